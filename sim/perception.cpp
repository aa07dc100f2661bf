#include "sim/perception.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace aspectlab::sim {

bool Percept::sees_tag(int id) const {
  return std::any_of(tags.begin(), tags.end(), [id](const TagObservation& t) { return t.detection.id == id; });
}

const HueBlob* Percept::largest_blob(const std::string& hue) const {
  for (const auto& b : blobs)
    if (b.hue == hue) return &b;
  return nullptr;
}

std::optional<std::string> hue_of(const PerceptionSpec& spec, const Rgb& c) {
  cv::Mat rgb(1, 1, CV_8UC3, cv::Scalar(c[2], c[1], c[0])), hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_BGR2HSV);
  const cv::Vec3b v = hsv.at<cv::Vec3b>(0, 0);
  for (const HueClass& h : spec.hues) {
    const bool hue_ok =
        h.hue[0] <= h.hue[1] ? v[0] >= h.hue[0] && v[0] <= h.hue[1] : v[0] >= h.hue[0] || v[0] <= h.hue[1];
    if (hue_ok && v[1] >= h.min_saturation && v[2] >= h.min_value) return h.name;
  }
  return std::nullopt;
}

Perception::Perception(const Scene& scene, const TagFamily& tags)
    : tags_(tags), camera_(scene.camera), spec_(scene.perception) {
  for (const auto& o : scene.objects)
    for (const auto& t : o.tags) tag_sizes_[t.id] = t.size;
}

Percept Perception::perceive(const cv::Mat& bgr) const {
  Percept out;
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  const cv::Matx33d K = camera_.intrinsics();
  for (TagDetection& d : tags_.detect(grey, spec_.min_tag_margin)) {
    const auto size = tag_sizes_.find(d.id);
    if (size == tag_sizes_.end()) continue;  // a known-id check removes rare false positives (notes)
    // tag36h11: the black square is 8 of the bitmap's 10 cells.
    const double h = size->second * 0.8 / 2;
    // The detector's corner order runs counterclockwise in the image from bottom-left.
    const std::vector<cv::Point3d> object{{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
    cv::Vec3d rvec, tvec;
    TagObservation t{d, Eigen::Isometry3d::Identity()};
    if (cv::solvePnP(object, d.corners, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE_SQUARE)) {
      cv::Matx33d R;
      cv::Rodrigues(rvec, R);
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) t.camera_from_tag.linear()(i, j) = R(i, j);
        t.camera_from_tag.translation()(i) = tvec[i];
      }
    }
    out.tags.push_back(std::move(t));
  }
  if (!spec_.hues.empty()) {
    cv::Mat hsv;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    for (const HueClass& c : spec_.hues) {
      cv::Mat mask;
      const auto in_range = [&](int lo, int hi, cv::Mat& m) {
        cv::inRange(hsv, cv::Scalar(lo, c.min_saturation, c.min_value), cv::Scalar(hi, 255, 255), m);
      };
      if (c.hue[0] <= c.hue[1]) {
        in_range(c.hue[0], c.hue[1], mask);
      } else {  // wraps through 0 (red)
        cv::Mat a, b;
        in_range(c.hue[0], 180, a);
        in_range(0, c.hue[1], b);
        mask = a | b;
      }
      cv::Mat labels, stats, centroids;
      const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
      std::vector<HueBlob> found;
      for (int i = 1; i < n; ++i) {
        const double area = stats.at<int>(i, cv::CC_STAT_AREA);
        if (area < spec_.min_blob_area_px) continue;
        const cv::Moments m = cv::moments(labels == i, true);
        const double a = m.mu20 / m.m00, b = m.mu11 / m.m00, cc = m.mu02 / m.m00;
        const double root = std::sqrt(4 * b * b + (a - cc) * (a - cc));
        const double l1 = (a + cc + root) / 2, l2 = (a + cc - root) / 2;
        const double ecc = l1 > 0 ? std::sqrt(std::max(0.0, 1 - l2 / l1)) : 0.0;
        found.push_back({c.name, {centroids.at<double>(i, 0), centroids.at<double>(i, 1)}, area, ecc});
      }
      std::sort(found.begin(), found.end(), [](const HueBlob& x, const HueBlob& y) { return x.area_px > y.area_px; });
      out.blobs.insert(out.blobs.end(), found.begin(), found.end());
    }
  }
  return out;
}

void Perception::draw(cv::Mat& bgr, const Percept& p) {
  for (const auto& t : p.tags) {
    std::vector<cv::Point> poly;
    for (const auto& c : t.detection.corners) poly.emplace_back(int(std::lround(c.x)), int(std::lround(c.y)));
    cv::polylines(bgr, poly, true, cv::Scalar(0, 220, 0), 2, cv::LINE_AA);
    cv::putText(bgr, std::to_string(t.detection.id), t.detection.center, cv::FONT_HERSHEY_SIMPLEX, 0.8,
                cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
  }
  for (const auto& b : p.blobs) {
    cv::drawMarker(bgr, b.centroid, cv::Scalar(255, 255, 0), cv::MARKER_CROSS, 16, 2);
    cv::putText(bgr, b.hue, b.centroid + cv::Point2d(8, -8), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 0), 1);
  }
}

}  // namespace aspectlab::sim
