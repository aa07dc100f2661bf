#include "core/model/model_json.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace aspectlab {
namespace {

using nlohmann::json;
constexpr double kSumTolerance = 1e-6;

class Validator {
 public:
  explicit Validator(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw ModelError(source_, field, message);
  }

  const json& member(const json& obj, const std::string& path, const char* key) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(path.empty() ? key : path + "." + key, "missing required field");
    return *it;
  }

  void expect_object(const json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, std::string("expected an object, got ") + j.type_name());
  }
  void expect_array(const json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, std::string("expected an array, got ") + j.type_name());
  }
  std::string expect_name(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, std::string("expected a string, got ") + j.type_name());
    std::string s = j.get<std::string>();
    if (s.empty()) fail(path, "expected a non-empty name");
    return s;
  }
  double expect_probability(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, std::string("expected a probability (number), got ") + j.type_name());
    double p = j.get<double>();
    if (!std::isfinite(p) || p < 0.0 || p > 1.0) fail(path, "expected a probability in [0, 1], got " + j.dump());
    return p;
  }
  void only_fields(const json& obj, const std::string& path, std::initializer_list<const char*> allowed) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || it.key() == a;
      if (!ok) fail(path.empty() ? it.key() : path + "." + it.key(), "unknown field");
    }
  }
  void expect_sum_one(double sum, const std::string& path) const {
    if (std::abs(sum - 1.0) > kSumTolerance) {
      std::ostringstream s;
      s << "probabilities sum to " << sum << ", expected 1 (within " << kSumTolerance << ")";
      fail(path, s.str());
    }
  }

 private:
  std::string source_;
};

std::string at(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }
std::string key(const std::string& path, const std::string& k) { return path + "." + k; }

template <class Index>
std::size_t resolve(const Validator& v, const Index& index, const std::string& name, const std::string& path,
                    const char* what) {
  auto i = index(name);
  if (!i) v.fail(path, std::string("unknown ") + what + " '" + name + "'");
  return *i;
}

}  // namespace

ModelError::ModelError(std::string source, std::string field, const std::string& message)
    : std::runtime_error(source + ": " + field + ": " + message),
      source_(std::move(source)),
      field_(std::move(field)) {}

