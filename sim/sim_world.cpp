#include "sim/sim_world.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "sim/visibility.hpp"

namespace aspectlab::sim {
namespace {

constexpr int kRobotGroup = 1;

std::string program_names(const Scene& scene) {
  std::string names;
  for (const ProgramSpec& p : scene.programs) names += (names.empty() ? "" : ", ") + p.program.name;
  return names.empty() ? "none" : names;
}

}  // namespace

SimWorld::SimWorld(Scene scene, const ObjectModel& model, SimOptions options)
    : SimWorld(std::make_shared<const Scene>(std::move(scene)), model, std::move(options)) {}

SimWorld::SimWorld(std::shared_ptr<const Scene> scene, const ObjectModel& model, SimOptions options)
    : shared_scene_(std::move(scene)),
      scene_(*shared_scene_),
      model_(model),
      options_(std::move(options)),
      renderer_(scene_, tags_),
      perception_(scene_, tags_) {
  if (!scene_.robot) throw SceneError("scene " + scene_.name + " has no robot to run skills with");
  for (const auto& o : model_.objects) scene_.object(o.name);  // throws naming the missing object
  for (const Program& p : model_.programs) {
    const ProgramSpec* spec = scene_.program(p.name);
    if (!spec)
      throw SceneError("scene " + scene_.name + " cannot run program '" + p.name + "' of model " + model_.name +
                       ": the scene's programs are " + program_names(scene_));
    if (spec->program.kind != p.kind)
      throw SceneError("program '" + p.name + "' is " + (p.kind == ProgramKind::Visual ? "visual" : "manual") +
                       " in model " + model_.name + " but not in scene " + scene_.name);
    bindings_.push_back({spec, find_skill_kind(spec->skill)});  // the scene reader checked the kind exists
  }
  if (!options_.skills) options_.skills = std::make_shared<SkillMemory>(scene_.name + "-skills");
  table_parts_ = {table_part(scene_.table)};
}

SimWorld::~SimWorld() = default;

void SimWorld::build(std::uint64_t seed) {
  t_.robot.reset();
  t_.physics = std::make_unique<PhysicsWorld>(stream_seed(seed, Stream::Physics), scene_.step_s, scene_.gravity);
  t_.physics->add_table(scene_.table);
  t_.robot = std::make_unique<Robot>(*t_.physics, *scene_.robot, kRobotGroup);
}

void SimWorld::place(Rng& rng, const Presentation& where) {
  const ObjectSpec& spec = object_spec();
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
  t_.body = t_.physics->add_body(spec.parts, pose);
}

void SimWorld::reset(const Presentation& p, std::uint64_t seed) {
  Rng rng = make_rng(seed, Stream::World);
  t_.object = p.object ? *p.object : std::uniform_int_distribution<std::size_t>(0, model_.objects.size() - 1)(rng);
  if (t_.object >= model_.objects.size()) throw std::out_of_range("no object " + std::to_string(t_.object));
  // A requested aspect: draw placements until one shows it.
  for (int attempt = 0;; ++attempt) {
    build(seed + std::uint64_t(attempt));
    place(rng, p);
    const ObjectSpec& spec = object_spec();
    Rig rig{scene_, *t_.physics, *t_.robot, t_.body, spec, {}};
    settle(rig, 1.0);
    if (!p.aspect || true_aspect() == model_.aspects.at(*p.aspect).name) break;
    if (attempt > 2000)
      throw std::runtime_error("no placement in scene " + scene_.name + " shows aspect " +
                               model_.aspects[*p.aspect].name);
  }
  t_.frame_counter = stream_seed(seed, Stream::ObservedFrames);
  t_.stream_counter = stream_seed(seed, Stream::WatchedFrames);
  t_.program_rng = make_rng(seed, Stream::Programs);
  t_.robot_state = {};
  renderer_.camera().set_pan_tilt(0, 0);
  t_.next_frame_s = t_.physics->time();
  t_.sim_start_s = t_.physics->time();
  t_.wall_start = std::chrono::steady_clock::now();
  t_.skill = {};
  t_.percept = {};
}

std::vector<Drawable> SimWorld::drawables() const {
  const ObjectSpec& spec = object_spec();
  std::vector<Drawable> d{{&table_parts_, Eigen::Isometry3d::Identity(), nullptr},
                          {&spec.parts, t_.physics->pose(t_.body), &spec.tags}};
  for (const auto& r : t_.robot->drawables()) d.push_back(r);
  return d;
}

namespace {
// Thrown from inside a running skill once the stop trips; execute() ends the skill there.
struct SkillInterrupted {};
}  // namespace

Percept SimWorld::look() {
  if (in_skill_ && options_.stop.should_stop()) throw SkillInterrupted{};
  return perception_.perceive(renderer_.render(drawables(), ++t_.frame_counter));
}

SimFrame SimWorld::frame(cv::Mat image) {
  SimFrame f;
  f.time_s = t_.physics->time() - t_.sim_start_s;
  f.image = std::move(image);
  f.percept = perception_.perceive(f.image);
  Perception::draw(f.image, f.percept);
  const ObjectSpec& spec = object_spec();
  f.bodies.push_back({spec.name, t_.physics->pose(t_.body), &spec.parts, &spec.tags});
  f.bodies.push_back({"table", Eigen::Isometry3d::Identity(), &table_parts_});
  const auto links = t_.robot->drawables();
  for (std::size_t i = 0; i < links.size(); ++i)
    f.bodies.push_back({scene_.robot->name + ":link" + std::to_string(i), links[i].pose, links[i].parts});
  f.world_from_camera = renderer_.camera().world_from_camera();
  f.camera = scene_.camera;
  return f;
}

// Frames shown while a skill runs draw their noise from a stream of their own, so watching a
// trial never changes what its observations see.
void SimWorld::stream_frame() { options_.on_frame(frame(renderer_.render(drawables(), ++t_.stream_counter))); }

void SimWorld::tick() {
  if (in_skill_ && options_.stop.should_stop()) throw SkillInterrupted{};
  if (options_.on_frame && t_.physics->time() >= t_.next_frame_s) {
    stream_frame();
    t_.next_frame_s += 1.0 / (options_.frame_rate > 0 ? options_.frame_rate : scene_.camera.frame_rate);
  }
  if (options_.real_time_factor > 0) {
    const auto due =
        t_.wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(
                            (t_.physics->time() - t_.sim_start_s) / options_.real_time_factor));
    // On the cancel token: a stop wakes it at once however slow the pacing asked for.
    options_.stop.sleep_until(due);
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
    SimFrame f = frame(renderer_.render(drawables(), ++t_.frame_counter));
    t_.percept = f.percept;
    options_.on_frame(f);
  } else {
    t_.percept = look();
  }
  Observation z;
  z.object_xy = measure_position(t_.percept);
  const Rig r = rig();
  for (std::size_t j = 0; j < bindings_.size(); ++j)
    if (bindings_[j].skill->read)
      z.readings.push_back({j, bindings_[j].skill->read(*bindings_[j].spec, t_.percept, r)});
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
    t_.skill = {};
    t_.skill.name = model_.programs.at(action).name;
    t_.skill.state = control::ControllerState::Unknown;
    t_.skill.trajectory = "X";
    t_.skill.reason = "interrupted: the run was stopped";
    return {};
  }
}

