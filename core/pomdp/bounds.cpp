#include "core/pomdp/bounds.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <numeric>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/util/processor.hpp"
#if defined(ASPECTLAB_PROCESSOR_CHECKS)
#include <immintrin.h>
#endif

namespace aspectlab::pomdp {
namespace {

// How many answers ahead a batch's filing asks for the slot it will write (BeliefCache::prefetch).
constexpr std::size_t kFilingLookahead = 8;

// A value iteration has settled when its last sweep changed no value by more than this.
bool settled(double change, double largest_value) { return change < 1e-9 * (1.0 + largest_value); }

// min_s a(s) b(s): the dense sawtooth ratio, four lanes at a time where the processor has AVX2
// (checked once), else two with SSE2; a minimum is the same in any order, so both give the same
// bound. Nearly all of an upper-bound read on a model of up to kDenseStates states is spent
// here. (AVX-512 was slower on this machine's 36-state Tiger-grid: its reduction costs more.)
double min_product_portable(const double* a, const double* b, std::size_t n) {
  double ratio = std::numeric_limits<double>::infinity();
  std::size_t s = 0;
#if defined(__SSE2__)
  __m128d r0 = _mm_set1_pd(ratio), r1 = r0;
  for (; s + 4 <= n; s += 4) {
    r0 = _mm_min_pd(r0, _mm_mul_pd(_mm_loadu_pd(a + s), _mm_loadu_pd(b + s)));
    r1 = _mm_min_pd(r1, _mm_mul_pd(_mm_loadu_pd(a + s + 2), _mm_loadu_pd(b + s + 2)));
  }
  alignas(16) double lanes[2];
  _mm_store_pd(lanes, _mm_min_pd(r0, r1));
  ratio = std::min(lanes[0], lanes[1]);
#endif
  for (; s < n; ++s) ratio = std::min(ratio, a[s] * b[s]);
  return ratio;
}
#if defined(ASPECTLAB_PROCESSOR_CHECKS)
__attribute__((target("avx2"))) double min_product_avx2(const double* a, const double* b, std::size_t n) {
  __m256d r0 = _mm256_set1_pd(std::numeric_limits<double>::infinity()), r1 = r0;
  std::size_t s = 0;
  for (; s + 8 <= n; s += 8) {
    r0 = _mm256_min_pd(r0, _mm256_mul_pd(_mm256_loadu_pd(a + s), _mm256_loadu_pd(b + s)));
    r1 = _mm256_min_pd(r1, _mm256_mul_pd(_mm256_loadu_pd(a + s + 4), _mm256_loadu_pd(b + s + 4)));
  }
  if (s + 4 <= n) {
    r0 = _mm256_min_pd(r0, _mm256_mul_pd(_mm256_loadu_pd(a + s), _mm256_loadu_pd(b + s)));
    s += 4;
  }
  const __m256d r = _mm256_min_pd(r0, r1);
  const __m128d half = _mm_min_pd(_mm256_castpd256_pd128(r), _mm256_extractf128_pd(r, 1));
  double ratio = std::min(_mm_cvtsd_f64(half), _mm_cvtsd_f64(_mm_unpackhi_pd(half, half)));
  for (; s < n; ++s) ratio = std::min(ratio, a[s] * b[s]);
  return ratio;
}
#endif
double min_product(const double* a, const double* b, std::size_t n) {
#if defined(ASPECTLAB_PROCESSOR_CHECKS)
  if (kProcessorHasAvx2) return min_product_avx2(a, b, n);
#endif
  return min_product_portable(a, b, n);
}

}  // namespace

void LowerBound::init_blind(const Pomdp& m, const Termination& stop) {
  const double g = m.discount;
  policy_ = {};
  policy_.num_states = m.num_states;
  witness_.clear();
  used_.clear();
  ++epoch_;
  for (int a = 0; a < m.num_actions; ++a) {
    // α_a = R(·,a) + γ T_a α_a, from the constant min_s R(s,a) / (1-γ) below it (each
    // iterate stays a lower bound on always doing a).
    Eigen::VectorXd alpha = Eigen::VectorXd::Constant(m.num_states, m.R.col(a).minCoeff() / (1.0 - g));
    const SparseMatrix& T = m.T[std::size_t(a)];
    Eigen::VectorXd next(m.num_states);
    for (int it = 0; it < 10000; ++it) {
      double change = 0;
      for (int s = 0; s < m.num_states; ++s) {
        double v = 0;
        for (int k = T.row_begin(s); k < T.row_end(s); ++k)
          v += T.value[std::size_t(k)] * alpha[T.index[std::size_t(k)]];
        next[s] = m.R(s, a) + g * v;
        change = std::max(change, std::abs(next[s] - alpha[s]));
      }
      alpha.swap(next);
      if (settled(change, alpha.cwiseAbs().maxCoeff()) || stop.should_stop()) break;
    }
    policy_.alpha.push_back(to_alpha(alpha));
    policy_.action.push_back(a);
    witness_.push_back(SparseVector::from_dense(m.initial));
    used_.emplace_back();  // built from itself
  }
}

LowerBound::Found LowerBound::peek_part(const SparseVector& b, std::uint64_t key, const Reader& r, std::size_t part,
                                        std::size_t parts) const {
  Found f;
  f.key_ = key;
  f.best_ = {0, 0, -std::numeric_limits<double>::infinity()};
  if (const auto* slot = r.cache.find(f.key_); slot && slot->key == f.key_ && slot->epoch == epoch_)
    f.best_ = slot->entry;
  // As Policy::best: the first of equal maxima wins. The vector the cache names is older than
  // all still to try, so every part may start from it.
  const std::size_t from = f.best_.vectors, to_try = policy_.alpha.size() - from;
  const std::size_t begin = from + to_try * part / parts, end = from + to_try * (part + 1) / parts;
  if (const HighestDot h = highest_dot(policy_.alpha.data() + begin, end - begin, b, f.best_.value);
      h.offset < end - begin) {
    f.best_.value = h.value;
    f.best_.index = std::uint32_t(begin + h.offset);
  }
  f.best_.vectors = std::uint32_t(policy_.alpha.size());
  return f;
}

void LowerBound::remember(Reader& r, const Found& f) const { r.cache.slot(f.key_) = {f.key_, epoch_, f.best_}; }

void LowerBound::remember(Reader& r, std::span<const Found> found) const {
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (i + kFilingLookahead < found.size()) r.cache.prefetch(found[i + kFilingLookahead].key_);
    remember(r, found[i]);
  }
}

