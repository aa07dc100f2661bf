#include "sim/image_codec.hpp"

#include <mutex>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

namespace aspectlab::sim {

namespace {
// One encode (or write) at a time: two tasks' frames encoded at once drew a race report inside OpenCV's
// image codecs (an open upstream report, opencv/opencv#24538, shows the same), and whether it is
// a real one is not known. A frame takes about a millisecond, so waiting costs little.
std::mutex encoding;
}  // namespace

std::vector<unsigned char> encode_jpeg(const cv::Mat& bgr, int quality) {
  std::vector<unsigned char> out;
  const std::lock_guard lock(encoding);
  if (!cv::imencode(".jpg", bgr, out, {cv::IMWRITE_JPEG_QUALITY, quality}))
    throw std::runtime_error("JPEG encoding failed");
  return out;
}

void write_png(const std::filesystem::path& file, const cv::Mat& bgr) {
  const std::lock_guard lock(encoding);
  if (!cv::imwrite(file.string(), bgr)) throw std::runtime_error(file.string() + ": cannot write the image");
}

}  // namespace aspectlab::sim