ObjectModel model_from_json(const json& j, std::string_view source) {
  Validator v(source);
  ObjectModel m;
  v.expect_object(j, "(root)");
  v.only_fields(j, "", {"format", "name", "description", "provenance", "programs", "aspects", "objects"});

  const json& format = v.member(j, "", "format");
  if (!format.is_string() || format.get<std::string>() != kModelFormat)
    v.fail("format", "expected \"" + std::string(kModelFormat) + "\", got " + format.dump());
  m.name = v.expect_name(v.member(j, "", "name"), "name");
  if (auto pv = j.find("provenance"); pv != j.end()) {
    if (!pv->is_object()) v.fail("provenance", "expected an object");
    m.provenance = *pv;
  }
  if (auto d = j.find("description"); d != j.end()) {
    if (!d->is_string()) v.fail("description", "expected a string");
    m.description = d->get<std::string>();
  }

  const json& programs = v.member(j, "", "programs");
  v.expect_array(programs, "programs");
  if (programs.empty()) v.fail("programs", "expected at least one program");
  for (std::size_t i = 0; i < programs.size(); ++i) {
    const std::string path = at("programs", i);
    v.expect_object(programs[i], path);
    v.only_fields(programs[i], path, {"name", "kind"});
    Program p;
    p.name = v.expect_name(v.member(programs[i], path, "name"), key(path, "name"));
    if (m.find_program(p.name)) v.fail(key(path, "name"), "duplicate program '" + p.name + "'");
    const json& kind = v.member(programs[i], path, "kind");
    if (kind == "visual")
      p.kind = ProgramKind::Visual;
    else if (kind == "manual")
      p.kind = ProgramKind::Manual;
    else
      v.fail(key(path, "kind"), "expected \"visual\" or \"manual\", got " + kind.dump());
    m.programs.push_back(std::move(p));
  }

  const json& aspects = v.member(j, "", "aspects");
  v.expect_array(aspects, "aspects");
  if (aspects.empty()) v.fail("aspects", "expected at least one aspect");
  for (std::size_t i = 0; i < aspects.size(); ++i) {
    const std::string path = at("aspects", i);
    v.expect_object(aspects[i], path);
    v.only_fields(aspects[i], path, {"name", "p_plus"});
    Aspect a;
    a.name = v.expect_name(v.member(aspects[i], path, "name"), key(path, "name"));
    if (m.find_aspect(a.name)) v.fail(key(path, "name"), "duplicate aspect '" + a.name + "'");
    const std::string pp = key(path, "p_plus");
    const json& p_plus = v.member(aspects[i], path, "p_plus");
    v.expect_object(p_plus, pp);
    a.p_plus.assign(m.num_programs(), -1.0);
    for (auto it = p_plus.begin(); it != p_plus.end(); ++it) {
      std::size_t prog = resolve(
          v, [&](auto& n) { return m.find_program(n); }, it.key(), key(pp, it.key()), "program");
      a.p_plus[prog] = v.expect_probability(it.value(), key(pp, it.key()));
    }
    for (std::size_t p = 0; p < m.num_programs(); ++p)
      if (a.p_plus[p] < 0) v.fail(pp, "missing program '" + m.programs[p].name + "'");
    m.aspects.push_back(std::move(a));
  }

  const json& objects = v.member(j, "", "objects");
  v.expect_array(objects, "objects");
  if (objects.empty()) v.fail("objects", "expected at least one object");
  auto find_aspect = [&](auto& n) { return m.find_aspect(n); };
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string path = at("objects", i);
    v.expect_object(objects[i], path);
    v.only_fields(objects[i], path, {"name", "prior", "transitions"});
    ObjectClass o;
    o.name = v.expect_name(v.member(objects[i], path, "name"), key(path, "name"));
    if (m.find_object(o.name)) v.fail(key(path, "name"), "duplicate object '" + o.name + "'");

    const std::string pr = key(path, "prior");
    const json& prior = v.member(objects[i], path, "prior");
    v.expect_object(prior, pr);
    o.prior.assign(m.num_aspects(), 0.0);
    double sum = 0;
    for (auto it = prior.begin(); it != prior.end(); ++it) {
      std::size_t x = resolve(v, find_aspect, it.key(), key(pr, it.key()), "aspect");
      sum += o.prior[x] = v.expect_probability(it.value(), key(pr, it.key()));
    }
    v.expect_sum_one(sum, pr);

    // Identity rows by default: an action leaves an aspect unchanged unless the file says otherwise.
    o.transition.assign(m.num_actions(), std::vector<TransitionRow>(m.num_aspects()));
    for (std::size_t a = 0; a < m.num_actions(); ++a)
      for (std::size_t x = 0; x < m.num_aspects(); ++x) o.transition[a][x] = {{x, 1.0}};
    if (auto t = objects[i].find("transitions"); t != objects[i].end()) {
      const std::string tp = key(path, "transitions");
      v.expect_object(*t, tp);
      for (auto ai = t->begin(); ai != t->end(); ++ai) {
        const std::string ap = key(tp, ai.key());
        std::size_t a = resolve(
            v, [&](auto& n) { return m.find_program(n); }, ai.key(), ap, "action");
        v.expect_object(ai.value(), ap);
        for (auto xi = ai->begin(); xi != ai->end(); ++xi) {
          const std::string xp = key(ap, xi.key());
          std::size_t x = resolve(v, find_aspect, xi.key(), xp, "aspect");
          v.expect_object(xi.value(), xp);
          TransitionRow row;
          double rsum = 0;
          for (auto yi = xi->begin(); yi != xi->end(); ++yi) {
            std::size_t y = resolve(v, find_aspect, yi.key(), key(xp, yi.key()), "aspect");
            double p = v.expect_probability(yi.value(), key(xp, yi.key()));
            rsum += p;
            if (p > 0) row.push_back({y, p});
          }
          v.expect_sum_one(rsum, xp);
          o.transition[a][x] = std::move(row);
        }
      }
    }
    m.objects.push_back(std::move(o));
  }
  return m;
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
  for (const ObjectClass& o : m.objects) {
    json prior = json::object();
    for (std::size_t x = 0; x < m.num_aspects(); ++x)
      if (o.prior[x] > 0) prior[m.aspects[x].name] = o.prior[x];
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
    json obj = {{"name", o.name}, {"prior", prior}};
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
