#include "core/pomdp/policy.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace aspectlab::pomdp {

using nlohmann::json;

AlphaVector::AlphaVector(const Eigen::VectorXf& dense)
    : num_states_(int(dense.size())),
      block_size_(std::max(1, int(dense.size()))),
      offset_{0},
      values_(dense.data(), dense.data() + dense.size()) {}

AlphaVector::AlphaVector(Values dense)
    : num_states_(int(dense.size())),
      block_size_(std::max(1, int(dense.size()))),
      offset_{0},
      values_(std::move(dense)) {}

AlphaVector::AlphaVector(int num_states, int block_size, float floor, const std::vector<int>& blocks, Values values)
    : num_states_(num_states),
      block_size_(block_size),
      floor_(floor),
      offset_(std::size_t((num_states + block_size - 1) / block_size), -1),
      values_(std::move(values)) {
  if (values_.size() != blocks.size() * std::size_t(block_size))
    throw std::invalid_argument("alpha vector: " + std::to_string(values_.size()) + " values for " +
                                std::to_string(blocks.size()) + " blocks of " + std::to_string(block_size));
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    if (blocks[k] < 0 || std::size_t(blocks[k]) >= offset_.size() || (k > 0 && blocks[k] <= blocks[k - 1]))
      throw std::invalid_argument("alpha vector: blocks must be ascending block numbers below " +
                                  std::to_string(offset_.size()));
    offset_[std::size_t(blocks[k])] = std::int32_t(k * std::size_t(block_size));
  }
}

namespace {

// b·v for W dense vectors at once, each sum in b's order: dot and highest_dot share it, so the
// interleaved sums are the same to the bit as one vector's.
template <std::size_t W>
void dense_dots(const float* const (&v)[W], const SparseVector& b, double (&sums)[W]) {
  for (double& s : sums) s = 0;
  for (std::size_t e = 0; e < b.index.size(); ++e) {
    const double p = b.value[e];
    const auto x = std::size_t(b.index[e]);
    for (std::size_t k = 0; k < W; ++k) sums[k] += p * double(v[k][x]);
  }
}

}  // namespace

// b's entries are sorted: the block changes rarely, so the division does too.
double AlphaVector::dot(const SparseVector& b) const {
  if (dense()) {
    const float* const v[1] = {values_.data()};
    double sum[1];
    dense_dots(v, b, sum);
    return sum[0];
  }
  if (!b.index.empty()) {  // a belief inside one block this vector does not cover: the floor
    const int first = b.index.front() / block_size_;
    if (b.index.back() / block_size_ == first && offset_[std::size_t(first)] < 0) {
      double mass = 0;
      for (const double p : b.value) mass += p;
      return mass * double(floor_);
    }
  }
  double s = 0;
  int block_end = -1, start = 0;
  const float* base = nullptr;
  for (std::size_t i = 0; i < b.index.size(); ++i) {
    const int x = b.index[i];
    if (x >= block_end) {
      const int block = x / block_size_;
      start = block * block_size_;
      block_end = start + block_size_;
      const std::int32_t at = offset_[std::size_t(block)];
      base = at < 0 ? nullptr : values_.data() + at;
    }
    s += b.value[i] * double(base ? base[x - start] : floor_);
  }
  return s;
}

std::vector<int> AlphaVector::blocks() const {
  std::vector<int> out;
  for (std::size_t k = 0; k < offset_.size(); ++k)
    if (offset_[k] >= 0) out.push_back(int(k));
  return out;
}

Eigen::VectorXf AlphaVector::to_dense() const {
  Eigen::VectorXf d(num_states_);
  for (int s = 0; s < num_states_; ++s) d[s] = (*this)[s];
  return d;
}

AlphaVector to_alpha(const Eigen::VectorXd& v) {
  Eigen::VectorXf out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out[i] = round_down(v[i]);
  return AlphaVector(out);
}

HighestDot highest_dot(const AlphaVector* first, std::size_t count, const SparseVector& b, double above) {
  HighestDot h{count, above};
  const auto consider = [&](std::size_t i, double v) {
    if (v > h.value) {
      h.value = v;
      h.offset = i;
    }
  };
  std::size_t i = 0;
  for (; i + 4 <= count; i += 4) {
    const AlphaVector* a = first + i;
    if (!(a[0].dense() && a[1].dense() && a[2].dense() && a[3].dense())) {
      for (std::size_t k = 0; k < 4; ++k) consider(i + k, a[k].dot(b));
      continue;
    }
    const float* const v[4] = {a[0].values().data(), a[1].values().data(), a[2].values().data(), a[3].values().data()};
    double sums[4];
    dense_dots(v, b, sums);
    for (std::size_t k = 0; k < 4; ++k) consider(i + k, sums[k]);
  }
  for (; i < count; ++i) consider(i, first[i].dot(b));
  return h;
}

