#include "sim/dexter_skills.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/control/potential.hpp"
#include "core/skills/hierarchical_program.hpp"
#include "sim/searchtrack_world.hpp"
#include "sim/skill_memory.hpp"

namespace aspectlab::sim {
namespace {

using control::ControllerState;

constexpr double kFingerLoad = 1.0;  // N on the feature, each finger
constexpr double kLiftHeight = 0.15, kPullDistance = 0.15;
constexpr double kSlowSpeed = 0.1;  // m/s, lifting and pulling

// The object's part of a hue: the largest whose colour segmentation would label so.
std::optional<std::size_t> feature_part(const Rig& rig, const std::string& hue) {
  std::optional<std::size_t> best;
  double best_volume = 0;
  for (std::size_t k = 0; k < rig.object_spec.parts.size(); ++k) {
    const Part& p = rig.object_spec.parts[k];
    if (hue_of(rig.scene.perception, p.colour) != hue) continue;
    const double v = p.size.prod();
    if (v > best_volume) {
      best_volume = v;
      best = k;
    }
  }
  return best;
}

// The part's long axis, as an index of its frame: a cylinder's is its z, a box's its longest side.
Eigen::Index long_axis(const Part& part) {
  Eigen::Index longest;
  part.size.maxCoeff(&longest);
  return part.shape == Part::Shape::Cylinder ? 2 : longest;
}

struct GraspPose {
  Eigen::Vector3d point;  // where the fingertips close
  Eigen::Matrix3d palm;   // world from palm: z up, x the closing direction
};

// A top grasp on a part: close across a long part, along a short one (its ends fit the hand).
GraspPose grasp_pose(const Rig& rig, std::size_t part_index) {
  const Part& part = rig.object_spec.parts[part_index];
  const Eigen::Isometry3d T = rig.world.pose(rig.object) * part.offset;
  const GripperSpec& g = *rig.robot.spec().arms[0].gripper;
  // The part's long axis and whether it fits between the fingers.
  const Eigen::Index axis_index = long_axis(part);
  Eigen::Vector3d axis = T.linear().col(axis_index);
  axis.z() = 0;
  if (axis.norm() < 1e-6) axis = Eigen::Vector3d::UnitX();
  axis.normalize();
  const bool fits_along = part.size(axis_index) < g.opening - 0.02;
  Eigen::Vector3d close = fits_along ? axis : Eigen::Vector3d(-axis.y(), axis.x(), 0);
  if (close.x() < 0) close = -close;  // of the two, the one nearer the wrist's rest: less turning
  GraspPose p;
  p.point = T.translation();
  if (!fits_along) {
    // Across a long part, as near the object's centre of mass as the fingers fit on it: the grip
    // then carries the weight without having to stop the object turning about the fingers.
    const Eigen::Vector3d along = T.linear().col(axis_index);
    const double half = part.size(axis_index) / 2 - g.finger.y() / 2 - 0.01;
    const double s = std::clamp((rig.world.centre_of_mass(rig.object) - p.point).dot(along), -half, half);
    p.point += s * along;
  }
  p.point.z() = std::max(p.point.z(), 0.03);
  p.palm.col(0) = close;
  p.palm.col(2) = Eigen::Vector3d::UnitZ();
  p.palm.col(1) = p.palm.col(2).cross(close);
  return p;
}

Eigen::Vector3d wrist_for(const Rig& rig, const Eigen::Vector3d& grasp_point) {
  const GripperSpec& g = *rig.robot.spec().arms[0].gripper;
  return grasp_point + Eigen::Vector3d(0, 0, g.palm.z() + 0.6 * g.finger.z());
}

// A finger's load on the feature: every part of that hue (the crimper's two red handles are one).
double finger_load(const Rig& rig, int finger, const std::string& hue) {
  double load = 0;
  for (std::size_t k = 0; k < rig.object_spec.parts.size(); ++k)
    if (hue_of(rig.scene.perception, rig.object_spec.parts[k].colour) == hue)
      load += rig.world.contact_force(finger, rig.object, k);
  return load;
}

bool holds(const Rig& rig, const std::string& hue) {
  const auto f = rig.robot.fingers(0);
  return finger_load(rig, f[0], hue) >= kFingerLoad && finger_load(rig, f[1], hue) >= kFingerLoad;
}

bool holds_over(Rig& rig, const std::string& hue, int periods = 10) {
  int n = 0;
  for (int k = 0; k < periods; ++k) {
    tick(rig);
    n += holds(rig, hue);
  }
  return 2 * n >= periods;
}

void open_and_retreat(Rig& rig, RobotState& state, std::string& trajectory) {
  rig.robot.grip(0, false);
  for (int k = 0; k < 30; ++k) tick(rig);
  state.holding.reset();
  move_hands(rig, {rig.robot.hand(0) + Eigen::Vector3d(0, 0, 0.12)}, 1.5, trajectory);
  go_home(rig, trajectory, 2.5);
}

// The top grasp's reference on a feature (Eq. 3.1): its pose, when the object has the feature
// and the wrist's place for it lies in the arm's workspace; none otherwise.
std::optional<GraspPose> grasp_reference(const Rig& rig, const std::string& hue) {
  const auto part = feature_part(rig, hue);
  if (!part) return std::nullopt;
  const GraspPose g = grasp_pose(rig, *part);
  if (!in_workspace(rig, 0, wrist_for(rig, g.point))) return std::nullopt;
  return g;
}

SkillResult run_grasp(Rig& rig, RobotState& state, const std::string& hue) {
  SkillResult out;
  if (state.holding) open_and_retreat(rig, state, out.trajectory);
  if (!feature_part(rig, hue)) return out.ended(ControllerState::NoReference, "the object has no " + hue + " feature");
  const auto g = grasp_reference(rig, hue);
  if (!g) return out.ended(ControllerState::NoReference, "the " + hue + " feature is outside the arm's workspace");
  const Eigen::Vector3d at = wrist_for(rig, g->point), above = at + Eigen::Vector3d(0, 0, 0.12);
  rig.robot.grip(0, false);
  rig.robot.set_palm_target(0, g->palm);
  if (move_hands(rig, {above}, 4.0, out.trajectory) == MotionEnd::TimedOut ||
      move_hands(rig, {at}, 2.0, out.trajectory, {}, kSlowSpeed) == MotionEnd::TimedOut) {
    open_and_retreat(rig, state, out.trajectory);
    return out.ended(ControllerState::Transient, "could not reach above the " + hue + " feature");
  }
  rig.robot.grip(0, true);
  for (int k = 0; k < 60; ++k) tick(rig);  // the fingers close and the load builds
  if (!holds_over(rig, hue)) {
    open_and_retreat(rig, state, out.trajectory);
    return out.ended(ControllerState::NoReference, "the fingers closed without a load on the " + hue + " feature");
  }
  state.holding = hue;
  out.state = ControllerState::Converged;
  out.reason = "holding the " + hue + " feature (" +
               std::to_string(int(finger_load(rig, rig.robot.fingers(0)[0], hue))) + " N, " +
               std::to_string(int(finger_load(rig, rig.robot.fingers(0)[1], hue))) + " N)";
  return out;
}

SkillResult run_pull(Rig& rig, RobotState& state) {
  SkillResult out;
  if (!state.holding) return out.ended(ControllerState::NoReference, "nothing grasped to pull");
  const Eigen::Vector3d start = rig.world.pose(rig.object).translation();
  const Eigen::Vector3d toward = Eigen::Vector3d(0, -kPullDistance, 0);
  const MotionEnd m = move_hands(rig, {rig.robot.hand(0) + toward}, 4.0, out.trajectory, {}, kSlowSpeed);
  const double moved = start.y() - rig.world.pose(rig.object).translation().y();
  open_and_retreat(rig, state, out.trajectory);
  settle(rig, 1.0);
  out.state =
      m != MotionEnd::TimedOut && moved > 0.6 * kPullDistance ? ControllerState::Converged : ControllerState::Transient;
  out.reason = "the object came " + std::to_string(int(std::lround(moved * 100))) + " cm nearer";
  return out;
}

SkillResult run_lift(Rig& rig, RobotState& state) {
  SkillResult out;
  if (!state.holding) return out.ended(ControllerState::NoReference, "nothing grasped to lift");
  const Eigen::Vector3d up = rig.robot.hand(0) + Eigen::Vector3d(0, 0, kLiftHeight);
  move_hands(rig, {up}, 4.0, out.trajectory, {}, kSlowSpeed);
  // Hold it up for half a second. What the robot feels over its last tenth (Eq. 3.1): the lift's
  // reference is the load in its fingers; a grasp that slipped leaves nothing to lift, '-', which
  // is what tells a head grasp from a handle grasp.
  int loaded = 0;
  for (int k = 0; k < 50; ++k) {
    tick(rig);
    if (k >= 40) loaded += holds(rig, *state.holding);
  }
  const bool held = 2 * loaded >= 10;
  // The world decides whether it really rose: the object's lowest point well above the table.
  const double clearance = object_bounds(rig).min().z();
  const bool lifted = clearance > 0.05;
  const double tilt_deg =
      std::acos(std::clamp(rig.world.pose(rig.object).linear()(2, 2), -1.0, 1.0)) * 180 / std::numbers::pi;

  move_hands(rig, {up - Eigen::Vector3d(0, 0, kLiftHeight - 0.01)}, 4.0, out.trajectory, {}, kSlowSpeed);
  open_and_retreat(rig, state, out.trajectory);
  settle(rig, 1.5);
  out.state = !held ? ControllerState::NoReference : lifted ? ControllerState::Converged : ControllerState::Transient;
  out.reason = lifted ? "the object rose " + std::to_string(int(std::lround(clearance * 100))) + " cm off the table"
               : !held
                   ? "the load left the fingers: the object slipped and stayed on the table (tilted " +
                         std::to_string(int(tilt_deg)) + " degrees)"
                   : "held, but the object stayed on the table (tilted " + std::to_string(int(tilt_deg)) + " degrees)";
  return out;
}

// PLACE: carry what is held, raised, until the object's centre is over the region's, lower it
// onto the table and let go. '-' when nothing is held or the load leaves the fingers on the way
// (a head grasp slips, as on LIFT); '1' when the object comes to rest inside the region.
SkillResult run_place(Rig& rig, RobotState& state, const std::string& region_name) {
  SkillResult out;
  if (!state.holding) return out.ended(ControllerState::NoReference, "nothing grasped to place");
  const Region& goal = rig.scene.placement.regions.at(region_name);
  const Eigen::Vector3d centre(0.5 * (goal.x[0] + goal.x[1]), 0.5 * (goal.y[0] + goal.y[1]), 0);
  const Eigen::Vector3d hand = rig.robot.hand(0), object = object_bounds(rig).center();
  const Eigen::Vector3d shift(centre.x() - object.x(), centre.y() - object.y(), 0);
  const Eigen::Vector3d up = hand + Eigen::Vector3d(0, 0, kLiftHeight), over = up + shift, down = hand + shift;
  if (!in_workspace(rig, 0, over) || !in_workspace(rig, 0, down))
    return out.ended(ControllerState::NoReference, "the " + region_name + " region is outside the arm's workspace");
  // The reference is the load in the fingers (Eq. 3.1): lost on the way, there is nothing to place.
  int loaded = 0, checked = 0;
  const auto carry = [&](const Eigen::Vector3d& to) {
    move_hands(rig, {to}, 5.0, out.trajectory, {}, kSlowSpeed);
    for (int k = 0; k < 10; ++k, ++checked) {
      tick(rig);
      loaded += holds(rig, *state.holding);
    }
  };
  carry(up);
  carry(over);
  const bool held = 2 * loaded >= checked;
  move_hands(rig, {down + Eigen::Vector3d(0, 0, 0.01)}, 4.0, out.trajectory, {}, kSlowSpeed);
  open_and_retreat(rig, state, out.trajectory);
  settle(rig, 1.5);
  const Eigen::Vector3d at = object_bounds(rig).center();
  const bool inside = goal.contains(at.x(), at.y());
  out.state = !held ? ControllerState::NoReference : inside ? ControllerState::Converged : ControllerState::Transient;
  const std::string where = "(" + std::to_string(int(std::lround(at.x() * 100))) + ", " +
                            std::to_string(int(std::lround(at.y() * 100))) + ") cm";
  out.reason = !held    ? "the load left the fingers on the way: the object slipped, now at " + where
               : inside ? "placed in the " + region_name + " region at " + where
                        : "let go outside the " + region_name + " region, at " + where;
  return out;
}

// REACHGRASP's force schema at the fingertips. Its effector reference u = (s, yaw): where along
// the feature the fingers close (s in [-1, 1] of the reachable half-length, around the point the
// head looks at) and how far the hand turns from the grasp's natural closing direction. SEARCH
// brings the open hand above that reference; TRACK descends ('0') and closes, '1' when both
// fingers carry a load on the feature, '-' when they close on nothing (then the hand opens and
// rises again, so SEARCH can sample anew); S◁T tracks when the hand is above a reference.
class FingertipSearchTrack final : public skills::SearchTrackEnvironment {
 public:
  // `looked_at`: the point the head looks at, asked when the schema starts (after the visual one).
  FingertipSearchTrack(Rig& rig, RobotState& state, std::string hue, std::size_t part,
                       std::function<Eigen::Vector3d()> looked_at, std::string& trajectory)
      : rig_(rig),
        state_(state),
        hue_(std::move(hue)),
        part_(part),
        looked_at_(std::move(looked_at)),
        trajectory_(trajectory) {}

