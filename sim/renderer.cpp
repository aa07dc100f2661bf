#include "sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "core/util/rng.hpp"

namespace aspectlab::sim {
namespace {

constexpr double kNear = 0.02;  // m
constexpr int kCylinderSides = 16;
const cv::Scalar kBackground(150, 155, 160);

struct Face {
  std::vector<Eigen::Vector3d> points;  // world, counterclockwise seen from outside
  Eigen::Vector3d normal;
  Rgb colour;
  const TagSpec* tag = nullptr;
  std::vector<Eigen::Vector3d> tag_corners;  // world: top-left, top-right, bottom-right, bottom-left
};

void box_faces(const Part& part, const Eigen::Isometry3d& T, const std::vector<TagSpec>* tags, std::size_t part_index,
               std::vector<Face>& out) {
  for (const std::string& name : face_names()) {
    const FaceFrame f = face_frame(part.size, name);
    const Eigen::Vector3d c = f.normal * f.offset;
    Face face;
    face.colour = part.colour;
    face.normal = T.linear() * f.normal;
    // u × v = n, so (+u+v, -u+v, -u-v, +u-v) runs counterclockwise seen from outside.
    for (const auto& [su, sv] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}})
      face.points.push_back(T * (c + su * f.half_u * f.u + sv * f.half_v * f.v));
    if (tags)
      for (const TagSpec& t : *tags)
        if (t.part == part_index && t.face == name) {
          face.tag = &t;
          const double h = t.size / 2;
          // As the bitmap is laid out: image x along -u... seen from outside, x right = u, y down = -v.
          face.tag_corners = {T * (c - h * f.u + h * f.v), T * (c + h * f.u + h * f.v), T * (c + h * f.u - h * f.v),
                              T * (c - h * f.u - h * f.v)};
        }
    out.push_back(std::move(face));
  }
}

void cylinder_faces(const Part& part, const Eigen::Isometry3d& T, std::vector<Face>& out) {
  const double r = part.size.x() / 2, h = part.size.z() / 2;
  std::vector<Eigen::Vector3d> ring;
  for (int i = 0; i < kCylinderSides; ++i) {
    const double a = 2 * std::numbers::pi * i / kCylinderSides;
    ring.emplace_back(r * std::cos(a), r * std::sin(a), 0);
  }
  Face top, bottom;
  top.normal = T.linear() * Eigen::Vector3d::UnitZ();
  bottom.normal = -top.normal;
  top.colour = bottom.colour = part.colour;
  for (int i = 0; i < kCylinderSides; ++i) {
    top.points.push_back(T * (ring[std::size_t(i)] + Eigen::Vector3d(0, 0, h)));
    bottom.points.push_back(T * (ring[std::size_t(kCylinderSides - 1 - i)] + Eigen::Vector3d(0, 0, -h)));
    const Eigen::Vector3d& a = ring[std::size_t(i)];
    const Eigen::Vector3d& b = ring[std::size_t((i + 1) % kCylinderSides)];
    Face side;
    side.colour = part.colour;
    side.normal = T.linear() * (a + b).normalized();
    side.points = {T * (a + Eigen::Vector3d(0, 0, -h)), T * (b + Eigen::Vector3d(0, 0, -h)),
                   T * (b + Eigen::Vector3d(0, 0, h)), T * (a + Eigen::Vector3d(0, 0, h))};
    out.push_back(std::move(side));
  }
  out.push_back(std::move(top));
  out.push_back(std::move(bottom));
}

// Sutherland-Hodgman against the plane z = kNear in camera coordinates.
std::vector<Eigen::Vector3d> clip_near(const std::vector<Eigen::Vector3d>& in) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3d& a = in[i];
    const Eigen::Vector3d& b = in[(i + 1) % in.size()];
    const bool ain = a.z() >= kNear, bin = b.z() >= kNear;
    if (ain) out.push_back(a);
    if (ain != bin) out.push_back(a + (b - a) * ((kNear - a.z()) / (b.z() - a.z())));
  }
  return out;
}

cv::Scalar shade(const Rgb& c, double intensity) {
  return {c[2] * intensity, c[1] * intensity, c[0] * intensity};  // BGR
}

}  // namespace

PinholeCamera::PinholeCamera(const CameraSpec& spec)
    : spec_(spec), mount_(spec.pose()), world_from_camera_(mount_), camera_from_world_(mount_.inverse()) {}

void PinholeCamera::set_pan_tilt(double pan, double tilt) {
  world_from_camera_ =
      mount_ * Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX());
  camera_from_world_ = world_from_camera_.inverse();
}

Eigen::Vector2d PinholeCamera::project(const Eigen::Vector3d& p) const {
  return {spec_.fx * p.x() / p.z() + spec_.cx, spec_.fy * p.y() / p.z() + spec_.cy};
}

