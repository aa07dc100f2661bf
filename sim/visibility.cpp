#include "sim/visibility.hpp"

#include <cmath>
#include <numbers>

namespace aspectlab::sim {

std::vector<TagVisibility> tag_visibility(const PinholeCamera& camera, const ObjectSpec& object,
                                          const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d eye = camera.world_from_camera().translation();
  const CameraSpec& spec = camera.spec();
  constexpr double kMarginPx = 4;
  std::vector<TagVisibility> out;
  for (const TagSpec& t : object.tags) {
    const Part& part = object.parts[t.part];
    const FaceFrame f = face_frame(part.size, t.face);
    const Eigen::Isometry3d T = pose * part.offset;
    const Eigen::Vector3d centre = T * (f.normal * f.offset);
    const Eigen::Vector3d normal = T.linear() * f.normal;
    const Eigen::Vector3d to_eye = (eye - centre).normalized();
    TagVisibility v;
    v.id = t.id;
    v.angle_deg = std::acos(std::clamp(normal.dot(to_eye), -1.0, 1.0)) * 180 / std::numbers::pi;
    v.in_frame = true;
    const double h = t.size / 2;
    for (const auto& [su, sv] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
      const Eigen::Vector3d c = camera.camera_from_world() * (T * (f.normal * f.offset + su * h * f.u + sv * h * f.v));
      if (c.z() <= 0.05) {
        v.in_frame = false;
        break;
      }
      const Eigen::Vector2d px = camera.project(c);
      if (px.x() < kMarginPx || px.y() < kMarginPx || px.x() > spec.width - kMarginPx ||
          px.y() > spec.height - kMarginPx)
        v.in_frame = false;
    }
    v.seen = v.in_frame && v.angle_deg <= kWorkableAngleDeg;
    out.push_back(v);
  }
  return out;
}

int tag_facing(const ObjectSpec& object, const Eigen::Isometry3d& pose, const Eigen::Vector3d& dir) {
  int best = -1;
  double best_dot = -2;
  for (const TagSpec& t : object.tags) {
    const Part& part = object.parts[t.part];
    const Eigen::Vector3d n = (pose * part.offset).linear() * face_frame(part.size, t.face).normal;
    if (n.dot(dir) > best_dot) {
      best_dot = n.dot(dir);
      best = t.id;
    }
  }
  return best;
}

}  // namespace aspectlab::sim
