// Camera frames as files and streams: JPEG for the live channel, PNG for `sim run --out`.
#pragma once
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace aspectlab::sim {

std::vector<unsigned char> encode_jpeg(const cv::Mat& bgr, int quality = 80);
void write_png(const std::filesystem::path& file, const cv::Mat& bgr);

}  // namespace aspectlab::sim
