// Which tags a camera sees, from geometry alone (independent of the renderer and the detector):
// a tag is seen when its face points at the camera within the workable angle, all its corners
// project inside the image with a margin, and it is near enough to resolve. The ground truth
// for TRACK-tag<k> (World::true_state) and the oracle the perception test checks against.
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "sim/renderer.hpp"
#include "sim/scene.hpp"

namespace aspectlab::sim {

constexpr double kWorkableAngleDeg = 75;  // beyond it a tag is too foreshortened to decode

struct TagVisibility {
  int id = 0;
  double angle_deg = 180;  // between the face's normal and the line of sight
  bool in_frame = false;
  bool seen = false;
};

std::vector<TagVisibility> tag_visibility(const PinholeCamera& camera, const ObjectSpec& object,
                                          const Eigen::Isometry3d& pose);

// The tag on the face whose outward normal is closest to `world_direction`.
int tag_facing(const ObjectSpec& object, const Eigen::Isometry3d& pose, const Eigen::Vector3d& world_direction);

}  // namespace aspectlab::sim
