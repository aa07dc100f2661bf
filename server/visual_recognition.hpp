// The visual recognition experiment of Sec. 3.3.1 (Table 3.1): Dexter is shown one of four
// objects (crimper, mallet, hammer, toy; balanced, poses from the seed) and recognises it with a
// model learned from its own exploration (`aspectlab learn --scene four-objects`). Each trial is
// run twice on the same presentation: with visual programs only — the robot looks, it cannot
// touch — and with manual programs allowed, the MI planner (Sec. 4.2) choosing either way. The
// result is a confusion matrix per condition; every trial is stored when a store is given.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/util/termination.hpp"
#include "db/store.hpp"

namespace aspectlab::server {

struct VisualRecognitionOptions {
  int trials = 140;
  std::uint64_t seed = 1;
  std::string model = "four-objects";  // --model FILE|NAME|ID
  std::string scene = "four-objects";
  int visual_actions = 3;   // budget with visual programs only
  int manual_actions = 10;  // budget with manual programs allowed
  double threshold = 0.99;
  std::string filter = "bayes";
  std::optional<std::string> db;
  std::string data_dir;
  bool json = false;
  Termination stop;  // a server task's cancel: the batch ends after the trial it interrupts
};

// `progress` hears every tenth trial of each condition.
nlohmann::json visual_recognition_experiment(const VisualRecognitionOptions& o, db::Store* store,
                                             const std::function<void(const nlohmann::json&)>& progress = {});
int run_visual_recognition(const VisualRecognitionOptions& o);

}  // namespace aspectlab::server
