// Long work off the I/O threads: a bounded queue of tasks run by a pool of worker threads.
// A task is QUEUED, RUNNING, then SUCCEEDED, FAILED or CANCELLED; cancelling a queued task
// ends it at once, a running one is asked through its cancel flag. Every change is reported
// through the on_change callback (the server publishes it on /task/status). With a store, a
// task is kept from the moment it is accepted: the store numbers it (an id is never given
// twice, across restarts), every change is written, and resume() runs again what a stopped
// server left queued.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/termination.hpp"

namespace aspectlab::db {
class Store;
struct TaskRow;
}  // namespace aspectlab::db

namespace aspectlab::server {

enum class TaskStatus { Queued, Running, Succeeded, Failed, Cancelled };
std::string_view to_string(TaskStatus s);

struct TaskInfo {
  std::int64_t id = 0;
  std::string kind;
  nlohmann::json request;
  TaskStatus status = TaskStatus::Queued;
  std::optional<std::int64_t> trial_id;
  nlohmann::json progress = nlohmann::json::object();
  nlohmann::json error;   // problem details once FAILED
  nlohmann::json result;  // what a task kind returns beyond its trial (an experiment's findings)
  std::string created_at, started_at, ended_at;
  nlohmann::json to_json() const;
};

struct TaskOutcome {
  TaskStatus status = TaskStatus::Succeeded;  // Succeeded, Failed or Cancelled
  nlohmann::json error;
  nlohmann::json result;
};

class TaskContext {
 public:
  virtual ~TaskContext() = default;
  virtual std::int64_t id() const = 0;
  // Raised when the task is cancelled (or the server stops): hand it to every loop the task runs.
  virtual const CancelToken& cancel_token() const = 0;
  bool cancelled() const { return cancel_token().cancelled(); }
  virtual void set_trial(std::int64_t trial_id) = 0;
  virtual void set_progress(nlohmann::json progress) = 0;
};

using TaskBody = std::function<TaskOutcome(TaskContext&)>;

class QueueFull : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class CancelResult { Cancelled, Requested, AlreadyEnded, NotFound };

class TaskQueue {
 public:
  TaskQueue(int workers, std::size_t max_waiting, std::function<void(const TaskInfo&)> on_change,
            db::Store* store = nullptr);
  ~TaskQueue();  // cancels what runs, drops what waits, joins the workers
  TaskQueue(const TaskQueue&) = delete;
  TaskQueue& operator=(const TaskQueue&) = delete;

  std::int64_t submit(std::string kind, nlohmann::json request, TaskBody body);  // throws QueueFull
  std::optional<TaskInfo> get(std::int64_t id) const;                            // from memory, or the store
  std::vector<TaskInfo> list() const;                                            // newest first
  CancelResult cancel(std::int64_t id);
  // Queues again tasks a stopped server left QUEUED (db::Store::recover_tasks), each with the
  // body `make` builds from its kind and request; one it cannot build ends FAILED.
  void resume(const std::vector<db::TaskRow>& queued, const std::function<TaskBody(const TaskInfo&)>& make);

 private:
  struct Entry;
  class Context;
  void work();
  void changed(const Entry& e);

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::map<std::int64_t, std::shared_ptr<Entry>> tasks_;
  std::deque<std::shared_ptr<Entry>> waiting_;
  std::int64_t next_id_ = 1;
  bool stopping_ = false;
  std::size_t max_waiting_;
  std::function<void(const TaskInfo&)> on_change_;
  db::Store* store_;
  std::vector<std::thread> workers_;
};

}  // namespace aspectlab::server
