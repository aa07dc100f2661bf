// Perception against geometry: over 100 placements drawn as trials draw them, the tags the real
// detector finds on the rendered image are exactly those the visibility oracle (sim/visibility,
// which never looks at pixels) says the camera sees at a workable angle; poses agree too.
#include "sim/perception.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/util/rng.hpp"
#include "sim/visibility.hpp"

namespace aspectlab::sim {
namespace {

const Scene& scene() {
  static const Scene s = load_scene(std::string(ASPECTLAB_SOURCE_DIR) + "/data/scenes/two-boxes.json");
  return s;
}

Eigen::Isometry3d random_placement(Rng& rng, const ObjectSpec& o) {
  const Placement& p = scene().placement;
  auto it = p.regions.begin();
  std::advance(it, std::uniform_int_distribution<std::size_t>(0, p.regions.size() - 1)(rng));
  // Wider than a trial's regions in x, so tags near the image's edge and side faces occur too.
  std::uniform_real_distribution<double> ux(it->second.x[0] - 0.15, it->second.x[1] + 0.15);
  std::uniform_real_distribution<double> uy(it->second.y[0], it->second.y[1]);
  std::uniform_real_distribution<double> yaw(-p.yaw_jitter_rad, p.yaw_jitter_rad);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()) *
                p.orientations[std::uniform_int_distribution<std::size_t>(0, p.orientations.size() - 1)(rng)])
                   .toRotationMatrix();
  const Eigen::AlignedBox3d b = world_bounds(o.parts, T);
  T.translation() = Eigen::Vector3d(ux(rng), uy(rng), 0) - Eigen::Vector3d(b.center().x(), b.center().y(), b.min().z());
  return T;
}

TEST(Perception, DetectsExactlyTheTagsGeometrySaysTheCameraSees) {
  TagFamily family;
  Renderer renderer(scene(), family);
  Perception perception(scene(), family);
  Part table;
  table.size = scene().table.size;
  table.offset.translation() = Eigen::Vector3d(scene().table.center.x(), scene().table.center.y(), -table.size.z() / 2);
  const std::vector<Part> table_parts{table};
  Rng rng(2026);
  int seen_faces = 0, near_threshold = 0, max_error_mm = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const ObjectSpec& o = scene().objects[std::size_t(trial) % scene().objects.size()];
    const Eigen::Isometry3d pose = random_placement(rng, o);
    const cv::Mat img = renderer.render(
        {{&table_parts, Eigen::Isometry3d::Identity(), nullptr}, {&o.parts, pose, &o.tags}}, std::uint64_t(trial));
    const Percept p = perception.perceive(img);
    std::multiset<int> expected, found;
    const auto visibility = tag_visibility(renderer.camera(), o, pose);  // in the order of o.tags
    for (const auto& v : visibility) {
      if (v.seen) expected.insert(v.id);
      if (std::abs(v.angle_deg - kWorkableAngleDeg) < 5 && v.in_frame) ++near_threshold;
    }
    for (const auto& t : p.tags) found.insert(t.detection.id);
    EXPECT_EQ(found, expected) << "placement " << trial << " of " << o.name;
    seen_faces += int(expected.size());
    // The PnP pose of each tag seen once puts it where it is (within 2 cm).
    for (std::size_t k = 0; k < o.tags.size(); ++k) {
      const TagSpec& t = o.tags[k];
      if (!visibility[k].seen || expected.count(t.id) != 1 || found.count(t.id) != 1) continue;
      const Part& part = o.parts[t.part];
      const FaceFrame f = face_frame(part.size, t.face);
      const Eigen::Vector3d truth =
          renderer.camera().camera_from_world() * (pose * part.offset * (f.normal * f.offset));
      for (const auto& obs : p.tags)
        if (obs.detection.id == t.id) {
          const double err = (obs.camera_from_tag.translation() - truth).norm();
          max_error_mm = std::max(max_error_mm, int(err * 1000));
          EXPECT_LT(err, 0.02) << "tag " << t.id << " in placement " << trial;
        }
    }
  }
  EXPECT_GT(seen_faces, 150);  // about two faces a placement: the test looks at something
  // No face sat within 5 degrees of the workable angle, where the detector and the oracle
  // could honestly disagree: the comparison above is sharp.
  EXPECT_EQ(near_threshold, 0);
  RecordProperty("max_pose_error_mm", max_error_mm);
}

TEST(Perception, FindsHueBlobs) {
  Scene s = scene();
  s.perception.hues = {{"red", {170, 10}, 100, 50}};
  s.objects[0].parts[0].colour = {220, 30, 30};
  s.objects[0].tags.clear();
  TagFamily family;
  Renderer renderer(s, family);
  Perception perception(s, family);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0, 0.45, 0.1);
  const Percept p = perception.perceive(renderer.render({{&s.objects[0].parts, pose, nullptr}}));
  const HueBlob* red = p.largest_blob("red");
  ASSERT_NE(red, nullptr);
  const Eigen::Vector2d centre =
      renderer.camera().project(renderer.camera().camera_from_world() * Eigen::Vector3d(0, 0.45, 0.1));
  EXPECT_NEAR(red->centroid.x, centre.x(), 15);
  EXPECT_NEAR(red->centroid.y, centre.y(), 40);  // the top face shifts the blob upward
  EXPECT_GT(red->area_px, 2000);
  EXPECT_EQ(p.largest_blob("blue"), nullptr);
}

}  // namespace
}  // namespace aspectlab::sim
