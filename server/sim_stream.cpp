#include "server/sim_stream.hpp"

#include "sim/image_codec.hpp"

namespace aspectlab::server {

using nlohmann::json;

std::string base64(const unsigned char* d, std::size_t n) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t v = std::uint32_t(d[i]) << 16 | (i + 1 < n ? std::uint32_t(d[i + 1]) << 8 : 0) |
                            (i + 2 < n ? std::uint32_t(d[i + 2]) : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < n ? kAlphabet[v & 63] : '=';
  }
  return out;
}

namespace {

json stamp(std::uint64_t ns) { return {{"sec", ns / 1000000000ULL}, {"nsec", ns % 1000000000ULL}}; }

json pose_json(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"position", {{"x", T.translation().x()}, {"y", T.translation().y()}, {"z", T.translation().z()}}},
          {"orientation", {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}}}};
}

}  // namespace

namespace {

json vec3(const Eigen::Vector3d& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }
json rgba(double r, double g, double b) { return {{"r", r}, {"g", g}, {"b", b}, {"a", 1.0}}; }

json entity(const std::string& id, json cubes, json cylinders, json lines = json::array(), json texts = json::array()) {
  return {{"frame_id", "world"},
          {"id", id},
          {"lifetime", {{"sec", 0}, {"nsec", 0}}},
          {"frame_locked", false},
          {"metadata", json::array()},
          {"arrows", json::array()},
          {"cubes", std::move(cubes)},
          {"spheres", json::array()},
          {"cylinders", std::move(cylinders)},
          {"lines", std::move(lines)},
          {"triangles", json::array()},
          {"texts", std::move(texts)},
          {"models", json::array()}};
}

// A tag as a thin dark square on its face, and its id as a label beside it.
void add_tag(const sim::TagSpec& t, const Eigen::Isometry3d& world_from_object, const std::vector<sim::Part>& parts,
             json& cubes, json& texts) {
  if (t.part >= parts.size() || t.face.size() != 2) return;
  const sim::Part& p = parts[t.part];
  const int axis = t.face[1] - 'x';
  if (axis < 0 || axis > 2) return;
  const double sign = t.face[0] == '-' ? -1.0 : 1.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), size = Eigen::Vector3d::Constant(t.size);
  centre[axis] = sign * (p.size[axis] / 2 + 0.001);
  size[axis] = 0.002;
  Eigen::Isometry3d on_face = world_from_object * p.offset;
  on_face.translation() = on_face * centre;
  cubes.push_back({{"pose", pose_json(on_face)}, {"size", vec3(size)}, {"color", rgba(0.08, 0.08, 0.08)}});
  Eigen::Isometry3d label = on_face;
  label.translation() += (world_from_object * p.offset).linear().col(axis) * sign * 0.02;
  texts.push_back({{"pose", pose_json(label)},
                   {"billboard", true},
                   {"font_size", 12.0},
                   {"scale_invariant", true},
                   {"color", rgba(0.1, 0.5, 0.1)},
                   {"text", "tag " + std::to_string(t.id)}});
}

// The camera's view as a pyramid of lines (a line list) from its centre to the image corners at
// a depth of 0.25 m, in the camera's frame.
json camera_frustum(const sim::SimFrame& f) {
  const sim::CameraSpec& c = f.camera;
  constexpr double kDepth = 0.25;
  const auto corner = [&](double u, double v) {
    return Eigen::Vector3d((u - c.cx) / c.fx * kDepth, (v - c.cy) / c.fy * kDepth, kDepth);
  };
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  const std::array<Eigen::Vector3d, 4> k{corner(0, 0), corner(c.width, 0), corner(c.width, c.height),
                                         corner(0, c.height)};
  json points = json::array();
  for (int i = 0; i < 4; ++i)
    for (const Eigen::Vector3d& p : {o, k[std::size_t(i)], k[std::size_t(i)], k[std::size_t((i + 1) % 4)]})
      points.push_back(vec3(p));
  return {{"type", 2},  // LINE_LIST
          {"pose", pose_json(f.world_from_camera)},
          {"thickness", 2.0},
          {"scale_invariant", true},
          {"points", std::move(points)},
          {"color", rgba(0.85, 0.2, 0.2)},
          {"colors", json::array()},
          {"indices", json::array()}};
}

}  // namespace

