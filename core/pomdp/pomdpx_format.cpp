#include "core/pomdp/pomdpx_format.hpp"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "core/pomdp/pomdp_format.hpp"

namespace aspectlab::pomdp {

int FactoredPomdp::value_of(int s, std::size_t v) const {
  int stride = 1;
  for (std::size_t i = state_variables.size(); i-- > v + 1;) stride *= int(state_variables[i].values.size());
  return (s / stride) % int(state_variables[v].values.size());
}

namespace {

constexpr double kRowTolerance = 1e-5;
// A table (or the flat model) larger than this is refused rather than allocated.
constexpr std::size_t kMaxEntries = std::size_t(1) << 28;

std::string name_of(const xmlNode* n) { return reinterpret_cast<const char*>(n->name); }
int line_of(const xmlNode* n) { return int(xmlGetLineNo(n)); }

std::string text_of(const xmlNode* n) {
  xmlChar* c = xmlNodeGetContent(n);
  std::string s = c ? reinterpret_cast<const char*>(c) : "";
  xmlFree(c);
  return s;
}

std::optional<std::string> attribute(const xmlNode* n, const char* name) {
  xmlChar* c = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!c) return std::nullopt;
  std::string s = reinterpret_cast<const char*>(c);
  xmlFree(c);
  return s;
}

std::vector<const xmlNode*> elements(const xmlNode* parent, const char* name = nullptr) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = parent->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE && (!name || name_of(c) == name)) out.push_back(c);
  return out;
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// Where a variable sits: the action, a state variable before or after the step, an
// observation variable, or the reward.
enum class Slot { Action, Prev, Curr, Obs, Reward };
struct VarRef {
  Slot slot;
  int index = 0;  // into the state or observation variables
};

