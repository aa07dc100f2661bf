#include "core/experiment/sequence_tally.hpp"

#include <algorithm>

#include "core/model/object_model.hpp"

namespace aspectlab {

void SequenceTally::add(const EpisodeResult& r) {
  const bool named = r.decided && r.named_by_planner;
  ++counts_[{r.truth, r.sequence, named ? std::ptrdiff_t(r.recognized) : -1}];
}

std::string SequenceTally::written(const ObjectModel& m, const Key& k) {
  std::string s;
  for (std::size_t a : k.actions) s += (s.empty() ? "" : " ") + m.programs[a].name;
  if (k.recognized >= 0) s += (s.empty() ? "" : " ") + ("RECOGNIZE-" + m.objects[std::size_t(k.recognized)].name);
  return s;
}

int SequenceTally::count(const ObjectModel& m, const std::string& sequence) const {
  int n = 0;
  for (const auto& [k, c] : counts_) n += written(m, k) == sequence ? c : 0;
  return n;
}

int SequenceTally::count(const ObjectModel& m, const std::string& sequence, std::size_t truth) const {
  int n = 0;
  for (const auto& [k, c] : counts_) n += k.truth == truth && written(m, k) == sequence ? c : 0;
  return n;
}

nlohmann::json SequenceTally::to_json(const ObjectModel& m) const {
  std::vector<std::pair<const Key*, int>> rows;
  for (const auto& [k, c] : counts_) rows.emplace_back(&k, c);
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [k, c] : rows)
    out.push_back({{"sequence", written(m, *k)}, {"object", m.objects[k->truth].name}, {"trials", c}});
  return out;
}

}  // namespace aspectlab
