#include "sim/sim_world.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "sim/ubot_skills.hpp"
#include "sim/visibility.hpp"

namespace aspectlab::sim {
namespace {

constexpr int kRobotGroup = 1;
constexpr std::string_view kTrackTag = "TRACK-tag";

// TRACK-<hue>: a visual program on a colour feature.
std::optional<std::string> tracked_hue(const Scene& scene, const std::string& program) {
  if (program.rfind("TRACK-", 0) != 0) return std::nullopt;
  const std::string hue = program.substr(6);
  for (const auto& h : scene.perception.hues)
    if (h.name == hue) return hue;
  return std::nullopt;
}

bool is_dexter(const Scene& scene) { return scene.robot && scene.robot->name == "dexter"; }

// GRASP-<hue> or REACHGRASP-<hue>: a grasp of a colour feature.
std::optional<std::string> grasped_hue(const Scene& scene, const std::string& program) {
  for (const std::string prefix : {"GRASP-", "REACHGRASP-"})
    if (program.rfind(prefix, 0) == 0) return tracked_hue(scene, "TRACK-" + program.substr(prefix.size()));
  return std::nullopt;
}

std::optional<int> tracked_tag(const std::string& program) {
  if (program.rfind(kTrackTag, 0) != 0) return std::nullopt;
  try {
    return std::stoi(program.substr(kTrackTag.size()));
  } catch (const std::exception&) { return std::nullopt; }
}

}  // namespace

SimWorld::SimWorld(Scene scene, const ObjectModel& model, SimOptions options)
    : scene_(std::move(scene)),
      model_(model),
      options_(std::move(options)),
      renderer_(scene_, tags_),
      perception_(scene_, tags_) {
  if (!scene_.robot) throw SceneError("scene " + scene_.name + " has no robot to run skills with");
  for (const auto& o : model_.objects) scene_.object(o.name);  // throws naming the missing object
  const auto& manual = is_dexter(scene_) ? dexter_manual_skills() : ubot_manual_skills();
  for (const auto& p : model_.programs) {
    const bool known = p.kind == ProgramKind::Visual
                           ? tracked_tag(p.name).has_value() || tracked_hue(scene_, p.name).has_value()
                           : std::find(manual.begin(), manual.end(), p.name) != manual.end() ||
                                 (is_dexter(scene_) && grasped_hue(scene_, p.name).has_value());
    if (!known) {
      std::string names;
      for (const auto& m : manual) names += (names.empty() ? "" : ", ") + m;
      if (is_dexter(scene_)) names += ", GRASP-<hue>, REACHGRASP-<hue>";
      throw SceneError("scene " + scene_.name + " cannot run program '" + p.name +
                       "' (visual: TRACK-tag<k> or TRACK-<hue>; manual: " + names + ")");
    }
  }
  table_parts_ = {table_part(scene_.table)};
}

SimWorld::~SimWorld() = default;

void SimWorld::build(std::uint64_t seed) {
  robot_.reset();
  world_ = std::make_unique<PhysicsWorld>(stream_seed(seed, Stream::Physics), scene_.step_s, scene_.gravity);
  world_->add_table(scene_.table);
  robot_ = std::make_unique<Robot>(*world_, *scene_.robot, kRobotGroup);
}

void SimWorld::place(Rng& rng, const Presentation& where) {
  const ObjectSpec& spec = scene_.object(model_.objects[object_].name);
  const auto& regions = scene_.placement.regions;
  // A requested aspect may be shown in any region; otherwise the scene's presentation regions.
  std::vector<std::string> presented_in = where.aspect ? std::vector<std::string>{} : scene_.placement.presented_in;
  if (presented_in.empty())
    for (const auto& [name, _] : regions) presented_in.push_back(name);
  const std::string drawn = presented_in[std::uniform_int_distribution<std::size_t>(0, presented_in.size() - 1)(rng)];
  const auto it = regions.find(where.region ? *where.region : drawn);
  if (it == regions.end())
    throw SceneError("scene " + scene_.name + " has no placement region '" + *where.region + "'");
  const Region& r = it->second;
  std::uniform_real_distribution<double> ux(r.x[0], r.x[1]), uy(r.y[0], r.y[1]);
  std::uniform_real_distribution<double> jitter(-scene_.placement.yaw_jitter_rad, scene_.placement.yaw_jitter_rad);
  const auto& orientations = scene_.placement.orientations;
  std::size_t o = std::uniform_int_distribution<std::size_t>(0, orientations.size() - 1)(rng);
  if (where.orientation) o = *where.orientation % orientations.size();
  const Eigen::Quaterniond q = orientations[o];
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(jitter(rng), Eigen::Vector3d::UnitZ()) * q).toRotationMatrix();
  const double x = ux(rng), y = uy(rng);
  const Eigen::AlignedBox3d b = world_bounds(spec.parts, pose);
  pose.translation() = Eigen::Vector3d(x, y, 0) - Eigen::Vector3d(b.center().x(), b.center().y(), b.min().z() - 0.002);
  body_ = world_->add_body(spec.parts, pose);
}