// A dense table over (parents..., variable) for a CondProb, over parents only for a Func.
struct Table {
  const xmlNode* node = nullptr;
  std::string var;  // the name in <Var>
  std::vector<VarRef> axes;
  std::vector<int> dims;
  std::vector<double> data;
  std::vector<std::size_t> strides;  // row-major, the last axis fastest; set with dims
  std::size_t stride(std::size_t axis) const { return strides[axis]; }
};

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  FactoredPomdp read(const xmlNode* root) {
    if (name_of(root) != "pomdpx") fail(root, "expected the root element <pomdpx>");
    read_variables(single(root, "Variable"));
    FactoredPomdp out;
    Pomdp& m = out.pomdp;
    const std::string discount = text_of(single(root, "Discount"));
    m.discount = number(single(root, "Discount"), discount);
    if (!(m.discount > 0 && m.discount <= 1)) fail(single(root, "Discount"), "expected a discount in (0, 1]");
    flat_sizes(root);
    m.num_states = num_states_;
    m.num_actions = int(action_.values.size());
    read_transitions(single(root, "StateTransitionFunction"), m);
    read_initial_belief(single(root, "InitialStateBelief"), m);
    observe_fully_observed_variables(root, out.notes);
    m.num_observations = num_observations_;
    name_everything(m);
    read_observations(single(root, "ObsFunction"), m);
    read_rewards(single(root, "RewardFunction"), m);
    out.state_variables = state_;
    for (const int v : observed_state_) out.observed_in_flat.push_back(std::size_t(v));
    int hidden = 1;
    bool any_observed = false;
    for (const auto& v : state_) {
      if (v.fully_observed)
        any_observed = true;
      else
        hidden *= int(v.values.size());
    }
    m.block_size = any_observed && hidden < m.num_states ? hidden : 0;
    return out;
  }

 private:
  struct NamedValues {
    std::string name;
    std::vector<std::string> values;
  };

  [[noreturn]] void fail(const xmlNode* n, const std::string& message) const {
    throw FormatError(source_, line_of(n), "<" + name_of(n) + ">: " + message);
  }

  const xmlNode* single(const xmlNode* parent, const char* name) const {
    const auto found = elements(parent, name);
    if (found.size() != 1)
      fail(parent, std::string(found.empty() ? "missing" : "more than one") + " <" + name + "> element");
    return found.front();
  }

  double number(const xmlNode* n, const std::string& w) const {
    double v = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(v)) fail(n, "'" + w + "' is not a number");
    return v;
  }

  std::vector<std::string> values_of(const xmlNode* var, const char* prefix) const {
    const auto en = elements(var, "ValueEnum"), count = elements(var, "NumValues");
    if (en.size() + count.size() != 1) fail(var, "expected one <ValueEnum> or <NumValues>");
    std::vector<std::string> values;
    if (!en.empty()) {
      values = words(text_of(en.front()));
    } else {
      const auto w = words(text_of(count.front()));
      if (w.size() != 1) fail(count.front(), "expected one number");
      const double n = number(count.front(), w.front());
      if (n < 1 || n > 1e7 || n != std::floor(n)) fail(count.front(), "expected a positive count");
      for (int i = 0; i < int(n); ++i) values.push_back(prefix + std::to_string(i));
    }
    if (values.empty()) fail(var, "a variable needs at least one value");
    std::unordered_map<std::string, int> seen;
    for (const auto& v : values)
      if (!seen.emplace(v, 0).second) fail(var, "value '" + v + "' is listed twice");
    return values;
  }

  void add_name(const xmlNode* n, const std::string& name, VarRef ref) {
    if (name.empty()) fail(n, "a variable needs a name");
    if (!refs_.emplace(name, ref).second) fail(n, "variable '" + name + "' is declared twice");
  }

  void read_variables(const xmlNode* vars) {
    for (const xmlNode* v : elements(vars)) {
      const std::string kind = name_of(v);
      if (kind == "StateVar") {
        StateVariable s;
        s.prev = attribute(v, "vnamePrev").value_or("");
        s.curr = attribute(v, "vnameCurr").value_or("");
        s.fully_observed = attribute(v, "fullyObs").value_or("false") == "true";
        s.values = values_of(v, "s");
        add_name(v, s.prev, {Slot::Prev, int(state_.size())});
        add_name(v, s.curr, {Slot::Curr, int(state_.size())});
        state_.push_back(std::move(s));
      } else if (kind == "ObsVar") {
        NamedValues o{attribute(v, "vname").value_or(""), values_of(v, "o")};
        add_name(v, o.name, {Slot::Obs, int(obs_.size())});
        obs_.push_back(std::move(o));
      } else if (kind == "ActionVar") {
        if (!action_.name.empty()) fail(v, "more than one <ActionVar>: one action variable is supported");
        action_ = {attribute(v, "vname").value_or(""), values_of(v, "a")};
        add_name(v, action_.name, {Slot::Action, 0});
      } else if (kind == "RewardVar") {
        const std::string name = attribute(v, "vname").value_or("");
        add_name(v, name, {Slot::Reward, 0});
      } else {
        fail(v, "unknown variable kind");
      }
    }
    if (state_.empty()) fail(vars, "no <StateVar>");
    order_fully_observed_first();
    if (obs_.empty()) fail(vars, "no <ObsVar>");
    if (action_.name.empty()) fail(vars, "no <ActionVar>");
  }

  // The fully observed variables first (most significant), so that the states sharing their
  // values are consecutive: the solver's blocks (Pomdp::block_size).
  void order_fully_observed_first() {
    std::vector<int> order;
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t v = 0; v < state_.size(); ++v)
        if (state_[v].fully_observed == (pass == 0)) order.push_back(int(v));
    std::vector<int> position(state_.size());
    std::vector<StateVariable> sorted;
    for (std::size_t k = 0; k < order.size(); ++k) {
      position[std::size_t(order[k])] = int(k);
      sorted.push_back(state_[std::size_t(order[k])]);
    }
    state_ = std::move(sorted);
    for (auto& [name, ref] : refs_)
      if (ref.slot == Slot::Prev || ref.slot == Slot::Curr) ref.index = position[std::size_t(ref.index)];
  }

  void flat_sizes(const xmlNode* root) {
    std::size_t s = 1;
    for (const auto& v : state_) s *= v.values.size();
    if (s > std::size_t(std::numeric_limits<int>::max()) || s * action_.values.size() > kMaxEntries)
      fail(root, "the flat model would have " + std::to_string(s) + " states: too many");
    num_states_ = int(s);
    state_stride_.assign(state_.size(), 1);
    for (std::size_t i = state_.size() - 1; i-- > 0;)
      state_stride_[i] = state_stride_[i + 1] * int(state_[i + 1].values.size());
  }

  // A fully observed variable is seen after every step: in the flat model its value joins the
  // observation, unless seeing it tells nothing, because it starts known and moves
  // deterministically with the action and other such variables only (RockSample's and
  // TagAvoid's robot). One that starts uncertain cannot be seen at the start in a flat model,
  // which has no first observation: said in the notes.
  void observe_fully_observed_variables(const xmlNode* root, std::vector<std::string>& notes) {
    std::vector<bool> known(state_.size(), false);
    for (std::size_t v = 0; v < state_.size(); ++v) {
      if (!state_[v].fully_observed) continue;
      const auto& p = initial_[v];
      known[v] = std::count_if(p.begin(), p.end(), [](double x) { return x != 0.0; }) == 1;
      if (!known[v])
        notes.push_back("fully observed variable '" + state_[v].prev +
                        "' starts uncertain: the flat model sees it only after the first step");
    }
    // Known and moved deterministically by known things: a fixed point over the variables.
    std::vector<bool> redundant = known;
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t v = 0; v < state_.size(); ++v) {
        if (!redundant[v]) continue;
        const Table& t = transitions_[v];
        bool ok = true;
        for (std::size_t i = 0; i + 1 < t.axes.size() && ok; ++i)
          ok = t.axes[i].slot == Slot::Action ||
               (t.axes[i].slot == Slot::Prev && redundant[std::size_t(t.axes[i].index)]);
        for (std::size_t k = 0; k < t.data.size() && ok; ++k) ok = t.data[k] == 0.0 || t.data[k] == 1.0;
        if (!ok) {
          redundant[v] = false;
          changed = true;
        }
      }
    }
    observed_state_.clear();
    for (std::size_t v = 0; v < state_.size(); ++v)
      if (state_[v].fully_observed && !redundant[v]) observed_state_.push_back(int(v));
    std::size_t o = 1;
    for (const auto& v : obs_) o *= v.values.size();
    for (const int v : observed_state_) o *= state_[std::size_t(v)].values.size();
    if (o > 1'000'000) fail(root, std::to_string(o) + " joint observations: too many");
    num_observations_ = int(o);
    const std::size_t parts = obs_.size() + observed_state_.size();
    obs_stride_.assign(parts, 1);
    for (std::size_t i = parts - 1; i-- > 0;) obs_stride_[i] = obs_stride_[i + 1] * observation_part_size(i + 1);
  }

  // The parts of the flat observation: the observation variables, then the fully observed
  // state variables it includes.
  int observation_part_size(std::size_t i) const {
    return i < obs_.size() ? int(obs_[i].values.size())
                           : int(state_[std::size_t(observed_state_[i - obs_.size()])].values.size());
  }
  const std::string& observation_part_value(std::size_t i, int value) const {
    return i < obs_.size() ? obs_[i].values[std::size_t(value)]
                           : state_[std::size_t(observed_state_[i - obs_.size()])].values[std::size_t(value)];
  }

  static std::string joined(const std::vector<std::string>& parts) {
    std::string s;
    for (const auto& p : parts) s += (s.empty() ? "" : "_") + p;
    return s;
  }

  void name_everything(Pomdp& m) const {
    m.action_names = action_.values;
    m.state_names.resize(std::size_t(num_states_));
    std::vector<std::string> parts(state_.size());
    for (int s = 0; s < num_states_; ++s) {
      for (std::size_t v = 0; v < state_.size(); ++v)
        parts[v] = state_[v].values[std::size_t((s / state_stride_[v]) % int(state_[v].values.size()))];
      m.state_names[std::size_t(s)] = joined(parts);
    }
    m.observation_names.resize(std::size_t(num_observations_));
    std::vector<std::string> oparts(obs_stride_.size());
    for (int o = 0; o < num_observations_; ++o) {
      for (std::size_t v = 0; v < oparts.size(); ++v)
        oparts[v] = observation_part_value(v, (o / obs_stride_[v]) % observation_part_size(v));
      m.observation_names[std::size_t(o)] = joined(oparts);
    }
  }

  const std::vector<std::string>& values(VarRef r) const {
    switch (r.slot) {
      case Slot::Action:
        return action_.values;
      case Slot::Prev:
      case Slot::Curr:
        return state_[std::size_t(r.index)].values;
      case Slot::Obs:
        return obs_[std::size_t(r.index)].values;
      case Slot::Reward:
        break;
    }
    static const std::vector<std::string> none;
    return none;
  }

  VarRef ref(const xmlNode* n, const std::string& name) const {
    const auto it = refs_.find(name);
    if (it == refs_.end()) fail(n, "no variable '" + name + "'");
    return it->second;
  }

  // <CondProb> (a probability table: the variable is the last axis) or <Func> (rewards over the parents).
  Table read_table(const xmlNode* node, bool func) const {
    Table t;
    t.node = node;
    const auto var_words = words(text_of(single(node, "Var")));
    if (var_words.size() != 1) fail(single(node, "Var"), "expected one variable (joint tables are not supported)");
    t.var = var_words.front();
    const VarRef var = ref(single(node, "Var"), t.var);
    if (func != (var.slot == Slot::Reward))
      fail(single(node, "Var"), func ? "a <Func> is over the reward variable" : "'" + t.var + "' is the reward");
    const auto parents = words(text_of(single(node, "Parent")));
    if (!(parents.size() == 1 && parents.front() == "null"))
      for (const auto& p : parents) {
        const VarRef r = ref(single(node, "Parent"), p);
        if (r.slot == Slot::Reward) fail(single(node, "Parent"), "the reward cannot be a parent");
        t.axes.push_back(r);
      }
    if (!func) t.axes.push_back(var);
    std::size_t size = 1;
    for (const VarRef& a : t.axes) {
      t.dims.push_back(int(values(a).size()));
      size *= values(a).size();
      if (size > kMaxEntries) fail(node, "its table would have more than 2^28 entries: too large");
    }
    t.data.assign(size, 0.0);
    t.strides.assign(t.dims.size(), 1);
    for (std::size_t i = t.dims.size(); i-- > 1;) t.strides[i - 1] = t.strides[i] * std::size_t(t.dims[i]);
    const xmlNode* param = single(node, "Parameter");
    if (const auto type = attribute(param, "type"); type && *type != "TBL")
      fail(param, "type=\"" + *type + "\": only TBL tables are supported, not decision diagrams");
    for (const xmlNode* e : elements(param, "Entry")) fill(t, e, func);
    return t;
  }

  // One <Entry>: its <Instance> names a value, `*` (each value) or `-` (the table runs over
  // the values, the last `-` fastest) on every axis.
  void fill(Table& t, const xmlNode* entry, bool func) const {
    const xmlNode* inst = single(entry, "Instance");
    const auto tokens = words(text_of(inst));
    if (tokens.size() != t.axes.size())
      fail(inst, "expected " + std::to_string(t.axes.size()) + " values (the parents" +
                     (func ? "" : " and the variable") + "), got " + std::to_string(tokens.size()));
    std::vector<int> fixed(tokens.size(), -1);
    std::vector<std::size_t> dashes, free;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      if (tokens[i] == "-" || tokens[i] == "*") {
        free.push_back(i);
        if (tokens[i] == "-") dashes.push_back(i);
        continue;
      }
      const auto& vs = values(t.axes[i]);
      const auto it = std::find(vs.begin(), vs.end(), tokens[i]);
      if (it == vs.end())
        fail(inst, "'" + tokens[i] + "' is not a value of its variable (position " + std::to_string(i + 1) + ")");
      fixed[i] = int(it - vs.begin());
    }
    const xmlNode* table = single(entry, func ? "ValueTable" : "ProbTable");
    const auto numbers = words(text_of(table));
    std::size_t expected = 1;
    for (const std::size_t d : dashes) expected *= std::size_t(t.dims[d]);
    enum class Fill { Numbers, Identity, Uniform } how = Fill::Numbers;
    std::vector<double> given;
    if (numbers.size() == 1 && numbers.front() == "identity") {
      if (func || dashes.size() != 2 || t.dims[dashes[0]] != t.dims[dashes[1]])
        fail(table, "identity needs two '-' axes of the same size");
      how = Fill::Identity;
    } else if (numbers.size() == 1 && numbers.front() == "uniform") {
      if (func) fail(table, "uniform is for probability tables");
      how = Fill::Uniform;
    } else {
      if (numbers.size() != expected)
        fail(table, "expected " + std::to_string(expected) + " numbers for the '-' axes, got " +
                        std::to_string(numbers.size()));
      for (const auto& w : numbers) given.push_back(number(table, w));
    }
    // Every assignment of the free axes, row-major.
    std::vector<int> at(tokens.size());
    for (std::size_t i = 0; i < tokens.size(); ++i) at[i] = std::max(fixed[i], 0);
    for (;;) {
      std::size_t offset = 0, k = 0;
      for (std::size_t i = 0; i < at.size(); ++i) offset += std::size_t(at[i]) * t.stride(i);
      for (const std::size_t d : dashes) k = k * std::size_t(t.dims[d]) + std::size_t(at[d]);
      switch (how) {
        case Fill::Numbers:
          t.data[offset] = given[k];
          break;
        case Fill::Identity:
          t.data[offset] = at[dashes[0]] == at[dashes[1]] ? 1.0 : 0.0;
          break;
        case Fill::Uniform:
          t.data[offset] = 1.0 / t.dims.back();
          break;
      }
      std::size_t f = free.size();
      while (f > 0) {
        const std::size_t i = free[f - 1];
        if (++at[i] < t.dims[i]) break;
        at[i] = 0;
        --f;
      }
      if (f == 0) break;
    }
  }

  // Each assignment of a probability table's parents gives a distribution over its variable.
  void check_rows(const Table& t) const {
    const std::size_t n = std::size_t(t.dims.back());
    for (std::size_t row = 0; row * n < t.data.size(); ++row) {
      double sum = 0;
      for (std::size_t v = 0; v < n; ++v) sum += t.data[row * n + v];
      if (std::abs(sum - 1) > kRowTolerance) {
        std::string where;
        std::size_t r = row;
        for (std::size_t i = t.axes.size() - 1; i-- > 0;) {
          const auto& vs = values(t.axes[i]);
          where = vs[r % vs.size()] + (where.empty() ? "" : " ") + where;
          r /= vs.size();
        }
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.9g", sum);
        fail(t.node, "P(" + t.var + " | " + (where.empty() ? "nothing" : where) + ") sums to " + buf +
                         ", expected 1 (within 1e-5)");
      }
    }
  }

  // The value an axis takes for action a, state s before and s' after, observation o.
  int axis_value(VarRef r, int a, int s, int s_next, int o) const {
    switch (r.slot) {
      case Slot::Action:
        return a;
      case Slot::Prev:
        return (s / state_stride_[std::size_t(r.index)]) % int(state_[std::size_t(r.index)].values.size());
      case Slot::Curr:
        return (s_next / state_stride_[std::size_t(r.index)]) % int(state_[std::size_t(r.index)].values.size());
      case Slot::Obs:
        return (o / obs_stride_[std::size_t(r.index)]) % int(obs_[std::size_t(r.index)].values.size());
      case Slot::Reward:
        break;
    }
    return 0;
  }

  // The offset of the row (all axes but the last) for this assignment.
  std::size_t row_offset(const Table& t, int a, int s, int s_next) const {
    std::size_t offset = 0;
    for (std::size_t i = 0; i + 1 < t.axes.size(); ++i)
      offset += std::size_t(axis_value(t.axes[i], a, s, s_next, 0)) * t.stride(i);
    return offset;
  }

  // One table per variable of `slot`, found by its <Var> name.
  std::vector<Table> tables_per_variable(const xmlNode* section, Slot slot, std::size_t count,
                                         const std::vector<std::string>& names, bool allow_prev,
                                         bool allow_curr) const {
    std::vector<std::optional<Table>> found(count);
    for (const xmlNode* c : elements(section, "CondProb")) {
      Table t = read_table(c, false);
      const VarRef v = t.axes.back();
      if (v.slot != slot) fail(single(c, "Var"), "'" + t.var + "' does not belong in <" + name_of(section) + ">");
      for (std::size_t i = 0; i + 1 < t.axes.size(); ++i) {
        const Slot p = t.axes[i].slot;
        if ((p == Slot::Prev && !allow_prev) || (p == Slot::Curr && !allow_curr) || p == Slot::Obs)
          fail(single(c, "Parent"), "a parent of this kind is not supported here (same-slice dependencies are not)");
      }
      check_rows(t);
      if (found[std::size_t(v.index)]) fail(c, "a second table for '" + t.var + "'");
      found[std::size_t(v.index)] = std::move(t);
    }
    std::vector<Table> out;
    for (std::size_t i = 0; i < count; ++i) {
      if (!found[i]) fail(section, "no table for '" + names[i] + "'");
      out.push_back(std::move(*found[i]));
    }
    return out;
  }

  // The product of the per-variable distributions, expanded most significant first, so the
  // indices come out sorted.
  template <class RowOf>
  void expand(const std::vector<Table>& tables, const std::vector<int>& strides, RowOf row_of,
              std::vector<std::pair<int, double>>& out, std::vector<std::pair<int, double>>& scratch) const {
    out.assign(1, {0, 1.0});
    for (std::size_t v = 0; v < tables.size(); ++v) {
      const Table& t = tables[v];
      const double* row = t.data.data() + row_of(t);
      const int n = t.dims.back();
      scratch.clear();
      for (const auto& [index, p] : out)
        for (int x = 0; x < n; ++x)
          if (row[x] != 0.0) scratch.emplace_back(index + x * strides[v], p * row[x]);
      out.swap(scratch);
    }
  }

  void read_transitions(const xmlNode* section, Pomdp& m) {
    std::vector<std::string> names;
    for (const auto& v : state_) names.push_back(v.curr);
    transitions_ = tables_per_variable(section, Slot::Curr, state_.size(), names, true, false);
    const auto& tables = transitions_;
    std::vector<std::pair<int, double>> next, scratch;
    m.T.resize(std::size_t(m.num_actions));
    for (int a = 0; a < m.num_actions; ++a) {
      SparseMatrix& T = m.T[std::size_t(a)];
      T.rows = T.cols = m.num_states;
      T.start.reserve(std::size_t(m.num_states) + 1);
      for (int s = 0; s < m.num_states; ++s) {
        expand(
            tables, state_stride_, [&](const Table& t) { return row_offset(t, a, s, 0); }, next, scratch);
        for (const auto& [sn, p] : next) {
          T.index.push_back(sn);
          T.value.push_back(p);
        }
        T.start.push_back(int(T.index.size()));
        if (T.index.size() > kMaxEntries) fail(section, "the flat transition model has more than 2^28 entries");
      }
    }
  }

  void read_observations(const xmlNode* section, Pomdp& m) {
    std::vector<std::string> names;
    for (const auto& v : obs_) names.push_back(v.name);
    const auto tables = tables_per_variable(section, Slot::Obs, obs_.size(), names, false, true);
    std::vector<std::pair<int, double>> obs, scratch;
    m.Z.resize(std::size_t(m.num_actions));
    for (int a = 0; a < m.num_actions; ++a) {
      SparseMatrix& Z = m.Z[std::size_t(a)];
      Z.rows = m.num_states;
      Z.cols = m.num_observations;
      Z.start.reserve(std::size_t(m.num_states) + 1);
      for (int sn = 0; sn < m.num_states; ++sn) {
        expand(
            tables, obs_stride_, [&](const Table& t) { return row_offset(t, a, 0, sn); }, obs, scratch);
        int seen = 0;  // the observed state variables' part of the observation index
        for (std::size_t k = 0; k < observed_state_.size(); ++k) {
          const std::size_t v = std::size_t(observed_state_[k]);
          seen += ((sn / state_stride_[v]) % int(state_[v].values.size())) * obs_stride_[obs_.size() + k];
        }
        for (const auto& [o, p] : obs) {
          Z.index.push_back(o + seen);
          Z.value.push_back(p);
        }
        Z.start.push_back(int(Z.index.size()));
      }
    }
  }

  // R(s,a) = Σ over <Func>s; one over the state after the step is folded in through T.
  void read_rewards(const xmlNode* section, Pomdp& m) {
    m.R = Eigen::MatrixXd::Zero(m.num_states, m.num_actions);
    for (const xmlNode* f : elements(section, "Func")) {
      const Table t = read_table(f, true);
      bool after = false;
      for (const VarRef& r : t.axes) after = after || r.slot == Slot::Curr;
      auto value = [&](int a, int s, int sn) {
        std::size_t offset = 0;
        for (std::size_t i = 0; i < t.axes.size(); ++i)
          offset += std::size_t(axis_value(t.axes[i], a, s, sn, 0)) * t.stride(i);
        return t.data[offset];
      };
      for (const VarRef& r : t.axes)
        if (r.slot == Slot::Obs) fail(single(f, "Parent"), "rewards over observations are not supported");
      for (int a = 0; a < m.num_actions; ++a)
        for (int s = 0; s < m.num_states; ++s) {
          if (!after) {
            m.R(s, a) += value(a, s, 0);
            continue;
          }
          const SparseMatrix& T = m.T[std::size_t(a)];
          for (int k = T.row_begin(s); k < T.row_end(s); ++k)
            m.R(s, a) += T.value[std::size_t(k)] * value(a, s, T.index[std::size_t(k)]);
        }
    }
  }

  void read_initial_belief(const xmlNode* section, Pomdp& m) {
    std::vector<std::optional<Table>> tables(state_.size());
    for (const xmlNode* c : elements(section, "CondProb")) {
      Table t = read_table(c, false);
      if (t.axes.size() != 1) fail(single(c, "Parent"), "an initial belief table has no parents (null)");
      const VarRef v = t.axes.back();
      if (v.slot != Slot::Prev && v.slot != Slot::Curr)
        fail(single(c, "Var"), "'" + t.var + "' is not a state variable");
      check_rows(t);
      if (tables[std::size_t(v.index)]) fail(c, "a second initial table for '" + t.var + "'");
      tables[std::size_t(v.index)] = std::move(t);
    }
    for (std::size_t i = 0; i < state_.size(); ++i)
      if (!tables[i]) fail(section, "no initial table for '" + state_[i].prev + "'");
    m.initial = Eigen::VectorXd::Ones(m.num_states);
    for (int s = 0; s < m.num_states; ++s)
      for (std::size_t i = 0; i < state_.size(); ++i)
        m.initial[s] *= tables[i]->data[std::size_t((s / state_stride_[i]) % int(state_[i].values.size()))];
    initial_.clear();
    for (auto& t : tables) initial_.push_back(std::move(t->data));
  }

  std::string source_;
  std::vector<StateVariable> state_;
  std::vector<NamedValues> obs_;
  NamedValues action_;
  std::unordered_map<std::string, VarRef> refs_;
  int num_states_ = 0, num_observations_ = 0;
  std::vector<int> state_stride_, obs_stride_;
  std::vector<Table> transitions_;            // per state variable
  std::vector<std::vector<double>> initial_;  // per state variable
  std::vector<int> observed_state_;           // fully observed variables the flat observation includes
};

struct XmlDocument {
  xmlDocPtr doc = nullptr;
  ~XmlDocument() { xmlFreeDoc(doc); }
};

}  // namespace

FactoredPomdp parse_pomdpx(std::string_view text, const std::string& source) {
  XmlDocument d;
  // No network, no entity expansion beyond the document: a model file is data.
  d.doc = xmlReadMemory(text.data(), int(text.size()), source.c_str(), nullptr,
                        XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_HUGE);
  if (!d.doc) {
    const xmlError* e = xmlGetLastError();
    std::string message = e && e->message ? e->message : "not well-formed XML";
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    throw FormatError(source, e ? e->line : 0, "not well-formed XML: " + message);
  }
  const xmlNode* root = xmlDocGetRootElement(d.doc);
  if (!root) throw FormatError(source, 0, "an empty document");
  return Reader(source).read(root);
}

FactoredPomdp load_pomdpx(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FormatError(file.string(), 0, "cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_pomdpx(text.str(), file.string());
}

}  // namespace aspectlab::pomdp