  void present(std::uint64_t) override {
    rig_.robot.grip(0, false);
    seen_at_ = looked_at_();
    phase_ = Phase::Away;
  }
  std::array<double, 2> effector() const override { return u_; }

  skills::StState step(skills::StAction a, const std::array<double, 2>& reference) override {
    using skills::StAction;
    skills::StState out;
    const bool above = phase_ == Phase::Above || phase_ == Phase::Descended;
    const bool search =
        a == StAction::Search || a == StAction::TrackSubjectToSearch || (a == StAction::SearchSubjectToTrack && !above);
    const bool track = a == StAction::Track || (a == StAction::SearchSubjectToTrack && above) ||
                       (a == StAction::TrackSubjectToSearch && above);
    if (search) out.search = move_above(reference);
    if (track) out.track = close();
    // SEARCH in TRACK's null space while the fingers descend or close: it cannot act, so it is
    // left in progress rather than converged (which would draw it a new reference).
    if (a == StAction::SearchSubjectToTrack && track) out.search = ControllerState::Transient;
    return out;
  }

 private:
  enum class Phase { Away, Above, Descended };

  GraspPose pose_for(const std::array<double, 2>& u) const {
    GraspPose g = grasp_pose(rig_, part_);
    const Part& part = rig_.object_spec.parts[part_];
    const Eigen::Isometry3d T = rig_.world.pose(rig_.object) * part.offset;
    const Eigen::Index axis = long_axis(part);
    Eigen::Vector3d along = T.linear().col(axis);
    along.z() = 0;
    if (along.norm() > 1e-6) along.normalize();
    // Where the head looks, moved along the feature by s, at the grasp's height.
    const GripperSpec& gs = *rig_.robot.spec().arms[0].gripper;
    const double half = std::max(0.0, part.size(axis) / 2 - gs.finger.y() / 2 - 0.01);
    Eigen::Vector3d point = seen_at_ + u[0] * half * along;
    point.z() = g.point.z();
    g.point = point;
    g.palm = Eigen::AngleAxisd(u[1], Eigen::Vector3d::UnitZ()).toRotationMatrix() * g.palm;
    return g;
  }

