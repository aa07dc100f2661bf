#include "core/model/aspect_learning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

#include "core/util/rng.hpp"

namespace aspectlab {
namespace {

struct Mixture {
  std::vector<double> weight;              // π_k
  std::vector<std::vector<double>> theta;  // θ_kj = p(γ_j = + | k)
  double log_likelihood = -std::numeric_limits<double>::infinity();
};

constexpr double kFloor = 1e-3;  // keeps θ off 0 and 1 so one odd reading never zeroes a likelihood

// The mixture's logarithms, taken once per EM iteration rather than once per record: the same
// values summed in the same order, so the same responsibilities, bit for bit.
struct MixtureLogs {
  std::vector<double> weight;                    // log π_k
  std::vector<std::vector<double>> plus, minus;  // log θ_kj, log (1 - θ_kj)
  explicit MixtureLogs(const Mixture& m) {
    for (std::size_t k = 0; k < m.weight.size(); ++k) {
      weight.push_back(std::log(m.weight[k]));
      plus.emplace_back();
      minus.emplace_back();
      for (const double t : m.theta[k]) {
        plus.back().push_back(std::log(t));
        minus.back().push_back(std::log(1 - t));
      }
    }
  }
};

double log_p(const MixtureLogs& m, std::size_t k, const std::vector<int>& g) {
  double l = m.weight[k];
  for (std::size_t j = 0; j < g.size(); ++j)
    if (g[j] >= 0) l += g[j] ? m.plus[k][j] : m.minus[k][j];
  return l;
}

// Responsibilities r_nk of one record, by the log-sum-exp trick; returns its log likelihood.
double responsibilities(const MixtureLogs& m, const std::vector<int>& g, std::vector<double>& r) {
  const std::size_t K = m.weight.size();
  r.resize(K);
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < K; ++k) top = std::max(top, r[k] = log_p(m, k, g));
  double sum = 0;
  for (double& v : r) sum += v = std::exp(v - top);
  for (double& v : r) v /= sum;
  return top + std::log(sum);
}

// EM from the mixture m's start, to convergence or `iterations`.
Mixture em(const std::vector<std::vector<int>>& data, Mixture m, int iterations) {
  const std::size_t K = m.weight.size(), J = m.theta.front().size();
  std::vector<double> r;
  for (int it = 0; it < iterations; ++it) {
    std::vector<double> nk(K, 0.0);
    std::vector<std::vector<double>> plus(K, std::vector<double>(J, 0.0)), seen(K, std::vector<double>(J, 0.0));
    double ll = 0;
    const MixtureLogs logs(m);
    for (const auto& g : data) {
      ll += responsibilities(logs, g, r);
      for (std::size_t k = 0; k < K; ++k) {
        nk[k] += r[k];
        for (std::size_t j = 0; j < J; ++j)
          if (g[j] >= 0) {
            seen[k][j] += r[k];
            plus[k][j] += r[k] * g[j];
          }
      }
    }
    for (std::size_t k = 0; k < K; ++k) {
      m.weight[k] = std::max(nk[k] / double(data.size()), 1e-9);
      for (std::size_t j = 0; j < J; ++j)  // Beta(1, 1) smoothing; unobserved stays 0.5
        m.theta[k][j] = std::clamp((plus[k][j] + 1) / (seen[k][j] + 2), kFloor, 1 - kFloor);
    }
    const bool converged = std::abs(ll - m.log_likelihood) < 1e-6 * std::abs(ll);
    m.log_likelihood = ll;
    if (converged) break;
  }
  return m;
}

// The snapshots of what is read at every observation (Sec. 3.1.1: the features simultaneously
// accessible), most frequent first: each pattern of the visual programs' states with the mean
// of every other program's readings among its records. A start for EM that no random draw
// beats to a small pattern seen often (the mallet held by its head, the arm hiding both hues).
std::vector<std::pair<std::vector<double>, int>> frequent_patterns(const std::vector<std::vector<int>>& data,
                                                                   const std::vector<Program>& programs) {
  const std::size_t J = programs.size();
  struct Tally {
    int count = 0;
    std::vector<double> plus, seen;
  };
  std::map<std::vector<int>, Tally> tally;
  for (const auto& g : data) {
    std::vector<int> key(J, -1);
    for (std::size_t j = 0; j < J; ++j)
      if (programs[j].kind == ProgramKind::Visual) key[j] = g[j];
    Tally& t = tally[key];
    t.plus.resize(J);
    t.seen.resize(J);
    ++t.count;
    for (std::size_t j = 0; j < J; ++j)
      if (key[j] < 0 && g[j] >= 0) {
        t.plus[j] += g[j];
        t.seen[j] += 1;
      }
  }
  std::vector<std::pair<const std::vector<int>*, const Tally*>> order;
  for (const auto& [key, t] : tally) order.emplace_back(&key, &t);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.second->count > b.second->count; });
  std::vector<std::pair<std::vector<double>, int>> out;
  for (const auto& [key, t] : order) {
    std::vector<double> theta(J);
    for (std::size_t j = 0; j < J; ++j)
      theta[j] = (*key)[j] >= 0 ? ((*key)[j] ? 0.9 : 0.1) : (t->plus[j] + 1) / (t->seen[j] + 2);
    out.emplace_back(theta, t->count);
  }
  return out;
}

