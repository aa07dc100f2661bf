#include "core/model/model_json.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "core/util/json_reader.hpp"

namespace aspectlab {
namespace {

using nlohmann::json;
constexpr double kSumTolerance = 1e-6;

// The name of an object, aspect or program: a non-empty string.
std::string read_name(const JsonReader& r, const std::string& field) {
  std::string s = r.string(field);
  if (s.empty()) r.invalid("expected a non-empty name", field);
  return s;
}

double read_probability(const JsonReader& r, const std::string& field) {
  const json& v = r.raw(field);
  if (!v.is_number()) r.fail("wrong_type", std::string("expected a probability (number), got ") + v.type_name(), field);
  const double p = v.get<double>();
  if (!std::isfinite(p) || p < 0.0 || p > 1.0) r.invalid("expected a probability in [0, 1], got " + v.dump(), field);
  return p;
}

void expect_sum_one(const JsonReader& r, double sum) {
  if (std::abs(sum - 1.0) > kSumTolerance) {
    std::ostringstream s;
    s << "probabilities sum to " << sum << ", expected 1 (within " << kSumTolerance << ")";
    r.invalid(s.str());
  }
}

// A name used as a key (a program, an aspect, an action) must be one the model declares.
template <class Index>
std::size_t resolve(const JsonReader& r, const Index& index, const std::string& name, const char* what) {
  auto i = index(name);
  if (!i) r.invalid(std::string("unknown ") + what + " '" + name + "'", name);
  return *i;
}

ObjectModel read_model(const JsonReader& r) {
  ObjectModel m;
  if (const std::string format = r.string("format"); format != kModelFormat)
    r.invalid("expected \"" + std::string(kModelFormat) + "\", got " + json(format).dump(), "format");
  m.name = read_name(r, "name");
  if (r.has("provenance")) {
    if (!r.raw("provenance").is_object()) r.fail("wrong_type", "expected an object", "provenance");
    m.provenance = r.raw("provenance");
  }
  m.description = r.string("description", "");

  if (r.count("programs") == 0) r.invalid("expected at least one program", "programs");
  for (std::size_t i = 0; i < r.count("programs"); ++i) {
    const JsonReader e = r.element("programs", i);
    Program p;
    p.name = read_name(e, "name");
    if (m.find_program(p.name)) e.invalid("duplicate program '" + p.name + "'", "name");
    const std::string kind = e.string("kind");
    if (kind != "visual" && kind != "manual")
      e.invalid("expected \"visual\" or \"manual\", got " + json(kind).dump(), "kind");
    p.kind = kind == "visual" ? ProgramKind::Visual : ProgramKind::Manual;
    e.done();
    m.programs.push_back(std::move(p));
  }

  if (r.count("aspects") == 0) r.invalid("expected at least one aspect", "aspects");
  for (std::size_t i = 0; i < r.count("aspects"); ++i) {
    const JsonReader e = r.element("aspects", i);
    Aspect a;
    a.name = read_name(e, "name");
    if (m.find_aspect(a.name)) e.invalid("duplicate aspect '" + a.name + "'", "name");
    const JsonReader p_plus = e.child("p_plus");
    a.p_plus.assign(m.num_programs(), -1.0);
    for (const std::string& program : p_plus.keys())
      a.p_plus[resolve(
          p_plus, [&](auto& n) { return m.find_program(n); }, program, "program")] = read_probability(p_plus, program);
    for (std::size_t p = 0; p < m.num_programs(); ++p)
      if (a.p_plus[p] < 0) p_plus.invalid("missing program '" + m.programs[p].name + "'");
    e.done();
    m.aspects.push_back(std::move(a));
  }

  if (r.count("objects") == 0) r.invalid("expected at least one object", "objects");
  const auto find_aspect = [&](auto& n) { return m.find_aspect(n); };
  for (std::size_t i = 0; i < r.count("objects"); ++i) {
    const JsonReader e = r.element("objects", i);
    ObjectClass o;
    o.name = read_name(e, "name");
    if (m.find_object(o.name)) e.invalid("duplicate object '" + o.name + "'", "name");

    const auto read_prior = [&](const JsonReader& prior) {
      std::vector<double> q(m.num_aspects(), 0.0);
      double sum = 0;
      for (const std::string& x : prior.keys())
        sum += q[resolve(prior, find_aspect, x, "aspect")] = read_probability(prior, x);
      expect_sum_one(prior, sum);
      return q;
    };
    o.prior = read_prior(e.child("prior"));
    if (e.has("prior_when_presented")) {
      const JsonReader by_region = e.child("prior_when_presented");
      for (const std::string& region : by_region.keys())
        o.prior_when_presented[region] = read_prior(by_region.child(region));
    }

    // Identity rows by default: an action leaves an aspect unchanged unless the file says otherwise.
    o.transition.assign(m.num_actions(), std::vector<TransitionRow>(m.num_aspects()));
    for (std::size_t a = 0; a < m.num_actions(); ++a)
      for (std::size_t x = 0; x < m.num_aspects(); ++x) o.transition[a][x] = {{x, 1.0}};
    if (e.has("transitions")) {
      const JsonReader t = e.child("transitions");
      for (const std::string& action : t.keys()) {
        const std::size_t a = resolve(
            t, [&](auto& n) { return m.find_program(n); }, action, "action");
        const JsonReader rows = t.child(action);
        for (const std::string& from : rows.keys()) {
          const std::size_t x = resolve(rows, find_aspect, from, "aspect");
          const JsonReader row_reader = rows.child(from);
          TransitionRow row;
          double rsum = 0;
          for (const std::string& to : row_reader.keys()) {
            const std::size_t y = resolve(row_reader, find_aspect, to, "aspect");
            const double p = read_probability(row_reader, to);
            rsum += p;
            if (p > 0) row.push_back({y, p});
          }
          expect_sum_one(row_reader, rsum);
          o.transition[a][x] = std::move(row);
        }
      }
    }
    e.done();
    m.objects.push_back(std::move(o));
  }
  r.done();
  return m;
}

}  // namespace

ModelError::ModelError(std::string source, std::string field, const std::string& message)
    : std::runtime_error(source + ": " + field + ": " + message),
      source_(std::move(source)),
      field_(std::move(field)) {}

ObjectModel model_from_json(const json& j, std::string_view source) {
  try {
    return read_model(JsonReader(j, std::string(source)));
  } catch (const JsonReadError& e) {
    throw ModelError(e.source(), e.path().empty() ? "(root)" : e.path(), e.message());
  }
}

json model_to_json(const ObjectModel& m) {
  json j;
  j["format"] = kModelFormat;
  j["name"] = m.name;
  if (!m.description.empty()) j["description"] = m.description;
  if (!m.provenance.is_null()) j["provenance"] = m.provenance;
  j["programs"] = json::array();
  for (const Program& p : m.programs) j["programs"].push_back({{"name", p.name}, {"kind", to_string(p.kind)}});
  j["aspects"] = json::array();
  for (const Aspect& a : m.aspects) {
    json pp = json::object();
    for (std::size_t p = 0; p < m.num_programs(); ++p) pp[m.programs[p].name] = a.p_plus[p];
    j["aspects"].push_back({{"name", a.name}, {"p_plus", pp}});
  }
  j["objects"] = json::array();
  const auto prior_json = [&](const std::vector<double>& q) {
    json prior = json::object();
    for (std::size_t x = 0; x < m.num_aspects(); ++x)
      if (q[x] > 0) prior[m.aspects[x].name] = q[x];
    return prior;
  };
  for (const ObjectClass& o : m.objects) {
    json transitions = json::object();
    for (std::size_t a = 0; a < m.num_actions(); ++a) {
      json rows = json::object();
      for (std::size_t x = 0; x < m.num_aspects(); ++x) {
        const TransitionRow& row = o.transition[a][x];
        if (row.size() == 1 && row[0].aspect == x && row[0].p == 1.0) continue;  // identity is the default
        json r = json::object();
        for (const Successor& s : row) r[m.aspects[s.aspect].name] = s.p;
        rows[m.aspects[x].name] = r;
      }
      if (!rows.empty()) transitions[m.programs[a].name] = rows;
    }
    json obj = {{"name", o.name}, {"prior", prior_json(o.prior)}};
    for (const auto& [region, q] : o.prior_when_presented) obj["prior_when_presented"][region] = prior_json(q);
    if (!transitions.empty()) obj["transitions"] = transitions;
    j["objects"].push_back(obj);
  }
  return j;
}

ObjectModel parse_model(std::string_view text, std::string_view source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // Turn the byte offset into LINE:COL so an editor can jump there.
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    std::string what = e.what();
    if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    throw ModelError(std::string(source) + ":" + std::to_string(line) + ":" + std::to_string(col), "(json)", what);
  }
  return model_from_json(j, source);
}

ObjectModel load_model(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ModelError(file.string(), "(file)", "cannot open for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_model(s.str(), file.string());
}

void save_model(const ObjectModel& m, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw ModelError(file.string(), "(file)", "cannot open for writing");
  out << model_to_json(m).dump(2) << '\n';
  if (!out) throw ModelError(file.string(), "(file)", "write failed");
}

}  // namespace aspectlab