std::size_t Policy::best(const SparseVector& b) const {
  const HighestDot h = highest_dot(alpha.data(), alpha.size(), b, -std::numeric_limits<double>::infinity());
  return h.offset < alpha.size() ? h.offset : 0;
}

json Policy::to_json() const {
  json vectors = json::array();
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    const AlphaVector& v = alpha[i];
    json j = {{"action", action[i]}, {"values", std::vector<double>(v.values().begin(), v.values().end())}};
    if (!v.dense()) {  // the blocks it covers; every other state has the floor
      j["block_size"] = v.block_size();
      j["blocks"] = v.blocks();
      j["floor"] = double(v.floor());
    }
    vectors.push_back(std::move(j));
  }
  // Marked: the values are the stored single-precision vectors (each entry rounded down, so a
  // lower bound stays one), written exactly; a reader needs no more precision than that.
  return {{"format", "aspectlab.policy/1"},
          {"states", num_states},
          {"value_precision", "float32, rounded down"},
          {"alpha_vectors", vectors}};
}

Policy Policy::from_json(const json& j) {
  auto fail = [](const std::string& field, const std::string& what) {
    throw std::invalid_argument("policy: " + field + ": " + what);
  };
  if (!j.is_object()) fail("(root)", "expected an object");
  if (j.value("format", "") != "aspectlab.policy/1") fail("format", "expected \"aspectlab.policy/1\"");
  if (!j.contains("states") || !j["states"].is_number_integer() || j["states"].get<int>() <= 0)
    fail("states", "expected a positive integer");
  if (!j.contains("alpha_vectors") || !j["alpha_vectors"].is_array()) fail("alpha_vectors", "expected an array");
  Policy p;
  p.num_states = j["states"];
  for (std::size_t i = 0; i < j["alpha_vectors"].size(); ++i) {
    const json& v = j["alpha_vectors"][i];
    const std::string at = "alpha_vectors[" + std::to_string(i) + "]";
    if (!v.is_object() || !v.contains("action") || !v["action"].is_number_integer())
      fail(at + ".action", "expected an integer");
    const bool blocked = v.contains("blocks");
    int block_size = p.num_states;
    std::vector<int> blocks{0};
    float floor = 0;
    if (blocked) {
      if (!v.contains("block_size") || !v["block_size"].is_number_integer() || v["block_size"].get<int>() <= 0 ||
          p.num_states % v["block_size"].get<int>() != 0)
        fail(at + ".block_size", "expected a positive divisor of states");
      if (!v["blocks"].is_array()) fail(at + ".blocks", "expected an array of block numbers");
      if (!v.contains("floor") || !v["floor"].is_number()) fail(at + ".floor", "expected a number");
      block_size = v["block_size"];
      blocks.clear();
      for (const json& b : v["blocks"]) {
        if (!b.is_number_integer()) fail(at + ".blocks", "expected integers");
        blocks.push_back(b);
      }
      floor = round_down(v["floor"].get<double>());
    }
    const std::size_t expected = blocks.size() * std::size_t(block_size);
    if (!v.contains("values") || !v["values"].is_array() || v["values"].size() != expected)
      fail(at + ".values", "expected " + std::to_string(expected) + " numbers");
    AlphaVector::Values values(expected);
    for (std::size_t k = 0; k < expected; ++k) {
      if (!v["values"][k].is_number()) fail(at + ".values[" + std::to_string(k) + "]", "expected a number");
      values[k] = round_down(v["values"][k].get<double>());
    }
    try {
      p.alpha.emplace_back(p.num_states, block_size, floor, blocks, std::move(values));
    } catch (const std::invalid_argument& e) { fail(at + ".blocks", e.what()); }
    p.action.push_back(v["action"]);
  }
  return p;
}

