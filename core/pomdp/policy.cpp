#include "core/pomdp/policy.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace aspectlab::pomdp {

using nlohmann::json;

AlphaVector to_alpha(const Eigen::VectorXd& v) {
  AlphaVector out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    float f = float(v[i]);
    if (double(f) > v[i]) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    out[i] = f;
  }
  return out;
}

std::size_t Policy::best(const SparseVector& b) const {
  std::size_t best_i = 0;
  double best_v = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    const double v = b.dot(alpha[i]);
    if (v > best_v) {
      best_v = v;
      best_i = i;
    }
  }
  return best_i;
}

json Policy::to_json() const {
  json vectors = json::array();
  for (std::size_t i = 0; i < alpha.size(); ++i)
    vectors.push_back({{"action", action[i]}, {"values", std::vector<double>(alpha[i].data(), alpha[i].data() + alpha[i].size())}});
  // Marked: the values are the stored single-precision vectors (each entry rounded down, so a
  // lower bound stays one), written exactly; a reader needs no more precision than that.
  return {{"format", "aspectlab.policy/1"},
          {"states", num_states},
          {"value_precision", "float32, rounded down"},
          {"alpha_vectors", vectors}};
}

Policy Policy::from_json(const json& j) {
  auto fail = [](const std::string& field, const std::string& what) { throw std::invalid_argument("policy: " + field + ": " + what); };
  if (!j.is_object()) fail("(root)", "expected an object");
  if (j.value("format", "") != "aspectlab.policy/1") fail("format", "expected \"aspectlab.policy/1\"");
  if (!j.contains("states") || !j["states"].is_number_integer() || j["states"].get<int>() <= 0) fail("states", "expected a positive integer");
  if (!j.contains("alpha_vectors") || !j["alpha_vectors"].is_array()) fail("alpha_vectors", "expected an array");
  Policy p;
  p.num_states = j["states"];
  for (std::size_t i = 0; i < j["alpha_vectors"].size(); ++i) {
    const json& v = j["alpha_vectors"][i];
    const std::string at = "alpha_vectors[" + std::to_string(i) + "]";
    if (!v.is_object() || !v.contains("action") || !v["action"].is_number_integer()) fail(at + ".action", "expected an integer");
    if (!v.contains("values") || !v["values"].is_array() || int(v["values"].size()) != p.num_states)
      fail(at + ".values", "expected " + std::to_string(p.num_states) + " numbers");
    Eigen::VectorXd a(p.num_states);
    for (int s = 0; s < p.num_states; ++s) {
      if (!v["values"][std::size_t(s)].is_number()) fail(at + ".values[" + std::to_string(s) + "]", "expected a number");
      a[s] = v["values"][std::size_t(s)];
    }
    p.alpha.push_back(to_alpha(a));
    p.action.push_back(v["action"]);
  }
  return p;
}

std::string Policy::to_appl_xml() const {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n"
    << "<Policy version=\"0.1\" type=\"value\" model=\"aspectlab\" "
       "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" xsi:noNamespaceSchemaLocation=\"policyx.xsd\">\n"
    << "<AlphaVector vectorLength=\"" << num_states << "\" numObsValue=\"1\" numVectors=\"" << alpha.size() << "\">\n";
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    x << "<Vector action=\"" << action[i] << "\" obsValue=\"0\">";
    for (int s = 0; s < num_states; ++s) x << alpha[i][s] << ' ';
    x << "</Vector>\n";
  }
  x << "</AlphaVector>\n</Policy>\n";
  return x.str();
}

namespace {

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = name + "=\"";
  const auto p = tag.find(key);
  if (p == std::string::npos) throw std::invalid_argument("policy XML: <" + tag.substr(0, tag.find(' ')) + "> has no " + name);
  const auto e = tag.find('"', p + key.size());
  return tag.substr(p + key.size(), e - p - key.size());
}

int to_int(const std::string& s, const char* what) {
  int v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) throw std::invalid_argument(std::string("policy XML: bad ") + what + " '" + s + "'");
  return v;
}

}  // namespace

Policy Policy::from_appl_xml(const std::string& xml) {
  Policy p;
  const auto av = xml.find("<AlphaVector");
  if (av == std::string::npos) throw std::invalid_argument("policy XML: no <AlphaVector> element");
  const std::string head = xml.substr(av, xml.find('>', av) - av);
  p.num_states = to_int(attribute(head, "vectorLength"), "vectorLength");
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
    if (tag_end == std::string::npos || body_end == std::string::npos) throw std::invalid_argument("policy XML: unterminated vector");
    const std::string body = xml.substr(tag_end + 1, body_end - tag_end - 1);
    Eigen::VectorXd a = Eigen::VectorXd::Zero(p.num_states);
    std::istringstream in(body);
    if (is_sparse) {
      std::string rest = body;
      std::size_t e = 0;
      while ((e = rest.find("<Entry>")) != std::string::npos) {
        const auto ee = rest.find("</Entry>", e);
        std::istringstream entry(rest.substr(e + 7, ee - e - 7));
        int s;
        double v;
        if (!(entry >> s >> v) || s < 0 || s >= p.num_states) throw std::invalid_argument("policy XML: bad <Entry>");
        a[s] = v;
        rest = rest.substr(ee + 8);
      }
    } else {
      for (int s = 0; s < p.num_states; ++s)
        if (!(in >> a[s])) throw std::invalid_argument("policy XML: a <Vector> has fewer than " + std::to_string(p.num_states) + " values");
    }
    p.alpha.push_back(to_alpha(a));
    p.action.push_back(to_int(attribute(tag, "action"), "action"));
    pos = body_end;
  }
  return p;
}

}  // namespace aspectlab::pomdp
