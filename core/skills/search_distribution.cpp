#include "core/skills/search_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aspectlab::skills {

SearchDistribution::SearchDistribution(std::array<double, 2> u, std::array<double, 2> v, int u_bins, int v_bins)
    : u_(u), v_(v), u_bins_(u_bins), v_bins_(v_bins), counts_(std::size_t(u_bins * v_bins), 1.0) {
  if (u_bins <= 0 || v_bins <= 0 || !(u[1] > u[0]) || !(v[1] > v[0]))
    throw std::invalid_argument("a search distribution needs ranges and bins");
}

std::array<double, 2> SearchDistribution::centre_of(int i, int j) const {
  return {u_[0] + (i + 0.5) * bin_width_u(), v_[0] + (j + 0.5) * bin_width_v()};
}

std::array<double, 2> SearchDistribution::sample(Rng& rng) const {
  std::discrete_distribution<std::size_t> bin(counts_.begin(), counts_.end());
  const std::size_t k = bin(rng);
  const int i = int(k) % u_bins_, j = int(k) / u_bins_;
  std::uniform_real_distribution<double> du(-0.5, 0.5);
  const auto c = centre_of(i, j);
  return {c[0] + du(rng) * bin_width_u(), c[1] + du(rng) * bin_width_v()};
}

void SearchDistribution::add(std::array<double, 2> u) {
  const int i = std::clamp(int((u[0] - u_[0]) / bin_width_u()), 0, u_bins_ - 1);
  const int j = std::clamp(int((u[1] - v_[0]) / bin_width_v()), 0, v_bins_ - 1);
  counts_[std::size_t(j * u_bins_ + i)] += 1.0;
  ++added_;
}

double SearchDistribution::mass_within(std::array<double, 2> centre, double radius, bool learned_only) const {
  double in = 0, total = 0;
  for (int j = 0; j < v_bins_; ++j)
    for (int i = 0; i < u_bins_; ++i) {
      const double c = counts_[std::size_t(j * u_bins_ + i)] - (learned_only ? 1.0 : 0.0);
      const auto x = centre_of(i, j);
      total += c;
      if (std::hypot(x[0] - centre[0], x[1] - centre[1]) <= radius) in += c;
    }
  return total > 0 ? in / total : 0.0;
}

nlohmann::json SearchDistribution::to_json() const {
  nlohmann::json rows = nlohmann::json::array();
  for (int j = 0; j < v_bins_; ++j) {
    nlohmann::json row = nlohmann::json::array();
    for (int i = 0; i < u_bins_; ++i) row.push_back(counts_[std::size_t(j * u_bins_ + i)]);
    rows.push_back(row);
  }
  return {{"u_range", u_},           {"v_range", v_}, {"bins", {u_bins_, v_bins_}}, {"prior_count_per_bin", 1.0},
          {"presentations", added_}, {"counts", rows}};
}

void SearchDistribution::restore(const nlohmann::json& j) {
  const auto bins = j.at("bins").get<std::array<int, 2>>();
  const auto rows = j.at("counts").get<std::vector<std::vector<double>>>();
  if (bins[0] != u_bins_ || bins[1] != v_bins_ || int(rows.size()) != v_bins_)
    throw std::invalid_argument("a search distribution of " + std::to_string(bins[0]) + "x" + std::to_string(bins[1]) +
                                " bins does not fit " + std::to_string(u_bins_) + "x" + std::to_string(v_bins_));
  std::vector<double> counts;
  for (const auto& row : rows) {
    if (int(row.size()) != u_bins_)
      throw std::invalid_argument("a row of the search distribution has the wrong length");
    counts.insert(counts.end(), row.begin(), row.end());
  }
  counts_ = std::move(counts);
  added_ = j.at("presentations").get<int>();
}

}  // namespace aspectlab::skills
