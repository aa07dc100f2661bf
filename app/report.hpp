// `aspectlab report --out DIR`: the dissertation's figures and tables next to what the lab gets
// now, from the learned default models, seeded, through the experiment registry (each section
// one or more registered experiments; docs/architecture.md, "Experiments"). Writes DIR/index.md
// (one Markdown page: for each figure the dissertation's result, the lab's, the command that
// reproduces it), DIR/*.svg (plan frequencies drawn) and DIR/results.json (every finding).
// --quick runs each section on few trials, for a check in minutes.
#pragma once
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/util/termination.hpp"

namespace aspectlab::app {

struct ReportOptions {
  std::filesystem::path out;
  bool quick = false;
  std::string data_dir;
  Termination stop;
  std::function<void(const std::string&)> progress = [](const std::string&) {};
};

// Runs every section and writes the page; returns results.json's content.
nlohmann::json write_report(const ReportOptions& options);

// The section ids of the page, in order (what a check of the page looks for).
const std::vector<std::string>& report_sections();

// A horizontal bar chart, one bar per (label, count), as a standalone SVG document.
std::string bar_chart_svg(const std::string& title, const std::vector<std::pair<std::string, int>>& bars);

}  // namespace aspectlab::app
