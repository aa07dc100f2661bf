#include "core/pomdp/pomdp.hpp"

namespace aspectlab::pomdp {

double SparseMatrix::at(int r, int c) const {
  for (int k = row_begin(r); k < row_end(r); ++k)
    if (index[std::size_t(k)] == c) return value[std::size_t(k)];
  return 0.0;
}

std::vector<bool> Pomdp::terminal_states() const {
  std::vector<bool> t(std::size_t(num_states), true);
  for (int s = 0; s < num_states; ++s)
    for (int a = 0; a < num_actions && t[std::size_t(s)]; ++a) {
      const SparseMatrix& m = T[std::size_t(a)];
      const bool stays = m.row_end(s) - m.row_begin(s) == 1 && m.index[std::size_t(m.row_begin(s))] == s &&
                         m.value[std::size_t(m.row_begin(s))] > 1.0 - 1e-12;
      t[std::size_t(s)] = stays && R(s, a) == 0.0;
    }
  return t;
}

bool Pomdp::operator==(const Pomdp& o) const {
  return num_states == o.num_states && num_actions == o.num_actions && num_observations == o.num_observations &&
         discount == o.discount && state_names == o.state_names && action_names == o.action_names &&
         observation_names == o.observation_names && T == o.T && Z == o.Z && R == o.R && initial == o.initial &&
         block_size == o.block_size;
}

}  // namespace aspectlab::pomdp
