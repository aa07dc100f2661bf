// A POMDP policy as alpha vectors with their actions (Sec. 5.1.1): V(b) = max_i b·α_i
// (Eq. 5.1) and the best action is the maximising vector's. Saved as JSON, and written and
// read in the policy XML that APPL/SARSOP's tools use, so another toolchain can check it.
// Vectors are stored in single precision, each entry rounded down (to_alpha), so a vector
// computed as a lower bound stays one at half the memory; values are summed in double. On a
// model with blocks (a MOMDP's fully observed part) a vector holds the blocks it was backed up
// on; JSON and the XML then say so (block_size, blocks; APPL's numObsValue / obsValue).
#pragma once
#include <bit>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/pomdp/pomdp.hpp"
#include "core/util/uninitialized_allocator.hpp"

namespace aspectlab::pomdp {

// An alpha vector over the model's blocks of states (Pomdp::block_size: states that share
// their fully observed part, a MOMDP's x): values on the blocks it covers and `floor` on the
// others, a value no entry of any backed-up vector is below (R_min / (1-γ)), so it stays a
// lower bound on V* while holding |Y| values per covered x instead of |S|. A dense vector
// covers the one block of all states.
class AlphaVector {
 public:
  // The stored values; a backup sizes them unwritten and its threads fill them.
  using Values = std::vector<float, UninitializedAllocator<float>>;
  AlphaVector() = default;
  explicit AlphaVector(const Eigen::VectorXf& dense);
  explicit AlphaVector(Values dense);  // one value per state
  // values: block_size entries per block of `blocks` (ascending), in that order.
  AlphaVector(int num_states, int block_size, float floor, const std::vector<int>& blocks, Values values);

  float operator[](int s) const {
    const std::int32_t at = offset_[std::size_t(s / block_size_)];
    return at < 0 ? floor_ : values_[std::size_t(at + s % block_size_)];
  }
  double dot(const SparseVector& b) const;
  int size() const { return num_states_; }
  bool dense() const { return block_size_ == num_states_; }
  int block_size() const { return block_size_; }
  float floor() const { return floor_; }
  std::vector<int> blocks() const;  // the covered ones, ascending
  const Values& values() const { return values_; }
  Eigen::VectorXf to_dense() const;
  std::size_t bytes() const { return values_.size() * sizeof(float) + offset_.size() * sizeof(std::int32_t); }
  bool operator==(const AlphaVector&) const = default;

 private:
  int num_states_ = 0, block_size_ = 1;
  float floor_ = 0;
  std::vector<std::int32_t> offset_{-1};  // per block: where its values start, -1 if not covered
  Values values_;
};

// The first vector of [first, first + count) whose b·α is the highest and above `above`, as its
// offset and that value; {count, above} when none is above it. Each sum is dot's, to the bit;
// dense vectors go four at a time with their sums interleaved, so that the processor overlaps
// the additions each sum takes in turn (a lower-bound read is mostly these sums).
struct HighestDot {
  std::size_t offset;
  double value;
};
HighestDot highest_dot(const AlphaVector* first, std::size_t count, const SparseVector& b, double above);

// The largest float not above v (NaN stays NaN): stored so, a vector computed as a lower bound
// stays one. Inline, one step of the float's bits, as a backup rounds every entry it computes.
inline float round_down(double v) {
  const float f = float(v);
  if (!(double(f) > v)) return f;
  if (f == 0.0f) return -std::numeric_limits<float>::denorm_min();
  // f above v and not 0: the next float towards -inf is one unit less in magnitude when f is
  // positive, one more when negative (+inf steps to the largest finite float).
  const auto bits = std::bit_cast<std::uint32_t>(f);
  return std::bit_cast<float>(f > 0.0f ? bits - 1 : bits + 1);
}
AlphaVector to_alpha(const Eigen::VectorXd& v);

class Policy {
 public:
  std::vector<AlphaVector> alpha;
  std::vector<int> action;
  int num_states = 0;

  std::size_t size() const { return alpha.size(); }
  std::size_t best(const SparseVector& b) const;  // index of the maximising vector
  double value(const SparseVector& b) const { return alpha.empty() ? 0.0 : alpha[best(b)].dot(b); }  // Eq. 5.1
  int action_at(const SparseVector& b) const { return action[best(b)]; }

  nlohmann::json to_json() const;
  static Policy from_json(const nlohmann::json& j);  // throws std::invalid_argument naming the field
  std::string to_appl_xml() const;
  static Policy from_appl_xml(const std::string& xml);  // throws std::invalid_argument
};

}  // namespace aspectlab::pomdp