void LowerBound::prefetch(const Reader& r, std::span<const Found> found) const {
  for (const Found& f : found) r.cache.prefetch(f.key_);
}

double LowerBound::value(const SparseVector& b, std::uint64_t key, Reader& r) const {
  return policy_.alpha.empty() ? 0.0 : lookup(b, key, r).value;
}

LowerBound::Best LowerBound::lookup(const SparseVector& b, std::uint64_t key, Reader& r) const {
  const Found f = peek(b, key, r);
  remember(r, f);
  return f.best_;
}

bool LowerBound::add(AlphaVector alpha, int action, const SparseVector& witness, std::uint64_t witness_key,
                     std::vector<std::uint32_t> used, Reader* reader) {
  if (!policy_.alpha.empty() && alpha.dot(witness) <= value(witness, witness_key, reader ? *reader : own_) + 1e-10)
    return false;
  policy_.alpha.push_back(std::move(alpha));
  policy_.action.push_back(action);
  witness_.push_back(witness);
  if (closed_) {
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
  } else {
    used.clear();  // nothing reads it: witness-only pruning
  }
  used_.push_back(std::move(used));
  return true;
}

void LowerBound::mark_built_from(std::vector<char>& keep) const {
  // A vector is built only from older ones: one pass from the newest down marks the closure.
  for (std::size_t i = policy_.size(); closed_ && i-- > 0;)
    if (keep[i])
      for (const std::uint32_t j : used_[i]) keep[j] = 1;
}

