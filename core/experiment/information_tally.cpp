#include "core/experiment/information_tally.hpp"

#include <algorithm>

#include "core/belief/bayes_filter.hpp"

namespace aspectlab {

InformationTally::InformationTally(const ObjectModel& m) : model_(m) {
  tables_.reserve(m.num_actions());
  for (std::size_t a = 0; a < m.num_actions(); ++a) tables_.emplace_back(m, a);
}

void InformationTally::begin_trial() {
  before_.reset();
  run_ = 0;
}

void InformationTally::on_step(const Step& s) {
  if (s.action && before_) {
    const double bits =
        mutual_information(tables_[*s.action], predict(model_, *before_, *s.action), InformationTarget::Object);
    ++actions_;
    if (bits < kNothingBits) {
      ++uninformative_;
      longest_run_ = std::max(longest_run_, ++run_);
    } else {
      run_ = 0;
    }
  }
  before_ = s.belief;
}

nlohmann::json InformationTally::to_json() const {
  return {{"actions", actions_},
          {"uninformative_actions", uninformative_},
          {"longest_uninformative_run", longest_run_},
          {"threshold_bits", kNothingBits}};
}

}  // namespace aspectlab
