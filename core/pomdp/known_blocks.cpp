#include "core/pomdp/known_blocks.hpp"

#include <algorithm>
#include <stdexcept>

namespace aspectlab::pomdp {

bool classes_stay_known(const Pomdp& m, const std::vector<int>& class_of) {
  if (class_of.size() != std::size_t(m.num_states))
    throw std::invalid_argument("classes_stay_known: one class per state is needed");
  int start = -1;
  for (int s = 0; s < m.num_states; ++s)
    if (m.initial[s] > 0) {
      if (start >= 0 && class_of[std::size_t(s)] != start) return false;
      start = class_of[std::size_t(s)];
    }
  // For each action and class: the class each observation leads to (-1: none seen yet). The
  // states of a class are visited together when classes are blocks; otherwise by a sort.
  std::vector<int> order(std::size_t(m.num_states));
  for (int s = 0; s < m.num_states; ++s) order[std::size_t(s)] = s;
  if (!std::is_sorted(class_of.begin(), class_of.end()))  // blocks are in order already
    std::stable_sort(order.begin(), order.end(),
                     [&](int x, int y) { return class_of[std::size_t(x)] < class_of[std::size_t(y)]; });
  std::vector<int> lead(std::size_t(m.num_observations), -1), touched;
  for (int a = 0; a < m.num_actions; ++a) {
    const SparseMatrix& T = m.T[std::size_t(a)];
    const SparseMatrix& Z = m.Z[std::size_t(a)];
    for (std::size_t i = 0; i < order.size();) {
      const int c = class_of[std::size_t(order[i])];
      for (; i < order.size() && class_of[std::size_t(order[i])] == c; ++i) {
        const int s = order[i];
        for (int k = T.row_begin(s); k < T.row_end(s); ++k) {
          if (T.value[std::size_t(k)] <= 0) continue;
          const int sp = T.index[std::size_t(k)];
          for (int j = Z.row_begin(sp); j < Z.row_end(sp); ++j) {
            if (Z.value[std::size_t(j)] <= 0) continue;
            int& to = lead[std::size_t(Z.index[std::size_t(j)])];
            if (to < 0) {
              to = class_of[std::size_t(sp)];
              touched.push_back(Z.index[std::size_t(j)]);
            } else if (to != class_of[std::size_t(sp)]) {
              return false;
            }
          }
        }
      }
      for (const int o : touched) lead[std::size_t(o)] = -1;
      touched.clear();
    }
  }
  return true;
}

std::optional<int> known_block_size(const Pomdp& m) {
  std::vector<int> class_of(std::size_t(m.num_states));
  for (int size = 1; size < m.num_states; ++size) {
    if (m.num_states % size != 0) continue;
    for (int s = 0; s < m.num_states; ++s) class_of[std::size_t(s)] = s / size;
    if (classes_stay_known(m, class_of)) return size;
  }
  return std::nullopt;
}

}  // namespace aspectlab::pomdp
