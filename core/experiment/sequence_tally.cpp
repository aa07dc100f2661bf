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

namespace {

// Most trials first; ties by object, then by sequence, so that the order follows from the rows
// alone (and shards merged give the whole batch's order).
nlohmann::json in_order(std::map<std::pair<std::string, std::string>, int> counts) {
  std::vector<std::pair<std::pair<std::string, std::string>, int>> rows(counts.begin(), counts.end());
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [key, c] : rows) out.push_back({{"sequence", key.second}, {"object", key.first}, {"trials", c}});
  return out;
}

}  // namespace

nlohmann::json SequenceTally::to_json(const ObjectModel& m) const {
  std::map<std::pair<std::string, std::string>, int> counts;  // (object, sequence)
  for (const auto& [k, c] : counts_) counts[{m.objects[k.truth].name, written(m, k)}] += c;
  return in_order(std::move(counts));
}

nlohmann::json SequenceTally::merge_json(const nlohmann::json& rows) {
  std::map<std::pair<std::string, std::string>, int> counts;
  for (const nlohmann::json& r : rows)
    counts[{r.at("object").get<std::string>(), r.at("sequence").get<std::string>()}] += r.at("trials").get<int>();
  return in_order(std::move(counts));
}

}  // namespace aspectlab