Observation SimWorld::run_program(std::size_t action) {
  const Binding& b = bindings_.at(action);
  const std::string& name = model_.programs[action].name;
  if (!b.skill->run) {
    // A fixed camera's program: it only looks, and ends in the state its reading shows.
    Observation z = observe();
    const bool seen = b.skill->read(*b.spec, t_.percept, rig()) == Gamma::Plus;
    t_.skill = {};
    t_.skill.name = name;
    t_.skill.state = seen ? control::ControllerState::Converged : control::ControllerState::NoReference;
    t_.skill.trajectory = std::string(1, control::to_char(t_.skill.state));
    t_.skill.reason = seen ? "in view" : "not in view";
    return z;
  }
  Rig r = rig();
  SkillContext context{r,
                       t_.robot_state,
                       renderer_.camera(),
                       [this] { return look(); },
                       [this] {
                         if (options_.on_frame) stream_frame();
                       },
                       t_.program_rng,
                       *options_.skills};
  t_.skill = b.skill->run(*b.spec, context);
  t_.skill.name = name;
  Observation z = observe();
  // A visual program's reading is in the observation already; a manual one's is how it ended.
  if (b.spec->program.kind == ProgramKind::Manual) z.readings.push_back({action, t_.skill.gamma()});
  return z;
}

Rig SimWorld::rig() {
  return Rig{scene_, *t_.physics, *t_.robot, t_.body, object_spec(), [this] { tick(); }};
}

Eigen::Isometry3d SimWorld::object_pose() const { return t_.physics->pose(t_.body); }

double SimWorld::time_s() const { return t_.physics->time() - t_.sim_start_s; }

std::string SimWorld::region() const {
  const ObjectSpec& spec = object_spec();
  const Eigen::Vector3d c = world_bounds(spec.parts, t_.physics->pose(t_.body)).center();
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
  const ObjectSpec& spec = object_spec();
  std::vector<int> seen;
  for (const auto& v : tag_visibility(renderer_.camera(), spec, t_.physics->pose(t_.body)))
    if (v.seen) seen.push_back(v.id);
  std::sort(seen.begin(), seen.end());
  seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
  std::string name = region() + ":";
  for (std::size_t i = 0; i < seen.size(); ++i) name += (i ? "+tag" : "tag") + std::to_string(seen[i]);
  return name;
}

std::optional<Gamma> SimWorld::true_state(std::size_t program) const {
  const Binding& b = bindings_.at(program);
  if (!b.skill->truth) return std::nullopt;
  return b.skill->truth(*b.spec, SkillTruth{scene_, renderer_.camera(), object_spec(), t_.physics->pose(t_.body)});
}

}  // namespace aspectlab::sim