db::FrameRecord encode_frame(const sim::SimFrame& f) {
  db::FrameRecord r;
  r.sim_time_s = f.time_s;
  const auto jpeg = sim::encode_jpeg(f.image);
  r.jpeg.assign(reinterpret_cast<const char*>(jpeg.data()), jpeg.size());
  r.tags = json::array();
  for (const auto& t : f.percept.tags) r.tags.push_back(t.detection.id);
  r.scene = json::array();
  for (const auto& b : f.bodies) {
    json cubes = json::array(), cylinders = json::array(), texts = json::array();
    for (const auto& p : *b.parts) {
      json prim = {{"pose", pose_json(b.pose * p.offset)},
                   {"size", vec3(p.size)},
                   {"color", rgba(p.colour[0] / 255.0, p.colour[1] / 255.0, p.colour[2] / 255.0)}};
      if (p.shape == sim::Part::Shape::Box) {
        cubes.push_back(std::move(prim));
      } else {
        prim["bottom_scale"] = 1.0;
        prim["top_scale"] = 1.0;
        cylinders.push_back(std::move(prim));
      }
    }
    if (b.tags)
      for (const auto& t : *b.tags) add_tag(t, b.pose, *b.parts, cubes, texts);
    r.scene.push_back(entity(b.name, std::move(cubes), std::move(cylinders), json::array(), std::move(texts)));
  }
  r.scene.push_back(entity("camera", json::array(), json::array(), json::array({camera_frustum(f)})));
  return r;
}

json compressed_image(const db::FrameRecord& f, std::int64_t task_id, std::uint64_t stamp_ns) {
  json m = {{"timestamp", stamp(stamp_ns)},
            {"frame_id", "camera"},
            {"format", "jpeg"},
            {"data", base64(reinterpret_cast<const unsigned char*>(f.jpeg.data()), f.jpeg.size())},
            {"sim_time_s", f.sim_time_s},
            {"tags_detected", f.tags}};
  if (task_id) m["task_id"] = task_id;
  return m;
}

json scene_update(const db::FrameRecord& f, std::int64_t task_id, std::uint64_t stamp_ns) {
  json entities = f.scene;
  for (json& e : entities) e["timestamp"] = stamp(stamp_ns);
  json m = {{"deletions", json::array()}, {"entities", std::move(entities)}};
  // task_id beside the format's fields, as on /camera: a latched scene names the task it shows.
  if (task_id) m["task_id"] = task_id;
  return m;
}

json compressed_image_schema() {
  return {{"type", "object"},
          {"required", {"timestamp", "frame_id", "format", "data"}},
          {"properties",
           {{"timestamp", {{"type", "object"}}},
            {"frame_id", {{"type", "string"}}},
            {"format", {{"type", "string"}}},
            {"data", {{"type", "string"}, {"contentEncoding", "base64"}}}}}};
}

// foxglove.SceneUpdate's fields as this server fills them: every entity carries every list of
// primitives the format requires (empty but for cubes and cylinders).
json scene_update_schema() {
  const json object = {{"type", "object"}};
  const json list = {{"type", "array"}, {"items", object}};
  json entity_props = {{"timestamp", object},
                       {"frame_id", {{"type", "string"}}},
                       {"id", {{"type", "string"}}},
                       {"lifetime", object},
                       {"frame_locked", {{"type", "boolean"}}}};
  json required = {"timestamp", "frame_id", "id", "lifetime", "frame_locked"};
  for (const char* primitives :
       {"metadata", "arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"}) {
    entity_props[primitives] = list;
    required.push_back(primitives);
  }
  return {
      {"type", "object"},
      {"required", {"deletions", "entities"}},
      {"properties",
       {{"task_id", {{"type", "integer"}}},
        {"deletions", list},
        {"entities",
         {{"type", "array"}, {"items", {{"type", "object"}, {"required", required}, {"properties", entity_props}}}}}}}};
}

}  // namespace aspectlab::server