Mixture fit(const std::vector<std::vector<int>>& data, std::size_t J, int K, int iterations, Rng& rng) {
  Mixture m;
  m.weight.assign(std::size_t(K), 1.0 / K);
  // Start from K records drawn apart (k-means++ style on the Hamming distance).
  std::vector<std::size_t> seeds{std::uniform_int_distribution<std::size_t>(0, data.size() - 1)(rng)};
  while (int(seeds.size()) < K) {
    std::vector<double> d(data.size());
    for (std::size_t n = 0; n < data.size(); ++n) {
      double best = 1e9;
      for (const std::size_t s : seeds) {
        double h = 0;
        for (std::size_t j = 0; j < J; ++j)
          if (data[n][j] >= 0 && data[s][j] >= 0) h += data[n][j] != data[s][j];
        best = std::min(best, h);
      }
      d[n] = best * best + 1e-6;
    }
    seeds.push_back(std::discrete_distribution<std::size_t>(d.begin(), d.end())(rng));
  }
  for (const std::size_t s : seeds) {
    std::vector<double> t(J);
    for (std::size_t j = 0; j < J; ++j) t[j] = data[s][j] < 0 ? 0.5 : (data[s][j] ? 0.9 : 0.1);
    m.theta.push_back(t);
  }
  return em(data, std::move(m), iterations);
}

std::string aspect_name(const std::vector<Program>& programs, const std::vector<double>& theta, int k) {
  std::string n = "x" + std::to_string(k) + ":";
  bool first = true;
  for (std::size_t j = 0; j < programs.size(); ++j)
    if (theta[j] >= 0.5) {
      n += (first ? "" : "+") + programs[j].name;
      first = false;
    }
  return first ? n + "nothing" : n;
}

std::size_t programs_count(const std::vector<Program>& p) { return p.size(); }

struct Hmm {
  std::vector<std::vector<double>> theta;                        // X × J
  std::vector<std::vector<double>> pi;                           // O × X
  std::vector<std::vector<std::vector<std::vector<double>>>> T;  // O × A × X × X
  double log_likelihood = -std::numeric_limits<double>::infinity();
};

Hmm init_hmm(const std::vector<std::vector<double>>& theta, std::size_t O, std::size_t A) {
  const std::size_t X = theta.size();
  Hmm h;
  h.theta = theta;
  h.pi.assign(O, std::vector<double>(X, 1.0 / double(X)));
  std::vector<std::vector<double>> row(X, std::vector<double>(X, 0.5 / double(X)));
  for (std::size_t x = 0; x < X; ++x) row[x][x] += 0.5;
  h.T.assign(O, std::vector<std::vector<std::vector<double>>>(A, row));
  return h;
}