void SimWorld::reset(const Presentation& p, std::uint64_t seed) {
  Rng rng = make_rng(seed, Stream::World);
  object_ = p.object ? *p.object : std::uniform_int_distribution<std::size_t>(0, model_.objects.size() - 1)(rng);
  if (object_ >= model_.objects.size()) throw std::out_of_range("no object " + std::to_string(object_));
  // A requested aspect: draw placements until one shows it.
  for (int attempt = 0;; ++attempt) {
    build(seed + std::uint64_t(attempt));
    place(rng, p);
    const ObjectSpec& spec = scene_.object(model_.objects[object_].name);
    Rig rig{scene_, *world_, *robot_, body_, spec, {}};
    settle(rig, 1.0);
    if (!p.aspect || true_aspect() == model_.aspects.at(*p.aspect).name) break;
    if (attempt > 2000)
      throw std::runtime_error("no placement in scene " + scene_.name + " shows aspect " +
                               model_.aspects[*p.aspect].name);
  }
  frame_counter_ = stream_seed(seed, Stream::ObservedFrames);
  stream_counter_ = stream_seed(seed, Stream::WatchedFrames);
  program_rng_ = make_rng(seed, Stream::Programs);
  dexter_ = {};
  renderer_.camera().set_pan_tilt(0, 0);
  next_frame_s_ = world_->time();
  sim_start_s_ = world_->time();
  wall_start_ = std::chrono::steady_clock::now();
  skill_ = {};
  percept_ = {};
}

std::vector<Drawable> SimWorld::drawables() const {
  const ObjectSpec& spec = scene_.object(model_.objects[object_].name);
  std::vector<Drawable> d{{&table_parts_, Eigen::Isometry3d::Identity(), nullptr},
                          {&spec.parts, world_->pose(body_), &spec.tags}};
  for (const auto& r : robot_->drawables()) d.push_back(r);
  return d;
}

namespace {
// Thrown from inside a running skill once the stop trips; execute() ends the skill there.
struct SkillInterrupted {};
}  // namespace

Percept SimWorld::look() {
  if (in_skill_ && options_.stop.should_stop()) throw SkillInterrupted{};
  return perception_.perceive(renderer_.render(drawables(), ++frame_counter_));
}

SimFrame SimWorld::frame(cv::Mat image) {
  SimFrame f;
  f.time_s = world_->time() - sim_start_s_;
  f.image = std::move(image);
  f.percept = perception_.perceive(f.image);
  Perception::draw(f.image, f.percept);
  const ObjectSpec& spec = scene_.object(model_.objects[object_].name);
  f.bodies.push_back({spec.name, world_->pose(body_), &spec.parts});
  f.bodies.push_back({"table", Eigen::Isometry3d::Identity(), &table_parts_});
  const auto links = robot_->drawables();
  for (std::size_t i = 0; i < links.size(); ++i)
    f.bodies.push_back({scene_.robot->name + ":link" + std::to_string(i), links[i].pose, links[i].parts});
  return f;
}

// Frames shown while a skill runs draw their noise from a stream of their own, so watching a
// trial never changes what its observations see.
void SimWorld::stream_frame() { options_.on_frame(frame(renderer_.render(drawables(), ++stream_counter_))); }

