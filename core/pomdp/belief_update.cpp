#include "core/pomdp/belief_update.hpp"

#include <algorithm>

#include "core/util/prefetch.hpp"

namespace aspectlab::pomdp {

void BeliefUpdater::predict_into(const SparseVector& b, int a, SparseVector& out) {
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
  out.index.clear();
  out.value.clear();
  for (int sp : touched_) {
    if (scratch_[std::size_t(sp)] > 0) {
      out.index.push_back(sp);
      out.value.push_back(scratch_[std::size_t(sp)]);
    }
    scratch_[std::size_t(sp)] = 0;
    mark_[std::size_t(sp)] = 0;
  }
}

SparseVector BeliefUpdater::predict(const SparseVector& b, int a) {
  SparseVector out;
  predict_into(b, a, out);
  return out;
}

std::vector<Successor> BeliefUpdater::successors(const SparseVector& b, int a) {
  std::vector<Successor> out;
  std::vector<SparseVector> none;
  successors(b, a, out, none);
  return out;
}

void BeliefUpdater::successors(const SparseVector& b, int a, std::vector<Successor>& by_o,
                               std::vector<SparseVector>& spare, double merged_mass) {
  for (Successor& s : by_o) spare.push_back(std::move(s.belief));
  by_o.clear();
  predict_into(b, a, predicted_);
  const SparseVector& ba = predicted_;
  const SparseMatrix& Z = m_.Z[std::size_t(a)];
  // Two passes over b^a, in the same order: the first counts each observation's states and sums
  // P(o|b,a), the second fills beliefs of exactly that size (one allocation each, none for a
  // spare one large enough). s' is visited in increasing order, so each belief comes out sorted.
  if (count_.size() != std::size_t(m_.num_observations)) {
    count_.assign(std::size_t(m_.num_observations), 0);
    mass_.assign(std::size_t(m_.num_observations), 0.0);
    slot_.assign(std::size_t(m_.num_observations), -1);
  }
  seen_.clear();
  double total = 0;
  for (std::size_t i = 0; i < ba.size(); ++i) {
    const int sp = ba.index[i];
    for (int k = Z.row_begin(sp); k < Z.row_end(sp); ++k) {
      const int o = Z.index[std::size_t(k)];
      const double w = Z.value[std::size_t(k)] * ba.value[i];
      if (w <= 0) continue;
      if (count_[std::size_t(o)]++ == 0) seen_.push_back(o);
      mass_[std::size_t(o)] += w;
      total += w;
    }
  }
  // The least likely observations while they stay within merged_mass of the whole (ties by
  // observation, so the split does not depend on the order they were met in).
  std::size_t merged = 0;
  if (merged_mass > 0 && seen_.size() > 2) {
    by_mass_ = seen_;
    std::sort(by_mass_.begin(), by_mass_.end(), [&](int x, int y) {
      return mass_[std::size_t(x)] < mass_[std::size_t(y)] || (mass_[std::size_t(x)] == mass_[std::size_t(y)] && x < y);
    });
    double cut = 0;
    while (merged < by_mass_.size() - 1 && cut + mass_[std::size_t(by_mass_[merged])] <= merged_mass * total)
      cut += mass_[std::size_t(by_mass_[merged++])];
    if (merged < 2) merged = 0;
  }
  std::sort(seen_.begin(), seen_.end());
  const std::size_t kept = seen_.size() - merged;
  by_o.resize(kept + (merged > 0 ? 1 : 0));
  auto start_belief = [&](Successor& s, std::size_t entries) {
    if (!spare.empty()) {
      s.belief = std::move(spare.back());
      spare.pop_back();
    }
    s.belief.index.clear();
    s.belief.value.clear();
    s.belief.index.reserve(entries);
    s.belief.value.reserve(entries);
    // The storage is most often a spare: a belief other cores have read, whose lines they hold.
    prefetch_range_to_write(s.belief.index.data(), entries * sizeof(int));
    prefetch_range_to_write(s.belief.value.data(), entries * sizeof(double));
  };
  if (merged > 0) {
    Successor& m = by_o.back();
    m.observation = Successor::kMerged;
    m.probability = 0;
    std::size_t entries = 0;
    for (std::size_t j = 0; j < merged; ++j) {
      const int o = by_mass_[j];
      m.probability += mass_[std::size_t(o)];
      entries += std::size_t(count_[std::size_t(o)]);
      slot_[std::size_t(o)] = int(kept);
    }
    start_belief(m, std::min(entries, ba.size()));
  }
  for (std::size_t j = 0, filled = 0; j < seen_.size(); ++j) {
    const int o = seen_[j];
    if (slot_[std::size_t(o)] >= 0) continue;  // merged
    by_o[filled].observation = o;
    by_o[filled].probability = mass_[std::size_t(o)];
    start_belief(by_o[filled], std::size_t(count_[std::size_t(o)]));
    slot_[std::size_t(o)] = int(filled++);
  }
  for (std::size_t i = 0; i < ba.size(); ++i) {
    const int sp = ba.index[i];
    for (int k = Z.row_begin(sp); k < Z.row_end(sp); ++k) {
      const double w = Z.value[std::size_t(k)] * ba.value[i];
      if (w <= 0) continue;
      Successor& s = by_o[std::size_t(slot_[std::size_t(Z.index[std::size_t(k)])])];
      if (!s.belief.index.empty() && s.belief.index.back() == sp) {  // a merged one's state again
        s.belief.value.back() += w / s.probability;
        continue;
      }
      s.belief.index.push_back(sp);
      s.belief.value.push_back(w / s.probability);
    }
  }
  for (const int o : seen_) {
    count_[std::size_t(o)] = 0;
    mass_[std::size_t(o)] = 0.0;
    slot_[std::size_t(o)] = -1;
  }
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