  control::ControllerState move_above(const std::array<double, 2>& reference) {
    if (phase_ == Phase::Descended) release();
    u_ = reference;
    grasp_ = pose_for(reference);
    const Eigen::Vector3d at = wrist_for(rig_, grasp_.point);
    if (!in_workspace(rig_, 0, at)) {
      phase_ = Phase::Away;
      return ControllerState::NoReference;
    }
    rig_.robot.set_palm_target(0, grasp_.palm);
    const MotionEnd m = move_hands(rig_, {at + Eigen::Vector3d(0, 0, 0.12)}, 4.0, trajectory_);
    phase_ = m == MotionEnd::TimedOut ? Phase::Away : Phase::Above;
    return m == MotionEnd::TimedOut ? ControllerState::Transient : ControllerState::Converged;
  }

  control::ControllerState close() {
    if (phase_ == Phase::Away) return ControllerState::NoReference;  // no fingertip reference yet
    if (phase_ == Phase::Above) {
      const MotionEnd m = move_hands(rig_, {wrist_for(rig_, grasp_.point)}, 2.0, trajectory_, {}, kSlowSpeed);
      phase_ = Phase::Descended;
      return m == MotionEnd::TimedOut ? ControllerState::NoReference : ControllerState::Transient;
    }
    rig_.robot.grip(0, true);
    for (int k = 0; k < 60; ++k) tick(rig_);  // the fingers close and the load builds
    if (holds_over(rig_, hue_)) {
      state_.holding = hue_;
      return ControllerState::Converged;
    }
    release();
    return ControllerState::NoReference;
  }

