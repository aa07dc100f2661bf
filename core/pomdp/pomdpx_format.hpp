// SARSOP's factored POMDPX format (XML), read into the flat POMDP (Sec. 5.1) the solvers use:
// state variables (with `fullyObs`: a fully observed variable's value joins the observation,
// unless it starts known and moves deterministically with known variables, so that seeing it
// tells nothing), observation and action variables given by <ValueEnum>
// names or <NumValues> counts (values then named s0.., o0.., a0..), conditional probability
// tables as TBL entries (`*`: the entry holds for every value, `-`: the table runs over the
// values, later entries override earlier ones, `identity` and `uniform`), rewards as a sum
// of <Func> tables over the action and the state before (and after: folded in as
// R(s,a) = Σ T(s'|s,a) r(s,a,s')), and the initial belief as a product of one table per
// state variable. The flat state is the variables' values in mixed radix, the fully
// observed variables first and the first variable most significant, so the states that share
// the fully observed values form one block (Pomdp::block_size, what the solver backs alpha
// vectors up over: SARSOP's mixed observability); its name joins the values with '_'. Errors
// name file, line and element; decision diagrams (Parameter type="DD") are refused.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/pomdp/pomdp.hpp"

namespace aspectlab::pomdp {

struct StateVariable {
  std::string prev, curr;  // vnamePrev, vnameCurr
  bool fully_observed = false;
  std::vector<std::string> values;
};

// The flat model and the factoring it came from (which variables, how many values each).
struct FactoredPomdp {
  Pomdp pomdp;
  std::vector<StateVariable> state_variables;
  // The fully observed variables whose value after each step is part of the flat observation
  // (after the observation variables'): those whose value seeing would tell something.
  std::vector<std::size_t> observed_in_flat;
  std::vector<std::string> notes;  // where the flat model differs from the factored one
  // The value of state variable v in flat state s.
  int value_of(int s, std::size_t v) const;
};

FactoredPomdp parse_pomdpx(std::string_view text, const std::string& source);
FactoredPomdp load_pomdpx(const std::filesystem::path& file);

}  // namespace aspectlab::pomdp
