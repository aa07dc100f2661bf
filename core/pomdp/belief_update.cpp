#include "core/pomdp/belief_update.hpp"

#include <algorithm>

namespace aspectlab::pomdp {

SparseVector BeliefUpdater::predict(const SparseVector& b, int a) {
  const SparseMatrix& T = m_.T[std::size_t(a)];
  touched_.clear();
  for (std::size_t i = 0; i < b.size(); ++i) {
    const int s = b.index[i];
    for (int k = T.row_begin(s); k < T.row_end(s); ++k) {
      const int sp = T.index[std::size_t(k)];
      if (!mark_[std::size_t(sp)]) {
        mark_[std::size_t(sp)] = 1;
        touched_.push_back(sp);
      }
      scratch_[std::size_t(sp)] += T.value[std::size_t(k)] * b.value[i];
    }
  }
  std::sort(touched_.begin(), touched_.end());
  SparseVector out;
  out.index.reserve(touched_.size());
  out.value.reserve(touched_.size());
  for (int sp : touched_) {
    if (scratch_[std::size_t(sp)] > 0) {
      out.index.push_back(sp);
      out.value.push_back(scratch_[std::size_t(sp)]);
    }
    scratch_[std::size_t(sp)] = 0;
    mark_[std::size_t(sp)] = 0;
  }
  return out;
}

std::vector<Successor> BeliefUpdater::successors(const SparseVector& b, int a) {
  const SparseVector ba = predict(b, a);
  const SparseMatrix& Z = m_.Z[std::size_t(a)];
  // Buckets by observation; s' is visited in increasing order, so each bucket stays sorted.
  std::vector<Successor> by_o;
  std::vector<int> slot(std::size_t(m_.num_observations), -1);
  for (std::size_t i = 0; i < ba.size(); ++i) {
    const int sp = ba.index[i];
    for (int k = Z.row_begin(sp); k < Z.row_end(sp); ++k) {
      const int o = Z.index[std::size_t(k)];
      const double w = Z.value[std::size_t(k)] * ba.value[i];
      if (w <= 0) continue;
      if (slot[std::size_t(o)] < 0) {
        slot[std::size_t(o)] = int(by_o.size());
        by_o.push_back({o, 0.0, {}});
      }
      Successor& s = by_o[std::size_t(slot[std::size_t(o)])];
      s.belief.index.push_back(sp);
      s.belief.value.push_back(w);
      s.probability += w;
    }
  }
  for (Successor& s : by_o)
    for (double& v : s.belief.value) v /= s.probability;
  std::sort(by_o.begin(), by_o.end(),
            [](const Successor& x, const Successor& y) { return x.observation < y.observation; });
  return by_o;
}

Successor BeliefUpdater::update(const SparseVector& b, int a, int o) {
  const SparseVector ba = predict(b, a);
  const SparseMatrix& Z = m_.Z[std::size_t(a)];
  Successor s{o, 0.0, {}};
  for (std::size_t i = 0; i < ba.size(); ++i) {
    const double w = Z.at(ba.index[i], o) * ba.value[i];
    if (w <= 0) continue;
    s.belief.index.push_back(ba.index[i]);
    s.belief.value.push_back(w);
    s.probability += w;
  }
  for (double& v : s.belief.value) v /= s.probability;
  return s;
}

}  // namespace aspectlab::pomdp
