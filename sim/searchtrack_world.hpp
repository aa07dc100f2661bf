// The SEARCHTRACK schema's world (Sec. 2.3.3.1, Fig. 2.1): Dexter's pan/tilt head over the table,
// a motion cue appearing where the scene's mixture puts it. SEARCH drives (pan, tilt) to its
// sampled reference under a configuration potential; TRACK centres the cue's blob under the
// image-centroid potential (J from the intrinsics); the composite actions put one in the other's
// null space (Eq. 2.3). Each controller's state comes from its potential: TRACK reads the
// rendered image through perception, so a cue out of view is '-', exactly as the camera sees it.
#pragma once
#include <array>

#include "core/skills/searchtrack.hpp"
#include "sim/perception.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"

namespace aspectlab::sim {

class SearchTrackWorld final : public skills::SearchTrackEnvironment {
 public:
  explicit SearchTrackWorld(const Scene& scene, std::string hue = "red");

  void present(std::uint64_t seed) override;
  std::array<double, 2> effector() const override { return {pan_, tilt_}; }
  skills::StState step(skills::StAction a, const std::array<double, 2>& search_reference) override;

  // The head angles that centre a table point in the image (for checking what M learned).
  std::array<double, 2> angles_toward(std::array<double, 2> table_xy) const;

 private:
  Percept look();

  Scene scene_;
  std::string hue_;
  TagFamily tags_;
  Renderer renderer_;
  Perception perception_;
  std::vector<Part> table_, marker_;
  std::array<double, 2> cue_{0, 0.5};
  double pan_ = 0, tilt_ = 0;
  std::uint64_t frame_ = 0;
};

}  // namespace aspectlab::sim
