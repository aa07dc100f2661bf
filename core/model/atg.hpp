// The Aspect Transition Graph of an object (Sec. 3.2, Figs. 3.3-3.5): its aspects as nodes, each
// with the pattern of program states it stands for (γ_j = + where p(γ_j = + | x) >= 0.5), and
// its actions as edges x -a-> x' weighted by P(x' | x, a, o), pruned below a probability.
// Exported as JSON (for the dashboard: each node with its + pattern and its full P(+ | x)) and as
// GraphViz DOT.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/model/object_model.hpp"

namespace aspectlab {

struct AtgEdge {
  std::size_t from = 0, to = 0;  // aspect indices
  std::size_t action = 0;
  double p = 0;
};

struct Atg {
  std::size_t object = 0;
  std::vector<std::size_t> nodes;  // aspects the object can be in: prior > 0 or reached by an edge
  std::vector<AtgEdge> edges;      // without self-loops (an action that leaves the aspect as it is)
  double min_probability = 0.05;
  bool has_node(std::size_t aspect) const;
};

Atg build_atg(const ObjectModel& m, std::size_t object, double min_probability = 0.05);

// The programs '+' in an aspect (p >= 0.5), in program order.
std::vector<std::string> aspect_pattern(const ObjectModel& m, std::size_t aspect);

nlohmann::json atg_to_json(const ObjectModel& m, const Atg& g);
std::string atg_to_dot(const ObjectModel& m, const Atg& g);

}  // namespace aspectlab
