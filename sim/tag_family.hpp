// AprilTag tag36h11 bitmaps and detection (the simulated stand-in for the ARTags of Sec. 4.4):
// tags are drawn from the library's own family bitmaps and read back by the real detector,
// so a visual program's state comes from pixels, not from the simulator's ground truth.
#pragma once
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

namespace aspectlab::sim {

struct TagDetection {
  int id = 0;
  cv::Point2d center;
  std::vector<cv::Point2d> corners;  // OpenCV pixel convention (the library's +0.5 px removed)
  double decision_margin = 0;
};

class TagFamily {
 public:
  TagFamily();
  ~TagFamily();
  TagFamily(const TagFamily&) = delete;
  TagFamily& operator=(const TagFamily&) = delete;

  // The tag's bitmap with its white border, each cell `cell_px` pixels wide (8-bit grey).
  cv::Mat render(int id, int cell_px) const;
  // Tags found in an 8-bit grey image; detections below `min_margin` are dropped.
  std::vector<TagDetection> detect(const cv::Mat& grey, double min_margin = 30.0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aspectlab::sim
