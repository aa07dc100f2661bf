// The BeliefFilter seam (docs/architecture.md, "The one loop"): a recursive state estimator that
// predicts through an action (Eq. 4.1) and corrects with an observation (Eq. 4.2).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/belief/belief.hpp"
#include "core/model/observation.hpp"

namespace aspectlab {

// An estimate of where the object is on the table: the mean and standard deviation (m) of a
// filter that tracks pose as well as (object, aspect).
struct PoseEstimate {
  std::array<double, 2> mean{0, 0}, sd{0, 0};
};

class BeliefFilter {
 public:
  virtual ~BeliefFilter() = default;
  virtual std::string name() const = 0;
  virtual void seed(std::uint64_t) {}            // a sampling filter's draws come from the trial's seed
  virtual void reset() = 0;                      // back to the model's prior
  virtual void predict(std::size_t action) = 0;  // Eq. 4.1
  // Eq. 4.2. Returns false, leaving the belief as predicted, when the model gives the
  // observation zero probability everywhere (an expected outcome, not an error).
  virtual bool correct(const Observation& z) = 0;
  virtual const Belief& belief() const = 0;
  virtual std::optional<PoseEstimate> pose() const { return std::nullopt; }
};

}  // namespace aspectlab
