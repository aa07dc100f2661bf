// sim_bench: the speed of the simulated world on the uBot scene at the scene camera's size
// (640x480): render and AprilTag detection per frame, the physics real-time factor (idle and
// while skills run), the wall time of each skill, and of a headless recognition trial.
// Prints a markdown table (medians over the repetitions); run by bench/run_sim_bench.sh.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "core/model/model_json.hpp"
#include "core/plan/planner_registry.hpp"
#include "core/task/episode.hpp"
#include "sim/perception.hpp"
#include "sim/renderer.hpp"
#include "sim/robot.hpp"
#include "sim/sim_world.hpp"
#include "sim/ubot_skills.hpp"

using namespace aspectlab;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : std::string(ASPECTLAB_SOURCE_DIR) + "/data";
  const int reps = argc > 2 ? std::atoi(argv[2]) : 20;
  const sim::Scene scene = sim::load_scene(data + "/scenes/two-boxes.json");
  const ObjectModel model = load_model(data + "/models/two-boxes.json");

  std::printf("| measure | median | unit | repetitions |\n|---|---:|---|---:|\n");
  const auto row = [](const char* what, double v, const char* unit, std::size_t n) {
    std::printf("| %s | %.3f | %s | %zu |\n", what, v, unit, n);
  };

  // Render and detect: a world after reset, the arms at home, the box in view.
  {
    sim::SimWorld world(scene, model);
    sim::TagFamily tags;
    sim::Renderer renderer(scene, tags);
    sim::Perception perception(scene, tags);
    std::vector<double> render_ms, detect_ms, frame_ms;
    for (int i = 0; i < reps * 5; ++i) {
      world.reset({}, std::uint64_t(i + 1));
      const auto t0 = Clock::now();
      world.observe();  // render + detect, as a trial's observation does
      frame_ms.push_back(ms_since(t0));
    }
    // Render alone and detect alone on the same frames.
    sim::PhysicsWorld physics(1);
    const sim::ObjectSpec& box = scene.object("box1");
    for (int i = 0; i < reps * 5; ++i) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() =
          scene.placement.orientations[std::size_t(i) % scene.placement.orientations.size()].toRotationMatrix();
      pose.translation() = Eigen::Vector3d(0.0, i % 2 ? 0.41 : 0.8, 0.1);
      std::vector<sim::Part> table{sim::Part{}};
      table[0].size = scene.table.size;
      table[0].offset.translation() =
          Eigen::Vector3d(scene.table.center.x(), scene.table.center.y(), -scene.table.size.z() / 2);
      const std::vector<sim::Drawable> d{{&table, Eigen::Isometry3d::Identity(), nullptr},
                                         {&box.parts, pose, &box.tags}};
      auto t0 = Clock::now();
      const cv::Mat img = renderer.render(d, std::uint64_t(i));
      render_ms.push_back(ms_since(t0));
      t0 = Clock::now();
      perception.perceive(img);
      detect_ms.push_back(ms_since(t0));
    }
    row("render, 640x480 (table + tagged box, noise)", median(render_ms), "ms/frame", render_ms.size());
    row("perceive: AprilTag detection + pose (and hue blobs)", median(detect_ms), "ms/frame", detect_ms.size());
    row("observe() in SimWorld: render + perceive with the robot drawn", median(frame_ms), "ms/frame", frame_ms.size());
  }

  // Physics alone: the scene with its robot holding still and a box resting.
  {
    sim::PhysicsWorld physics(1, scene.step_s, scene.gravity);
    physics.add_table(scene.table);
    sim::Robot robot(physics, *scene.robot, 1);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0, 0.41, 0.1);
    physics.add_body(scene.object("box1").parts, pose);
    const int steps = 5000;
    const auto t0 = Clock::now();
    physics.step(steps);
    const double wall = ms_since(t0) / 1000;
    row("physics real-time factor, robot + box at rest", steps * scene.step_s / wall, "x", 1);
  }

  // Each skill from a fresh reset, near and far presentations alternating.
  {
    sim::SimWorld world(scene, model);
    double sim_s = 0, wall_s = 0;
    for (const sim::ProgramSpec& program : scene.programs) {
      if (program.program.kind != ProgramKind::Manual) continue;
      const std::string& skill = program.program.name;
      std::vector<double> ms;
      for (int i = 0; i < reps; ++i) {
        world.reset({}, std::uint64_t(100 + i));
        const double before = world.time_s();
        const auto t0 = Clock::now();
        world.execute(*model.find_program(skill));
        ms.push_back(ms_since(t0));
        sim_s += world.time_s() - before;
        wall_s += ms.back() / 1000;
      }
      row(("skill " + skill + " (wall, incl. the observation after it)").c_str(), median(ms), "ms", ms.size());
    }
    row("physics real-time factor while skills run (control + physics + observation)", sim_s / wall_s, "x", 1);
  }

  // Headless recognition trials with the MI planner (no solver time in the trial).
  {
    sim::SimWorld world(scene, model);
    auto planner = make_planner("mi", model);
    auto filter = make_filter("bayes", model);
    NullSink sink;
    std::vector<double> ms, actions;
    for (int i = 0; i < reps; ++i) {
      const auto t0 = Clock::now();
      const EpisodeResult r = run_episode(world, *filter, *planner, sink, {}, std::uint64_t(1000 + i), {});
      ms.push_back(ms_since(t0));
      actions.push_back(r.actions);
    }
    const auto mean = [](const std::vector<double>& v) {
      double t = 0;
      for (double x : v) t += x;
      return v.empty() ? 0 : t / double(v.size());
    };
    row("recognition trial, MI planner, headless (wall, median)", median(ms), "ms", ms.size());
    row("recognition trial, MI planner, headless (wall, mean)", mean(ms), "ms", ms.size());
    row("recognition trial, MI planner, headless (wall, slowest)", *std::max_element(ms.begin(), ms.end()), "ms",
        ms.size());
    row("  actions per trial (mean)", mean(actions), "actions", actions.size());
  }
  return 0;
}
