// Dexter's pan/tilt head as a SEARCHTRACK environment (Sec. 2.3.3.1, Fig. 2.1). SEARCH drives
// (pan, tilt) to its sampled reference under a configuration potential; TRACK centres the hue's
// blob under the image-centroid potential (J from the intrinsics); the composite actions put one
// in the other's null space (Eq. 2.3). Each controller's state comes from its potential: TRACK
// reads the rendered image through perception, so a blob out of view is '-', exactly as the
// camera sees it. HeadSearchTrack looks at whatever `look` renders (in SimWorld: the scene with
// the robot, for REACHGRASP's visual schema); SearchTrackWorld is the table alone with a motion
// cue appearing where the scene's mixture puts it.
#pragma once
#include <array>
#include <functional>
#include <string>

#include "core/skills/searchtrack.hpp"
#include "sim/perception.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"

namespace aspectlab::sim {

class HeadSearchTrack : public skills::SearchTrackEnvironment {
 public:
  using Look = std::function<Percept(double pan, double tilt)>;
  HeadSearchTrack(CameraSpec camera, std::string hue, Look look);

  void present(std::uint64_t) override {}  // the scene is as it is; the head starts where it points
  std::array<double, 2> effector() const override { return {pan_, tilt_}; }
  skills::StState step(skills::StAction a, const std::array<double, 2>& search_reference) override;
  void point(double pan, double tilt) {
    pan_ = pan;
    tilt_ = tilt;
  }

 private:
  CameraSpec camera_;
  std::string hue_;
  Look look_;
  double pan_ = 0, tilt_ = 0;
};

class SearchTrackWorld final : public HeadSearchTrack {
 public:
  explicit SearchTrackWorld(const Scene& scene, std::string hue = "red");

  void present(std::uint64_t seed) override;
  // The head angles that centre a table point in the image (for checking what M learned).
  std::array<double, 2> angles_toward(std::array<double, 2> table_xy) const;

 private:
  Percept render(double pan, double tilt);

  Scene scene_;
  TagFamily tags_;
  Renderer renderer_;
  Perception perception_;
  std::vector<Part> table_, marker_;
  std::array<double, 2> cue_{0, 0.5};
  std::uint64_t frame_ = 0;
};

}  // namespace aspectlab::sim