void SimWorld::tick() {
  if (in_skill_ && options_.stop.should_stop()) throw SkillInterrupted{};
  if (options_.on_frame && world_->time() >= next_frame_s_) {
    stream_frame();
    next_frame_s_ += 1.0 / (options_.frame_rate > 0 ? options_.frame_rate : scene_.camera.frame_rate);
  }
  if (options_.real_time_factor > 0) {
    const auto due =
        wall_start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>((world_->time() - sim_start_s_) / options_.real_time_factor));
    // In slices, so a stop is heard within 20 ms however slow the pacing asked for.
    while (!options_.stop.should_stop() && std::chrono::steady_clock::now() < due)
      std::this_thread::sleep_until(std::min(due, std::chrono::steady_clock::now() + std::chrono::milliseconds(20)));
  }
}

// Each detected tag's PnP pose, stepped into the part along the tag's z (PnP's z points away
// from the camera, into the face) by the depth of the face it is on
// (the tag layout is the scene's), gives the centre of the part carrying it; the mean of those is
// the measurement. Without a tag in view there is none.
std::optional<std::array<double, 2>> SimWorld::measure_position(const Percept& seen) const {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  const Eigen::Isometry3d& world_from_camera = renderer_.camera().world_from_camera();
  for (const TagObservation& t : seen.tags)
    for (const ObjectSpec& o : scene_.objects) {
      const auto spec =
          std::find_if(o.tags.begin(), o.tags.end(), [&](const TagSpec& s) { return s.id == t.detection.id; });
      if (spec == o.tags.end()) continue;
      const Part& part = o.parts.at(spec->part);
      const Eigen::Isometry3d world_from_tag = world_from_camera * t.camera_from_tag;
      const Eigen::Vector3d centre =
          world_from_tag.translation() + face_frame(part.size, spec->face).offset * world_from_tag.linear().col(2);
      sum += centre.head<2>();
      ++n;
      break;
    }
  if (n == 0) return std::nullopt;
  sum /= n;
  return std::array<double, 2>{sum.x(), sum.y()};
}

Observation SimWorld::observe() {
  if (options_.on_frame) {  // one rendering serves the observation and the frame shown
    SimFrame f = frame(renderer_.render(drawables(), ++frame_counter_));
    percept_ = f.percept;
    options_.on_frame(f);
  } else {
    percept_ = look();
  }
  Observation z;
  z.object_xy = measure_position(percept_);
  for (std::size_t j = 0; j < model_.programs.size(); ++j) {
    const Program& p = model_.programs[j];
    if (p.kind != ProgramKind::Visual) continue;
    if (const auto tag = tracked_tag(p.name))
      z.readings.push_back({j, percept_.sees_tag(*tag) ? Gamma::Plus : Gamma::Minus});
    else if (const auto hue = tracked_hue(scene_, p.name))
      z.readings.push_back({j, percept_.largest_blob(*hue) ? Gamma::Plus : Gamma::Minus});
  }
  return z;
}

Observation SimWorld::execute(std::size_t action) {
  // A stop (a task's cancel) ends the running skill at its next control period or camera frame:
  // nothing is read (an empty observation), and the episode loop stops before the next action.
  struct InSkill {
    bool& flag;
    explicit InSkill(bool& f) : flag(f) { flag = true; }
    ~InSkill() { flag = false; }
  };
  try {
    const InSkill running(in_skill_);
    return run_program(action);
  } catch (const SkillInterrupted&) {
    skill_ = {};
    skill_.name = model_.programs.at(action).name;
    skill_.state = control::ControllerState::Unknown;
    skill_.trajectory = "X";
    skill_.reason = "interrupted: the run was stopped";
    return {};
  }
}

