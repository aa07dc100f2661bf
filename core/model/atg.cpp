#include "core/model/atg.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

namespace aspectlab {

bool Atg::has_node(std::size_t aspect) const { return std::find(nodes.begin(), nodes.end(), aspect) != nodes.end(); }

Atg build_atg(const ObjectModel& m, std::size_t object, double min_probability) {
  if (object >= m.num_objects())
    throw std::out_of_range("model " + m.name + " has no object " + std::to_string(object));
  Atg g;
  g.object = object;
  g.min_probability = min_probability;
  std::set<std::size_t> nodes;
  const ObjectClass& o = m.objects[object];
  for (std::size_t x = 0; x < m.num_aspects(); ++x)
    if (o.prior[x] > 0) nodes.insert(x);
  // Every aspect reachable from the prior's support through edges at or above the threshold.
  std::vector<std::size_t> frontier(nodes.begin(), nodes.end());
  while (!frontier.empty()) {
    const std::size_t x = frontier.back();
    frontier.pop_back();
    for (std::size_t a = 0; a < m.num_actions(); ++a)
      for (const Successor& s : m.successors(object, a, x)) {
        if (s.p < min_probability || s.aspect == x) continue;
        g.edges.push_back({x, s.aspect, a, s.p});
        if (nodes.insert(s.aspect).second) frontier.push_back(s.aspect);
      }
  }
  g.nodes.assign(nodes.begin(), nodes.end());
  std::sort(g.edges.begin(), g.edges.end(), [](const AtgEdge& a, const AtgEdge& b) {
    return std::tie(a.from, a.action, a.to) < std::tie(b.from, b.action, b.to);
  });
  return g;
}

std::vector<std::string> aspect_pattern(const ObjectModel& m, std::size_t aspect) {
  std::vector<std::string> plus;
  for (std::size_t j = 0; j < m.num_programs(); ++j)
    if (m.aspects[aspect].p_plus[j] >= 0.5) plus.push_back(m.programs[j].name);
  return plus;
}

nlohmann::json atg_to_json(const ObjectModel& m, const Atg& g) {
  nlohmann::json nodes = nlohmann::json::array(), edges = nlohmann::json::array();
  for (const std::size_t x : g.nodes) {
    nlohmann::json states = nlohmann::json::object(), p_plus = nlohmann::json::object();
    for (std::size_t j = 0; j < m.num_programs(); ++j) {
      states[m.programs[j].name] = m.aspects[x].p_plus[j] >= 0.5 ? "+" : "-";
      p_plus[m.programs[j].name] = m.aspects[x].p_plus[j];
    }
    nodes.push_back({{"aspect", m.aspects[x].name},
                     {"prior", m.objects[g.object].prior[x]},
                     {"plus", aspect_pattern(m, x)},
                     {"states", states},
                     {"p_plus", p_plus}});
  }
  for (const AtgEdge& e : g.edges)
    edges.push_back({{"from", m.aspects[e.from].name},
                     {"to", m.aspects[e.to].name},
                     {"action", m.programs[e.action].name},
                     {"p", e.p}});
  return {{"format", "aspectlab.atg/1"},          {"model", m.name}, {"object", m.objects[g.object].name},
          {"min_probability", g.min_probability}, {"nodes", nodes},  {"edges", edges}};
}

namespace {

std::string dot_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '\\';  // a label's \n line breaks stay DOT escapes
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string atg_to_dot(const ObjectModel& m, const Atg& g) {
  std::string out = "digraph " + dot_string("ATG " + m.name + "/" + m.objects[g.object].name) + " {\n";
  out += "  rankdir=LR;\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n";
  for (const std::size_t x : g.nodes) {
    std::string label = m.aspects[x].name + "\\n";
    for (const auto& p : aspect_pattern(m, x)) label += p + "+ ";
    out += "  " + dot_string(m.aspects[x].name) + " [label=" + dot_string(label) + "];\n";
  }
  for (const AtgEdge& e : g.edges) {
    char p[16];
    std::snprintf(p, sizeof p, "%.2f", e.p);
    out += "  " + dot_string(m.aspects[e.from].name) + " -> " + dot_string(m.aspects[e.to].name) +
           " [label=" + dot_string(m.programs[e.action].name + " " + p) + "];\n";
  }
  return out + "}\n";
}

}  // namespace aspectlab
