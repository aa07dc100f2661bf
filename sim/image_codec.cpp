#include "sim/image_codec.hpp"

#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

namespace aspectlab::sim {

std::vector<unsigned char> encode_jpeg(const cv::Mat& bgr, int quality) {
  std::vector<unsigned char> out;
  if (!cv::imencode(".jpg", bgr, out, {cv::IMWRITE_JPEG_QUALITY, quality}))
    throw std::runtime_error("JPEG encoding failed");
  return out;
}

void write_png(const std::filesystem::path& file, const cv::Mat& bgr) {
  if (!cv::imwrite(file.string(), bgr)) throw std::runtime_error(file.string() + ": cannot write the image");
}

}  // namespace aspectlab::sim