// An aspect from which one action leads to two different aspects, each often (the crimper's
// "red seen": GRASP-red holds it in reach and fails when far), is really two aspects that look
// alike: split it so each copy has one outcome. The copies share the aspect's emissions, its
// other transitions and, halved, its prior and the transitions into it; Baum-Welch refines them.
Hmm split_by_outcome(const Hmm& h, double min_share, std::size_t max_aspects) {
  const std::size_t X = h.theta.size(), O = h.pi.size(), A = h.T.front().size();
  struct Split {
    std::size_t aspect, object, action, first, second;
  };
  // The most mixed aspect only: one split at a time, each judged on its own.
  std::vector<Split> splits;
  std::optional<Split> best;
  double best_share = min_share;
  for (std::size_t x = 0; x < X && X < max_aspects; ++x) {
    for (std::size_t ob = 0; ob < O; ++ob)
      for (std::size_t a = 0; a < A; ++a) {
        const auto& row = h.T[ob][a][x];
        std::vector<std::size_t> order(X);
        std::iota(order.begin(), order.end(), 0);
        std::partial_sort(order.begin(), order.begin() + 2, order.end(),
                          [&](std::size_t u, std::size_t v) { return row[u] > row[v]; });
        // weighted by how much of the object's start lies here, so rarely visited rows do not count
        const double share = std::min(row[order[0]], row[order[1]]) * std::min(1.0, 4 * h.pi[ob][x]);
        if (share > best_share) {
          best_share = share;
          best = Split{x, ob, a, order[0], order[1]};
        }
      }
  }
  if (best) splits.push_back(*best);
  if (splits.empty()) return h;
  Hmm g = h;
  for (const Split& sp : splits) {
    const std::size_t x = sp.aspect, copy = g.theta.size();
    g.theta.push_back(g.theta[x]);
    for (auto& p : g.pi) {
      p.push_back(p[x] / 2);
      p[x] /= 2;
    }
    for (auto& per_object : g.T)
      for (auto& per_action : per_object) {
        for (auto& row : per_action) {
          row.push_back(row[x] / 2);
          row[x] /= 2;
        }
        per_action.push_back(per_action[x]);
      }
    // each copy gets one of the two outcomes
    const auto one_outcome = [&](std::vector<double>& row, std::size_t to) {
      std::fill(row.begin(), row.end(), 0.05 / double(row.size()));
      row[to] += 0.95;
    };
    auto& rows = g.T[sp.object][sp.action];
    one_outcome(rows[x], sp.first);  // a self-loop of the copy stays on the copy
    one_outcome(rows[copy], sp.second == x ? copy : sp.second);
  }
  g.log_likelihood = -std::numeric_limits<double>::infinity();
  return g;
}

double emission(const std::vector<double>& theta, const std::vector<int>& g) {
  double l = 1;
  for (std::size_t j = 0; j < g.size(); ++j)
    if (g[j] >= 0) l *= g[j] ? theta[j] : 1 - theta[j];
  return l;
}

// The scaled forward and backward passes over one episode (its object known, actions given).
struct ForwardBackward {
  std::vector<std::vector<double>> alpha, beta, e;  // per step: α, β and the emission of each aspect
  double log_likelihood = 0;
};

ForwardBackward forward_backward(const std::vector<const InteractionRecord*>& ep, const Hmm& h) {
  const std::size_t X = h.theta.size(), n = ep.size(), ob = ep.front()->object;
  ForwardBackward fb;
  fb.alpha.assign(n, std::vector<double>(X));
  fb.beta.assign(n, std::vector<double>(X, 1.0));
  fb.e.assign(n, std::vector<double>(X));
  auto &alpha = fb.alpha, &beta = fb.beta, &e = fb.e;
  std::vector<double> scale(n);
  for (std::size_t t = 0; t < n; ++t)
    for (std::size_t x = 0; x < X; ++x) e[t][x] = emission(h.theta[x], ep[t]->gamma);
  for (std::size_t t = 0; t < n; ++t) {
    double s = 0;
    for (std::size_t y = 0; y < X; ++y) {
      double v = 0;
      if (t == 0 || !ep[t]->action) {
        v = h.pi[ob][y];
      } else {
        for (std::size_t x = 0; x < X; ++x) v += alpha[t - 1][x] * h.T[ob][*ep[t]->action][x][y];
      }
      s += alpha[t][y] = v * e[t][y];
    }
    scale[t] = s > 0 ? s : 1e-300;
    for (double& v : alpha[t]) v /= scale[t];
    fb.log_likelihood += std::log(scale[t]);
  }
  for (std::size_t t = n - 1; t-- > 0;) {
    if (!ep[t + 1]->action) continue;
    const auto& Ta = h.T[ob][*ep[t + 1]->action];
    for (std::size_t x = 0; x < X; ++x) {
      double v = 0;
      for (std::size_t y = 0; y < X; ++y) v += Ta[x][y] * e[t + 1][y] * beta[t + 1][y];
      beta[t][x] = v / scale[t + 1];
    }
  }
  return fb;
}

