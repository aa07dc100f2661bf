#include "core/model/aspect_learning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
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

double log_p(const Mixture& m, std::size_t k, const std::vector<int>& g) {
  double l = std::log(m.weight[k]);
  for (std::size_t j = 0; j < g.size(); ++j)
    if (g[j] >= 0) l += std::log(g[j] ? m.theta[k][j] : 1 - m.theta[k][j]);
  return l;
}

// Responsibilities r_nk of one record, by the log-sum-exp trick; returns its log likelihood.
double responsibilities(const Mixture& m, const std::vector<int>& g, std::vector<double>& r) {
  const std::size_t K = m.weight.size();
  r.resize(K);
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < K; ++k) top = std::max(top, r[k] = log_p(m, k, g));
  double sum = 0;
  for (double& v : r) sum += v = std::exp(v - top);
  for (double& v : r) v /= sum;
  return top + std::log(sum);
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
  std::vector<double> r;
  for (int it = 0; it < iterations; ++it) {
    std::vector<double> nk(std::size_t(K), 0.0);
    std::vector<std::vector<double>> plus(std::size_t(K), std::vector<double>(J, 0.0)),
        seen(std::size_t(K), std::vector<double>(J, 0.0));
    double ll = 0;
    for (const auto& g : data) {
      ll += responsibilities(m, g, r);
      for (std::size_t k = 0; k < std::size_t(K); ++k) {
        nk[k] += r[k];
        for (std::size_t j = 0; j < J; ++j)
          if (g[j] >= 0) {
            seen[k][j] += r[k];
            plus[k][j] += r[k] * g[j];
          }
      }
    }
    for (std::size_t k = 0; k < std::size_t(K); ++k) {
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

}  // namespace

LearnedModel learn_object_model(std::string name, std::vector<Program> programs, std::vector<std::string> objects,
                                const std::vector<InteractionRecord>& records, const AspectLearningOptions& o) {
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
    if (bic < best_bic) {
      best_bic = bic;
      best = std::move(kbest);
    }
  }
  // Keep the components that explain some records; their order is the aspects'.
  std::vector<std::size_t> keep;
  for (std::size_t k = 0; k < best.weight.size(); ++k)
    if (best.weight[k] * double(data.size()) >= 1.0) keep.push_back(k);
  const std::size_t X = keep.size();

  ObjectModel m;
  m.name = std::move(name);
  m.description = "learned from " + std::to_string(records.size()) + " observations by EM over a Bernoulli mixture (" +
                  std::to_string(X) + " aspects by BIC)";
  m.programs = std::move(programs);
  for (std::size_t i = 0; i < X; ++i)
    m.aspects.push_back({aspect_name(m.programs, best.theta[keep[i]], int(i)), best.theta[keep[i]]});
  Mixture kept;
  for (const std::size_t k : keep) {
    kept.weight.push_back(best.weight[k]);
    kept.theta.push_back(best.theta[k]);
  }
  // Expected counts of P(x | o) (first records of episodes) and P(x' | x, a, o) (consecutive ones).
  const std::size_t A = m.programs.size(), O = objects.size();
  std::vector<std::vector<double>> prior(O, std::vector<double>(X, o.dirichlet));
  std::vector<std::vector<std::vector<std::vector<double>>>> trans(
      O, std::vector<std::vector<std::vector<double>>>(
             A, std::vector<std::vector<double>>(X, std::vector<double>(X, 0.0))));
  std::vector<double> r, previous;
  for (std::size_t n = 0; n < records.size(); ++n) {
    const auto& rec = records[n];
    if (rec.object >= O) throw std::invalid_argument("a record names object " + std::to_string(rec.object));
    responsibilities(kept, rec.gamma, r);
    if (!rec.action) {
      for (std::size_t x = 0; x < X; ++x) prior[rec.object][x] += r[x];
    } else if (n > 0 && records[n - 1].episode == rec.episode) {
      for (std::size_t x = 0; x < X; ++x)
        for (std::size_t y = 0; y < X; ++y) trans[rec.object][*rec.action][x][y] += previous[x] * r[y];
    }
    previous = r;
  }
  for (std::size_t ob = 0; ob < O; ++ob) {
    ObjectClass c;
    c.name = objects[ob];
    double total = 0;
    for (double v : prior[ob]) total += v;
    for (double v : prior[ob]) c.prior.push_back(v / total);
    c.transition.assign(A, std::vector<TransitionRow>(X));
    for (std::size_t a = 0; a < A; ++a)
      for (std::size_t x = 0; x < X; ++x) {
        // Smoothed toward "nothing changes" where the data are thin: the pseudo-count sits on x.
        std::vector<double> row = trans[ob][a][x];
        row[x] += o.dirichlet;
        double sum = 0;
        for (double v : row) sum += v;
        for (std::size_t y = 0; y < X; ++y)
          if (row[y] / sum > 1e-4) c.transition[a][x].push_back({y, row[y] / sum});
        double kept_sum = 0;
        for (const auto& s : c.transition[a][x]) kept_sum += s.p;
        for (auto& s : c.transition[a][x]) s.p /= kept_sum;
      }
    m.objects.push_back(std::move(c));
  }
  out.model = std::move(m);
  out.aspects = int(X);
  out.bic = best_bic;
  return out;
}

}  // namespace aspectlab