void LowerBound::keep_closure(std::vector<char> keep) {
  mark_built_from(keep);
  std::vector<std::uint32_t> renumber(policy_.size(), 0);
  Policy kept;
  kept.num_states = policy_.num_states;
  std::vector<SparseVector> kept_w;
  std::vector<std::vector<std::uint32_t>> kept_used;
  for (std::size_t i = 0; i < policy_.size(); ++i) {
    if (!keep[i]) continue;
    renumber[i] = std::uint32_t(kept.alpha.size());
    kept.alpha.push_back(std::move(policy_.alpha[i]));
    kept.action.push_back(policy_.action[i]);
    kept_w.push_back(std::move(witness_[i]));
    std::vector<std::uint32_t> used;
    for (const std::uint32_t j : used_[i])
      if (keep[j]) used.push_back(renumber[j]);  // all of them, but after a memory drop
    kept_used.push_back(std::move(used));
  }
  policy_ = std::move(kept);
  witness_ = std::move(kept_w);
  used_ = std::move(kept_used);
  ++epoch_;
}

void LowerBound::prune(const SparseVector& keep_at, Reader* reader, Team* team) {
  Reader& r = reader ? *reader : own_;
  std::vector<char> keep(policy_.size(), 0);
  keep[best(keep_at, r)] = 1;
  std::vector<Found> found(witness_.size());
  const auto read = [&](int, std::size_t i) { found[i] = peek(witness_[i], r); };
  if (team)
    team->for_each(found.size(), 16, read);
  else
    for (std::size_t i = 0; i < found.size(); ++i) read(0, i);
  for (const Found& f : found) keep[f.index()] = 1;
  remember(r, found);
  keep_closure(std::move(keep));
}

void LowerBound::drop_oldest(std::size_t n, const SparseVector& keep_at) {
  if (policy_.size() <= n) return;
  // The closure of the best at keep_at stays; then the newest of the rest, up to n in all.
  std::vector<char> keep(policy_.size(), 0);
  keep[best(keep_at)] = 1;
  mark_built_from(keep);
  std::size_t count = std::size_t(std::count(keep.begin(), keep.end(), 1));
  for (std::size_t i = policy_.size(); i-- > 0 && count < n;)
    if (!keep[i]) {
      keep[i] = 1;
      ++count;
    }
  keep_closure(std::move(keep));
}

std::size_t LowerBound::bytes() const {
  std::size_t b = 0;
  for (const AlphaVector& a : policy_.alpha) b += a.bytes();
  for (const SparseVector& w : witness_) b += w.size() * (sizeof(int) + sizeof(double));
  for (const auto& u : used_) b += u.size() * sizeof(std::uint32_t);
  return b + own_.cache.bytes();
}

QTable mdp_upper_bound(const Pomdp& m, const Termination& stop) {
  const int S = m.num_states, A = m.num_actions;
  const double g = m.discount;
  // Q(s,a) = R(s,a) + γ Σ_s' T(s'|s,a) max_a' Q(s',a'), down from R_max / (1-γ) and in place:
  // the operator is monotone and the start lies above its fixed point, so every iterate does.
  QTable Q = QTable::Constant(S, A, m.R.maxCoeff() / (1.0 - g));
  const auto terminal = m.terminal_states();
  for (int s = 0; s < S; ++s)
    if (terminal[std::size_t(s)]) Q.row(s).setZero();
  Eigen::VectorXd best_of = Q.rowwise().maxCoeff();
  for (int it = 0; it < 100000 && !stop.should_stop(); ++it) {
    double change = 0;
    for (int s = 0; s < S; ++s) {
      for (int a = 0; a < A; ++a) {
        const SparseMatrix& T = m.T[std::size_t(a)];
        double future = 0;
        for (int k = T.row_begin(s); k < T.row_end(s); ++k)
          future += T.value[std::size_t(k)] * best_of[T.index[std::size_t(k)]];
        const double updated = m.R(s, a) + g * future;
        change = std::max(change, std::abs(updated - Q(s, a)));
        Q(s, a) = updated;
      }
      best_of[s] = Q.row(s).maxCoeff();
    }
    if (settled(change, Q.cwiseAbs().maxCoeff())) break;
  }
  return Q;
}