// With blocks, APPL's MOMDP form: vectorLength is the block size, numObsValue the number of
// blocks, and a vector is written once per block it covers (obsValue = the block); a dense one
// (the blind policies') once per block.
std::string Policy::to_appl_xml() const {
  int block_size = num_states;
  for (const AlphaVector& v : alpha)
    if (!v.dense()) block_size = v.block_size();
  for (const AlphaVector& v : alpha)
    if (!v.dense() && v.block_size() != block_size)
      throw std::invalid_argument("policy XML: vectors over blocks of different sizes");
  const int blocks = num_states / std::max(1, block_size);
  std::ostringstream x;
  x.precision(17);
  std::size_t count = 0;
  std::ostringstream body;
  body.precision(17);
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    const AlphaVector& v = alpha[i];
    const std::vector<int> covered = v.dense() ? std::vector<int>() : v.blocks();
    for (int k = 0; k < blocks; ++k) {
      if (!v.dense() && !std::binary_search(covered.begin(), covered.end(), k)) continue;
      body << "<Vector action=\"" << action[i] << "\" obsValue=\"" << k << "\">";
      for (int s = k * block_size; s < (k + 1) * block_size; ++s) body << v[s] << ' ';
      body << "</Vector>\n";
      ++count;
    }
  }
  x << "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n"
    << "<Policy version=\"0.1\" type=\"value\" model=\"aspectlab\" "
       "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" xsi:noNamespaceSchemaLocation=\"policyx.xsd\">\n"
    << "<AlphaVector vectorLength=\"" << block_size << "\" numObsValue=\"" << blocks << "\" numVectors=\"" << count
    << "\">\n"
    << body.str() << "</AlphaVector>\n</Policy>\n";
  return x.str();
}

namespace {

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = name + "=\"";
  const auto p = tag.find(key);
  if (p == std::string::npos)
    throw std::invalid_argument("policy XML: <" + tag.substr(0, tag.find(' ')) + "> has no " + name);
  const auto e = tag.find('"', p + key.size());
  return tag.substr(p + key.size(), e - p - key.size());
}

int to_int(const std::string& s, const char* what) {
  int v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size())
    throw std::invalid_argument(std::string("policy XML: bad ") + what + " '" + s + "'");
  return v;
}

}  // namespace

Policy Policy::from_appl_xml(const std::string& xml) {
  Policy p;
  const auto av = xml.find("<AlphaVector");
  if (av == std::string::npos) throw std::invalid_argument("policy XML: no <AlphaVector> element");
  const std::string head = xml.substr(av, xml.find('>', av) - av);
  const int length = to_int(attribute(head, "vectorLength"), "vectorLength");
  // The MOMDP form: one vector per fully observed value (obsValue), over the rest of the state.
  const int observed_values =
      head.find("numObsValue=\"") == std::string::npos ? 1 : to_int(attribute(head, "numObsValue"), "numObsValue");
  if (length <= 0 || observed_values <= 0 || std::int64_t(length) * observed_values > (1 << 30))
    throw std::invalid_argument("policy XML: bad vectorLength or numObsValue");
  p.num_states = length * observed_values;
  std::size_t pos = av;
  for (;;) {
    const auto dense = xml.find("<Vector", pos), sparse = xml.find("<SparseVector", pos);
    const auto start = std::min(dense, sparse);
    if (start == std::string::npos) break;
    const bool is_sparse = start == sparse;
    const auto tag_end = xml.find('>', start);
    const std::string tag = xml.substr(start + 1, tag_end - start - 1);
    const std::string close = is_sparse ? "</SparseVector>" : "</Vector>";
    const auto body_end = xml.find(close, tag_end);
    if (tag_end == std::string::npos || body_end == std::string::npos)
      throw std::invalid_argument("policy XML: unterminated vector");
    const std::string body = xml.substr(tag_end + 1, body_end - tag_end - 1);
    Eigen::VectorXd a = Eigen::VectorXd::Zero(length);
    std::istringstream in(body);
    if (is_sparse) {
      std::string rest = body;
      std::size_t e = 0;
      while ((e = rest.find("<Entry>")) != std::string::npos) {
        const auto ee = rest.find("</Entry>", e);
        std::istringstream entry(rest.substr(e + 7, ee - e - 7));
        int s;
        double v;
        if (!(entry >> s >> v) || s < 0 || s >= length) throw std::invalid_argument("policy XML: bad <Entry>");
        a[s] = v;
        rest = rest.substr(ee + 8);
      }
    } else {
      for (int s = 0; s < length; ++s)
        if (!(in >> a[s]))
          throw std::invalid_argument("policy XML: a <Vector> has fewer than " + std::to_string(length) + " values");
    }
    if (observed_values == 1) {
      p.alpha.push_back(to_alpha(a));
    } else {
      // Elsewhere than its block the vector must never be chosen: the lowest float.
      const int block = to_int(attribute(tag, "obsValue"), "obsValue");
      if (block < 0 || block >= observed_values) throw std::invalid_argument("policy XML: obsValue out of range");
      AlphaVector::Values values(static_cast<std::size_t>(length));
      for (int s = 0; s < length; ++s) values[std::size_t(s)] = round_down(a[s]);
      p.alpha.emplace_back(p.num_states, length, std::numeric_limits<float>::lowest(), std::vector<int>{block},
                           std::move(values));
    }
    p.action.push_back(to_int(attribute(tag, "action"), "action"));
    pos = body_end;
  }
  return p;
}

}  // namespace aspectlab::pomdp
