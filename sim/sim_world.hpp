// The simulated world behind the World seam (docs/architecture.md, "The one loop"): physics, the robot and
// its skills, the rendered camera and perception. reset() places the object (a region and a
// stable orientation drawn from the seed, or any pose showing a requested aspect) and lets it
// settle; observe() renders the camera and reads the visual programs from what perception finds;
// execute() runs a skill in physics. Ground truth (object, aspect, visible tags) is for scoring.
// Three kinds of state are kept apart (docs/architecture.md, "Simulation"): the scene, read-only
// and shared by every world made from it; the trial's state (physics, the robot's grasp and head,
// what was seen), rebuilt by reset(); and what skills learn across trials, in a SkillMemory the
// caller owns. Each model program runs by the skill its scene binds it to (sim/skill_registry.hpp).
#pragma once
#include <Eigen/Geometry>
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/model/object_model.hpp"
#include "core/util/rng.hpp"
#include "core/util/termination.hpp"
#include "core/world/world.hpp"
#include "sim/perception.hpp"
#include "sim/physics_world.hpp"
#include "sim/renderer.hpp"
#include "sim/robot.hpp"
#include "sim/scene.hpp"
#include "sim/skill.hpp"
#include "sim/skill_memory.hpp"
#include "sim/skill_registry.hpp"

namespace aspectlab::sim {

struct BodyPose {
  std::string name;
  Eigen::Isometry3d pose;
  const std::vector<Part>* parts = nullptr;
  const std::vector<TagSpec>* tags = nullptr;  // the object's fiducials, on faces of its parts
};

// One camera frame as a person would watch it: the image with the detections drawn on it.
struct SimFrame {
  double time_s = 0;
  cv::Mat image;  // BGR, annotated
  Percept percept;
  std::vector<BodyPose> bodies;                                         // the object, the table and the robot's links
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();  // OpenCV axes, as CameraSpec
  CameraSpec camera;                                                    // its intrinsics
};

struct SimOptions {
  std::function<void(const SimFrame&)> on_frame;  // frames while skills run, and at every observation
  double frame_rate = 0;                          // frames per simulated second; 0: the scene camera's
  double real_time_factor = 0;                    // 0: as fast as possible; 1: paced to the wall clock
  Termination stop;  // once it trips (cancel, deadline), pacing stops so the skill ends at once
  // What skills learn across trials, shared with whoever else holds it; the world's own if null.
  std::shared_ptr<SkillMemory> skills;
};

class SimWorld final : public World {
 public:
  // Every program of the model must be one the scene binds to a skill.
  SimWorld(std::shared_ptr<const Scene> scene, const ObjectModel& model, SimOptions options = {});
  SimWorld(Scene scene, const ObjectModel& model, SimOptions options = {});
  ~SimWorld() override;

  void reset(const Presentation& p, std::uint64_t seed) override;
  Observation observe() override;
  Observation execute(std::size_t action) override;
  std::size_t true_object() const override { return t_.object; }
  std::string true_aspect() const override;
  std::optional<Gamma> true_state(std::size_t program) const override;

  // What the last observe() or execute() saw and did, for traces, the CLI and the dashboard.
  const Percept& last_percept() const { return t_.percept; }
  const SkillResult& last_skill() const { return t_.skill; }
  Eigen::Isometry3d object_pose() const;
  std::string region() const;  // the placement region the object is in, or "outside"
  const Scene& scene() const { return scene_; }
  SkillMemory& skills() { return *options_.skills; }
  double time_s() const;
  std::optional<double> clock_s() const override { return time_s(); }

 private:
  // One model program as the scene binds it.
  struct Binding {
    const ProgramSpec* spec;
    const SkillKind* skill;
  };
  // What a trial changes, rebuilt by reset() (as MuJoCo's mjData).
  struct Trial {
    std::unique_ptr<PhysicsWorld> physics;
    std::unique_ptr<Robot> robot;
    int body = -1;
    std::size_t object = 0;
    RobotState robot_state;
    Percept percept;
    SkillResult skill;
    Rng program_rng = make_rng(0, Stream::Programs);  // reset() seeds it from the trial
    std::uint64_t frame_counter = 0, stream_counter = 0;
    double next_frame_s = 0, sim_start_s = 0;
    std::chrono::steady_clock::time_point wall_start;
  };

  void build(std::uint64_t seed);
  void place(Rng& rng, const Presentation& where);
  Observation run_program(std::size_t action);  // execute() without the stop's interruption
  void tick();
  Rig rig();  // the trial's world as skills act in it
  std::vector<Drawable> drawables() const;
  SimFrame frame(cv::Mat image);  // perceive the rendered image, annotate it, list the bodies
  void stream_frame();
  Percept look();
  std::optional<std::array<double, 2>> measure_position(const Percept& seen) const;
  const ObjectSpec& object_spec() const { return scene_.object(model_.objects[t_.object].name); }

  std::shared_ptr<const Scene> shared_scene_;
  const Scene& scene_;
  const ObjectModel& model_;
  SimOptions options_;
  std::vector<Binding> bindings_;  // by model program
  TagFamily tags_;
  Renderer renderer_;
  Perception perception_;
  std::vector<Part> table_parts_;
  bool in_skill_ = false;  // only a running skill is interrupted by the stop
  Trial t_;
};

}  // namespace aspectlab::sim
