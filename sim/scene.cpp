#include "sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/util/json_reader.hpp"
#include "sim/skill_registry.hpp"

namespace aspectlab::sim {
namespace {

using json = nlohmann::json;

// The strict reader (core/util/json_reader.hpp) with the scene's value types: vectors, ranges, colours.
class Reader : public JsonReader {
 public:
  using JsonReader::JsonReader;
  explicit Reader(JsonReader r) : JsonReader(std::move(r)) {}

  [[noreturn]] void fail(const std::string& msg, const std::string& field = "") const { invalid(msg, field); }
  Reader child(const std::string& f) const { return Reader(JsonReader::child(f)); }
  Reader element(const std::string& f, std::size_t i) const { return Reader(JsonReader::element(f, i)); }

  Eigen::VectorXd vector(const std::string& f, std::size_t n) const {
    const std::vector<double> v = numbers(f, n);
    return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
  }
  Eigen::Vector3d vec3(const std::string& f, std::optional<Eigen::Vector3d> fallback = std::nullopt) const {
    if (fallback && !has(f)) return *fallback;
    return vector(f, 3);
  }
  std::array<double, 2> range(const std::string& f) const {
    const Eigen::VectorXd r = vector(f, 2);
    if (!(r(0) <= r(1))) fail("expected [low, high] with low <= high", f);
    return {r(0), r(1)};
  }
  Rgb colour(const std::string& f, Rgb fallback) const {
    if (!has(f)) return fallback;
    const Eigen::VectorXd c = vector(f, 3);
    Rgb out{};
    for (int i = 0; i < 3; ++i) {
      if (c(i) < 0 || c(i) > 255) fail("colour components are 0..255", f);
      out[std::size_t(i)] = static_cast<unsigned char>(std::lround(c(i)));
    }
    return out;
  }
};

Eigen::Quaterniond rpy_deg(const Eigen::Vector3d& rpy) {
  const double k = std::numbers::pi / 180.0;
  return Eigen::AngleAxisd(rpy.z() * k, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(rpy.y() * k, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x() * k, Eigen::Vector3d::UnitX());
}

// The 24 rotations of a cube: every one rests a face on the table.
std::vector<Eigen::Quaterniond> cube_rotations() {
  std::vector<Eigen::Quaterniond> out;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
      for (int i = 0; i < 3; ++i) m(i, p[i]) = (signs >> i) & 1 ? -1 : 1;
      if (m.determinant() > 0) out.emplace_back(m);
    }
  return out;
}

Part read_part(const Reader& r) {
  Part p;
  const std::string shape = r.string("shape");
  if (shape == "box") {
    p.shape = Part::Shape::Box;
    p.size = r.vec3("size");
  } else if (shape == "cylinder") {
    p.shape = Part::Shape::Cylinder;
    const double d = 2 * r.positive("radius");
    p.size = {d, d, r.positive("length")};
  } else {
    r.fail("expected \"box\" or \"cylinder\", got \"" + shape + "\"", "shape");
  }
  if ((p.size.array() <= 0).any()) r.fail("sizes must be positive", "size");
  p.offset = Eigen::Isometry3d::Identity();
  p.offset.translate(r.vec3("offset", Eigen::Vector3d::Zero()));
  p.offset.rotate(rpy_deg(r.vec3("rpy_deg", Eigen::Vector3d::Zero())));
  p.mass = r.positive("mass");
  p.friction = r.positive("friction", 0.5);
  p.colour = r.colour("colour", {200, 200, 200});
  r.done();
  return p;
}

ObjectSpec read_object(const Reader& r) {
  ObjectSpec o;
  o.name = r.string("name");
  for (std::size_t i = 0; i < r.count("parts"); ++i) o.parts.push_back(read_part(r.element("parts", i)));
  if (o.parts.empty()) r.fail("an object needs at least one part", "parts");
  if (r.has("tags"))
    for (std::size_t i = 0; i < r.count("tags"); ++i) {
      const Reader t = r.element("tags", i);
      TagSpec tag;
      const double id = t.number("id");
      if (id < 0 || id > 586 || id != std::floor(id)) t.fail("tag36h11 ids are integers 0..586", "id");
      tag.id = int(id);
      tag.part = std::size_t(t.number("part", 0));
      if (tag.part >= o.parts.size()) t.fail("no part " + std::to_string(tag.part), "part");
      if (o.parts[tag.part].shape != Part::Shape::Box) t.fail("tags go on box parts", "part");
      tag.face = t.string("face");
      if (std::find(face_names().begin(), face_names().end(), tag.face) == face_names().end())
        t.fail("expected one of +x -x +y -y +z -z", "face");
      tag.size = t.positive("size");
      const FaceFrame f = face_frame(o.parts[tag.part].size, tag.face);
      if (tag.size > 2 * std::min(f.half_u, f.half_v) + 1e-9) t.fail("the tag is larger than its face", "size");
      t.done();
      o.tags.push_back(tag);
    }
  r.done();
  return o;
}

ArmSpec read_arm(const Reader& r) {
  ArmSpec a;
  a.name = r.string("name");
  a.base = r.vec3("base");
  const std::size_t n = r.count("joints");
  if (n == 0 || r.count("links") != n) r.fail("an arm needs as many links as joints (at least one)", "links");
  for (std::size_t i = 0; i < n; ++i) {
    const Reader j = r.element("joints", i);
    JointSpec js;
    js.axis = j.vec3("axis").normalized();
    js.limits = j.range("limits");
    js.home = j.number("home", 0);
    if (js.home < js.limits[0] || js.home > js.limits[1]) j.fail("home is outside the limits", "home");
    j.done();
    a.joints.push_back(js);
    const Reader l = r.element("links", i);
    LinkSpec ls;
    ls.direction = l.vec3("direction").normalized();
    ls.length = l.number("length");
    if (ls.length < 0) l.fail("must not be negative", "length");
    ls.width = l.positive("width", 0.05);
    ls.mass = l.positive("mass", 0.3);
    l.done();
    a.links.push_back(ls);
  }
  a.hand_radius = r.positive("hand_radius", 0.03);
  a.hand_friction = r.positive("hand_friction", 1.0);
  if (r.has("gripper")) {
    const Reader g = r.child("gripper");
    GripperSpec gs;
    gs.palm = g.vec3("palm", gs.palm);
    gs.finger = g.vec3("finger", gs.finger);
    if ((gs.palm.array() <= 0).any() || (gs.finger.array() <= 0).any()) g.fail("sizes must be positive");
    gs.opening = g.positive("opening", gs.opening);
    gs.grip_force = g.positive("grip_force", gs.grip_force);
    gs.friction = g.positive("friction", gs.friction);
    gs.mass = g.positive("mass", gs.mass);
    g.done();
    a.gripper = gs;
  }
  r.done();
  return a;
}

}  // namespace

double ArmSpec::reach() const {
  double s = 0;
  for (const auto& l : links) s += l.length;
  return s;
}

Eigen::Isometry3d CameraSpec::pose() const {
  const Eigen::Vector3d z = (look_at - position).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = position;
  return T;
}

const ObjectSpec& Scene::object(const std::string& name) const {
  for (const auto& o : objects)
    if (o.name == name) return o;
  std::string known;
  for (const auto& o : objects) known += (known.empty() ? "" : ", ") + o.name;
  throw SceneError("scene " + this->name + " has no object '" + name + "'; known: " + known);
}

std::vector<int> Scene::tag_ids() const {
  std::set<int> ids;
  for (const auto& o : objects)
    for (const auto& t : o.tags) ids.insert(t.id);
  return {ids.begin(), ids.end()};
}

const std::array<std::string, 6>& face_names() {
  static const std::array<std::string, 6> names{"+x", "-x", "+y", "-y", "+z", "-z"};
  return names;
}

FaceFrame face_frame(const Eigen::Vector3d& s, const std::string& face) {
  const double sign = face[0] == '+' ? 1.0 : -1.0;
  const int axis = face[1] - 'x';
  FaceFrame f;
  f.normal = Eigen::Vector3d::Zero();
  f.normal(axis) = sign;
  // u, v complete a right-handed frame with the outward normal: u × v = n.
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  f.u = Eigen::Vector3d::Zero();
  f.v = Eigen::Vector3d::Zero();
  f.u(a1) = 1;
  f.v(a2) = sign;
  f.half_u = s(a1) / 2;
  f.half_v = s(a2) / 2;
  f.offset = s(axis) / 2;
  return f;
}

Part table_part(const TableSpec& t) {
  Part p;
  p.size = t.size;
  p.offset.translation() = Eigen::Vector3d(t.center.x(), t.center.y(), -t.size.z() / 2);
  p.colour = t.colour;
  return p;
}

Eigen::AlignedBox3d world_bounds(const std::vector<Part>& parts, const Eigen::Isometry3d& pose) {
  Eigen::AlignedBox3d box;
  for (const Part& p : parts)
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner((c & 1 ? 0.5 : -0.5) * p.size.x(), (c & 2 ? 0.5 : -0.5) * p.size.y(),
                                   (c & 4 ? 0.5 : -0.5) * p.size.z());
      box.extend(pose * (p.offset * corner));
    }
  return box;
}

