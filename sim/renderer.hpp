// The pinhole camera, rendered with OpenCV: every face of every box and cylinder part is
// back-face culled, clipped at the near plane, projected with the scene's intrinsics, flat
// shaded (ambient + Lambert) and painted far to near; tags are warped onto their faces from the
// AprilTag library's own bitmaps; optional Gaussian noise. Perception reads the result.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/scene.hpp"
#include "sim/tag_family.hpp"

namespace aspectlab::sim {

// Something to draw: parts in a frame at `pose`, with the tags on them.
struct Drawable {
  const std::vector<Part>* parts = nullptr;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const std::vector<TagSpec>* tags = nullptr;
};

// The camera model alone: pose and projection, for perception and for geometry tests.
class PinholeCamera {
 public:
  explicit PinholeCamera(const CameraSpec& spec);
  const CameraSpec& spec() const { return spec_; }
  const Eigen::Isometry3d& world_from_camera() const { return world_from_camera_; }
  const Eigen::Isometry3d& camera_from_world() const { return camera_from_world_; }
  Eigen::Vector2d project(const Eigen::Vector3d& camera_point) const;
  cv::Matx33d intrinsics() const;
  // A pan/tilt head turns the camera from its mounting pose (the scene's position and look_at).
  void set_pan_tilt(double pan, double tilt);

 private:
  CameraSpec spec_;
  Eigen::Isometry3d mount_, world_from_camera_, camera_from_world_;
};

class Renderer {
 public:
  Renderer(const Scene& scene, const TagFamily& tags);

  // A BGR frame; `noise_seed` picks the noise pattern, so a frame replays exactly.
  cv::Mat render(const std::vector<Drawable>& drawables, std::uint64_t noise_seed = 0) const;
  const PinholeCamera& camera() const { return camera_; }
  PinholeCamera& camera() { return camera_; }

 private:
  PinholeCamera camera_;
  Eigen::Vector3d light_;
  std::map<int, cv::Mat> tag_bitmaps_;  // BGR, white border included
  cv::Mat noise_plus_, noise_minus_;    // precomputed once: per-frame randn costs 2.4 ms (notes)
};

}  // namespace aspectlab::sim