void UpperBound::init_fib(const Pomdp& m, const Termination& stop) {
  const int S = m.num_states, A = m.num_actions;
  const double g = m.discount;
  // FIB falls from the MDP bound instead of from R_max / (1-γ): an MDP sweep costs |O|·|A|
  // times less than a FIB sweep, and the long fall is most of FIB's time when γ is near 1
  // (aloha: 0.999). FIB's operator is monotone with Q_FIB <= Q_MDP, so every iterate, partly
  // updated or not (in place, Gauss-Seidel), stays above Q_FIB and hence is an upper bound.
  const auto& span = stop.deadline_span_s();
  QTable Q = mdp_upper_bound(m, span ? stop.with_deadline(*span / 4) : stop);
  // The fast informed bound, Q(s,a) = R(s,a) + γ Σ_o max_a' Σ_s' T(s'|s,a) O(o|s',a) Q(s',a').
  std::vector<double> acc(std::size_t(m.num_observations) * std::size_t(A), 0.0);
  std::vector<int> seen;
  for (int it = 0; it < 100000; ++it) {
    double change = 0;
    for (int a = 0; a < A && !stop.cancelled(); ++a) {  // a sweep cut short is still an upper bound
      const SparseMatrix& T = m.T[std::size_t(a)];
      const SparseMatrix& Z = m.Z[std::size_t(a)];
      for (int s = 0; s < S; ++s) {
        seen.clear();
        for (int k = T.row_begin(s); k < T.row_end(s); ++k) {
          const int sp = T.index[std::size_t(k)];
          const double t = T.value[std::size_t(k)];
          const double* q = &Q(sp, 0);
          for (int j = Z.row_begin(sp); j < Z.row_end(sp); ++j) {
            const int o = Z.index[std::size_t(j)];
            double* row = &acc[std::size_t(o) * std::size_t(A)];
            bool fresh = true;
            for (int x : seen) fresh = fresh && x != o;
            if (fresh) seen.push_back(o);
            const double w = t * Z.value[std::size_t(j)];
            for (int ap = 0; ap < A; ++ap) row[ap] += w * q[ap];
          }
        }
        double future = 0;
        for (int o : seen) {
          double* row = &acc[std::size_t(o) * std::size_t(A)];
          double best = -std::numeric_limits<double>::infinity();
          for (int ap = 0; ap < A; ++ap) {
            best = std::max(best, row[ap]);
            row[ap] = 0;
          }
          future += best;
        }
        const double updated = m.R(s, a) + g * future;
        change = std::max(change, std::abs(updated - Q(s, a)));
        Q(s, a) = updated;
      }
    }
    if (settled(change, Q.cwiseAbs().maxCoeff()) || stop.should_stop()) break;
  }
  corner_ = Q.rowwise().maxCoeff();
  points_.clear();
  own_.dense.clear();
  by_state_.assign(std::size_t(S), {});
  by_hash_.clear();
  order_dirty_ = true;
  forget_changes();
  own_.cache.clear();
}

double UpperBound::value(const SparseVector& b, Reader& r) const {
  return b.size() == 0 ? 0.0 : value(b, belief_hash(b), r);
}

double UpperBound::value(const SparseVector& b, std::uint64_t key, Reader& r) const {
  if (b.size() == 0) return 0.0;
  const Found f = peek(b, key, r, r.dense);
  remember(r, f);
  return f.value_;
}

UpperBound::Found UpperBound::peek(const SparseVector& b, std::uint64_t key, const Reader& r, Scratch& dense) const {
  Found f;
  if (b.size() == 0) return f;  // value 0, key 0: nothing to file
  // A belief met before is looked up, and only the points changed since are tried against it;
  // a corner of b's lowered since, or a compaction of the points, means a full evaluation.
  // Any value computed once stays an upper bound (the bound only tightens), so the smaller of
  // the stored and the fresh value is kept.
  f.key_ = key;
  const auto* slot = r.cache.find(f.key_);
  const bool met = slot && slot->key == f.key_;
  const auto log_end = std::uint32_t(change_log_.size());
  double v;
  if (met && slot->epoch == epoch_ && log_end - slot->entry.log_position <= points_.size() / 4 + 8 &&
      std::none_of(b.index.begin(), b.index.end(), [&](int s) {
        return corner_changed_at_[std::size_t(s)] >= std::int64_t(slot->entry.log_position);
      })) {
    const double cb = b.dot(corner_);
    load(b, dense);
    const Signature b_signature = signature(b);
    double best = slot->entry.value - cb;
    for (std::uint32_t k = slot->entry.log_position; k < log_end; ++k) {
      const int id = change_log_[k];
      if (id >= 0) best = std::min(best, contribution(points_[std::size_t(id)], b.size(), b_signature, dense));
    }
    unload(b, dense);
    v = cb + best;
  } else {
    v = value_excluding(b, dense, points_.size());
    if (met) v = std::min(v, slot->entry.value);
  }
  f.value_ = v;
  f.log_position_ = log_end;
  return f;
}

