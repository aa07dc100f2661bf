#include "sim/searchtrack_world.hpp"

#include <cmath>
#include <stdexcept>

#include "core/control/controller.hpp"
#include "core/control/potential.hpp"
#include "core/util/rng.hpp"

namespace aspectlab::sim {

using control::ControllerState;
using skills::StAction;

namespace {

constexpr double kSearchTolerance = 0.02;  // rad: SEARCH has converged on its reference
constexpr double kTrackTolerance = 12;     // px: the cue is centred
constexpr double kMaxStep = 0.12;          // rad per decision period

}  // namespace

HeadSearchTrack::HeadSearchTrack(CameraSpec camera, std::string hue, Look look)
    : camera_(std::move(camera)), hue_(std::move(hue)), look_(std::move(look)) {}

SearchTrackWorld::SearchTrackWorld(const Scene& scene, std::string hue)
    : HeadSearchTrack(scene.camera, std::move(hue), [this](double pan, double tilt) { return render(pan, tilt); }),
      scene_(scene),
      renderer_(scene_, tags_),
      perception_(scene_, tags_) {
  if (!scene_.motion_cues) throw SceneError("scene " + scene_.name + " has no motion_cues to search for");
  if (!scene_.camera.pan_tilt) throw SceneError("scene " + scene_.name + " has no pan/tilt head");
  table_ = {table_part(scene_.table)};
  Part m;
  const double s = scene_.motion_cues->size;
  m.size = {s, s, s};
  m.colour = scene_.motion_cues->colour;
  marker_ = {m};
}

void SearchTrackWorld::present(std::uint64_t seed) {
  Rng rng(seed);
  const auto& mix = scene_.motion_cues->mixture;
  std::vector<double> w;
  for (const auto& k : mix) w.push_back(k.weight);
  const auto& k = mix[std::discrete_distribution<std::size_t>(w.begin(), w.end())(rng)];
  cue_ = {std::normal_distribution<double>(k.mean[0], k.sigma[0])(rng),
          std::normal_distribution<double>(k.mean[1], k.sigma[1])(rng)};
  frame_ = seed;
}

Percept SearchTrackWorld::render(double pan, double tilt) {
  renderer_.camera().set_pan_tilt(pan, tilt);
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.translation() = Eigen::Vector3d(cue_[0], cue_[1], scene_.motion_cues->size / 2);
  return perception_.perceive(
      renderer_.render({{&table_, Eigen::Isometry3d::Identity(), nullptr}, {&marker_, at, nullptr}}, ++frame_));
}

std::array<double, 2> SearchTrackWorld::angles_toward(std::array<double, 2> xy) const {
  // Solve for the angles that put the point at the principal point, by Gauss-Newton on the
  // same potential TRACK descends (the head's own kinematics, no image needed).
  PinholeCamera cam(scene_.camera);
  double pan = 0, tilt = 0;
  const Eigen::Vector3d p(xy[0], xy[1], scene_.motion_cues->size / 2);
  for (int k = 0; k < 50; ++k) {
    cam.set_pan_tilt(pan, tilt);
    const Eigen::Vector2d px = cam.project(cam.camera_from_world() * p);
    pan += (px.x() - scene_.camera.cx) / scene_.camera.fx;   // ∂u/∂pan = -fx
    tilt -= (px.y() - scene_.camera.cy) / scene_.camera.fy;  // ∂v/∂tilt = fy
  }
  return {pan, tilt};
}

skills::StState HeadSearchTrack::step(StAction a, const std::array<double, 2>& reference) {
  const CameraSpec& c = camera_;
  const Percept seen = look_(pan_, tilt_);
  const HueBlob* blob = seen.largest_blob(hue_);
  const control::Controller search(control::configuration(Eigen::Vector2d(reference[0], reference[1])), "pan-tilt-ref",
                                   {0, 1}, 0.6);
  const control::Controller track(control::image_centroid({c.cx, c.cy}, 0.25 * c.width), "cue", {0, 1}, 0.6);
  std::optional<control::Feedback> head = control::Feedback{Eigen::Vector2d(pan_, tilt_), Eigen::Matrix2d::Identity()};
  std::optional<control::Feedback> cue;
  if (blob) {
    Eigen::Matrix2d J;
    J << -c.fx, 0, 0, c.fy;
    cue = control::Feedback{Eigen::Vector2d(blob->centroid.x, blob->centroid.y), J};
  }
  const auto s_term = search.evaluate(head);
  const auto t_term = track.evaluate(cue);
  std::vector<control::ControlTerm> terms;  // by priority, only controllers with a reference act
  switch (a) {
    case StAction::Search:
      terms = {*s_term};
      break;
    case StAction::Track:
      if (t_term) terms = {*t_term};
      break;
    case StAction::SearchSubjectToTrack:  // SEARCH in TRACK's null space
      if (t_term)
        terms = {*t_term, *s_term};
      else
        terms = {*s_term};
      break;
    case StAction::TrackSubjectToSearch:
      terms = t_term ? std::vector<control::ControlTerm>{*s_term, *t_term} : std::vector<control::ControlTerm>{*s_term};
      break;
  }
  if (!terms.empty()) {
    Eigen::VectorXd du = control::subject_to(terms);
    if (du.norm() > kMaxStep) du *= kMaxStep / du.norm();
    pan_ = std::clamp(pan_ + du(0), c.pan_limits[0], c.pan_limits[1]);
    tilt_ = std::clamp(tilt_ + du(1), c.tilt_limits[0], c.tilt_limits[1]);
  }
  // The states after the period, from each evaluated controller's potential.
  skills::StState out;
  const bool search_runs = a != StAction::Track, track_runs = a != StAction::Search;
  if (search_runs)
    out.search = std::hypot(pan_ - reference[0], tilt_ - reference[1]) < kSearchTolerance ? ControllerState::Converged
                                                                                          : ControllerState::Transient;
  if (track_runs) {
    const Percept now = look_(pan_, tilt_);  // kept: the blob points into it
    const HueBlob* after = now.largest_blob(hue_);
    if (!after)
      out.track = ControllerState::NoReference;
    else
      out.track = std::hypot(after->centroid.x - c.cx, after->centroid.y - c.cy) < kTrackTolerance
                      ? ControllerState::Converged
                      : ControllerState::Transient;
  }
  return out;
}

}  // namespace aspectlab::sim
