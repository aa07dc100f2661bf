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

db::FrameRecord encode_frame(const sim::SimFrame& f) {
  db::FrameRecord r;
  r.sim_time_s = f.time_s;
  const auto jpeg = sim::encode_jpeg(f.image);
  r.jpeg.assign(reinterpret_cast<const char*>(jpeg.data()), jpeg.size());
  r.tags = json::array();
  for (const auto& t : f.percept.tags) r.tags.push_back(t.detection.id);
  r.scene = json::array();
  for (const auto& b : f.bodies) {
    json cubes = json::array(), cylinders = json::array();
    for (const auto& p : *b.parts) {
      json prim = {
          {"pose", pose_json(b.pose * p.offset)},
          {"size", {{"x", p.size.x()}, {"y", p.size.y()}, {"z", p.size.z()}}},
          {"color", {{"r", p.colour[0] / 255.0}, {"g", p.colour[1] / 255.0}, {"b", p.colour[2] / 255.0}, {"a", 1.0}}}};
      if (p.shape == sim::Part::Shape::Box) {
        cubes.push_back(std::move(prim));
      } else {
        prim["bottom_scale"] = 1.0;
        prim["top_scale"] = 1.0;
        cylinders.push_back(std::move(prim));
      }
    }
    r.scene.push_back({{"frame_id", "world"},
                       {"id", b.name},
                       {"lifetime", {{"sec", 0}, {"nsec", 0}}},
                       {"frame_locked", false},
                       {"metadata", json::array()},
                       {"arrows", json::array()},
                       {"cubes", cubes},
                       {"spheres", json::array()},
                       {"cylinders", cylinders},
                       {"lines", json::array()},
                       {"triangles", json::array()},
                       {"texts", json::array()},
                       {"models", json::array()}});
  }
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
