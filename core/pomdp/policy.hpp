// A POMDP policy as alpha vectors with their actions (Sec. 5.1.1): V(b) = max_i b·α_i
// (Eq. 5.1) and the best action is the maximising vector's. Saved as JSON, and written and
// read in the policy XML that APPL/SARSOP's tools use, so another toolchain can check it.
// Vectors are stored in single precision, each entry rounded down (to_alpha), so a vector
// computed as a lower bound stays one at half the memory; values are summed in double.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/pomdp/pomdp.hpp"

namespace aspectlab::pomdp {

using AlphaVector = Eigen::VectorXf;

// Rounds each entry towards -inf: the stored vector is pointwise <= the computed one.
AlphaVector to_alpha(const Eigen::VectorXd& v);

class Policy {
 public:
  std::vector<AlphaVector> alpha;
  std::vector<int> action;
  int num_states = 0;

  std::size_t size() const { return alpha.size(); }
  std::size_t best(const SparseVector& b) const;  // index of the maximising vector
  double value(const SparseVector& b) const { return alpha.empty() ? 0.0 : b.dot(alpha[best(b)]); }  // Eq. 5.1
  int action_at(const SparseVector& b) const { return action[best(b)]; }

  nlohmann::json to_json() const;
  static Policy from_json(const nlohmann::json& j);  // throws std::invalid_argument naming the field
  std::string to_appl_xml() const;
  static Policy from_appl_xml(const std::string& xml);  // throws std::invalid_argument
};

}  // namespace aspectlab::pomdp
