// The HTTP surface apart from the WebSocket: REST under /api/v1, /healthz, the OpenAPI
// document at /api/openapi.json and the built web app at /. Pure request -> response, so
// it is tested and reasoned about without sockets; errors are problem+json (server/problem.hpp).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "app/catalog.hpp"
#include "server/channel_hub.hpp"
#include "server/http_types.hpp"
#include "server/static_files.hpp"
#include "server/task_queue.hpp"

namespace aspectlab::server {

using app::Catalog;
using app::Scenario;

struct RouteSpec {
  std::string method;
  std::string pattern;  // OpenAPI path template, e.g. /api/v1/tasks/{id}:cancel
};

struct ApiDeps {
  db::Store& store;
  const Catalog& catalog;
  TaskQueue& tasks;
  ChannelHub& hub;
  std::filesystem::path web_root;
  std::filesystem::path data_dir;          // scenes and models, for the experiments the server runs
  std::filesystem::path report_root = {};  // the latest `aspectlab report`, served at /report/
};

class Api {
 public:
  explicit Api(ApiDeps deps) : d_(deps), web_files_(deps.web_root), report_files_(deps.report_root) {}
  HttpResponse handle(const HttpRequest& req) const;  // never throws
  // What a stored task runs when a restarted server queues it again (TaskQueue::resume).
  TaskBody body_for(const TaskInfo& t) const;
  static const std::vector<RouteSpec>& routes();
  static const std::string& openapi_document();  // the repo's server/openapi.json, built in

 private:
  HttpResponse route(const HttpRequest& req, const ParsedTarget& target) const;
  HttpResponse static_file(const HttpRequest& req, const std::string& path) const;
  ApiDeps d_;
  StaticFiles web_files_, report_files_;
};

}  // namespace aspectlab::server