void UpperBound::remember(Reader& r, const Found& f) const {
  if (f.key_ != 0) r.cache.slot(f.key_) = {f.key_, epoch_, {f.value_, f.log_position_}};
}

void UpperBound::remember(Reader& r, std::span<const Found> found) const {
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (i + kFilingLookahead < found.size() && found[i + kFilingLookahead].key_ != 0)
      r.cache.prefetch(found[i + kFilingLookahead].key_);
    remember(r, found[i]);
  }
}

void UpperBound::prefetch(const Reader& r, std::span<const Found> found) const {
  for (const Found& f : found)
    if (f.key_ != 0) r.cache.prefetch(f.key_);
}

double UpperBound::contribution(const Point& pt, std::size_t b_size, const Signature& b_signature,
                                const Scratch& dense) const {
  if (pt.excess >= 0 || pt.b.size() > b_size) return 0.0;
  for (std::size_t w = 0; w < b_signature.size(); ++w)
    if ((pt.signature[w] & ~b_signature[w]) != 0) return 0.0;
  double ratio = std::numeric_limits<double>::infinity();
  if (dense_points()) {
    // The signature is exact: the support lies inside b's, and outside it 1 × inf changes nothing.
    ratio = min_product(dense.data(), pt.inverse.data(), dense.size());
  } else {
    for (std::size_t k = 0; k < pt.b.size(); ++k) {
      const double v = dense[std::size_t(pt.b.index[k])];
      if (v == 0.0) return 0.0;  // a state b lacks: the point says nothing here
      ratio = std::min(ratio, v * pt.inverse[k]);
    }
  }
  return ratio * pt.excess;
}

void UpperBound::load(const SparseVector& b, Scratch& dense) const {
  const double background = dense_points() ? 1.0 : 0.0;
  if (dense.size() != std::size_t(corner_.size())) dense.assign(std::size_t(corner_.size()), background);
  // A state b holds at 0 stays at the background: it is outside b's signature too.
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.value[i] != 0.0) dense[std::size_t(b.index[i])] = b.value[i];
}

void UpperBound::unload(const SparseVector& b, Scratch& dense) const {
  const double background = dense_points() ? 1.0 : 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) dense[std::size_t(b.index[i])] = background;
}

const std::vector<int>& UpperBound::sorted_order() const {
  if (order_dirty_) {
    order_.resize(points_.size());
    std::iota(order_.begin(), order_.end(), 0);
    std::sort(order_.begin(), order_.end(),
              [&](int x, int y) { return points_[std::size_t(x)].excess < points_[std::size_t(y)].excess; });
    order_dirty_ = false;
  }
  return order_;
}

double UpperBound::value_excluding(const SparseVector& b, Scratch& dense, std::size_t skip,
                                   const std::vector<char>* removed) const {
  const double cb = b.dot(corner_);
  if (points_.empty()) return cb;
  const std::vector<int>& order = sorted_order();
  load(b, dense);
  // Sawtooth: min over points whose support lies inside b's of ratio * excess, ratio the
  // smallest b(s) / b_i(s). The ratio is at most 1 (both sum to 1), so in order of excess the
  // first point that cannot beat the minimum ends the search. A point with more states than b,
  // or a signature bit b lacks, cannot lie inside it; any other is left at its first state b lacks.
  const Signature b_signature = signature(b);
  double best = 0;
  for (const int p : order) {
    const std::size_t pi = std::size_t(p);
    const Point& pt = points_[pi];
    if (pt.excess >= best) break;
    if (pi == skip || (removed && (*removed)[pi])) continue;
    best = std::min(best, contribution(pt, b.size(), b_signature, dense));
  }
  unload(b, dense);
  return cb + best;
}

UpperBound::Signature UpperBound::signature(const SparseVector& b) {
  Signature bits{};
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.value[i] != 0.0) bits[(unsigned(b.index[i]) >> 6) & 3u] |= std::uint64_t{1} << (unsigned(b.index[i]) & 63u);
  return bits;
}