cv::Matx33d PinholeCamera::intrinsics() const { return {spec_.fx, 0, spec_.cx, 0, spec_.fy, spec_.cy, 0, 0, 1}; }

Renderer::Renderer(const Scene& scene, const TagFamily& tags) : camera_(scene.camera), light_(scene.light_direction) {
  for (const int id : scene.tag_ids()) {
    cv::Mat grey = tags.render(id, 8), bgr;
    cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
    tag_bitmaps_[id] = bgr;
  }
  if (scene.camera.noise_sigma > 0) {
    const int w = scene.camera.width, h = scene.camera.height;
    cv::Mat noise(2 * h, 2 * w, CV_16SC3);
    cv::RNG rng(0x5eed);
    rng.fill(noise, cv::RNG::NORMAL, 0, scene.camera.noise_sigma);
    cv::Mat pos = cv::max(noise, 0), neg = cv::max(-noise, 0);
    pos.convertTo(noise_plus_, CV_8UC3);
    neg.convertTo(noise_minus_, CV_8UC3);
  }
}

cv::Mat Renderer::render(const std::vector<Drawable>& drawables, std::uint64_t noise_seed) const {
  const CameraSpec& cam = camera_.spec();
  cv::Mat img(cam.height, cam.width, CV_8UC3, kBackground);
  const Eigen::Vector3d eye = camera_.world_from_camera().translation();

  std::vector<Face> faces;
  for (const Drawable& d : drawables)
    for (std::size_t i = 0; i < d.parts->size(); ++i) {
      const Part& p = (*d.parts)[i];
      const Eigen::Isometry3d T = d.pose * p.offset;
      if (p.shape == Part::Shape::Box)
        box_faces(p, T, d.tags, i, faces);
      else
        cylinder_faces(p, T, faces);
    }

  struct Visible {
    double depth;
    std::vector<cv::Point> polygon;
    const Face* face;
    double intensity;
  };
  std::vector<Visible> visible;
  for (const Face& f : faces) {
    if (f.normal.dot(eye - f.points[0]) <= 0) continue;  // back face
    std::vector<Eigen::Vector3d> pc;
    for (const auto& p : f.points) pc.push_back(camera_.camera_from_world() * p);
    pc = clip_near(pc);
    if (pc.size() < 3) continue;
    Visible v;
    v.face = &f;
    v.depth = 0;
    for (const auto& p : pc) {
      const Eigen::Vector2d px = camera_.project(p);
      v.polygon.emplace_back(int(std::lround(px.x() * 16)), int(std::lround(px.y() * 16)));  // 4 fractional bits
      v.depth += p.norm();
    }
    v.depth /= double(pc.size());
    v.intensity = 0.35 + 0.65 * std::max(0.0, f.normal.dot(light_));
    visible.push_back(std::move(v));
  }
  std::sort(visible.begin(), visible.end(), [](const Visible& a, const Visible& b) { return a.depth > b.depth; });

  const cv::Rect frame(0, 0, cam.width, cam.height);
  for (const Visible& v : visible) {
    cv::fillConvexPoly(img, v.polygon, shade(v.face->colour, v.intensity), cv::LINE_AA, 4);
    const Face& f = *v.face;
    if (!f.tag) continue;
    std::vector<cv::Point2f> dst;
    bool in_front = true;
    for (const auto& p : f.tag_corners) {
      const Eigen::Vector3d c = camera_.camera_from_world() * p;
      if (c.z() < kNear) in_front = false;
      const Eigen::Vector2d px = camera_.project(c);
      dst.emplace_back(float(px.x()), float(px.y()));
    }
    if (!in_front) continue;
    const cv::Rect box = cv::boundingRect(dst) & frame;
    if (box.area() <= 0) continue;
    const cv::Mat& bitmap = tag_bitmaps_.at(f.tag->id);
    const float s = float(bitmap.cols);
    const std::vector<cv::Point2f> src{{0, 0}, {s, 0}, {s, s}, {0, s}};
    for (auto& p : dst) p -= cv::Point2f(float(box.x), float(box.y));
    const cv::Mat H = cv::getPerspectiveTransform(src, dst);
    cv::Mat shaded;
    bitmap.convertTo(shaded, -1, v.intensity);
    cv::Mat roi = img(box);
    cv::warpPerspective(shaded, roi, H, box.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  }
  if (!noise_plus_.empty()) {
    const std::uint64_t r64 = splitmix64(noise_seed);
    const int ox = int(r64 % std::uint64_t(cam.width)), oy = int((r64 >> 32) % std::uint64_t(cam.height));
    const cv::Rect r(ox, oy, cam.width, cam.height);
    cv::add(img, noise_plus_(r), img);
    cv::subtract(img, noise_minus_(r), img);
  }
  return img;
}

}  // namespace aspectlab::sim
