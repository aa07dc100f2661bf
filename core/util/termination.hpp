// When an anytime computation stops (docs/architecture.md, "Termination"), after OMPL's
// PlannerTerminationCondition: a cancel token, a wall-clock deadline and a work budget, any of
// them optional, combined — the first to trip stops the work. The unit of work is the
// consumer's (HSVI counts backups, learning episodes, the episode loop actions); a consumer
// that runs inner loops counting other units hands them `without_work()`.
//
// Results the lab reports come from work budgets, so a seed gives the same numbers on any
// machine under any load; a deadline is for a person who asks for one, and the stop cause says
// when it cut a run short.
#pragma once
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string_view>
#include <thread>

namespace aspectlab {

// A flag one party raises and any number of workers watch; shared, so it outlives whoever
// raised it. A worker that waits (pacing, a pause to watch) waits on the token, so a cancel
// wakes it at once rather than at its next poll.
class CancelToken {
 public:
  CancelToken() : state_(std::make_shared<State>()) {}
  void cancel() const {
    {
      std::lock_guard lock(state_->mutex);
      state_->flag.store(true);
    }
    state_->woken.notify_all();
  }
  bool cancelled() const { return state_->flag.load(std::memory_order_relaxed); }
  // Sleeps until `at` or a cancel, whichever comes first; true if cancelled.
  template <class Clock, class Duration>
  bool wait_until(const std::chrono::time_point<Clock, Duration>& at) const {
    std::unique_lock lock(state_->mutex);
    return state_->woken.wait_until(lock, at, [&] { return state_->flag.load(); });
  }

 private:
  struct State {
    std::atomic<bool> flag{false};
    std::mutex mutex;
    std::condition_variable woken;
  };
  std::shared_ptr<State> state_;
};

enum class StopCause { None, WorkBudget, Deadline, Cancelled };

constexpr std::string_view to_string(StopCause c) {
  switch (c) {
    case StopCause::None:
      return "none";
    case StopCause::WorkBudget:
      return "work_budget";
    case StopCause::Deadline:
      return "deadline";
    case StopCause::Cancelled:
      return "cancelled";
  }
  return "?";
}

class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  Termination() = default;  // never stops by itself
  static Termination work(std::int64_t units) { return Termination().with_work(units); }
  static Termination seconds(double s) { return Termination().with_deadline(s); }

  Termination with_work(std::int64_t units) const {
    Termination t = *this;
    t.work_ = units;
    return t;
  }
  // A deadline `s` seconds from now (the earlier one, if there is one already).
  Termination with_deadline(double s) const {
    Termination t = *this;
    const auto at = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
    t.deadline_ = deadline_ ? std::min(*deadline_, at) : at;
    t.span_s_ = span_s_ ? std::min(*span_s_, s) : s;
    return t;
  }
  Termination with_cancel(CancelToken token) const {
    Termination t = *this;
    t.token_ = std::move(token);
    return t;
  }
  // The same cancel token and deadline, no work budget: for a part counting other units.
  Termination without_work() const {
    Termination t = *this;
    t.work_.reset();
    return t;
  }

  bool cancelled() const { return token_ && token_->cancelled(); }
  // Past the deadline by more than `grace_s` (false without a deadline).
  bool past_deadline(double grace_s = 0) const {
    return deadline_ && Clock::now() > *deadline_ + std::chrono::duration_cast<Clock::duration>(
                                                        std::chrono::duration<double>(grace_s));
  }
  // What stops work of which `done` units are done; cancel before the deadline before the budget.
  StopCause check(std::int64_t done = 0) const {
    if (cancelled()) return StopCause::Cancelled;
    if (past_deadline()) return StopCause::Deadline;
    if (work_ && done >= *work_) return StopCause::WorkBudget;
    return StopCause::None;
  }
  bool should_stop(std::int64_t done = 0) const { return check(done) != StopCause::None; }
  // Sleeps until `at`, the deadline or a cancel, whichever comes first; true if it should stop.
  bool sleep_until(Clock::time_point at) const {
    if (deadline_) at = std::min(at, *deadline_);
    if (token_) {
      token_->wait_until(at);
    } else if (Clock::now() < at) {
      std::this_thread::sleep_until(at);
    }
    return should_stop();
  }

  // The seconds the deadline was set for, if any (e.g. to give a share of it to a phase).
  const std::optional<double>& deadline_span_s() const { return span_s_; }
  const std::optional<CancelToken>& cancel_token() const { return token_; }

 private:
  std::optional<std::int64_t> work_;
  std::optional<Clock::time_point> deadline_;
  std::optional<double> span_s_;
  std::optional<CancelToken> token_;
};

}  // namespace aspectlab
