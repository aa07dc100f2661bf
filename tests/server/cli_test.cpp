// The aspectlab command line, run as a user runs it.
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/cli_run.hpp"
#include "../support/pomdp_files.hpp"
#include "db/store.hpp"

namespace {

using nlohmann::json;

struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag)
      : path(std::filesystem::temp_directory_path() / ("aspectlab-" + tag + "-" + std::to_string(getpid()))) {
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

// The trials an experiment stored, from its result's experiment_id.
std::vector<aspectlab::db::TrialRecord> experiment_trials(const std::string& db, const json& result) {
  aspectlab::db::Store store(db);
  aspectlab::db::TrialFilter f;
  f.experiment_id = result["experiment_id"].get<std::int64_t>();
  return store.trials(f, 200, std::nullopt).trials;
}

TEST(Cli, BoxRecognitionWithMiIsAccurateAndBeatsRandomOnTheSameSeeds) {
  const CliRun mi = run("experiment box-recognition --planner mi --trials 200 --seed 1 --json");
  ASSERT_EQ(mi.status, 0) << mi.err;
  const CliRun rnd = run("experiment box-recognition --planner random --trials 200 --seed 1 --json");
  ASSERT_EQ(rnd.status, 0) << rnd.err;
  const json a = json::parse(mi.out), b = json::parse(rnd.out);
  EXPECT_EQ(a["trials"], 200);
  // Greedy MI sees one step ahead: a far box looks like a near one (the simulated camera reads its
  // top tag too), so no single action tells the boxes apart and MI can stall where the POMDP
  // planner does not (Ch. 5; its >= 0.98 is asserted in core). Here: better than chance, fewer actions.
  EXPECT_GT(a["accuracy"].get<double>(), b["accuracy"].get<double>());
  EXPECT_LT(a["mean_actions"].get<double>(), b["mean_actions"].get<double>());
  int cells = 0, undecided = 0;
  for (const auto& [truth, row] : a["confusion"].items())
    for (const auto& [column, n] : row.items()) {
      cells += n.get<int>();
      if (column == "undecided") undecided += n.get<int>();
    }
  EXPECT_EQ(cells, 200);  // every trial in one cell: an object named, or undecided
  EXPECT_EQ(undecided, a["undecided"].get<int>());
  EXPECT_NEAR(a["undecided_rate"].get<double>(), undecided / 200.0, 1e-12);
  const double acc = a["accuracy"], lo = a["accuracy_ci95"][0], hi = a["accuracy_ci95"][1];
  EXPECT_LE(lo, acc);
  EXPECT_GE(hi, acc);
  EXPECT_NE(mi.err.find("trial 200/200"), std::string::npos);  // progress goes to stderr
}

// Sec. 4.4 in the sim world: MI recognises the boxes and does not stall. What each chosen action
// told about the object (InformationTally, whatever the planner's own scores) never runs to more
// than 2 actions of nothing in a row (the one-step planner ran up to 14 on the model world, seed 1);
// the tally counts the actions the store holds.
TEST(Cli, MiInTheSimWorldRecognisesWithoutStalling) {
  const TempDir dir("mi-sim");
  const std::string db = (dir.path / "mi.db").string();
  const CliRun r = run("experiment box-recognition --planner mi --world sim --trials 50 --seed 1 --json --db " + db);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_GE(j["accuracy"].get<double>(), 0.96);
  aspectlab::db::Store store(db);
  int actions = 0;
  for (const auto& t : experiment_trials(db, j))
    for (const auto& s : store.steps(t.id)) actions += s.action ? 1 : 0;
  EXPECT_GT(actions, 50);
  EXPECT_EQ(j["information"]["actions"].get<int>(), actions);
  EXPECT_LE(j["information"]["longest_uninformative_run"].get<int>(), 2);
}

TEST(Cli, BoxRecognitionStoresItsTrialsWhereTheServerReadsThem) {
  const auto db = std::filesystem::temp_directory_path() / ("aspectlab-cli-" + std::to_string(getpid()) + ".db");
  std::filesystem::remove(db);
  const CliRun r = run("experiment box-recognition --planner mi --trials 5 --seed 3 --json --db " + db.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const json out = json::parse(r.out);
  aspectlab::db::Store store(db);
  aspectlab::db::TrialFilter f;
  f.experiment_id = out["experiment_id"].get<std::int64_t>();
  const auto page = store.trials(f, 10, std::nullopt);
  ASSERT_EQ(page.trials.size(), 5u);
  int correct = 0;
  for (const auto& t : page.trials) {
    EXPECT_EQ(t.status, aspectlab::db::RunStatus::Succeeded);
    EXPECT_EQ(t.step_count, t.result["actions"].get<int>() + 1);
    correct += t.result["correct"].get<bool>();
  }
  EXPECT_DOUBLE_EQ(out["accuracy"].get<double>(), correct / 5.0);
  std::filesystem::remove(db);
}

TEST(Cli, ListsExperimentsAndHelpsOnEverySubcommand) {
  const CliRun list = run("experiment --list");
  EXPECT_EQ(list.status, 0);
  EXPECT_NE(list.out.find("box-recognition"), std::string::npos);
  for (const char* sub : {"--help", "serve --help", "experiment --help", "experiment box-recognition --help"}) {
    const CliRun h = run(sub);
    EXPECT_EQ(h.status, 0) << sub;
    EXPECT_NE(h.out.find("Usage"), std::string::npos) << sub << ": " << h.out;
  }
}

TEST(Cli, BadUsageAndBadInputExitWithStatusTwoAndOneLine) {
  for (const char* args :
       {"", "fly", "experiment box-recognition --trials zero", "experiment box-recognition --planner oracle",
        "serve --port 70000", "experiment box-recognition --model /nonexistent.json",
        "experiment box-recognition --presented behind", "experiment box-goal --presented far,,near"}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("aspectlab: ", 0), 0u) << r.err;
  }
  // A region the model's objects were never presented in is named, with the field.
  EXPECT_NE(run("experiment box-recognition --presented behind").err.find("field 'presented'"), std::string::npos);
}

TEST(Cli, AnInvalidModelFileIsRefusedNamingTheFieldAndFile) {
  const auto file =
      std::filesystem::temp_directory_path() / ("aspectlab-bad-model-" + std::to_string(getpid()) + ".json");
  std::ofstream(file)
      << R"({"format":"aspectlab.model/1","name":"x","programs":[{"name":"A","kind":"visual"}],"aspects":[],"objects":[]})";
  const CliRun r = run("experiment box-recognition --model " + file.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(file.string() + ": aspects: expected at least one aspect"), std::string::npos) << r.err;
  std::filesystem::remove(file);
}

// Tiger, with its discount or another, in a file of its own; the caller removes it.
std::filesystem::path tiger_file(const std::string& name, const std::string& discount = "0.95") {
  const auto file = std::filesystem::temp_directory_path() / ("aspectlab-" + std::to_string(getpid()) + "-" + name);
  std::string text = aspectlab::testing::kTigerPomdp;
  const std::string line = "discount: 0.95";
  text.replace(text.find(line), line.size(), "discount: " + discount);
  std::ofstream(file) << text;
  return file;
}

TEST(Cli, SolvePrintsProgressAndOneJsonResult) {
  const auto tiger = tiger_file("tiger.pomdp");
  const auto policy =
      std::filesystem::temp_directory_path() / ("aspectlab-tiger-" + std::to_string(getpid()) + ".policy");
  const CliRun r = run("solve " + tiger.string() + " --timeout 5 --json --policy-out " + policy.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* k : {"lower", "upper", "gap", "time_s", "alpha_vectors", "states", "actions", "observations"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_LE(j["gap"].get<double>(), 1e-3);
  EXPECT_NE(r.err.find("time_s"), std::string::npos);  // the progress table goes to stderr with --json
  const CliRun s = run("simulate " + tiger.string() + " --policy " + policy.string() + " --runs 2000 --seed 4 --json");
  ASSERT_EQ(s.status, 0) << s.err;
  const json e = json::parse(s.out);
  EXPECT_EQ(e["runs"], 2000);
  EXPECT_NEAR(e["mean_reward"].get<double>(), 19.37, 3 * e["ci95"].get<double>() + 0.5);
  std::filesystem::remove(policy);
  std::filesystem::remove(tiger);
}

// A POMDPX file solved with block vectors over its fully observed part, acted by 500 times:
// the JSON says the blocks, the peak memory and the simulation, which lies within the bounds
// (a closed policy earns its lower bound).
TEST(Cli, SolveReadsPomdpxWithBlocksAndSimulatesThePolicy) {
  const auto file = std::filesystem::temp_directory_path() / ("aspectlab-door-" + std::to_string(getpid()) + ".pomdpx");
  std::ofstream(file) << aspectlab::testing::pomdpx_document(aspectlab::testing::kDoorLightVariables,
                                                             aspectlab::testing::kDoorLightFunctions);
  const CliRun r = run("solve " + file.string() + " --backups 3000 --blocks --closed-policy --simulate 500 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["states"], 6);
  EXPECT_EQ(j["block_size"], 3);  // the door (fully observed) first: blocks of the light's 3 values
  EXPECT_GT(j["peak_rss_mb"].get<double>(), 1.0);
  const json& sim = j["simulation"];
  EXPECT_EQ(sim["runs"], 500);
  EXPECT_GE(sim["mean_reward"].get<double>() + sim["ci95"].get<double>(), j["lower"].get<double>());
  EXPECT_LE(sim["mean_reward"].get<double>() - sim["ci95"].get<double>(), j["upper"].get<double>());
  EXPECT_NE(r.err.find("blocks: 2 of 3 states"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("within the bounds"), std::string::npos) << r.err;
  std::filesystem::remove(file);
}

// Two solver threads with sampled observations: the JSON names them, and acting by the closed
// policy they built earns what the bounds say.
TEST(Cli, SolveWithTwoThreadsKeepsItsBoundsValid) {
  const auto tiger = tiger_file("threads.pomdp", "0.95");
  const CliRun r = run("solve " + tiger.string() +
                       " --backups 2000 --threads 2 --algorithm hsvi2-sampled --closed-policy --simulate 2000 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["threads"], 2);
  EXPECT_EQ(j["algorithm"], "hsvi2-sampled");
  EXPECT_LE(j["lower"].get<double>(), j["upper"].get<double>());
  const json& sim = j["simulation"];
  EXPECT_GE(sim["mean_reward"].get<double>() + sim["ci95"].get<double>(), j["lower"].get<double>());
  EXPECT_LE(sim["mean_reward"].get<double>() - sim["ci95"].get<double>(), j["upper"].get<double>());
  EXPECT_EQ(run("solve " + tiger.string() + " --threads 0").status, 2) << "at least one thread";
  std::filesystem::remove(tiger);
}

// A flat file whose blocks stay known is told so, and --blocks takes them; Tiger has none.
TEST(Cli, SolveFindsTheBlocksAFlatFileKeepsKnown) {
  const auto rooms =
      std::filesystem::temp_directory_path() / ("aspectlab-rooms-" + std::to_string(getpid()) + ".pomdp");
  std::ofstream(rooms) << aspectlab::testing::kRoomsPomdp;
  const CliRun r = run("solve " + rooms.string() + " --blocks --backups 200 --json");
  std::filesystem::remove(rooms);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["known_block_size"], 2);
  EXPECT_EQ(j["block_size"], 2);
  EXPECT_NE(r.err.find("2 blocks of 2 whose block stays known"), std::string::npos) << r.err;
  const auto tiger = tiger_file("no-blocks.pomdp", "0.95");
  const CliRun t = run("solve " + tiger.string() + " --backups 50 --json");
  std::filesystem::remove(tiger);
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_TRUE(json::parse(t.out)["known_block_size"].is_null());
}

TEST(Cli, SolveRefusesBrokenFilesAndADiscountOfOneWithStatusTwo) {
  const auto bad = std::filesystem::temp_directory_path() / ("aspectlab-bad-" + std::to_string(getpid()) + ".pomdp");
  std::ofstream(bad) << "discount: 0.9\nstates: 2\nactions: 1\nobservations: 1\nT: 0 : 0 : 5 1\n";
  const CliRun r = run("solve " + bad.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad.string() + ":5:12: state index 5 is out of range"), std::string::npos) << r.err;
  std::filesystem::remove(bad);
  const auto undiscounted = tiger_file("undiscounted.pomdp", "1");
  const CliRun d = run("solve " + undiscounted.string());
  EXPECT_EQ(d.status, 2);
  EXPECT_NE(d.err.find("needs a discount below 1"), std::string::npos) << d.err;
  std::filesystem::remove(undiscounted);
}

// And the seed is what it depends on: another seed is another run.
TEST(Cli, AnotherSeedGivesAnotherRun) {
  const CliRun a = run("experiment box-recognition --planner mi --trials 30 --seed 3 --json");
  const CliRun b = run("experiment box-recognition --planner mi --trials 30 --seed 3 --json");
  const CliRun c = run("experiment box-recognition --planner mi --trials 30 --seed 4 --json");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(json::parse(a.out)["seed"], json::parse(c.out)["seed"]);
  // Not only the echoed seed: what happened differs (actions taken, or what was shown).
  json ja = json::parse(a.out), jc = json::parse(c.out);
  ja.erase("seed");
  jc.erase("seed");
  EXPECT_NE(ja, jc);
}

TEST(Cli, BoxGoalReachesTag4AndExportPomdpWritesAReadableFile) {
  const CliRun g = run("experiment box-goal --goal tag4 --planner pomdp --trials 30 --seed 2 --json");
  ASSERT_EQ(g.status, 0) << g.err;
  EXPECT_GE(json::parse(g.out)["success_rate"].get<double>(), 0.9);
  const CliRun e = run("export-pomdp --model two-boxes --task recognize");
  ASSERT_EQ(e.status, 0) << e.err;
  EXPECT_NE(e.out.find("RECOGNIZE-box1"), std::string::npos);
  EXPECT_NE(e.out.find("discount: 0.95"), std::string::npos);
}

}  // namespace

namespace {

TEST(Cli, SimRunReportsEveryStepAndWritesAnnotatedFrames) {
  const auto out = std::filesystem::temp_directory_path() / ("aspectlab-sim-run-" + std::to_string(getpid()));
  std::filesystem::remove_all(out);
  const CliRun r =
      run("sim run --scene two-boxes --object box1 --seed 3 --actions PULL,ROTATE-X --json --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["steps"].size(), 3u);  // the initial observation, then one step per skill
  EXPECT_TRUE(j["steps"][0]["action"].is_null());
  EXPECT_EQ(j["steps"][1]["action"], "PULL");
  EXPECT_EQ(j["steps"][2]["action"], "ROTATE-X");
  for (const auto& s : j["steps"]) {
    EXPECT_TRUE(s["tags_detected"].is_array());
    EXPECT_EQ(s["object_pose"]["position"].size(), 3u);
    EXPECT_TRUE(s["gamma"].contains("TRACK-tag1"));
    for (const auto& [program, g] : s["gamma"].items()) EXPECT_TRUE(g == "+" || g == "-") << program;
  }
  for (int i = 1; i <= 2; ++i) {
    const std::string st = j["steps"][i]["state"];
    EXPECT_NE(std::string("-01").find(st), std::string::npos);
    EXPECT_TRUE(j["steps"][i]["gamma"].contains(j["steps"][i]["action"].get<std::string>()));
  }
  // The tags reported are what TRACK reads: γ(TRACK-tagk) = + exactly for the detected k.
  for (const auto& s : j["steps"])
    for (int k = 1; k <= 5; ++k) {
      const bool detected =
          std::find(s["tags_detected"].begin(), s["tags_detected"].end(), k) != s["tags_detected"].end();
      EXPECT_EQ(s["gamma"]["TRACK-tag" + std::to_string(k)] == "+", detected);
    }
  int pngs = 0;
  for (const auto& e : std::filesystem::directory_iterator(out)) pngs += e.path().extension() == ".png";
  EXPECT_GT(pngs, 10);  // frames while the skills ran, not only one per step
  std::filesystem::remove_all(out);
}

// REACHGRASP's schemas learn across runs of `sim run` through the store: the second run starts
// from what the first learned (a scene file binds REACHGRASP-red to the reach-grasp skill).
TEST(Cli, SimRunKeepsWhatTheSkillsLearnedInTheStore) {
  const auto dir = std::filesystem::temp_directory_path() / ("aspectlab-skills-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  json scene = json::parse(std::ifstream(std::string(ASPECTLAB_SOURCE_DIR) + "/data/scenes/mallet.json"));
  scene["programs"].push_back(
      {{"name", "REACHGRASP-red"}, {"kind", "manual"}, {"skill", "reach-grasp"}, {"feature", "red"}});
  std::ofstream(dir / "mallet-rg.json") << scene.dump();
  const std::string db_file = (dir / "lab.db").string();
  const auto run_once = [&](int seed) {
    const CliRun r = run("sim run --scene " + (dir / "mallet-rg.json").string() + " --seed " + std::to_string(seed) +
                         " --actions REACHGRASP-red --skills mallet-skills --db " + db_file + " --json");
    EXPECT_EQ(r.status, 0) << r.err;
  };
  run_once(1);
  aspectlab::db::Store store(db_file);
  const json first = *store.latest_skill_memory("mallet-skills");
  run_once(2);
  const json second = *store.latest_skill_memory("mallet-skills");
  EXPECT_EQ(store.skill_memory_versions("mallet-skills"), 2);
  // The visual schema's Q-values changed from where the first run left them, not from nothing:
  // its visit counts only grew.
  const auto visits = [](const json& m) { return m["reach_grasp"]["red"]["visual"]["q"]["visits"]; };
  ASSERT_EQ(visits(first).size(), visits(second).size());
  int more = 0;
  for (std::size_t i = 0; i < visits(first).size(); ++i) {
    EXPECT_GE(visits(second)[i].get<int>(), visits(first)[i].get<int>());
    more += visits(second)[i].get<int>() > visits(first)[i].get<int>();
  }
  EXPECT_GT(more, 0);
  const CliRun no_db = run("sim run --scene mallet --actions LIFT --skills mallet-skills");
  EXPECT_EQ(no_db.status, 2);
  EXPECT_NE(no_db.err.find("--skills needs --db"), std::string::npos) << no_db.err;
  std::filesystem::remove_all(dir);
}

TEST(Cli, SimRunRefusesAnUnknownSkillWithStatusTwo) {
  const CliRun r = run("sim run --scene two-boxes --actions PULL,JUMP");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no skill 'JUMP'"), std::string::npos) << r.err;
  const CliRun s = run("sim run --scene nowhere --actions PULL");
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("nowhere.json: cannot read the scene file"), std::string::npos) << s.err;
}

TEST(Cli, BoxRecognitionRunsWithTheParticleFilter) {
  const CliRun r = run("experiment box-recognition --filter particles --planner mi --trials 50 --seed 1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const CliRun e = run("experiment box-recognition --filter bayes --planner mi --trials 50 --seed 1 --json");
  const json p = json::parse(r.out), x = json::parse(e.out);
  // The same planner on the same seeds: accuracy within sampling error of the exact filter's.
  EXPECT_NEAR(p["accuracy"].get<double>(), x["accuracy"].get<double>(), 0.12);
}

TEST(Cli, BoxRecognitionRunsInTheSimWorld) {
  const CliRun r = run("experiment box-recognition --world sim --planner mi --trials 6 --seed 2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["world"], "sim");
  EXPECT_EQ(j["trials"], 6);
  EXPECT_GE(j["accuracy"].get<double>(), 0.5);  // a sanity floor; the 100-trial figure is in the note
}

}  // namespace

namespace {

TEST(Cli, ModelShowAndAtgPrintAModelAndItsGraph) {
  const CliRun show = run("model show two-boxes-geometry");  // a baseline, by its name under models/baselines
  ASSERT_EQ(show.status, 0) << show.err;
  EXPECT_NE(show.out.find("near:tag1+tag4"), std::string::npos);
  EXPECT_NE(show.out.find("-ROTATE-X->"), std::string::npos);
  const CliRun dot = run("model atg mallet --format dot");
  ASSERT_EQ(dot.status, 0) << dot.err;
  EXPECT_EQ(dot.out.rfind("digraph", 0), 0u);
  const CliRun j = run("model atg two-boxes --object box2 --format json --min-p 0.2");
  ASSERT_EQ(j.status, 0) << j.err;
  const json g = json::parse(j.out);
  EXPECT_EQ(g["object"], "box2");
  for (const auto& e : g["edges"]) EXPECT_GE(e["p"].get<double>(), 0.2);
  EXPECT_EQ(run("model atg two-boxes --object box9").status, 2);
  EXPECT_EQ(run("model show 3").status, 2);  // an id needs --db
}

}  // namespace

namespace {

TEST(Cli, MalletLiftPlansOnTheAtgFromBothPresentations) {
  const auto db = std::filesystem::temp_directory_path() / ("aspectlab-mallet-" + std::to_string(getpid()) + ".db");
  std::filesystem::remove(db);
  // The hand-made baseline (Fig. 3.3 as drawn): what the ATG planner does with a model that is right.
  const CliRun r = run("experiment mallet-lift --model mallet-handmade --seed 1 --json --db " + db.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["runs"][0]["presentation"], "in-reach");
  EXPECT_EQ(j["runs"][0]["plan"], json::array({"GRASP-red", "LIFT"}));
  EXPECT_EQ(j["runs"][0]["lifted"], true);
  // Handle out of reach: the first GRASP-red reveals it, and the plan goes round by the head.
  EXPECT_EQ(j["runs"][1]["presentation"], "handle-out-of-reach");
  EXPECT_EQ(j["runs"][1]["plan"], json::array({"GRASP-red", "GRASP-wood", "PULL", "GRASP-red", "LIFT"}));
  EXPECT_EQ(j["runs"][1]["replans"], 1);
  EXPECT_EQ(j["runs"][1]["lifted"], true);  // seed 1; over seeds 1-8 it lifts in 6 of 8 (see the note)
  aspectlab::db::Store store(db);
  EXPECT_EQ(store.trials(aspectlab::db::TrialFilter{}, 10, std::nullopt).trials.size(), 2u);
  std::filesystem::remove(db);
}

}  // namespace

namespace {

TEST(Cli, SearchTrackLearnsToFindAndTrackTheCueWhereItAppears) {
  const CliRun r = run("experiment searchtrack --trials 25 --seed 1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j["policy"].contains("[X X]"));
  const auto& curve = j["learning_curve"];
  ASSERT_EQ(curve.size(), 50u);
  // It gets faster at tracking: medians, since ε-greedy exploration keeps an occasional long trial.
  const auto median = [&](int from, int to) {
    std::vector<int> v;
    for (int i = from; i < to; ++i) v.push_back(curve[std::size_t(i)].get<int>());
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  EXPECT_LT(median(40, 50), median(0, 5));
  int tracked = 0;
  for (int i = 25; i < 50; ++i) tracked += j["tracked"][std::size_t(i)].get<bool>();
  EXPECT_GE(tracked, 22);
  // M puts most of what it learned where the cues appear.
  EXPECT_GE(j["learned_mass_near_cues"].get<double>(), 0.8);
}

}  // namespace

namespace {

TEST(Cli, LearnStoresAModelEveryPlannerCanUse) {
  const auto dir = std::filesystem::temp_directory_path() / ("aspectlab-learn-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "learned.json").string(), db = (dir / "learn.db").string();
  const CliRun r = run("learn --scene two-boxes --episodes 16 --steps 4 --seed 2 --json --out " + out + " --db " + db);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_GE(j["aspects"].get<int>(), 2);
  EXPECT_EQ(j["observations"], 16 * 5);
  EXPECT_NE(r.err.find("learn: episode 16/16"), std::string::npos);  // progress
  // The same format as hand-written models: the planners run on it unchanged. Five actions a
  // trial: on a model this thin every MI score ties and the planner looks three actions ahead
  // over 2^6 visual outcomes each, about 1.6 s an action here.
  const CliRun e = run("experiment box-recognition --model " + out + " --planner mi --trials 3 --max-actions 5 --json");
  ASSERT_EQ(e.status, 0) << e.err;
  const CliRun show = run("model show " + std::to_string(j["model_id"].get<int>()) + " --db " + db);
  ASSERT_EQ(show.status, 0) << show.err;
  EXPECT_NE(show.out.find("learned from 80 observations"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace

namespace {

// The learned model in use: 120 exploration episodes, then recognition in the sim world by the
// MI planner on nothing but what was learned (measured 0.925 over these 40 trials; with 240
// episodes 0.97 over 100, MI and POMDP alike — see the README's learn command).
TEST(Cli, ALearnedTwoBoxModelRecognisesTheBoxesInTheSimWorld) {
  const auto file =
      std::filesystem::temp_directory_path() / ("aspectlab-learned-" + std::to_string(getpid()) + ".json");
  // 240 episodes: the scene's 22 aspects need them (at 120 this model took box1 for box2 in 9 of 22).
  const CliRun l = run("learn --scene two-boxes --episodes 240 --seed 1 --json --out " + file.string());
  ASSERT_EQ(l.status, 0) << l.err;
  EXPECT_GT(json::parse(l.out)["aspects"].get<int>(), 7);  // more than the visual patterns: near and far split
  const CliRun r = run("experiment box-recognition --world sim --model " + file.string() +
                       " --planner mi --trials 40 --seed 1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GE(json::parse(r.out)["accuracy"].get<double>(), 0.9);
  std::filesystem::remove(file);
}

}  // namespace

namespace {

// Table 3.1 in the sim world with the learned four-object model (data/models/four-objects.json):
// the blob programs tell the crimper (a large red blob) from the toy (a small one), so the most
// probable object after looking is right; but looking never reaches the 0.99 threshold, as the
// learned model keeps some of every aspect's mass on each other object. Every trial is stored.
TEST(Cli, VisualRecognitionNamesTheMostProbableObjectByLookingButDecidesNothingAtTheThreshold) {
  const TempDir dir("visual");
  const std::string db = (dir.path / "vr.db").string();
  const CliRun r = run("experiment visual-recognition --trials 16 --seed 1 --json --db " + db);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const json& seen = j["visual"]["confusion"];
  int undecided = 0;
  for (const auto& [truth, row] : seen.items()) undecided += row["undecided"].get<int>();
  EXPECT_EQ(undecided, 16) << seen.dump();  // measured 140 of 140
  // Table 3.1's inference, the most probable object: the crimper and the toy apart too.
  const json& most = j["visual"]["most_probable"]["confusion"];
  int right = 0;
  for (const auto& [truth, row] : most.items()) right += row[truth].get<int>();
  EXPECT_GE(right, 15) << most.dump();  // measured 16 of 16 (140 of 140 over 140 trials)
  EXPECT_EQ(most["crimper"]["toy"].get<int>() + most["toy"]["crimper"].get<int>(), 0) << most.dump();
  // Looking never names a wrong object: every visual trial is right or undecided.
  for (const auto& [truth, row] : seen.items())
    for (const auto& [named, n] : row.items())
      if (named != truth && named != "undecided") EXPECT_EQ(n, 0) << truth << " taken for " << named;
  EXPECT_EQ(j["manual"]["trials"], 16);
  EXPECT_NE(r.err.find("visual-recognition: manual: trial 16/16"), std::string::npos);  // progress

  const auto trials = experiment_trials(db, j);
  ASSERT_EQ(trials.size(), 32u);
  aspectlab::db::Store store(db);
  int visual = 0, leaning_right = 0;
  for (const auto& t : trials) {
    visual += t.parameters["condition"] == "visual";
    // The mallet and the hammer look like nothing else: even undecided, the belief leans to them.
    const std::string truth = t.result["truth"];
    if (t.parameters["condition"] == "visual" && (truth == "mallet" || truth == "hammer"))
      leaning_right += t.result["recognized"] == truth;
    EXPECT_EQ(t.model_id, j["model_id"].get<std::int64_t>());
    EXPECT_FALSE(store.steps(t.id).empty());
  }
  EXPECT_EQ(visual, 16);
  EXPECT_EQ(leaning_right, 8);
}

// --model takes a file, a name under data/models or a stored model id.
TEST(Cli, ExperimentsTakeAStoredModelById) {
  const TempDir dir("model-id");
  const std::string db = (dir.path / "m.db").string();
  const CliRun l = run("learn --scene two-boxes --episodes 8 --steps 3 --seed 2 --json --db " + db);
  ASSERT_EQ(l.status, 0) << l.err;
  const std::string id = std::to_string(json::parse(l.out)["model_id"].get<int>());
  const CliRun r = run("experiment box-recognition --model " + id + " --db " + db + " --trials 3 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto trials = experiment_trials(db, json::parse(r.out));
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[0].model_id, std::stoll(id));  // the trials name the stored version they ran on

  const CliRun goal = run("experiment box-goal --planner mi --model " + id + " --db " + db + " --trials 2 --json");
  EXPECT_EQ(goal.status, 0) << goal.err;
  const CliRun no_db = run("experiment box-recognition --model " + id + " --trials 1");
  EXPECT_EQ(no_db.status, 2);
  EXPECT_NE(no_db.err.find("needs --db"), std::string::npos) << no_db.err;
  const CliRun missing = run("experiment mallet-lift --model 999 --db " + db);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("--model 999: no such model"), std::string::npos) << missing.err;
}

TEST(Cli, SearchTrackStoresEachPresentationAsATrial) {
  const TempDir dir("searchtrack");
  const std::string db = (dir.path / "st.db").string();
  const CliRun r = run("experiment searchtrack --trials 3 --presentations 4 --seed 1 --json --db " + db);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const auto trials = experiment_trials(db, j);
  ASSERT_EQ(trials.size(), 4u);
  for (const auto& t : trials) {
    EXPECT_EQ(t.planner, "searchtrack");
    const int i = t.parameters["presentation"].get<int>() - 1;
    EXPECT_EQ(t.result["steps"], j["learning_curve"][std::size_t(i)]);
    EXPECT_EQ(t.result["tracked"], j["tracked"][std::size_t(i)]);
  }
}

}  // namespace

namespace {

// `report --quick`: every section of the page is there, each with what the lab found, the
// dissertation's result beside it, the command that reproduces it, and its plots written.
TEST(Cli, TheQuickReportWritesEverySectionWithItsFindings) {
  const TempDir dir("report");
  const CliRun r = run("report --quick --out " + dir.path.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream page_in(dir.path / "index.md");
  const std::string page((std::istreambuf_iterator<char>(page_in)), std::istreambuf_iterator<char>());
  const json results = json::parse(std::ifstream(dir.path / "results.json"));
  EXPECT_EQ(results["quick"], true);
  const std::vector<std::string> sections{"fig-2.1",      "figs-3.4-3.5", "table-3.1",    "figs-4.6-4.7",
                                          "figs-5.5-5.6", "figs-5.2-5.3", "figs-3.8-3.11"};
  ASSERT_EQ(results["sections"].size(), sections.size());
  for (const std::string& id : sections) {
    EXPECT_TRUE(results["sections"].contains(id)) << id;
    const auto at = page.find("<a id=\"" + id + "\"></a>");
    ASSERT_NE(at, std::string::npos) << id;
    const auto next = page.find("<a id=", at + 1);
    const std::string section = page.substr(at, next == std::string::npos ? std::string::npos : next - at);
    EXPECT_NE(section.find("*Dissertation*"), std::string::npos) << id;
    EXPECT_NE(section.find("./lab experiment "), std::string::npos) << id;
  }
  // Grasp-and-place ran both presentations (Figs. 3.10 and 3.11).
  const json& place = results["sections"]["figs-3.8-3.11"]["by_presentation"];
  EXPECT_EQ(place["in-reach"]["runs"], 1);
  EXPECT_EQ(place["in-reach"]["placed"], 1);  // the learned model plans GRASP-red PLACE (measured 5 of 5)
  EXPECT_EQ(place["handle-out-of-reach"]["runs"], 1);
  // What the page says is what the experiments found.
  const json& mi = results["sections"]["figs-4.6-4.7"]["model_world"];
  char accuracy[64];
  std::snprintf(accuracy, sizeof accuracy, "Model world: accuracy %.3f", mi["accuracy"].get<double>());
  EXPECT_NE(page.find(accuracy), std::string::npos) << accuracy;
  for (const char* svg : {"figs-4.6-4.7-plans.svg", "figs-5.5-5.6-plans.svg", "figs-5.2-5.3-plans.svg"}) {
    std::ifstream f(dir.path / svg);
    std::string head(4, ' ');
    ASSERT_TRUE(f.read(head.data(), 4)) << svg;
    EXPECT_EQ(head, "<svg") << svg;
    EXPECT_NE(page.find(std::string("](") + svg + ")"), std::string::npos) << svg;
  }
}

}  // namespace