// Baum-Welch over the episodes (object known, actions given), scaled forward-backward.
Hmm baum_welch(const std::vector<std::vector<const InteractionRecord*>>& episodes, Hmm h,
               const AspectLearningOptions& o) {
  const std::size_t X = h.theta.size(), J = h.theta.front().size(), O = h.pi.size(), A = h.T.front().size();
  for (int it = 0; it < 60; ++it) {
    std::vector<std::vector<double>> plus(X, std::vector<double>(J, 0)), seen(X, std::vector<double>(J, 0));
    std::vector<std::vector<double>> pi(O, std::vector<double>(X, o.dirichlet));
    auto T = std::vector<std::vector<std::vector<std::vector<double>>>>(
        O, std::vector<std::vector<std::vector<double>>>(
               A, std::vector<std::vector<double>>(X, std::vector<double>(X, 0))));
    for (std::size_t ob = 0; ob < O; ++ob)
      for (std::size_t a = 0; a < A; ++a)
        for (std::size_t x = 0; x < X; ++x) T[ob][a][x][x] = o.dirichlet;  // smoothed toward "nothing changes"
    double ll = 0;
    for (const auto& ep : episodes) {
      const std::size_t n = ep.size(), ob = ep.front()->object;
      const ForwardBackward fb = forward_backward(ep, h);
      const auto &alpha = fb.alpha, &beta = fb.beta, &e = fb.e;
      ll += fb.log_likelihood;
      for (std::size_t t = 0; t < n; ++t) {
        double z = 0;
        std::vector<double> g(X);
        for (std::size_t x = 0; x < X; ++x) z += g[x] = alpha[t][x] * beta[t][x];
        for (std::size_t x = 0; x < X; ++x) {
          g[x] /= z;
          for (std::size_t j = 0; j < J; ++j)
            if (ep[t]->gamma[j] >= 0) {
              seen[x][j] += g[x];
              plus[x][j] += g[x] * ep[t]->gamma[j];
            }
          if (t == 0) pi[ob][x] += g[x];
        }
        if (t + 1 < n && ep[t + 1]->action) {
          const std::size_t a = *ep[t + 1]->action;
          double zx = 0;
          std::vector<std::vector<double>> xi(X, std::vector<double>(X));
          for (std::size_t x = 0; x < X; ++x)
            for (std::size_t y = 0; y < X; ++y)
              zx += xi[x][y] = alpha[t][x] * h.T[ob][a][x][y] * e[t + 1][y] * beta[t + 1][y];
          for (std::size_t x = 0; x < X; ++x)
            for (std::size_t y = 0; y < X; ++y) T[ob][a][x][y] += xi[x][y] / zx;
        }
      }
    }
    for (std::size_t x = 0; x < X; ++x)
      for (std::size_t j = 0; j < J; ++j)
        h.theta[x][j] = std::clamp((plus[x][j] + 1) / (seen[x][j] + 2), kFloor, 1 - kFloor);
    for (std::size_t ob = 0; ob < O; ++ob) {
      double s = 0;
      for (double v : pi[ob]) s += v;
      for (std::size_t x = 0; x < X; ++x) h.pi[ob][x] = pi[ob][x] / s;
      for (std::size_t a = 0; a < A; ++a)
        for (std::size_t x = 0; x < X; ++x) {
          double r = 0;
          for (double v : T[ob][a][x]) r += v;
          for (std::size_t y = 0; y < X; ++y) h.T[ob][a][x][y] = T[ob][a][x][y] / r;
        }
    }
    const bool converged = std::abs(ll - h.log_likelihood) < 1e-7 * std::abs(ll);
    h.log_likelihood = ll;
    if (converged) break;
  }
  return h;
}

// BIC of a fitted HMM: its emissions, priors, and the transitions it uses (cells above 0.01 past
// the first of each row; a row never acted on keeps its smoothing's self-loop and counts none).
double hmm_bic(const Hmm& h, double log_n) {
  const std::size_t X = h.theta.size(), J = h.theta.front().size();
  double k = double(X * J) + double(h.pi.size()) * double(X - 1);
  for (const auto& per_object : h.T)
    for (const auto& per_action : per_object)
      for (const auto& row : per_action) {
        int used = 0;
        for (const double p : row) used += p > 0.01;
        k += std::max(0, used - 1);
      }
  return -2 * h.log_likelihood + k * log_n;
}

}  // namespace

