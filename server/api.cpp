#include "server/api.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "app/experiment_shards.hpp"
#include "app/model_source.hpp"
#include "app/sweep.hpp"
#include "core/model/atg.hpp"
#include "core/model/model_json.hpp"
#include "core/plan/planner_registry.hpp"
#include "server/experiment_task.hpp"
#include "server/problem.hpp"
#include "server/recognize_task.hpp"
#include "server/trial_messages.hpp"
#include "server/wire_json.hpp"

namespace aspectlab::server {

using namespace app;  // the application layer: catalog, worlds, policies, versions

using nlohmann::json;

namespace {

using Params = std::map<std::string, std::string>;
using Query = std::vector<std::pair<std::string, std::string>>;

HttpResponse json_response(int status, const json& body) {
  HttpResponse r;
  r.status = status;
  r.body = wire_json(body);
  return r;
}

std::int64_t parse_id(const std::string& s, const char* what) {
  if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string::npos)
    throw ApiError(404, "not_found", std::string("no ") + what + " '" + s + "'");
  return std::stoll(s);
}

// Query parameters: unknown names and repeats are refused, so a typo never goes unnoticed.
class QueryParams {
 public:
  QueryParams(const Query& q, std::set<std::string> allowed) {
    for (const auto& [k, v] : q) {
      if (!allowed.count(k))
        throw ApiError(400, "unknown_parameter", "query parameter '" + k + "' is not accepted here");
      if (v.empty())  // "?planner=" filters on nothing: say so rather than match no trial
        throw ApiError(400, "invalid_parameter", "query parameter '" + k + "' is empty");
      if (!values_.emplace(k, v).second)
        throw ApiError(400, "invalid_parameter", "query parameter '" + k + "' is repeated");
    }
  }
  std::optional<std::string> get(const std::string& k) const {
    auto it = values_.find(k);
    return it == values_.end() ? std::nullopt : std::optional(it->second);
  }
  int integer(const std::string& k, int lo, int hi, int dflt) const {
    auto v = get(k);
    if (!v) return dflt;
    if (v->empty() || v->size() > 9 || v->find_first_not_of("0123456789") != std::string::npos || std::stoi(*v) < lo ||
        std::stoi(*v) > hi)
      throw ApiError(400, "invalid_parameter",
                     "query parameter '" + k + "' must be an integer in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "], got '" + *v + "'");
    return std::stoi(*v);
  }

