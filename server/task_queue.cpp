#include "server/task_queue.hpp"

#include "db/store.hpp"
#include "server/problem.hpp"

namespace aspectlab::server {

using nlohmann::json;

std::string_view to_string(TaskStatus s) {
  switch (s) {
    case TaskStatus::Queued:
      return "QUEUED";
    case TaskStatus::Running:
      return "RUNNING";
    case TaskStatus::Succeeded:
      return "SUCCEEDED";
    case TaskStatus::Failed:
      return "FAILED";
    case TaskStatus::Cancelled:
      return "CANCELLED";
  }
  return "?";
}

json TaskInfo::to_json() const {
  auto opt = [](const std::string& s) { return s.empty() ? json(nullptr) : json(s); };
  return {{"id", id},
          {"kind", kind},
          {"status", to_string(status)},
          {"trial_id", trial_id ? json(*trial_id) : json(nullptr)},
          {"request", request},
          {"progress", progress},
          {"error", error},
          {"result", result},
          {"created_at", created_at},
          {"started_at", opt(started_at)},
          {"ended_at", opt(ended_at)}};
}

namespace {

db::TaskRow to_row(const TaskInfo& t) {
  db::TaskRow r;
  r.id = t.id;
  r.kind = t.kind;
  r.request = t.request;
  r.status = std::string(to_string(t.status));
  r.trial_id = t.trial_id;
  r.progress = t.progress;
  r.error = t.error;
  r.result = t.result;
  r.created_at = t.created_at;
  if (!t.started_at.empty()) r.started_at = t.started_at;
  if (!t.ended_at.empty()) r.ended_at = t.ended_at;
  return r;
}

TaskInfo from_row(const db::TaskRow& r) {
  TaskInfo t;
  t.id = r.id;
  t.kind = r.kind;
  t.request = r.request;
  for (TaskStatus s :
       {TaskStatus::Queued, TaskStatus::Running, TaskStatus::Succeeded, TaskStatus::Failed, TaskStatus::Cancelled})
    if (to_string(s) == r.status) t.status = s;
  t.trial_id = r.trial_id;
  t.progress = r.progress;
  t.error = r.error;
  t.result = r.result;
  t.created_at = r.created_at;
  t.started_at = r.started_at.value_or("");
  t.ended_at = r.ended_at.value_or("");
  return t;
}

}  // namespace

struct TaskQueue::Entry {
  TaskInfo info;
  TaskBody body;
  CancelToken cancel;
};

class TaskQueue::Context final : public TaskContext {
 public:
  Context(TaskQueue& q, Entry& e) : q_(q), e_(e) {}
  std::int64_t id() const override { return e_.info.id; }
  const CancelToken& cancel_token() const override { return e_.cancel; }
  void set_trial(std::int64_t t) override {
    {
      std::lock_guard lock(q_.mutex_);
      e_.info.trial_id = t;
    }
    q_.changed(e_);
  }
  void set_progress(json p) override {
    {
      std::lock_guard lock(q_.mutex_);
      e_.info.progress = std::move(p);
    }
    q_.changed(e_);
  }

 private:
  TaskQueue& q_;
  Entry& e_;
};

TaskQueue::TaskQueue(int workers, std::size_t max_waiting, std::function<void(const TaskInfo&)> on_change,
                     db::Store* store)
    : max_waiting_(max_waiting), on_change_(std::move(on_change)), store_(store) {
  for (int i = 0; i < std::max(1, workers); ++i) workers_.emplace_back([this] { work(); });
}

TaskQueue::~TaskQueue() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    for (auto& [id, e] : tasks_) e->cancel.cancel();
  }
  cv_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void TaskQueue::changed(const Entry& e) {
  TaskInfo copy;
  {
    std::lock_guard lock(mutex_);
    copy = e.info;
  }
  if (store_) store_->update_task(to_row(copy));
  if (on_change_) on_change_(copy);
}

