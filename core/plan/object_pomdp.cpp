#include "core/plan/object_pomdp.hpp"

#include <nlohmann/json.hpp>

namespace aspectlab {

using pomdp::SparseMatrix;

namespace {

// A name the .pomdp format can carry: no ':', '#', '*' or white space.
std::string pomdp_name(std::string n) {
  for (char& c : n)
    if (c == ':' || c == '#' || c == '*' || std::isspace(static_cast<unsigned char>(c))) c = '_';
  return n;
}

}  // namespace

ObjectPomdp::ObjectPomdp(const ObjectModel& m, int extra_actions)
    : num_aspects_(m.num_aspects()), num_objects_(m.num_objects()), num_programs_(m.num_programs()) {
  std::size_t max_bits = 0;
  for (std::size_t a = 0; a < m.num_actions(); ++a) {
    observed_.push_back(m.observed_programs(a));
    max_bits = std::max(max_bits, observed_.back().size());
  }
  auto& p = pomdp_;
  p.num_states = int(num_objects_ * num_aspects_) + 1;
  p.num_actions = int(m.num_actions()) + extra_actions;
  p.num_observations = 1 << max_bits;
  for (std::size_t o = 0; o < num_objects_; ++o)
    for (std::size_t x = 0; x < num_aspects_; ++x)
      p.state_names.push_back(pomdp_name(m.objects[o].name + "." + m.aspects[x].name));
  p.state_names.push_back("sink");
  for (const Program& prog : m.programs) p.action_names.push_back(pomdp_name(prog.name));
  p.R = Eigen::MatrixXd::Zero(p.num_states, p.num_actions);
  p.initial = Eigen::VectorXd::Zero(p.num_states);
  for (std::size_t o = 0; o < num_objects_; ++o)
    for (std::size_t x = 0; x < num_aspects_; ++x)
      p.initial[state(o, x)] = m.objects[o].prior[x] / double(num_objects_);
}

void ObjectPomdp::fill_dynamics(const ObjectModel& m) {
  auto& p = pomdp_;
  const int S = p.num_states;
  for (int a = 0; a < p.num_actions; ++a) {
    SparseMatrix T, Z;
    T.rows = Z.rows = S;
    T.cols = S;
    Z.cols = p.num_observations;
    const bool program = a < int(num_programs_);
    for (int s = 0; s < S; ++s) {
      if (program && s != sink()) {
        const std::size_t o = std::size_t(s) / num_aspects_, x = std::size_t(s) % num_aspects_;
        std::vector<std::pair<int, double>> row;
        for (const Successor& n : m.successors(o, std::size_t(a), x)) row.emplace_back(state(o, n.aspect), n.p);
        std::sort(row.begin(), row.end());
        for (auto& [i, v] : row) {
          T.index.push_back(i);
          T.value.push_back(v);
        }
      } else {  // RECOGNIZE leads to the Sink (Eq. 5.4); the Sink keeps itself
        T.index.push_back(sink());
        T.value.push_back(1.0);
      }
      T.start.push_back(int(T.index.size()));
      // Ω(z | s', a): the naive-Bayes product over the programs read after a (Eq. 3.3).
      if (program && s != sink()) {
        const Aspect& asp = m.aspects[std::size_t(s) % num_aspects_];
        const auto& progs = observed_[std::size_t(a)];
        for (int z = 0; z < (1 << progs.size()); ++z) {
          double l = 1;
          for (std::size_t j = 0; j < progs.size(); ++j) {
            const double q = asp.p_plus[progs[j]];
            l *= (z >> j) & 1 ? q : 1 - q;
          }
          if (l > 0) {
            Z.index.push_back(z);
            Z.value.push_back(l);
          }
        }
      } else {
        Z.index.push_back(0);
        Z.value.push_back(1.0);
      }
      Z.start.push_back(int(Z.index.size()));
    }
    p.T.push_back(std::move(T));
    p.Z.push_back(std::move(Z));
  }
}

ObjectPomdp ObjectPomdp::recognition(const ObjectModel& m, const RecognitionRewards& r) {
  ObjectPomdp op(m, int(m.num_objects()));
  auto& p = op.pomdp_;
  p.discount = r.discount;
  for (const auto& o : m.objects) p.action_names.push_back(pomdp_name("RECOGNIZE-" + o.name));
  op.fill_dynamics(m);
  for (std::size_t o = 0; o < m.num_objects(); ++o)
    for (std::size_t x = 0; x < m.num_aspects(); ++x) {
      const int s = op.state(o, x);
      for (std::size_t a = 0; a < m.num_actions(); ++a) p.R(s, int(a)) = r.action_cost;
      // Eq. 5.5: Pr(o_i | x) is 1 for the true object's states (and `wrong` for the others).
      for (std::size_t i = 0; i < m.num_objects(); ++i) p.R(s, int(m.num_actions() + i)) = i == o ? r.correct : r.wrong;
    }
  op.key_ = nlohmann::json({{"kind", "recognize"},
                            {"correct", r.correct},
                            {"wrong", r.wrong},
                            {"action_cost", r.action_cost},
                            {"discount", r.discount},
                            {"presented", m.presented}})
                .dump();
  return op;
}

ObjectPomdp ObjectPomdp::goal(const ObjectModel& m, const GoalSpec& g) {
  ObjectPomdp op(m, 0);
  auto& p = op.pomdp_;
  p.discount = g.discount;
  op.fill_dynamics(m);
  // Eq. 5.3: R(x, a) = Pr(z_g | x, a) = Σ_x' P(x' | x, a, o) p(γ_g | x').
  for (std::size_t o = 0; o < m.num_objects(); ++o)
    for (std::size_t x = 0; x < m.num_aspects(); ++x)
      for (std::size_t a = 0; a < m.num_actions(); ++a) {
        double r = 0;
        for (const Successor& n : m.successors(o, a, x)) {
          const double q = m.aspects[n.aspect].p_plus[g.program];
          r += n.p * (g.gamma == Gamma::Plus ? q : 1 - q);
        }
        p.R(op.state(o, x), int(a)) = r;
      }
  op.key_ = nlohmann::json({{"kind", "goal"},
                            {"program", m.programs[g.program].name},
                            {"gamma", std::string(1, to_char(g.gamma))},
                            {"discount", g.discount},
                            {"presented", m.presented}})
                .dump();
  return op;
}

std::optional<std::size_t> ObjectPomdp::program_of(int action) const {
  if (action >= 0 && action < int(num_programs_)) return std::size_t(action);
  return std::nullopt;
}

std::optional<std::size_t> ObjectPomdp::recognized_by(int action) const {
  if (action >= int(num_programs_) && action < pomdp_.num_actions) return std::size_t(action) - num_programs_;
  return std::nullopt;
}

int ObjectPomdp::observation_of(std::size_t program, const Observation& z) const {
  const auto& progs = observed_[program];
  int index = 0;
  for (const Reading& r : z.readings)
    for (std::size_t j = 0; j < progs.size(); ++j)
      if (progs[j] == r.program && r.gamma == Gamma::Plus) index |= 1 << j;
  return index;
}

pomdp::SparseVector ObjectPomdp::belief(const Belief& b) const {
  pomdp::SparseVector v;
  for (std::size_t o = 0; o < num_objects_; ++o)
    for (std::size_t x = 0; x < num_aspects_; ++x)
      if (b(o, x) > 0) {
        v.index.push_back(state(o, x));
        v.value.push_back(b(o, x));
      }
  return v;
}

}  // namespace aspectlab
