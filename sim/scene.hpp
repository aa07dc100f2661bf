// A scene as a data file (data/scenes/*.json, format "aspectlab.scene/1"): the table, the camera
// (pinhole intrinsics and pose), the light, the objects as composed boxes and cylinders with
// mass, friction and colour per part and fiducial tags per face, where objects may be placed
// (named workspace regions and stable orientations) and the robot's arms as serial chains of
// hinges. A new object or another tag layout is a new file, not new code.
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/program.hpp"

namespace aspectlab::sim {

using Rgb = std::array<unsigned char, 3>;

struct Part {
  enum class Shape { Box, Cylinder };  // a cylinder's axis is its local z
  Shape shape = Shape::Box;
  Eigen::Vector3d size{0.1, 0.1, 0.1};  // box: edge lengths; cylinder: (diameter, diameter, length)
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  // in the object's frame
  double mass = 0.1;
  double friction = 0.5;
  Rgb colour{200, 200, 200};
};

// A tag centred on one face of a box part; `size` is the printed square with its white border.
struct TagSpec {
  int id = 0;
  std::size_t part = 0;
  std::string face;  // "+x", "-x", "+y", "-y", "+z", "-z" of the part
  double size = 0.1;
};

struct ObjectSpec {
  std::string name;
  std::vector<Part> parts;
  std::vector<TagSpec> tags;
};

struct CameraSpec {
  int width = 640, height = 480;
  double fx = 525, fy = 525, cx = 319.5, cy = 239.5;
  Eigen::Vector3d position{0, 0, 1};
  Eigen::Vector3d look_at{0, 1, 0};
  double noise_sigma = 0;  // grey levels, Gaussian
  // A pan/tilt head: pan turns about the camera's down axis, tilt about its right axis (radians).
  bool pan_tilt = false;
  std::array<double, 2> pan_limits{-1.2, 1.2}, tilt_limits{-0.8, 0.8};
  double frame_rate = 15;  // frames a second while a skill runs (for streaming and --out)
  // World-from-camera with the OpenCV convention: x right, y down, z along the line of sight.
  Eigen::Isometry3d pose() const;
};

struct Region {
  std::array<double, 2> x{0, 0}, y{0, 0};
  bool contains(double px, double py) const { return px >= x[0] && px <= x[1] && py >= y[0] && py <= y[1]; }
};

struct Placement {
  std::map<std::string, Region> regions;
  // Where an object is put when a presentation names no region, drawn uniformly: the regions of
  // the experiments the scene models (the boxes of Sec. 4.4 start out of reach). All, if unset.
  std::vector<std::string> presented_in;
  std::vector<Eigen::Quaterniond> orientations;  // stable poses on the table
  double yaw_jitter_rad = 0;
};

struct JointSpec {
  Eigen::Vector3d axis{0, 0, 1};  // in the zero configuration, world frame
  std::array<double, 2> limits{-3.1, 3.1};
  double home = 0;
};

// A link from its joint along `direction`; length 0 makes a knuckle between two joints at one place.
struct LinkSpec {
  Eigen::Vector3d direction{0, 1, 0};  // in the zero configuration, world frame
  double length = 0.3;
  double width = 0.05;
  double mass = 0.3;
};

// A parallel gripper at the wrist: a palm on a motorised gimbal (it keeps the orientation it is
// given) and two fingers on force-limited sliders closing along the palm's x axis.
struct GripperSpec {
  Eigen::Vector3d palm{0.06, 0.04, 0.04};
  Eigen::Vector3d finger{0.015, 0.03, 0.08};
  double opening = 0.13;   // m between the fingers' inner faces, fully open
  double grip_force = 12;  // N each finger squeezes with
  double friction = 1.0;
  double mass = 0.1;                                       // each of palm and fingers
  double length() const { return palm.z() + finger.z(); }  // wrist to fingertips
};

// A serial arm: joint i at the start of link i; the hand is a pad at the end of the last link,
// or a gripper.
struct ArmSpec {
  std::string name;
  Eigen::Vector3d base{0, 0, 0};
  std::vector<JointSpec> joints;
  std::vector<LinkSpec> links;
  double hand_radius = 0.03;
  double hand_friction = 1.0;
  std::optional<GripperSpec> gripper;
  double reach() const;  // the sum of link lengths
};

struct RobotSpec {
  std::string name;
  std::vector<ArmSpec> arms;
  double max_joint_speed = 2.0;  // rad/s
  double max_torque = 40;        // N m per hinge motor
  Rgb colour{60, 60, 70};
};

struct TableSpec {
  Eigen::Vector3d size{1.6, 1.2, 0.04};  // the top surface is at z = 0
  Eigen::Vector2d center{0, 0.5};
  double friction = 0.5;
  Rgb colour{140, 110, 80};
};

// A colour class for segmentation, in OpenCV's HSV (hue 0..180); hue ranges may wrap (lo > hi).
struct HueClass {
  std::string name;
  std::array<int, 2> hue{0, 10};
  int min_saturation = 100;
  int min_value = 50;
};

struct PerceptionSpec {
  std::vector<HueClass> hues;
  double min_blob_area_px = 150;
  double min_tag_margin = 30;  // AprilTag decision margin below which a detection is dropped
};

// Motion cues for the head to find (Sec. 2.3.3.1): a coloured marker appearing on the table at a
// position drawn from a mixture of Gaussians, so some places are likelier than others.
struct MotionCue {
  struct Component {
    double weight = 1;
    std::array<double, 2> mean{0, 0.5}, sigma{0.03, 0.03};
  };
  Rgb colour{220, 30, 30};
  double size = 0.05;
  std::vector<Component> mixture;
};

// One of the robot's programs as the scene binds it: the program, the registered skill kind that
// runs it (sim/skill_registry.hpp) and that kind's arguments.
struct ProgramSpec {
  Program program;
  std::string skill;
  std::string feature;  // a hue class of the scene's perception, for skills on a colour feature
  int tag = -1;         // a tag id, for skills on a tag
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // a world axis, for skills that turn the object
  std::string region;                              // a placement region, for skills that put the object somewhere
  // A blob's shape, for skills on blobs of a kind (Sec. 3.3.1): its eccentricity within a range
  // (0 a disc, toward 1 a line) and at least an area in the image.
  std::array<double, 2> eccentricity{0, 1};
  double min_area_px = 0;
};

struct Scene {
  std::string name;
  std::string description;
  double step_s = 0.002;
  Eigen::Vector3d gravity{0, 0, -9.81};
  TableSpec table;
  CameraSpec camera;
  Eigen::Vector3d light_direction{0.3, -0.5, 1.0};  // toward the light
  std::vector<ObjectSpec> objects;
  Placement placement;
  std::optional<RobotSpec> robot;
  PerceptionSpec perception;
  std::optional<MotionCue> motion_cues;
  // The robot's programs and the skills that run them: its repertoire.
  std::vector<ProgramSpec> programs;

  const ObjectSpec& object(const std::string& name) const;
  const ProgramSpec* program(const std::string& name) const;  // nullptr if the scene has no such program
  std::vector<Program> repertoire() const;                    // the programs without their bindings
  std::vector<int> tag_ids() const;                           // every tag on every object, sorted, unique
};

// "SOURCE: FIELD: message", as model files report errors.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Scene load_scene(const std::filesystem::path& file);
Scene parse_scene(const std::string& text, const std::string& source);

// The face of an axis-aligned box part: outward normal and two in-plane axes (u right, v up).
struct FaceFrame {
  Eigen::Vector3d normal, u, v;
  double half_u = 0, half_v = 0, offset = 0;  // half extents along u, v; distance of the face from the centre
};
FaceFrame face_frame(const Eigen::Vector3d& box_size, const std::string& face);

// The table top as a part to draw: its box, top face at z = 0.
Part table_part(const TableSpec& table);

// The axis-aligned bounds of parts placed at `pose` (a cylinder by its enclosing box).
Eigen::AlignedBox3d world_bounds(const std::vector<Part>& parts, const Eigen::Isometry3d& pose);
const std::array<std::string, 6>& face_names();

}  // namespace aspectlab::sim