std::int64_t TaskQueue::submit(std::string kind, json request, TaskBody body) {
  auto e = std::make_shared<Entry>();
  {
    std::lock_guard lock(mutex_);
    if (waiting_.size() >= max_waiting_)
      throw QueueFull(std::to_string(waiting_.size()) + " tasks are already waiting; try again later");
    // Keep the history bounded: forget the oldest ended tasks past kKeepEnded.
    constexpr std::size_t kKeepEnded = 1000;
    for (auto it = tasks_.begin(); tasks_.size() > kKeepEnded && it != tasks_.end();) {
      const TaskStatus st = it->second->info.status;
      if (st != TaskStatus::Queued && st != TaskStatus::Running)
        it = tasks_.erase(it);
      else
        ++it;
    }
    e->info.kind = std::move(kind);
    e->info.request = std::move(request);
    e->info.created_at = db::utc_now_iso8601();
    e->info.id = store_ ? store_->add_task(to_row(e->info)) : next_id_++;
    e->body = std::move(body);
    tasks_[e->info.id] = e;
    waiting_.push_back(e);
  }
  changed(*e);
  cv_.notify_one();
  return e->info.id;
}

std::optional<TaskInfo> TaskQueue::get(std::int64_t id) const {
  {
    std::lock_guard lock(mutex_);
    auto it = tasks_.find(id);
    if (it != tasks_.end()) return it->second->info;
  }
  if (!store_) return std::nullopt;
  const auto row = store_->task(id);
  return row ? std::optional(from_row(*row)) : std::nullopt;
}

std::vector<TaskInfo> TaskQueue::list() const {
  std::map<std::int64_t, TaskInfo> by_id;  // what the store keeps, overlaid by what runs here
  if (store_)
    for (const db::TaskRow& r : store_->tasks(1000)) by_id[r.id] = from_row(r);
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, e] : tasks_) by_id[id] = e->info;
  }
  std::vector<TaskInfo> out;
  for (auto it = by_id.rbegin(); it != by_id.rend() && out.size() < 1000; ++it) out.push_back(it->second);
  return out;
}

void TaskQueue::resume(const std::vector<db::TaskRow>& queued, const std::function<TaskBody(const TaskInfo&)>& make) {
  for (const db::TaskRow& row : queued) {
    auto e = std::make_shared<Entry>();
    e->info = from_row(row);
    try {
      e->body = make(e->info);
    } catch (const std::exception& ex) {
      e->info.status = TaskStatus::Failed;
      e->info.error =
          problem_json(422, "invalid_value", std::string("the stored request no longer runs: ") + ex.what());
      e->info.ended_at = db::utc_now_iso8601();
      changed(*e);
      continue;
    }
    {
      std::lock_guard lock(mutex_);
      tasks_[e->info.id] = e;
      waiting_.push_back(e);
    }
    changed(*e);
    cv_.notify_one();
  }
}

CancelResult TaskQueue::cancel(std::int64_t id) {
  std::shared_ptr<Entry> e;
  CancelResult r;
  {
    std::lock_guard lock(mutex_);
    auto it = tasks_.find(id);
    if (it == tasks_.end()) return store_ && store_->task(id) ? CancelResult::AlreadyEnded : CancelResult::NotFound;
    e = it->second;
    switch (e->info.status) {
      case TaskStatus::Queued:
        std::erase(waiting_, e);
        e->info.status = TaskStatus::Cancelled;
        e->info.ended_at = db::utc_now_iso8601();
        r = CancelResult::Cancelled;
        break;
      case TaskStatus::Running:
        e->cancel.cancel();
        r = CancelResult::Requested;
        break;
      default:
        return CancelResult::AlreadyEnded;
    }
  }
  if (r == CancelResult::Cancelled) changed(*e);
  return r;
}

void TaskQueue::work() {
  for (;;) {
    std::shared_ptr<Entry> e;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return stopping_ || !waiting_.empty(); });
      if (stopping_) return;
      e = waiting_.front();
      waiting_.pop_front();
      e->info.status = TaskStatus::Running;
      e->info.started_at = db::utc_now_iso8601();
    }
    changed(*e);
    Context ctx(*this, *e);
    TaskOutcome out;
    try {
      out = e->body(ctx);
    } catch (const std::exception& ex) {  // a task never takes a worker down
      out = {TaskStatus::Failed, problem_json(500, "internal_error", ex.what()), nullptr};
    }
    {
      std::lock_guard lock(mutex_);
      e->info.status = out.status;
      e->info.error = out.error;
      e->info.result = out.result;
      e->info.ended_at = db::utc_now_iso8601();
      e->body = nullptr;
    }
    changed(*e);
  }
}

}  // namespace aspectlab::server