  void release() {
    rig_.robot.grip(0, false);
    for (int k = 0; k < 30; ++k) tick(rig_);
    move_hands(rig_, {rig_.robot.hand(0) + Eigen::Vector3d(0, 0, 0.12)}, 1.5, trajectory_);
    phase_ = Phase::Above;
  }

  Rig& rig_;
  RobotState& state_;
  std::string hue_;
  std::size_t part_;
  std::function<Eigen::Vector3d()> looked_at_;
  Eigen::Vector3d seen_at_ = Eigen::Vector3d::Zero();
  std::string& trajectory_;
  Phase phase_ = Phase::Away;
  GraspPose grasp_;
  std::array<double, 2> u_{0, 0};
};

// The table point at the image centre, at height z: where the head looks after TRACK centred a blob.
Eigen::Vector3d point_at_image_centre(const PinholeCamera& camera, double z) {
  const Eigen::Isometry3d& T = camera.world_from_camera();
  const Eigen::Vector3d o = T.translation(), d = T.linear().col(2);
  const double t = std::abs(d.z()) > 1e-9 ? (z - o.z()) / d.z() : 0.0;
  return o + t * d;
}

SkillResult run_track_hue(const std::string& hue, PinholeCamera& camera, RobotState& state,
                          const std::function<Percept()>& look, const std::function<void()>& on_frame) {
  SkillResult out;
  const CameraSpec& c = camera.spec();
  // φ = ½|(centroid - centre)/scale|² over (pan, tilt); at small angles ∂(u,v)/∂(pan,tilt) = diag(-fx, fy).
  const control::Controller track(control::image_centroid({c.cx, c.cy}, 0.25 * c.width), "blob:" + hue, {0, 1}, 0.5);
  control::StateClassifier p(0.02, 3);
  const double period = 1.0 / 15;  // the head servos at the camera's rate
  for (int k = 0; k < 40; ++k) {
    const Percept seen = look();
    const HueBlob* blob = seen.largest_blob(hue);
    std::optional<control::Feedback> sigma;
    if (blob) {
      Eigen::MatrixXd J(2, 2);
      J << -c.fx, 0, 0, c.fy;
      sigma = control::Feedback{Eigen::Vector2d(blob->centroid.x, blob->centroid.y), J};
    }
    const auto term = track.evaluate(sigma);
    const ControllerState s = p.update(term ? std::optional<double>(term->phi) : std::nullopt, k * period);
    out.trajectory += control::to_char(s);
    if (!term) {
      out.state = s;
      out.reason = "no " + hue + " blob in view";
      return out;
    }
    state.pan = std::clamp(state.pan + term->du(0), c.pan_limits[0], c.pan_limits[1]);
    state.tilt = std::clamp(state.tilt + term->du(1), c.tilt_limits[0], c.tilt_limits[1]);
    camera.set_pan_tilt(state.pan, state.tilt);
    if (on_frame) on_frame();
    if (s == ControllerState::Converged && term->phi < 1e-3) {
      out.state = s;
      out.reason = "the " + hue + " blob is centred";
      return out;
    }
  }
  out.state = ControllerState::Transient;
  out.reason = "the " + hue + " blob is still moving in the image";
  return out;
}

}  // namespace

ReachGraspSchemas::ReachGraspSchemas(const CameraSpec& camera)
    : visual(skills::SearchDistribution(camera.pan_limits, camera.tilt_limits, 20, 12), visual_options()),
      force(skills::SearchDistribution({-1, 1}, {-0.5, 0.5}, 10, 5), force_options()) {}

skills::SearchTrackOptions ReachGraspSchemas::visual_options() {
  skills::SearchTrackOptions o;
  o.epsilon = 0.1;
  return o;
}

skills::SearchTrackOptions ReachGraspSchemas::force_options() {
  skills::SearchTrackOptions o;
  o.max_samples = 4;  // grasp references tried before the feature is judged ungraspable
  o.max_steps = 16;   // each period is a motion of the arm
  o.epsilon = 0.1;
  return o;
}

namespace {

SkillResult run_reach_grasp(const std::string& hue, Rig& rig, RobotState& state, PinholeCamera& camera,
                            const std::function<Percept()>& look, ReachGraspSchemas& schemas, Rng& rng) {
  const double start = rig.world.time();
  SkillResult out;
  if (state.holding) open_and_retreat(rig, state, out.trajectory);
  HeadSearchTrack head(camera.spec(), hue, [&](double pan, double tilt) {
    camera.set_pan_tilt(pan, tilt);
    return look();
  });
  head.point(state.pan, state.tilt);
  const auto part = feature_part(rig, hue);
  if (!part) return out.ended(ControllerState::NoReference, "the object has no " + hue + " feature");
  const double feature_z = (rig.world.pose(rig.object) * rig.object_spec.parts[*part].offset).translation().z();
  FingertipSearchTrack fingers(
      rig, state, hue, *part,
      [&] {
        const auto [pan, tilt] = head.effector();
        camera.set_pan_tilt(pan, tilt);
        return point_at_image_centre(camera, feature_z);
      },
      out.trajectory);
  const skills::ProgramOutcome r =
      skills::run_program({{"visual", &schemas.visual, &head}, {"force", &schemas.force, &fingers}}, rng, true);
  state.pan = head.effector()[0];
  state.tilt = head.effector()[1];
  camera.set_pan_tilt(state.pan, state.tilt);
  out.state = r.state;
  out.reason = "schemas " + r.trajectory() + ":";
  for (const auto& st : r.stages)
    out.reason += " " + st.name + " " + std::string(1, control::to_char(st.trial.end)) + " after " +
                  std::to_string(st.trial.steps) + " periods, " + std::to_string(st.trial.samples) + " samples;";
  if (r.state != ControllerState::Converged && state.holding) open_and_retreat(rig, state, out.trajectory);
  if (r.state != ControllerState::Converged) go_home(rig, out.trajectory, 2.5);
  out.duration_s = rig.world.time() - start;
  return out;
}

// Some part of the feature's hue faces the camera inside the image.
Gamma hue_in_view(const ProgramSpec& p, const SkillTruth& t) {
  for (const Part& part : t.object.parts) {
    if (hue_of(t.scene.perception, part.colour) != p.feature) continue;
    const Eigen::Vector3d c = t.camera.camera_from_world() * (t.pose * part.offset.translation());
    if (c.z() <= 0.05) continue;
    const Eigen::Vector2d px = t.camera.project(c);
    if (px.x() >= 0 && px.y() >= 0 && px.x() < t.scene.camera.width && px.y() < t.scene.camera.height)
      return Gamma::Plus;
  }
  return Gamma::Minus;
}

}  // namespace

std::vector<SkillKind> dexter_skill_kinds() {
  using A = SkillArgument;
  std::vector<SkillKind> k;
  k.push_back({"track-hue",
               "servo the pan/tilt head until the feature's largest blob is centred (Eqs. 2.1-2.2)",
               ProgramKind::Visual,
               {A::Feature},
               [](const ProgramSpec& p, SkillContext& c) {
                 return run_track_hue(p.feature, c.camera, c.robot, c.look, c.on_frame);
               },
               [](const ProgramSpec& p, const Percept& seen, const Rig&) {
                 return seen.largest_blob(p.feature) ? Gamma::Plus : Gamma::Minus;
               },
               hue_in_view});
  k.push_back({"reachable-hue",
               "the top grasp's reference on the feature: '+' when its blob is in view and the grasp lies in the "
               "arm's workspace, as top-grasp would find it before moving",
               ProgramKind::Visual,
               {A::Feature},
               {},  // nothing moves: the program is its reading
               [](const ProgramSpec& p, const Percept& seen, const Rig& rig) {
                 return seen.largest_blob(p.feature) && grasp_reference(rig, p.feature) ? Gamma::Plus : Gamma::Minus;
               },
               {}});
  k.push_back({"holding-hue",
               "the top grasp's force schema on the feature: '+' while both fingers carry a load on it",
               ProgramKind::Visual,
               {A::Feature},
               {},  // nothing moves: the program is its reading
               [](const ProgramSpec& p, const Percept&, const Rig& rig) {
                 return holds(rig, p.feature) ? Gamma::Plus : Gamma::Minus;
               },
               {}});
  k.push_back({"top-grasp",
               "a top grasp on the object's part of the feature's hue; '1' when both fingers carry a load",
               ProgramKind::Manual,
               {A::Feature},
               [](const ProgramSpec& p, SkillContext& c) {
                 return timed(c.rig, [&] { return run_grasp(c.rig, c.robot, p.feature); });
               },
               {},
               {}});
  k.push_back(
      {"draw-grasped",
       "draw the grasped feature 15 cm toward the robot along the table, then let go",
       ProgramKind::Manual,
       {},
       [](const ProgramSpec&, SkillContext& c) { return timed(c.rig, [&] { return run_pull(c.rig, c.robot); }); },
       {},
       {}});
  k.push_back(
      {"lift-grasped",
       "raise the grasped feature 15 cm; '1' only if the object left the table",
       ProgramKind::Manual,
       {},
       [](const ProgramSpec&, SkillContext& c) { return timed(c.rig, [&] { return run_lift(c.rig, c.robot); }); },
       {},
       {}});
  k.push_back({"place-grasped",
               "carry the grasped object over the scene region, lower it and let go; '1' when it rests inside",
               ProgramKind::Manual,
               {A::Region},
               [](const ProgramSpec& p, SkillContext& c) {
                 return timed(c.rig, [&] { return run_place(c.rig, c.robot, p.region); });
               },
               {},
               {}});
  k.push_back(
      {"reach-grasp",
       "REACHGRASP (Sec. 2.3.3.2): a visual and a force SEARCHTRACK schema that learn where to grasp the feature",
       ProgramKind::Manual,
       {A::Feature},
       [](const ProgramSpec& p, SkillContext& c) {
         return run_reach_grasp(p.feature, c.rig, c.robot, c.camera, c.look,
                                c.memory.reach_grasp(p.feature, c.rig.scene.camera), c.rng);
       },
       {},
       {}});
  return k;
}

}  // namespace aspectlab::sim