LearnedModel learn_object_model(std::string name, std::vector<Program> programs_, std::vector<std::string> objects,
                                const std::vector<InteractionRecord>& records, const AspectLearningOptions& o) {
  const std::vector<Program>& programs = programs_;
  if (records.empty()) throw std::invalid_argument("no interaction records to learn from");
  const std::size_t J = programs.size();
  std::vector<std::vector<int>> data;
  for (const auto& r : records) {
    if (r.gamma.size() != J) throw std::invalid_argument("a record has the wrong number of program states");
    data.push_back(r.gamma);
  }
  Rng rng(o.seed);
  LearnedModel out;
  Mixture best;
  double best_bic = std::numeric_limits<double>::infinity();
  for (int K = o.min_aspects; K <= o.max_aspects; ++K) {
    Mixture kbest;
    for (int restart = 0; restart < o.restarts; ++restart) {
      Mixture m = fit(data, J, K, o.iterations, rng);
      if (m.log_likelihood > kbest.log_likelihood) kbest = std::move(m);
    }
    const double params = double(K - 1) + double(K) * double(J);
    const double bic = -2 * kbest.log_likelihood + params * std::log(double(data.size()));
    out.bic_by_k.emplace_back(K, bic);
    if (o.progress) o.progress("aspects " + std::to_string(K) + ": BIC " + std::to_string(bic));
    if (o.on_bic) o.on_bic(K, bic);
    if (bic < best_bic) {
      best_bic = bic;
      best = std::move(kbest);
    }
  }
  // An HMM over each episode refines the mixture: a manual program's reading tells apart aspects
  // that look alike (a near and a far box), and the episode carries that evidence from step to
  // step. Each component whose manual readings are mixed is split in two (one succeeding, one
  // failing), Baum-Welch fits emissions, P(x | o) and P(x' | x, a, o) together, and the split is
  // kept when the emission part of BIC says so; splitting repeats while it is kept.
  const std::size_t A = programs_count(programs_), O = objects.size();
  std::vector<std::vector<const InteractionRecord*>> episodes;
  for (const auto& r : records) {
    if (r.object >= O) throw std::invalid_argument("a record names object " + std::to_string(r.object));
    if (episodes.empty() || episodes.back().front()->episode != r.episode) episodes.emplace_back();
    episodes.back().push_back(&r);
  }
  std::vector<std::vector<double>> theta;
  for (std::size_t k = 0; k < best.weight.size(); ++k)
    if (best.weight[k] * double(data.size()) >= 1.0) theta.push_back(best.theta[k]);
  // Split again while it pays: an aspect split once may still hide another manual distinction,
  // in what its programs read (emissions) or in what an action does from it (outcomes).
  // BIC's penalty: a split by readings adds an aspect's J emission parameters; a split by
  // outcomes copies the emissions and makes the mixed row deterministic on each copy, so what is
  // free is where the aspect's mass goes — one parameter.
  const double log_n = std::log(double(data.size()));
  const auto refine = [&](const std::vector<std::vector<double>>& start, const std::string& from) {
    Hmm chosen = baum_welch(episodes, init_hmm(start, O, A), o);
    const auto accept = [&](Hmm candidate, const char* why, double penalty) {
      const std::size_t before = chosen.theta.size(), after = candidate.theta.size();
      if (after == before) return false;
      Hmm refined = baum_welch(episodes, std::move(candidate), o);
      if (o.progress)
        o.progress(from + ": split by " + std::string(why) + " " + std::to_string(before) + " -> " +
                   std::to_string(after) + " aspects: log likelihood " + std::to_string(chosen.log_likelihood) +
                   " -> " + std::to_string(refined.log_likelihood));
      if (refined.log_likelihood - chosen.log_likelihood <= penalty * double(after - before)) return false;
      chosen = std::move(refined);
      return true;
    };
    while (chosen.theta.size() < std::size_t(o.max_aspects)) {
      std::vector<std::vector<double>> split;
      for (const auto& t : chosen.theta) {
        bool mixed = false;
        std::vector<double> hi = t, lo = t;
        for (std::size_t j = 0; j < J; ++j)
          if (programs_[j].kind == ProgramKind::Manual && t[j] > 0.2 && t[j] < 0.8) {
            mixed = true;
            hi[j] = 0.9;
            lo[j] = 0.1;
          }
        split.push_back(hi);
        if (mixed && split.size() < std::size_t(o.max_aspects)) split.push_back(lo);
      }
      if (accept(init_hmm(split, O, A), "readings", 0.5 * double(J) * log_n)) continue;
      if (!accept(split_by_outcome(chosen, 0.15, std::size_t(o.max_aspects)), "outcomes", 0.5 * log_n)) break;
    }
    return chosen;
  };
  // Two starts, each refined: the mixture's components, and the snapshots of what is read at
  // every observation seen at least min_count times. The mixture judges records one at a time,
  // so it may pool snapshots that only the sequence tells apart (what an action does from them);
  // the HMM's own BIC, counting the transitions it uses, chooses between the two.
  Hmm chosen = refine(theta, "mixture");
  std::string start = "a Bernoulli mixture by EM (" + std::to_string(theta.size()) + " components by BIC)";
  const double chosen_bic = hmm_bic(chosen, log_n);
  std::vector<std::vector<double>> snapshots;
  const auto patterns = frequent_patterns(data, programs);
  const int min_count = std::max(5, int(0.005 * double(data.size())));
  for (const auto& [t, count] : patterns)
    if (count >= min_count && snapshots.size() < std::size_t(o.max_aspects)) snapshots.push_back(t);
  if (snapshots.size() >= 2) {
    Hmm from_snapshots = refine(snapshots, "snapshots");
    const double bic = hmm_bic(from_snapshots, log_n);
    if (o.progress)
      o.progress("BIC of the refined model: from the mixture " + std::to_string(chosen_bic) + " (" +
                 std::to_string(chosen.theta.size()) + " aspects), from the snapshots " + std::to_string(bic) + " (" +
                 std::to_string(from_snapshots.theta.size()) + " aspects)");
    if (bic < chosen_bic) {
      chosen = std::move(from_snapshots);
      start = std::to_string(snapshots.size()) +
              " snapshots of the visual programs (the HMM's BIC preferred them to a " + std::to_string(theta.size()) +
              "-component mixture)";
    }
  }
  const std::size_t X = chosen.theta.size();

  ObjectModel m;
  m.name = std::move(name);
  m.description = "learned from " + std::to_string(records.size()) + " observations: " + start +
                  ", refined by Baum-Welch over the episodes to " + std::to_string(X) + " aspects";
  m.programs = std::move(programs_);
  for (std::size_t i = 0; i < X; ++i)
    m.aspects.push_back({aspect_name(m.programs, chosen.theta[i], int(i)), chosen.theta[i]});
  // P(x | o, presented in r): the smoothed posterior of each episode's first aspect, given all it
  // saw, over the episodes presented in r (where the start looks alike, what followed tells).
  std::vector<std::map<std::string, std::vector<double>>> presented_priors(O);
  for (const auto& ep : episodes) {
    const std::string& region = ep.front()->presented;
    if (region.empty()) continue;
    const ForwardBackward fb = forward_backward(ep, chosen);
    std::vector<double>& q = presented_priors[ep.front()->object][region];
    // A pseudo-count of o.dirichlet in all, not per aspect: at 0.5 an aspect, the two boxes' 14
    // aspects were 7 pseudo-episodes against some 60 of a region's, so in the model world 2% of one
    // box's trials began in aspects only the other shows (its discriminating tag in view), and the
    // POMDP recognised the other at once: its 4 errors in 200 trials.
    if (q.empty()) q.assign(X, o.dirichlet / double(X));
    double z = 0;
    for (std::size_t x = 0; x < X; ++x) z += fb.alpha[0][x] * fb.beta[0][x];
    for (std::size_t x = 0; x < X; ++x) q[x] += fb.alpha[0][x] * fb.beta[0][x] / z;
  }
  for (auto& by_region : presented_priors)
    for (auto& [region, q] : by_region) {
      double z = 0;
      for (const double v : q) z += v;
      for (double& v : q) v /= z;
    }
  for (std::size_t ob = 0; ob < O; ++ob) {
    ObjectClass c;
    c.name = objects[ob];
    c.prior = chosen.pi[ob];
    c.prior_when_presented = std::move(presented_priors[ob]);
    c.transition.assign(A, std::vector<TransitionRow>(X));
    for (std::size_t a2 = 0; a2 < A; ++a2)
      for (std::size_t x = 0; x < X; ++x) {
        double sum = 0;
        for (std::size_t y = 0; y < X; ++y)
          if (chosen.T[ob][a2][x][y] > 1e-4) {
            c.transition[a2][x].push_back({y, chosen.T[ob][a2][x][y]});
            sum += chosen.T[ob][a2][x][y];
          }
        for (auto& succ : c.transition[a2][x]) succ.p /= sum;
      }
    m.objects.push_back(std::move(c));
  }
  out.model = std::move(m);
  out.aspects = int(X);
  out.bic = best_bic;
  return out;
}

}  // namespace aspectlab
