#include "app/report.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <stdexcept>

#include "app/catalog.hpp"
#include "app/experiment_registry.hpp"
#include "app/experiments.hpp"
#include "app/model_source.hpp"
#include "core/plan/policy_solve.hpp"

namespace aspectlab::app {
namespace {

using nlohmann::json;

struct Run {
  json findings;
  std::string command;
  double seconds = 0;
};

// The CLI line that runs the same: each given parameter under its declared option name.
std::string command_line(const ExperimentSpec& spec, const json& given) {
  std::string s = "./lab experiment " + spec.name;
  for (const auto& [k, v] : given.items())
    for (const Parameter& p : spec.parameters)
      if (p.name == k) s += " " + p.cli_name() + " " + (v.is_string() ? v.get<std::string>() : v.dump());
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Run run_experiment(const std::string& name, const json& given, const ReportOptions& o) {
  const ExperimentSpec* spec = ExperimentRegistry::instance().find(name);
  if (!spec) throw std::logic_error("report: no experiment '" + name + "'");
  const json params = ExperimentRegistry::read_parameters(*spec, given, false);
  ExperimentContext ctx;
  ctx.data_dir = o.data_dir;
  ctx.stop = o.stop;
  ctx.progress = [&](const json& p) {
    if (!spec->progress_line) return;
    if (std::string line = spec->progress_line(p); !line.empty()) o.progress(line);
  };
  const auto t0 = std::chrono::steady_clock::now();
  Run r{spec->run(params, ctx), command_line(*spec, given), 0};
  r.seconds = seconds_since(t0);
  return r;
}

// Trials whose whole plan was `sequence` (any object shown).
int plans(const json& findings, const std::string& sequence) {
  int n = 0;
  for (const auto& row : findings["sequences"]) n += row["sequence"] == sequence ? row["trials"].get<int>() : 0;
  return n;
}

std::string scoring(const json& r) {
  return format(
      "accuracy %.3f [%.3f, %.3f] over %d trials; undecided %.1f%%; accuracy when decided %.3f; mean "
      "actions %.2f",
      r["accuracy"].get<double>(), r["accuracy_ci95"][0].get<double>(), r["accuracy_ci95"][1].get<double>(),
      r["trials"].get<int>(), 100 * r["undecided_rate"].get<double>(), r["accuracy_decided"].get<double>(),
      r["mean_actions"].get<double>());
}

// An ATG goal run's plan as a chain of skills.
std::string plan_text(const json& plan) {
  std::string s;
  for (const auto& a : plan) s += (s.empty() ? "" : " → ") + a.get<std::string>();
  return s.empty() ? "(none)" : s;
}

// What the boxes' tag layout decides about the plans of Figs. 4.6-5.6 (which can be shortest, and
// how rarely), said where those plans are counted.
std::string tag_layout_note(bool in_full = true) {
  if (!in_full)
    return "*The boxes' tags*: how their layout decides which plans are shortest is said under Figs. 4.6 and 4.7.\n\n";
  return "*The boxes' tags*: Fig. 4.3 is an image the text does not carry; it says two features repeat and one "
         "face discriminates. The camera sees the box's front and top (Fig. 5.2's caption has the goal face seen on "
         "top). This scene's tags (3 on the front, 2 on +x and the top, 1 on -x and the back, the discriminating "
         "face underneath) make each of the dissertation's plans the only shortest one from some start. Of the 15 "
         "layouts the text allows, the three that put the unique tag opposite the discriminating face make Figs. "
         "4.7, 5.5 and 5.3 impossible. In every layout Fig. 5.3's plan is the only shortest one from 1 of a near "
         "box's 24 orientations, and Figs. 4.7/5.5's from 2 of a far box's, so they are rare "
         "(`tools/two_box_layouts.py`).\n\n";
}

// The recognition POMDP (Eq. 5.5) of the default two-box model solved by plain HSVI2, as the lab
// and the dissertation solve it, and by the engine's default hsvi2-mixed, at the lab's budget.
std::string solver_comparison(const ReportOptions& o) {
  const auto model = resolve_model("two-boxes", o.data_dir, nullptr).model;
  const ObjectPomdp task = ObjectPomdp::recognition(*model);
  std::string s =
      "The same POMDP solved by plain HSVI2 (the lab's policies) and by the engine's default hsvi2-mixed, each "
      "with the lab's budget (2,000 backups, `PolicySolveSettings`): the bounds on the value at the start.\n\n"
      "| solver | lower | upper | gap | seconds here |\n|---|---:|---:|---:|---:|\n";
  for (const char* algorithm : {"hsvi2", "hsvi2-mixed"}) {
    PolicySolveSettings settings;
    settings.algorithm = algorithm;
    const auto t0 = std::chrono::steady_clock::now();
    const PolicySolve solved = solve_task_policy(task, settings, o.stop);
    const double seconds = seconds_since(t0);
    s += format("| %s | %.4f | %.4f | %.4f | %.1f |\n", algorithm, solved.final.lower, solved.final.upper,
                solved.final.upper - solved.final.lower, seconds);
  }
  return s +
         "\n```sh\n./lab export-pomdp --model two-boxes > recognition.pomdp\n"
         "./lab solve recognition.pomdp --algorithm hsvi2 --backups 2000 --closed-policy --merge-observations 0.001"
         "   # and --algorithm hsvi2-mixed\n```\n\n";
}

std::string reproduce(const Run& r) {
  return format("\n```sh\n%s\n```\n(%.1f s here)\n", r.command.c_str(), r.seconds);
}

std::string confusion_markdown(const json& confusion) {
  std::string s = "| truth |";
  std::string rule = "|---|";
  for (const auto& [column, _] : confusion.begin().value().items()) {
    s += " " + column + " |";
    rule += "---:|";
  }
  s += "\n" + rule + "\n";
  for (const auto& [truth, row] : confusion.items()) {
    s += "| " + truth + " |";
    for (const auto& [_, n] : row.items()) s += " " + n.dump() + " |";
    s += "\n";
  }
  return s;
}

// The most frequent plans drawn, written beside the page; returns the Markdown that shows it.
std::string plans_chart(const ReportOptions& o, const std::string& file, const std::string& title, const json& seqs) {
  std::vector<std::pair<std::string, int>> bars;
  for (std::size_t i = 0; i < std::min<std::size_t>(8, seqs.size()); ++i) {
    const std::string plan = seqs[i]["sequence"];
    bars.emplace_back(seqs[i]["object"].get<std::string>() + ": " + (plan.empty() ? "(no action)" : plan),
                      seqs[i]["trials"].get<int>());
  }
  std::ofstream(o.out / file) << bar_chart_svg(title, bars);
  return "\n![" + title + "](" + file + ")\n";
}

struct Section {
  std::string id, title, dissertation;
  std::function<std::string(const ReportOptions&, json&)> body;  // Markdown; findings into the json
};

int n(const ReportOptions& o, int full, int quick) { return o.quick ? quick : full; }

const std::vector<Section>& sections() {
  static const std::vector<Section> all = {
      {"fig-2.1", "Fig. 2.1: SEARCHTRACK on Dexter's head",
       "SEARCH samples a new goal from states whose search state is X or 1; the distribution of Pr((u, v)) "
       "concentrates where the cues appear after 50 presentations.",
       [](const ReportOptions& o, json& found) {
         const Run r = run_experiment("searchtrack", {{"trials", 25}, {"presentations", n(o, 50, 25)}}, o);
         found = r.findings;
         std::string s =
             "Policy after 25 learning trials (seed 1), every state:\n\n"
             "| state | visits | greedy action | Q(S) | Q(S◁T) | Q(T) | Q(T◁S) |\n|---|---:|---|---:|---:|---:|---:|\n";
         for (const auto& row : r.findings["policy_table"]) {
           if (row["greedy"].is_null()) {
             s += "| `" + row["state"].get<std::string>() + "` | 0 | *never visited* | | | | |\n";
             continue;
           }
           s += format("| `%s` | %d | %s |", row["state"].get<std::string>().c_str(), row["visits"].get<int>(),
                       row["greedy"].get<std::string>().c_str());
           for (const auto& [_, q] : row["q"].items()) s += format(" %.3f |", q.get<double>());
           s += "\n";
         }
         s += r.findings["matches_fig_2_1"].get<bool>()
                  ? "\nThis policy is the one Fig. 2.1 describes.\n"
                  : "\nThis policy differs from Fig. 2.1: " + r.findings["differs_from_fig_2_1"].get<std::string>() +
                        ".\n";
         s += format(
             "\nSearch distribution after %d presentations: %.0f%% of the learned mass within 0.15 rad of the "
             "cues, but %.0f%% of the whole distribution is still the uniform prior.\n",
             r.findings["search_distribution"]["presentations"].get<int>(),
             100 * r.findings["learned_mass_near_cues"].get<double>(), 100 * r.findings["prior_share"].get<double>());
         // How often learning finds the dissertation's policy.
         const int seeds = n(o, 10, 3);
         int matching = 0;
         std::string rows = "| seed | policy from [X X] | as Fig. 2.1 |\n|---|---|---|\n";
         for (int seed = 1; seed <= seeds; ++seed) {
           const Run k = run_experiment("searchtrack", {{"trials", 25}, {"presentations", 25}, {"seed", seed}}, o);
           const bool m = k.findings["matches_fig_2_1"];
           matching += m;
           std::string start = "?";
           for (const auto& row : k.findings["policy_table"])
             if (row["state"] == "[X X]" && row["greedy"].is_string()) start = row["greedy"];
           rows += format("| %d | %s | %s |\n", seed, start.c_str(),
                          m ? "yes" : ("no: " + k.findings["differs_from_fig_2_1"].get<std::string>()).c_str());
         }
         found["seeds"] = seeds;
         found["seeds_matching_fig_2_1"] = matching;
         s += format("\nOver %d learning seeds, %d learn the policy Fig. 2.1 describes:\n\n", seeds, matching) + rows;
         return s + reproduce(r);
       }},
      {"figs-3.4-3.5", "Figs. 3.4 and 3.5: lifting the mallet by planning on its ATG",
       "In reach: GRASP the red feature, then LIFT (Fig. 3.4). Handle out of reach: grasp the wooden feature, PULL "
       "the mallet closer, regrasp and LIFT (Fig. 3.5).",
       [](const ReportOptions& o, json& found) {
         std::string s = "| model | presentation | plan | lifted |\n|---|---|---|---|\n";
         std::string commands;
         for (const std::string model : {"mallet", "mallet-handmade"}) {
           const Run r = run_experiment("mallet-lift", {{"model", model}}, o);
           found[model] = r.findings;
           for (const auto& run : r.findings["runs"]) {
             s += "| " + model + (model == "mallet" ? " (learned)" : " (baseline, by hand)") + " | " +
                  run["presentation"].get<std::string>() + " | " + plan_text(run["plan"]) + " | " +
                  (run["lifted"].get<bool>() ? "yes" : "**no**") + " |\n";
           }
           commands += reproduce(r);
         }
         s += commands;
         if (o.quick) return s + "\nLearning seeds (full report only): not run.\n";
         // The bar: the mallet model learned from each of 5 seeds lifts in both presentations.
         std::string rows = "| learning seed | in reach | handle out of reach |\n|---|---|---|\n";
         int both = 0;
         json seeds = json::array();
         for (int seed = 1; seed <= 5; ++seed) {
           const std::string file = (o.out / ("mallet-seed-" + std::to_string(seed) + ".json")).string();
           run_experiment("learn", {{"scene", "mallet"}, {"seed", seed}, {"name", "mallet"}, {"out", file}}, o);
           const Run r = run_experiment("mallet-lift", {{"model", file}}, o);
           const json& runs = r.findings["runs"];
           const bool a = runs[0]["lifted"], b = runs[1]["lifted"];
           both += a && b;
           seeds.push_back({{"seed", seed}, {"in_reach", a}, {"handle_out_of_reach", b}});
           rows += format("| %d | %s | %s |\n", seed, a ? "lifted" : "**not lifted**", b ? "lifted" : "**not lifted**");
         }
         found["learning_seeds"] = seeds;
         found["lifted_in_both"] = both;
         return s +
                format(
                    "\nModels learned by `./lab learn --scene mallet --seed N` (240 episodes; the files are "
                    "beside this page): %d of 5 lift in both presentations.\n\n",
                    both) +
                rows;
       }},
      {"table-3.1", "Table 3.1: recognising four objects by looking, and with manual actions",
       "Looking only (colour features and blobs of various eccentricities), the object inferred from the "
       "observation: 63.6% correct over the four objects (89 of 140). Rows truth, columns recognised: crimper "
       "19/0/0/16 (crimper, hammer, mallet, toy), hammer 0/35/0/0, mallet 0/9/14/12, toy 0/6/8/21.",
       [](const ReportOptions& o, json& found) {
         const Run r = run_experiment("visual-recognition", {{"trials", n(o, 140, 8)}}, o);
         found = r.findings;
         std::string s =
             "The visual programs are TRACK on the red and wooden features and three blobs of a kind "
             "(`track-blob`: the red blob long or large, the wooden blob long). Each condition is scored twice: "
             "decided only when the belief reaches the threshold (accuracy over all trials, undecided apart), and "
             "by the most probable object when the trial ends, as Table 3.1 infers it (a tie at the top counts "
             "undecided).\n";
         for (const char* c : {"visual", "manual"}) {
           const json& k = r.findings[c];
           s += std::string("\n**") + (std::string(c) == "visual" ? "Looking only" : "Manual actions allowed") +
                "**: " + scoring(k) + "\n\n" + confusion_markdown(k["confusion"]) +
                format("\nThe most probable object at the end: accuracy %.3f [%.3f, %.3f]%s\n\n",
                       k["most_probable"]["accuracy"].get<double>(),
                       k["most_probable"]["accuracy_ci95"][0].get<double>(),
                       k["most_probable"]["accuracy_ci95"][1].get<double>(),
                       std::string(c) == "visual" ? " (the dissertation: 0.636)" : "") +
                confusion_markdown(k["most_probable"]["confusion"]);
         }
         return s + reproduce(r);
       }},
      {"figs-4.6-4.7", "Figs. 4.6 and 4.7: MI recognises the two boxes",
       "Plans PULL → ROTATE-X (Fig. 4.6) and PULL → ROTATE-Z → PULL → ROTATE-Z (Fig. 4.7) until the object is "
       "known.",
       [](const ReportOptions& o, json& found) {
         const Run model = run_experiment("box-recognition", {{"planner", "mi"}, {"trials", n(o, 200, 40)}}, o);
         const Run sim =
             run_experiment("box-recognition", {{"planner", "mi"}, {"world", "sim"}, {"trials", n(o, 50, 10)}}, o);
         found = {{"model_world", model.findings}, {"sim_world", sim.findings}};
         std::string s = "Model world: " + scoring(model.findings) +
                         format(". Longest run of actions that told nothing: %d.\n\n",
                                model.findings["information"]["longest_uninformative_run"].get<int>()) +
                         "Sim world: " + scoring(sim.findings) +
                         format(". Longest run of actions that told nothing: %d.\n\n",
                                sim.findings["information"]["longest_uninformative_run"].get<int>());
         s += format(
             "| plan | dissertation | trials here (model world) |\n|---|---|---:|\n"
             "| PULL ROTATE-X | Fig. 4.6 | %d |\n| PULL ROTATE-Z PULL ROTATE-Z | Fig. 4.7 | %d |\n",
             plans(model.findings, "PULL ROTATE-X"), plans(model.findings, "PULL ROTATE-Z PULL ROTATE-Z"));
         s += plans_chart(o, "figs-4.6-4.7-plans.svg", "MI plans, model world", model.findings["sequences"]);
         return s + tag_layout_note() + reproduce(model) + reproduce(sim);
       }},
      {"figs-5.5-5.6", "Figs. 5.5 and 5.6: the recognition POMDP (Eq. 5.5, plain HSVI2)",
       "Policy runs PULL-ROTATE-Z-PULL-ROTATE-Z-RECOGNIZE₁ (Fig. 5.5) and PULL-ROTATE-X-RECOGNIZE₂ (Fig. 5.6).",
       [](const ReportOptions& o, json& found) {
         const Run r = run_experiment("box-recognition", {{"planner", "pomdp"}, {"trials", n(o, 200, 40)}}, o);
         found = r.findings;
         std::string s = scoring(r.findings) + ".\n\n";
         s += format(
             "| plan | dissertation | trials here |\n|---|---|---:|\n"
             "| PULL ROTATE-Z PULL ROTATE-Z RECOGNIZE-box1 | Fig. 5.5 | %d |\n"
             "| PULL ROTATE-X RECOGNIZE-box2 | Fig. 5.6 | %d |\n",
             plans(r.findings, "PULL ROTATE-Z PULL ROTATE-Z RECOGNIZE-box1"),
             plans(r.findings, "PULL ROTATE-X RECOGNIZE-box2"));
         s += plans_chart(o, "figs-5.5-5.6-plans.svg", "POMDP recognition plans", r.findings["sequences"]);
         const Run tuned =
             run_experiment("box-recognition", {{"planner", "pomdp-tuned"}, {"trials", n(o, 200, 40)}}, o);
         s += "To compare, the lab's earlier reward (+10 / -100 for a right / wrong RECOGNIZE, -0.5 per action, "
              "`--planner pomdp-tuned`): " +
              scoring(tuned.findings) + ".\n\n";
         s += solver_comparison(o);
         return s + tag_layout_note(false) + reproduce(r) + reproduce(tuned);
       }},
      {"figs-5.2-5.3", "Figs. 5.2 and 5.3: the goal POMDP (Eq. 5.3): show tag 4",
       "Policy runs PULL → ROTATE-X → PULL → ROTATE-X (Fig. 5.2) and ROTATE-Z → PULL → ROTATE-Z (Fig. 5.3) to the "
       "goal.",
       [](const ReportOptions& o, json& found) {
         const Run r = run_experiment("box-goal", {{"trials", n(o, 100, 20)}}, o);
         found = r.findings;
         std::string s = format("Success rate %.3f over %d trials, %.2f actions when successful.\n\n",
                                r.findings["success_rate"].get<double>(), r.findings["trials"].get<int>(),
                                r.findings["mean_steps"].get<double>());
         s += format(
             "| plan | dissertation | trials here |\n|---|---|---:|\n"
             "| PULL ROTATE-X PULL ROTATE-X | Fig. 5.2 | %d |\n| ROTATE-Z PULL ROTATE-Z | Fig. 5.3 | %d |\n",
             plans(r.findings, "PULL ROTATE-X PULL ROTATE-X"), plans(r.findings, "ROTATE-Z PULL ROTATE-Z"));
         s += plans_chart(o, "figs-5.2-5.3-plans.svg", "Goal POMDP plans", r.findings["sequences"]);
         return s + tag_layout_note(false) + reproduce(r);
       }},
      {"figs-3.8-3.11", "Figs. 3.8-3.11: grasp-and-place (Sec. 3.3.2)",
       "Ten trials per object in a variety of poses. In reach: a top grasp, then place on the goal (Figs. 3.8, "
       "3.10). Out of reach: PULL the object nearer, grasp it again, place it (Figs. 3.9, 3.11). The dissertation "
       "shows a mallet and an emergency light.",
       [](const ReportOptions& o, json& found) {
         const Run r = run_experiment("grasp-and-place", {{"trials", n(o, 10, 2)}}, o);
         found = r.findings;
         std::string s =
             "The mallet scene only: the lab has no emergency light, and its four-objects scene presents the "
             "objects either in reach or wholly out of the arm's workspace, where no grasp, and so no PULL, can "
             "start. Model: the learned default `mallet` (PLACE is one of the programs it explored).\n\n"
             "| presentation | placed | runs | the plan of the first run |\n|---|---:|---:|---|\n";
         for (const auto& [name, row] : r.findings["by_presentation"].items()) {
           const auto first = std::find_if(r.findings["runs"].begin(), r.findings["runs"].end(),
                                           [&](const json& run) { return run["presentation"] == name; });
           s += format("| %s | %d | %d | %s |\n", name.c_str(), row["placed"].get<int>(), row["runs"].get<int>(),
                       plan_text((*first)["plan"]).c_str());
         }
         return s + reproduce(r);
       }},
  };
  return all;
}

}  // namespace

const std::vector<std::string>& report_sections() {
  static const std::vector<std::string> ids = [] {
    std::vector<std::string> v;
    for (const Section& s : sections()) v.push_back(s.id);
    return v;
  }();
  return ids;
}

std::string bar_chart_svg(const std::string& title, const std::vector<std::pair<std::string, int>>& bars) {
  const auto esc = [](const std::string& t) {
    std::string o;
    for (char c : t) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
    return o;
  };
  int most = 1;
  for (const auto& [_, v] : bars) most = std::max(most, v);
  const int label_w = 420, bar_w = 300, row = 22, top = 30;
  const int height = top + row * int(bars.size()) + 10;
  std::string s = format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\" "
      "font-size=\"12\">\n<text x=\"4\" y=\"18\" font-weight=\"bold\">%s</text>\n",
      label_w + bar_w + 60, height, esc(title).c_str());
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const int y = top + row * int(i);
    const int w = std::max(1, bars[i].second * bar_w / most);
    s += format("<text x=\"%d\" y=\"%d\" text-anchor=\"end\">%s</text>\n", label_w - 6, y + 15,
                esc(bars[i].first).c_str());
    s += format("<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"#c0392b\"/>\n", label_w, y + 3, w, row - 6);
    s += format("<text x=\"%d\" y=\"%d\">%d</text>\n", label_w + w + 4, y + 15, bars[i].second);
  }
  return s + "</svg>\n";
}

json write_report(const ReportOptions& o) {
  std::filesystem::create_directories(o.out);
  json results = {{"git_version", git_version()}, {"quick", o.quick}, {"sections", json::object()}};
  std::string page = "# aspectlab: the dissertation's results, reproduced from learned models\n\n";
  page += format(
      "Version %s, %s run (`./lab report --out DIR%s`). Every model is the learned default of "
      "`data/models` unless a row names a baseline; every number comes from a seeded run through the "
      "experiment registry.\n",
      git_version().c_str(), o.quick ? "quick" : "full", o.quick ? " --quick" : "");
  const auto t0 = std::chrono::steady_clock::now();
  for (const Section& sec : sections()) {
    o.progress("report: " + sec.title);
    json found;
    const std::string body = sec.body(o, found);
    results["sections"][sec.id] = found;
    page += "\n<a id=\"" + sec.id + "\"></a>\n## " + sec.title + "\n\n*Dissertation*: " + sec.dissertation +
            "\n\n*Here*:\n\n" + body;
  }
  const double total = seconds_since(t0);
  results["seconds"] = total;
  page += format("\n---\nThe whole report took %.0f s on %s.\n", total, host_name().c_str());
  std::ofstream(o.out / "index.md") << page;
  std::ofstream(o.out / "results.json") << results.dump(1) << '\n';
  return results;
}

}  // namespace aspectlab::app