Observation SimWorld::run_program(std::size_t action) {
  const Program& program = model_.programs.at(action);
  if (program.kind == ProgramKind::Visual && tracked_hue(scene_, program.name)) {
    skill_ = run_track_hue(
        *tracked_hue(scene_, program.name), renderer_.camera(), dexter_, [this] { return look(); },
        [this] {
          if (options_.on_frame) stream_frame();
        });
    Observation z = observe();
    return z;
  }
  if (program.kind == ProgramKind::Visual) {
    // A fixed camera: TRACK converges at once when the tag is in view, else its reference is missing.
    Observation z = observe();
    const int tag = *tracked_tag(program.name);
    skill_ = {};
    skill_.name = program.name;
    skill_.state = percept_.sees_tag(tag) ? control::ControllerState::Converged : control::ControllerState::NoReference;
    skill_.trajectory = std::string(1, control::to_char(skill_.state));
    skill_.reason = percept_.sees_tag(tag) ? "tag detected" : "tag not detected";
    return z;
  }
  const ObjectSpec& spec = scene_.object(model_.objects[object_].name);
  Rig rig{scene_, *world_, *robot_, body_, spec, [this] { tick(); }};
  if (is_dexter(scene_) && program.name.rfind("REACHGRASP-", 0) == 0) {
    const std::string hue = *grasped_hue(scene_, program.name);
    auto it = reach_grasp_.try_emplace(hue, scene_.camera).first;
    skill_ = run_reach_grasp(
        hue, rig, dexter_, renderer_.camera(), [this] { return look(); }, it->second, program_rng_);
  } else {
    skill_ = is_dexter(scene_) ? run_dexter_skill(program.name, rig, dexter_) : run_ubot_skill(program.name, rig);
  }
  Observation z = observe();
  z.readings.push_back({action, skill_.gamma()});
  return z;
}

Eigen::Isometry3d SimWorld::object_pose() const { return world_->pose(body_); }

double SimWorld::time_s() const { return world_->time() - sim_start_s_; }

std::string SimWorld::region() const {
  const ObjectSpec& spec = scene_.object(model_.objects[object_].name);
  const Eigen::Vector3d c = world_bounds(spec.parts, world_->pose(body_)).center();
  for (const auto& [name, r] : scene_.placement.regions)
    if (r.contains(c.x(), c.y())) return name;
  // Between regions: the nearest one by its centre's distance.
  std::string best = "outside";
  double best_d = 1e9;
  for (const auto& [name, r] : scene_.placement.regions) {
    const double d = std::hypot(c.x() - 0.5 * (r.x[0] + r.x[1]), c.y() - 0.5 * (r.y[0] + r.y[1]));
    if (d < best_d) {
      best_d = d;
      best = name;
    }
  }
  return best;
}

std::string SimWorld::true_aspect() const {
  const ObjectSpec& spec = scene_.object(model_.objects[object_].name);
  std::vector<int> seen;
  for (const auto& v : tag_visibility(renderer_.camera(), spec, world_->pose(body_)))
    if (v.seen) seen.push_back(v.id);
  std::sort(seen.begin(), seen.end());
  seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
  std::string name = region() + ":";
  for (std::size_t i = 0; i < seen.size(); ++i) name += (i ? "+tag" : "tag") + std::to_string(seen[i]);
  return name;
}

std::optional<Gamma> SimWorld::true_state(std::size_t program) const {
  if (const auto hue = tracked_hue(scene_, model_.programs.at(program).name)) {
    // Some part of that hue faces the camera inside the image.
    const ObjectSpec& spec = scene_.object(model_.objects[object_].name);
    const Eigen::Isometry3d pose = world_->pose(body_);
    for (const Part& p : spec.parts) {
      if (hue_of(scene_.perception, p.colour) != *hue) continue;
      const Eigen::Vector3d c = renderer_.camera().camera_from_world() * (pose * p.offset.translation());
      if (c.z() <= 0.05) continue;
      const Eigen::Vector2d px = renderer_.camera().project(c);
      if (px.x() >= 0 && px.y() >= 0 && px.x() < scene_.camera.width && px.y() < scene_.camera.height)
        return Gamma::Plus;
    }
    return Gamma::Minus;
  }
  const auto tag = tracked_tag(model_.programs.at(program).name);
  if (!tag) return std::nullopt;
  const ObjectSpec& spec = scene_.object(model_.objects[object_].name);
  for (const auto& v : tag_visibility(renderer_.camera(), spec, world_->pose(body_)))
    if (v.id == *tag && v.seen) return Gamma::Plus;
  return Gamma::Minus;
}

}  // namespace aspectlab::sim
