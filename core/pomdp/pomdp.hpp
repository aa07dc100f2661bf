// A discrete POMDP <S, A, O, T, Ω, R> (Sec. 5.1) with sparse transition and observation
// models: T[a] is an S x S' matrix of P(s'|s,a) and Z[a] an S' x O matrix of P(o|s',a),
// each stored row by row (CSR); rewards are R(s,a) (rewards on (s',o) are folded in on
// load); b0 is the initial belief. Immutable once built.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

namespace aspectlab::pomdp {

// A sparse row-major matrix: row r holds entries [start[r], start[r+1]).
struct SparseMatrix {
  int rows = 0, cols = 0;
  std::vector<int> start{0};
  std::vector<int> index;
  std::vector<double> value;

  int row_begin(int r) const { return start[std::size_t(r)]; }
  int row_end(int r) const { return start[std::size_t(r) + 1]; }
  std::size_t nonzeros() const { return value.size(); }
  double at(int r, int c) const;  // O(row length)
  bool operator==(const SparseMatrix&) const = default;
};

// Sparse vectors (beliefs, back-projections) as sorted (index, value) pairs.
struct SparseVector {
  std::vector<int> index;
  std::vector<double> value;
  std::size_t size() const { return index.size(); }
  template <class Dense>
  double dot(const Dense& dense) const {
    double s = 0;
    for (std::size_t i = 0; i < index.size(); ++i) s += value[i] * double(dense[index[i]]);
    return s;
  }
  static SparseVector from_dense(const Eigen::VectorXd& d, double eps = 0.0) {
    SparseVector v;
    for (int i = 0; i < d.size(); ++i)
      if (std::abs(d[i]) > eps) {
        v.index.push_back(i);
        v.value.push_back(d[i]);
      }
    return v;
  }
  bool operator==(const SparseVector&) const = default;
};

struct Pomdp {
  int num_states = 0, num_actions = 0, num_observations = 0;
  double discount = 0.95;
  std::vector<std::string> state_names, action_names, observation_names;  // empty when given as counts
  std::vector<SparseMatrix> T;                                            // [a]: S x S
  std::vector<SparseMatrix> Z;                                            // [a]: S' x O
  Eigen::MatrixXd R;                                                      // S x A
  Eigen::VectorXd initial;                                                // b0
  // States come in consecutive blocks of this size that share their fully observed part (a
  // MOMDP's x; POMDPX's fullyObs variables, ordered first); 0: none declared. Only a hint for
  // the solver, which can back alpha vectors up over the blocks a belief touches
  // (SolverOptions::blocks): any block size that divides the states gives valid bounds.
  int block_size = 0;

  // Zero-reward absorbing states: every action keeps the state and earns nothing.
  std::vector<bool> terminal_states() const;
  std::string state_name(int s) const { return state_names.empty() ? std::to_string(s) : state_names[std::size_t(s)]; }
  std::string action_name(int a) const {
    return action_names.empty() ? std::to_string(a) : action_names[std::size_t(a)];
  }
  std::string observation_name(int o) const {
    return observation_names.empty() ? std::to_string(o) : observation_names[std::size_t(o)];
  }
  bool operator==(const Pomdp& o) const;
};

}  // namespace aspectlab::pomdp