UpperBound::Point UpperBound::make_point(const SparseVector& b, std::uint64_t key, double v, double excess) const {
  Point p{b, key, v, excess, {}, signature(b)};
  if (dense_points()) {
    p.inverse.assign(std::size_t(corner_.size()), std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < b.size(); ++k) p.inverse[std::size_t(b.index[k])] = 1.0 / b.value[k];
  } else {
    p.inverse.resize(b.size());
    for (std::size_t k = 0; k < b.size(); ++k) p.inverse[k] = 1.0 / b.value[k];
  }
  return p;
}

void UpperBound::reindex() {
  for (auto& v : by_state_) v.clear();
  by_hash_.clear();
  for (std::size_t p = 0; p < points_.size(); ++p) {
    for (int s : points_[p].b.index) by_state_[std::size_t(s)].push_back(int(p));
    by_hash_.emplace(points_[p].key, int(p));
  }
  order_dirty_ = true;
}

void UpperBound::add(const SparseVector& b, std::uint64_t key, double v) {
  const double excess = v - b.dot(corner_);
  if (excess >= 0 || b.size() == 0) return;  // the corners already say as much
  if (b.size() == 1) {
    // A corner: lower it. Every point on that state is then measured against the lower corner;
    // those the corners now imply (excess >= 0) say nothing more and go at the next prune.
    const auto s = std::size_t(b.index[0]);
    corner_[Eigen::Index(s)] = v / b.value[0];
    for (int id : by_state_[s]) {
      Point& p = points_[std::size_t(id)];
      p.excess = p.v - p.b.dot(corner_);
    }
    corner_changed_at_[s] = std::int64_t(change_log_.size());
    change_log_.push_back(-1);
    order_dirty_ = true;
    return;
  }
  if (const auto at = by_hash_.find(key); at != by_hash_.end()) {
    Point& p = points_[std::size_t(at->second)];
    const int id = at->second;
    if (p.b == b) {
      if (v < p.v) {
        p.v = v;
        p.excess = excess;
        change_log_.push_back(id);
        if (!order_dirty_) {  // moved to where its new excess sorts
          order_.erase(std::find(order_.begin(), order_.end(), id));
          insert_in_order(id);
        }
      }
      return;
    }
  }
  if (frozen_) return;
  points_.push_back(make_point(b, key, v, excess));
  entries_ += b.size();
  const int id = int(points_.size()) - 1;
  for (int s : b.index) by_state_[std::size_t(s)].push_back(id);
  by_hash_.emplace(key, id);
  change_log_.push_back(id);
  if (!order_dirty_) insert_in_order(id);
}

// A point into the order by excess, most negative first: what a full sort would give, without
// sorting every point again for each one added.
void UpperBound::insert_in_order(int id) {
  const double e = points_[std::size_t(id)].excess;
  const auto at = std::lower_bound(order_.begin(), order_.end(), e,
                                   [&](int x, double v) { return points_[std::size_t(x)].excess < v; });
  order_.insert(at, id);
}

void UpperBound::prune(Team* team) {
  // Any subset of points is still an upper bound; drop those the remaining ones imply, in order.
  // Fewer points interpolate no lower (a minimum over fewer), so a point all the others do not
  // imply is not implied by those that remain either: with a team, those are found first, side
  // by side, and only the others are tried in order. The same points go either way.
  std::vector<char> candidate(points_.size(), 1);
  if (team && team->size() > 1) {
    sort_for_readers();
    std::vector<Scratch> dense(std::size_t(team->size()));
    team->for_each(points_.size(), 16, [&](int k, std::size_t i) {
      candidate[i] = value_excluding(points_[i].b, dense[std::size_t(k)], i) <= points_[i].v + 1e-12;
    });
  }
  std::vector<char> removed(points_.size(), 0);
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (candidate[i] && value_excluding(points_[i].b, own_.dense, i, &removed) <= points_[i].v + 1e-12) removed[i] = 1;
  std::vector<Point> kept;
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (!removed[i]) kept.push_back(std::move(points_[i]));
  points_ = std::move(kept);
  entries_ = 0;
  for (const Point& p : points_) entries_ += p.b.size();
  reindex();
  forget_changes();  // the points have new ids: what the cache holds is measured afresh
}

void UpperBound::forget_changes() {
  change_log_.clear();
  corner_changed_at_.assign(corner_.size(), -1);
  ++epoch_;
}

}  // namespace aspectlab::pomdp