 private:
  std::map<std::string, std::string> values_;
};

// Built by moving the record's JSON in, not copying it: a page of trials is mostly that.
json trial_json(db::TrialRecord t) {
  auto opt = [](const auto& o) { return o ? json(*o) : json(nullptr); };
  const std::string self = "/api/v1/trials/" + std::to_string(t.id);
  json j = json::object();
  j["id"] = t.id;
  j["experiment_id"] = opt(t.experiment_id);
  j["model_id"] = opt(t.model_id);
  j["scenario"] = std::move(t.scenario);
  j["planner"] = std::move(t.planner);
  j["parameters"] = std::move(t.parameters);
  j["root_seed"] = t.root_seed;
  j["root_seed_text"] = std::to_string(t.root_seed);  // exact where JSON numbers are doubles (JS)
  j["git_version"] = std::move(t.git_version);
  j["host"] = std::move(t.host);
  j["status"] = db::to_string(t.status);
  j["status_detail"] = opt(t.status_detail);
  j["started_at"] = std::move(t.started_at);
  j["ended_at"] = opt(t.ended_at);
  j["result"] = std::move(t.result);
  j["steps"] = t.step_count;
  j["links"] = {{"self", self}, {"steps", self + "/steps"}, {"messages", self + "/messages"}};
  return j;
}

json experiment_json(db::Store& store, db::ExperimentRecord e) {
  const std::string self = "/api/v1/experiments/" + std::to_string(e.id);
  json shards = app::shard_report(store, e);
  return {{"id", e.id},
          {"key", e.key ? json(*e.key) : json(nullptr)},
          {"shards", std::move(shards)},
          {"name", std::move(e.name)},
          {"parameters", std::move(e.parameters)},
          {"status", db::to_string(e.status)},
          {"summary", std::move(e.summary)},
          {"created_at", std::move(e.created_at)},
          {"ended_at", e.ended_at ? json(*e.ended_at) : json(nullptr)},
          {"trials", e.trial_count},
          {"links", {{"self", self}, {"trials", "/api/v1/trials?experiment_id=" + std::to_string(e.id)}}}};
}

json model_summary_json(const db::ModelRecord& m) {
  return {{"id", m.id}, {"name", m.name}, {"version", m.version}, {"source", m.source}, {"created_at", m.created_at}};
}

json task_json(const TaskInfo& t) {
  json j = t.to_json();
  j["links"] = {{"self", "/api/v1/tasks/" + std::to_string(t.id)}};
  if (t.trial_id) j["links"]["trial"] = "/api/v1/trials/" + std::to_string(*t.trial_id);
  return j;
}

// A route pattern's segments: literal, or {name} with an optional ":verb" suffix.
bool match(const std::string& pattern, const std::string& path, Params& out) {
  auto split = [](const std::string& s) {
    std::vector<std::string> parts;
    std::stringstream ss(s);
    std::string p;
    while (std::getline(ss, p, '/')) parts.push_back(p);
    return parts;
  };
  const auto ps = split(pattern), xs = split(path);
  if (ps.size() != xs.size()) return false;
  Params params;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const std::string& p = ps[i];
    if (p.size() > 1 && p.front() == '{') {
      const auto close = p.find('}');
      const std::string name = p.substr(1, close - 1), suffix = p.substr(close + 1);
      const std::string& x = xs[i];
      if (x.size() <= suffix.size() || x.compare(x.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
      const std::string value = x.substr(0, x.size() - suffix.size());
      if (value.find(':') != std::string::npos) return false;
      params[name] = value;
    } else if (p != xs[i]) {
      return false;
    }
  }
  out = std::move(params);
  return true;
}

// ------------------------------------------------------------------ handlers
struct Call {
  const HttpRequest& req;
  const ParsedTarget& target;
  const Params& params;
};

HttpResponse get_health(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  return json_response(200, {{"status", "ok"},
                             {"version", git_version()},
                             {"schema_version", d.store.schema_version()},
                             {"scenarios", d.catalog.names()}});
}

HttpResponse get_openapi(const ApiDeps&, const Call&) {
  HttpResponse r;
  r.body = Api::openapi_document();
  return r;
}

HttpResponse list_scenarios(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  json list = json::array();
  for (const Scenario& s : d.catalog.scenarios()) {
    json objects = json::array(), actions = json::array();
    for (const auto& o : s.model->objects) objects.push_back(o.name);
    for (const auto& p : s.model->programs) actions.push_back({{"name", p.name}, {"kind", to_string(p.kind)}});
    list.push_back({{"name", s.name},
                    {"description", s.model->description},
                    {"model_id", s.model_id},
                    {"objects", objects},
                    {"actions", actions},
                    {"aspects", s.model->num_aspects()},
                    {"worlds", s.scene ? json{"model", "sim"} : json{"model"}}});
  }
  return json_response(200, {{"scenarios", list}});
}

HttpResponse list_planners(const ApiDeps&, const Call& c) {
  QueryParams(c.target.query, {});
  auto list = [](const std::vector<NamedEntry>& v) {
    json a = json::array();
    for (const NamedEntry& e : v) a.push_back({{"name", e.name}, {"description", e.description}});
    return a;
  };
  return json_response(200, {{"planners", list(planner_names())}, {"filters", list(filter_names())}});
}

HttpResponse list_tasks(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  json list = json::array();
  for (const TaskInfo& t : d.tasks.list()) list.push_back(task_json(t));
  return json_response(200, {{"tasks", list}});
}

struct ParsedTask {
  std::string kind;
  json request;  // as stored: every field resolved (the seed drawn)
  TaskBody body;
};

// A task body of a POST, or of a stored request run again after a restart.
ParsedTask parse_task(const ApiDeps& d, const json& body) {
  auto kind = body.find("kind");
  if (kind == body.end()) throw ApiError(422, "missing_field", "field 'kind' is required", "/kind");
  if (!kind->is_string()) throw ApiError(422, "wrong_type", "field 'kind' must be a string", "/kind");
  if (*kind == "experiment") {
    ExperimentRequest er = parse_experiment_request(body);
    if (const auto model = er.parameters.find("model"); model != er.parameters.end() && model->is_string()) try {
        app::resolve_model(model->get<std::string>(), d.data_dir.string(), &d.store);
      } catch (const std::exception&) {  // refused now, not a task that fails with a 500 later
        throw ApiError(422, "unknown_model",
                       "no model '" + model->get<std::string>() +
                           "': not a name under data/models or data/models/baselines, nor a stored model id",
                       "/model");
      }
    json request = er.to_json();
    return {"experiment", std::move(request), make_experiment_task(std::move(er), d.store, d.data_dir)};
  }
  if (*kind != "recognize")
    throw ApiError(422, "unknown_kind", "no task kind " + kind->dump() + "; known: recognize, experiment", "/kind");
  RecognizeRequest rr = parse_recognize_request(body, d.catalog);
  const Scenario& scenario = *d.catalog.find(rr.scenario);
  json request = rr.to_json();
  return {"recognize", std::move(request), make_recognize_task(std::move(rr), scenario, d.store, d.hub)};
}

HttpResponse create_task(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  const std::string ct = c.req.header("content-type");
  if (!is_json_media_type(ct))
    throw ApiError(415, "unsupported_media_type",
                   "Content-Type must be application/json, got '" + (ct.empty() ? "(none)" : ct) + "'");
  // A NUL ends the JSON text for the parser, which would take what follows it unread.
  if (c.req.body.find('\0') != std::string::npos)
    throw ApiError(400, "malformed_json",
                   "the request body holds a NUL byte at offset " + std::to_string(c.req.body.find('\0')));
  json body = json::parse(c.req.body, nullptr, false);
  if (body.is_discarded()) throw ApiError(400, "malformed_json", "the request body is not valid JSON");
  if (!body.is_object())
    throw ApiError(422, "wrong_type", std::string("the body must be a JSON object, got ") + body.type_name());
  ParsedTask t = parse_task(d, body);
  std::int64_t id;
  try {
    id = d.tasks.submit(t.kind, std::move(t.request), std::move(t.body));
  } catch (const QueueFull& e) {
    HttpResponse busy = problem_response(ApiError(503, "queue_full", e.what()), "/api/v1/tasks");
    busy.headers.emplace_back("Retry-After", "5");  // a task takes seconds: try again after one
    return busy;
  }
  HttpResponse r = json_response(202, task_json(*d.tasks.get(id)));
  r.headers.emplace_back("Location", "/api/v1/tasks/" + std::to_string(id));
  return r;
}

HttpResponse get_task(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  auto t = d.tasks.get(parse_id(c.params.at("id"), "task"));
  if (!t) throw ApiError(404, "not_found", "no task '" + c.params.at("id") + "'");
  return json_response(200, task_json(*t));
}

HttpResponse cancel_task(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  const std::int64_t id = parse_id(c.params.at("id"), "task");
  switch (d.tasks.cancel(id)) {
    case CancelResult::NotFound:
      throw ApiError(404, "not_found", "no task '" + c.params.at("id") + "'");
    case CancelResult::AlreadyEnded:
      throw ApiError(409, "task_not_cancellable",
                     "task " + c.params.at("id") + " is already " + std::string(to_string(d.tasks.get(id)->status)));
    case CancelResult::Cancelled:
      return json_response(200, task_json(*d.tasks.get(id)));
    case CancelResult::Requested:
      return json_response(202, task_json(*d.tasks.get(id)));
  }
  throw ApiError(500, "internal_error", "unexpected cancel result");
}

HttpResponse list_trials(const ApiDeps& d, const Call& c) {
  QueryParams q(c.target.query, {"page_size", "page_token", "scenario", "planner", "status", "experiment_id"});
  db::TrialFilter f;
  f.scenario = q.get("scenario");
  f.planner = q.get("planner");
  if (auto s = q.get("status")) {
    f.status = db::parse_run_status(*s);
    if (!f.status)
      throw ApiError(400, "invalid_parameter",
                     "status must be one of RUNNING, SUCCEEDED, FAILED, CANCELLED; got '" + *s + "'");
  }
  if (auto e = q.get("experiment_id")) f.experiment_id = q.integer("experiment_id", 1, 999999999, 0);
  const int page_size =
      std::min(q.integer("page_size", 1, 999999999, 20), 200);  // above the maximum: clamped (AIP-158)
  db::TrialPage page = d.store.trials(f, page_size, q.get("page_token"));
  json body = json::object();
  json& list = body["trials"] = json::array();
  for (auto& t : page.trials) list.push_back(trial_json(std::move(t)));
  body["next_page_token"] = page.next_page_token ? json(*page.next_page_token) : json(nullptr);
  return json_response(200, body);
}

HttpResponse list_experiments(const ApiDeps& d, const Call& c) {
  QueryParams q(c.target.query, {"page_size", "page_token", "name"});
  const int page_size = std::min(q.integer("page_size", 1, 999999999, 20), 200);  // clamped (AIP-158)
  db::ExperimentPage page = d.store.experiments(q.get("name"), page_size, q.get("page_token"));
  json body = json::object();
  json& list = body["experiments"] = json::array();
  for (auto& e : page.experiments) list.push_back(experiment_json(d.store, std::move(e)));
  body["next_page_token"] = page.next_page_token ? json(*page.next_page_token) : json(nullptr);
  return json_response(200, body);
}

HttpResponse get_experiment(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  auto e = d.store.experiment(parse_id(c.params.at("id"), "experiment"));
  if (!e) throw ApiError(404, "not_found", "no experiment '" + c.params.at("id") + "'");
  return json_response(200, experiment_json(d.store, std::move(*e)));
}

HttpResponse list_sweeps(const ApiDeps& d, const Call& c) {
  QueryParams q(c.target.query, {"limit"});
  const int limit = q.integer("limit", 1, 200, 20);
  json list = json::array();
  for (const db::SweepRecord& r : d.store.sweeps(limit)) {
    const json report = app::sweep_report(d.store, r);
    list.push_back({{"sweep", r.id},
                    {"name", r.name},
                    {"engine", r.engine},
                    {"created_at", r.created_at},
                    {"tasks", report["tasks"].size()},
                    {"counts", report["counts"]},
                    {"finished", report["finished"]},
                    {"links", {{"self", "/api/v1/sweeps/" + std::to_string(r.id)}}}});
  }
  return json_response(200, {{"sweeps", list}});
}

HttpResponse get_sweep(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  const auto r = d.store.sweep(parse_id(c.params.at("id"), "sweep"));
  if (!r) throw ApiError(404, "not_found", "no sweep '" + c.params.at("id") + "'");
  return json_response(200, app::sweep_report(d.store, *r));
}

HttpResponse get_trial(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  auto t = d.store.trial(parse_id(c.params.at("id"), "trial"));
  if (!t) throw ApiError(404, "not_found", "no trial '" + c.params.at("id") + "'");
  return json_response(200, trial_json(std::move(*t)));
}

HttpResponse get_trial_steps(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  const std::int64_t id = parse_id(c.params.at("id"), "trial");
  if (!d.store.trial(id)) throw ApiError(404, "not_found", "no trial '" + c.params.at("id") + "'");
  json list = json::array();
  for (const auto& s : d.store.steps(id)) list.push_back(s.data);
  return json_response(200, {{"trial_id", id}, {"steps", list}});
}

// A stored trial's messages on the live channels, timed by the world's clock
// (server/trial_messages.hpp): what the dashboard writes into an MCAP file.
HttpResponse get_trial_messages(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  const std::int64_t id = parse_id(c.params.at("id"), "trial");
  auto t = d.store.trial(id);
  if (!t) throw ApiError(404, "not_found", "no trial '" + c.params.at("id") + "'");
  std::optional<ObjectModel> model;
  if (t->model_id)
    if (auto m = d.store.model(*t->model_id)) model = model_from_json(m->body, "model " + std::to_string(m->id));
  const auto messages = replay_trial(*t, d.store.steps(id), d.store.frames(id), model ? &*model : nullptr);
  std::set<std::string> topics;
  json list = json::array();
  for (const TimedMessage& m : messages) {
    topics.insert(m.topic);
    list.push_back({{"topic", m.topic}, {"time_ns", m.time_ns}, {"data", m.data}});
  }
  json channels = json::array();
  for (const auto& ch : d.hub.channels())
    if (topics.count(ch.topic))
      channels.push_back({{"topic", ch.topic},
                          {"schema_name", ch.schema_name},
                          {"schema_encoding", "jsonschema"},
                          {"schema", ch.schema},
                          {"message_encoding", "json"}});
  return json_response(200, {{"trial_id", id}, {"channels", channels}, {"messages", list}});
}

HttpResponse list_models(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  json list = json::array();
  for (const auto& m : d.store.models()) list.push_back(model_summary_json(m));
  return json_response(200, {{"models", list}});
}

HttpResponse get_model(const ApiDeps& d, const Call& c) {
  QueryParams(c.target.query, {});
  auto m = d.store.model(parse_id(c.params.at("id"), "model"));
  if (!m) throw ApiError(404, "not_found", "no model '" + c.params.at("id") + "'");
  json j = model_summary_json(*m);
  j["model"] = m->body;
  return json_response(200, j);
}

// The model's Aspect Transition Graph for one object (Sec. 3.2), edges below min_percent pruned.
HttpResponse get_model_atg(const ApiDeps& d, const Call& c) {
  QueryParams q(c.target.query, {"object", "min_percent"});
  auto m = d.store.model(parse_id(c.params.at("id"), "model"));
  if (!m) throw ApiError(404, "not_found", "no model '" + c.params.at("id") + "'");
  const ObjectModel model = model_from_json(m->body, "model " + c.params.at("id"));
  std::size_t object = 0;
  if (const auto name = q.get("object")) {
    const auto found = model.find_object(*name);
    if (!found) throw ApiError(400, "invalid_parameter", "model '" + model.name + "' has no object '" + *name + "'");
    object = *found;
  }
  const double min_p = q.integer("min_percent", 0, 100, 5) / 100.0;
  return json_response(200, atg_to_json(model, build_atg(model, object, min_p)));
}

using Handler = HttpResponse (*)(const ApiDeps&, const Call&);
struct Route {
  RouteSpec spec;
  Handler handler;
};

const std::vector<Route>& route_table() {
  static const std::vector<Route> table = {
      {{"GET", "/healthz"}, &get_health},
      {{"GET", "/api/openapi.json"}, &get_openapi},
      {{"GET", "/api/v1/scenarios"}, &list_scenarios},
      {{"GET", "/api/v1/planners"}, &list_planners},
      {{"GET", "/api/v1/tasks"}, &list_tasks},
      {{"POST", "/api/v1/tasks"}, &create_task},
      {{"GET", "/api/v1/tasks/{id}"}, &get_task},
      {{"POST", "/api/v1/tasks/{id}:cancel"}, &cancel_task},
      {{"GET", "/api/v1/experiments"}, &list_experiments},
      {{"GET", "/api/v1/experiments/{id}"}, &get_experiment},
      {{"GET", "/api/v1/sweeps"}, &list_sweeps},
      {{"GET", "/api/v1/sweeps/{id}"}, &get_sweep},
      {{"GET", "/api/v1/trials"}, &list_trials},
      {{"GET", "/api/v1/trials/{id}"}, &get_trial},
      {{"GET", "/api/v1/trials/{id}/steps"}, &get_trial_steps},
      {{"GET", "/api/v1/trials/{id}/messages"}, &get_trial_messages},
      {{"GET", "/api/v1/models"}, &list_models},
      {{"GET", "/api/v1/models/{id}"}, &get_model},
      {{"GET", "/api/v1/models/{id}/atg"}, &get_model_atg},
  };
  return table;
}

}  // namespace

TaskBody Api::body_for(const TaskInfo& t) const {
  json request = t.request;  // stored with nulls for what was absent
  for (auto it = request.begin(); it != request.end();) it = it->is_null() ? request.erase(it) : std::next(it);
  return parse_task(d_, request).body;
}

const std::vector<RouteSpec>& Api::routes() {
  static const std::vector<RouteSpec> r = [] {
    std::vector<RouteSpec> out;
    for (const Route& x : route_table()) out.push_back(x.spec);
    return out;
  }();
  return r;
}

HttpResponse Api::handle(const HttpRequest& req) const {
  std::string instance;
  try {
    const ParsedTarget target = parse_target(req.target);  // once per request
    instance = target.path;
    return route(req, target);
  } catch (const ApiError& e) { return problem_response(e, instance); } catch (const db::InvalidPageToken& e) {
    return problem_response(ApiError(400, "invalid_page_token", e.what()), instance);
  } catch (const std::invalid_argument& e) {
    return problem_response(ApiError(400, "bad_request", e.what()), instance);
  } catch (const std::exception& e) { return problem_response(ApiError(500, "internal_error", e.what()), instance); }
}

HttpResponse Api::route(const HttpRequest& req, const ParsedTarget& target) const {
  const std::string& path = target.path;
  const std::string method = req.method == "HEAD" ? "GET" : req.method;

  std::vector<std::string> allowed;
  // Everything else is a file: it need not be matched against every route.
  static const std::vector<Route> no_routes;
  const bool routed = path == "/healthz" || path.rfind("/api", 0) == 0;
  for (const Route& r : routed ? route_table() : no_routes) {
    Params params;
    if (!match(r.spec.pattern, path, params)) continue;
    if (r.spec.method == method) {
      HttpResponse resp = r.handler(d_, {req, target, params});
      return resp;
    }
    allowed.push_back(r.spec.method);
  }
  if (!allowed.empty()) {
    std::string allow;
    for (const auto& m : allowed) allow += (allow.empty() ? "" : ", ") + m;
    HttpResponse r = problem_response(
        ApiError(405, "method_not_allowed", req.method + " is not allowed on " + path + "; allowed: " + allow), path);
    r.headers.emplace_back("Allow", allow);
    return r;
  }
  if (path.rfind("/api/", 0) == 0 || path == "/api" || path == "/ws")
    throw ApiError(404, "not_found", "no route " + req.method + " " + path);
  if (method != "GET") {
    HttpResponse r = problem_response(
        ApiError(405, "method_not_allowed", req.method + " is not allowed on " + path + "; allowed: GET"), path);
    r.headers.emplace_back("Allow", "GET");
    return r;
  }
  return static_file(req, path);
}

HttpResponse Api::static_file(const HttpRequest& req, const std::string& path) const {
  std::string rel = path == "/" ? "index.html" : path.substr(1);
  // /report/...: the latest report (index.md, its plots and results.json), beside the web app.
  const StaticFiles* files = &web_files_;
  if (rel == "report" || rel.rfind("report/", 0) == 0) {
    files = &report_files_;
    rel = rel.size() <= 7 ? "index.md" : rel.substr(7);
    if (files->root().empty()) throw ApiError(404, "not_found", "this server serves no report");
  }
  const std::optional<StaticFile> file = files->find(rel);
  if (!file) {
    if (rel == "index.html" && files == &web_files_)
      throw ApiError(404, "not_found",
                     "the web app is not built in " + d_.web_root.string() + " (./lab serve builds it)");
    throw ApiError(404, "not_found", "no file " + path);
  }
  HttpResponse r;
  r.content_type = file->content_type;
  // Vite puts a content hash in asset names: those may be cached for good; index.html never.
  r.headers.emplace_back("Cache-Control",
                         rel.rfind("assets/", 0) == 0 ? "public, max-age=31536000, immutable" : "no-cache");
  r.headers.emplace_back("ETag", file->etag);
  if (file->gzip) r.headers.emplace_back("Vary", "Accept-Encoding");
  if (req.header("if-none-match") == file->etag) {
    r.status = 304;
    return r;
  }
  const bool gzip = file->gzip && req.header("accept-encoding").find("gzip") != std::string::npos;
  if (gzip) r.headers.emplace_back("Content-Encoding", "gzip");
  r.shared_body = gzip ? file->gzip : file->body;  // for HEAD too: its Content-Length is GET's
  return r;
}

}  // namespace aspectlab::server