namespace {

// A program bound to a registered skill kind with the arguments that kind takes, each checked
// against the scene (a feature is one of its hues, a tag is on one of its objects).
ProgramSpec read_program(const Reader& r, const Scene& scene) {
  ProgramSpec p;
  p.program.name = r.string("name");
  if (p.program.name.empty()) r.fail("expected a non-empty name", "name");
  const std::string kind = r.string("kind");
  if (kind != "visual" && kind != "manual") r.fail("expected \"visual\" or \"manual\", got '" + kind + "'", "kind");
  p.program.kind = kind == "visual" ? ProgramKind::Visual : ProgramKind::Manual;
  p.skill = r.string("skill");
  const SkillKind* skill = find_skill_kind(p.skill);
  if (!skill) r.fail("no skill '" + p.skill + "'; registered: " + skill_kind_names(), "skill");
  if (skill->kind != p.program.kind)
    r.fail("skill '" + p.skill + "' gives a " + (skill->kind == ProgramKind::Visual ? "visual" : "manual") +
               " program, but the program is " + kind,
           "kind");
  for (const SkillArgument a : skill->arguments) switch (a) {
      case SkillArgument::Feature: {
        p.feature = r.string("feature");
        const auto& hues = scene.perception.hues;
        if (std::none_of(hues.begin(), hues.end(), [&](const HueClass& h) { return h.name == p.feature; }))
          r.fail("no hue '" + p.feature + "' in the scene's perception.hues", "feature");
        break;
      }
      case SkillArgument::Tag: {
        p.tag = int(r.integer("tag", 0, 586));
        const std::vector<int> ids = scene.tag_ids();
        if (std::find(ids.begin(), ids.end(), p.tag) == ids.end())
          r.fail("no object in the scene carries tag " + std::to_string(p.tag), "tag");
        break;
      }
      case SkillArgument::Axis: {
        const std::string axis = r.string("axis");
        if (axis != "x" && axis != "y" && axis != "z") r.fail("expected \"x\", \"y\" or \"z\"", "axis");
        p.axis = Eigen::Vector3d::Unit(axis[0] - 'x');
        break;
      }
      case SkillArgument::BlobShape: {
        if (r.has("eccentricity")) {
          p.eccentricity = r.range("eccentricity");
          if (p.eccentricity[0] < 0 || p.eccentricity[1] > 1) r.fail("eccentricities are 0..1", "eccentricity");
        }
        p.min_area_px = r.number("min_area_px", 0);
        if (p.min_area_px < 0) r.fail("must not be negative", "min_area_px");
        break;
      }
      case SkillArgument::Region: {
        p.region = r.string("region");
        if (!scene.placement.regions.contains(p.region))
          r.fail("no region '" + p.region + "' in the scene's placement.regions", "region");
        break;
      }
    }
  r.done();
  return p;
}

Scene read_scene(const json& j, const std::string& source) {
  const Reader r(j, source);
  if (r.string("format") != "aspectlab.scene/1") r.fail("expected \"aspectlab.scene/1\"", "format");
  Scene s;
  s.name = r.string("name");
  s.description = r.string("description", "");
  if (r.has("physics")) {
    const Reader p = r.child("physics");
    s.step_s = p.positive("step_s", 0.002);
    s.gravity = p.vec3("gravity", s.gravity);
    p.done();
  }
  if (r.has("table")) {
    const Reader t = r.child("table");
    s.table.size = t.vec3("size");
    s.table.center = t.vector("center", 2);
    s.table.friction = t.positive("friction", 0.5);
    s.table.colour = t.colour("colour", s.table.colour);
    t.done();
  }
  {
    const Reader c = r.child("camera");
    s.camera.width = int(c.positive("width"));
    s.camera.height = int(c.positive("height"));
    s.camera.fx = c.positive("fx");
    s.camera.fy = c.positive("fy");
    s.camera.cx = c.number("cx");
    s.camera.cy = c.number("cy");
    s.camera.position = c.vec3("position");
    s.camera.look_at = c.vec3("look_at");
    if ((s.camera.look_at - s.camera.position).norm() < 1e-6) c.fail("look_at must differ from position", "look_at");
    s.camera.noise_sigma = c.number("noise_sigma", 0);
    s.camera.frame_rate = c.positive("frame_rate", 15);
    if (c.has("pan_tilt")) {
      const Reader pt = c.child("pan_tilt");
      s.camera.pan_tilt = true;
      s.camera.pan_limits = pt.range("pan_limits");
      s.camera.tilt_limits = pt.range("tilt_limits");
      pt.done();
    }
    c.done();
  }
  s.light_direction = r.vec3("light_direction", s.light_direction).normalized();
  for (std::size_t i = 0; i < r.count("objects"); ++i) {
    s.objects.push_back(read_object(r.element("objects", i)));
    for (std::size_t k = 0; k + 1 < s.objects.size(); ++k)
      if (s.objects[k].name == s.objects.back().name)
        r.fail("duplicate object name '" + s.objects.back().name + "'", "objects[" + std::to_string(i) + "].name");
  }
  if (s.objects.empty()) r.fail("a scene needs at least one object", "objects");
  {
    const Reader p = r.child("placement");
    const json& regions = p.raw("regions");
    if (!regions.is_object() || regions.empty()) p.fail("expected an object of named regions", "regions");
    for (const auto& [name, _] : regions.items()) {
      const Reader g = p.child("regions").child(name);
      s.placement.regions[name] = {g.range("x"), g.range("y")};
      g.done();
    }
    if (p.has("presented_in")) {
      for (std::size_t i = 0; i < p.count("presented_in"); ++i) {
        const std::string f = "presented_in[" + std::to_string(i) + "]";
        const json& e = p.raw("presented_in")[i];
        if (!e.is_string() || !s.placement.regions.contains(e.get<std::string>()))
          p.fail("expected the name of a region of \"regions\"", f);
        s.placement.presented_in.push_back(e.get<std::string>());
      }
      if (s.placement.presented_in.empty()) p.fail("name at least one region, or leave the field out", "presented_in");
    } else {
      for (const auto& [name, _] : s.placement.regions) s.placement.presented_in.push_back(name);
    }
    const json& o = p.raw("orientations");
    if (o.is_string()) {
      if (o.get<std::string>() != "cube-24")
        p.fail("expected \"cube-24\" or a list of [roll, pitch, yaw] in degrees", "orientations");
      s.placement.orientations = cube_rotations();
    } else {
      for (std::size_t i = 0; i < p.count("orientations"); ++i) {
        const std::string f = "orientations[" + std::to_string(i) + "]";
        const json& e = o[i];
        if (!e.is_array() || e.size() != 3) p.fail("expected [roll, pitch, yaw] in degrees", f);
        s.placement.orientations.push_back(rpy_deg({e[0].get<double>(), e[1].get<double>(), e[2].get<double>()}));
      }
    }
    if (s.placement.orientations.empty()) p.fail("at least one stable orientation", "orientations");
    s.placement.yaw_jitter_rad = p.number("yaw_jitter_deg", 0) * std::numbers::pi / 180.0;
    p.done();
  }
  if (r.has("perception")) {
    const Reader pc = r.child("perception");
    if (pc.has("hues"))
      for (std::size_t i = 0; i < pc.count("hues"); ++i) {
        const Reader h = pc.element("hues", i);
        HueClass c;
        c.name = h.string("name");
        const auto range = h.vector("hue", 2);
        if ((range.array() < 0).any() || (range.array() > 180).any()) h.fail("OpenCV hues are 0..180", "hue");
        c.hue = {int(range(0)), int(range(1))};
        c.min_saturation = int(h.number("min_saturation", 100));
        c.min_value = int(h.number("min_value", 50));
        h.done();
        s.perception.hues.push_back(c);
      }
    s.perception.min_blob_area_px = pc.positive("min_blob_area_px", s.perception.min_blob_area_px);
    s.perception.min_tag_margin = pc.positive("min_tag_margin", s.perception.min_tag_margin);
    pc.done();
  }
  if (r.has("motion_cues")) {
    const Reader mc = r.child("motion_cues");
    MotionCue cue;
    cue.colour = mc.colour("colour", cue.colour);
    cue.size = mc.positive("size", cue.size);
    for (std::size_t i = 0; i < mc.count("mixture"); ++i) {
      const Reader c = mc.element("mixture", i);
      MotionCue::Component k;
      k.weight = c.positive("weight");
      const auto mean = c.vector("mean", 2), sigma = c.vector("sigma", 2);
      if ((sigma.array() <= 0).any()) c.fail("sigmas must be positive", "sigma");
      k.mean = {mean(0), mean(1)};
      k.sigma = {sigma(0), sigma(1)};
      c.done();
      cue.mixture.push_back(k);
    }
    if (cue.mixture.empty()) mc.fail("at least one mixture component", "mixture");
    mc.done();
    s.motion_cues = cue;
  }
  if (r.has("robot")) {
    const Reader rb = r.child("robot");
    RobotSpec robot;
    robot.name = rb.string("name");
    for (std::size_t i = 0; i < rb.count("arms"); ++i) robot.arms.push_back(read_arm(rb.element("arms", i)));
    robot.max_joint_speed = rb.positive("max_joint_speed", robot.max_joint_speed);
    robot.max_torque = rb.positive("max_torque", robot.max_torque);
    robot.colour = rb.colour("colour", robot.colour);
    rb.done();
    s.robot = std::move(robot);
  }
  if (r.has("programs"))
    for (std::size_t i = 0; i < r.count("programs"); ++i) {
      s.programs.push_back(read_program(r.element("programs", i), s));
      for (std::size_t k = 0; k + 1 < s.programs.size(); ++k)
        if (s.programs[k].program.name == s.programs.back().program.name)
          r.fail("duplicate program name '" + s.programs.back().program.name + "'",
                 "programs[" + std::to_string(i) + "].name");
    }
  r.done();
  return s;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) { throw SceneError(source + ": not JSON: " + e.what()); }
  try {
    return read_scene(j, source);
  } catch (const JsonReadError& e) { throw SceneError(e.what()); }
}

const ProgramSpec* Scene::program(const std::string& name) const {
  for (const ProgramSpec& p : programs)
    if (p.program.name == name) return &p;
  return nullptr;
}

std::vector<Program> Scene::repertoire() const {
  std::vector<Program> out;
  for (const ProgramSpec& p : programs) out.push_back(p.program);
  return out;
}

Scene load_scene(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw SceneError(file.string() + ": cannot read the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), file.string());
}

}  // namespace aspectlab::sim
