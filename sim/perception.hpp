// Perception on the rendered image: the real AprilTag detector gives which tags are seen, and
// each tag's pose in the camera frame from its four corners (cv::solvePnP with IPPE_SQUARE, as
// accurate as estimate_tag_pose and ~100x faster, notes); OpenCV HSV segmentation gives the
// blobs of each named hue (centroid, area, eccentricity). Visual programs read only this.
#pragma once
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/renderer.hpp"
#include "sim/scene.hpp"
#include "sim/tag_family.hpp"

namespace aspectlab::sim {

struct TagObservation {
  TagDetection detection;
  Eigen::Isometry3d camera_from_tag = Eigen::Isometry3d::Identity();  // z out of the tag's face
};

struct HueBlob {
  std::string hue;
  cv::Point2d centroid;
  double area_px = 0;
  double eccentricity = 0;  // 0 for a disc, toward 1 for a line
};

struct Percept {
  std::vector<TagObservation> tags;  // known ids only
  std::vector<HueBlob> blobs;        // largest first within each hue
  bool sees_tag(int id) const;
  const HueBlob* largest_blob(const std::string& hue) const;
};

// The hue class an RGB colour falls in, as the segmentation would label its pixels.
std::optional<std::string> hue_of(const PerceptionSpec& spec, const Rgb& colour);

class Perception {
 public:
  Perception(const Scene& scene, const TagFamily& tags);
  Percept perceive(const cv::Mat& bgr) const;
  // The image with detections drawn on it: tag outlines and ids, blob centroids.
  static void draw(cv::Mat& bgr, const Percept& p);

 private:
  const TagFamily& tags_;
  PinholeCamera camera_;
  PerceptionSpec spec_;
  std::map<int, double> tag_sizes_;  // printed size, white border included
};

}  // namespace aspectlab::sim
