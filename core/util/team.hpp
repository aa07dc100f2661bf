// A fixed team of threads that run one job at a time together (fork-join): run(job) calls
// job(k) for every member k = 0..size-1, the caller being member 0, and returns when all have
// finished. Jobs come back to back in the solver (a few per belief node, each microseconds to
// milliseconds long), so between jobs a helper spins on the job counter for a while before it
// sleeps on it (C++20 atomic wait): handing out a job then costs a cache line, not a wake-up.
// An exception a member throws is rethrown by run() once every member has finished.
#pragma once
#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace aspectlab {

class Team {
 public:
  explicit Team(int size);
  ~Team();
  Team(const Team&) = delete;
  Team& operator=(const Team&) = delete;

  int size() const { return size_; }

  // Runs job(k) on every member k; job must be callable as void(int).
  template <class Job>
  void run(Job&& job) {
    if (size_ == 1) {
      job(0);
      return;
    }
    using J = std::remove_reference_t<Job>;
    dispatch(const_cast<void*>(static_cast<const void*>(&job)), [](void* j, int k) { (*static_cast<J*>(j))(k); });
  }

 private:
  using Call = void (*)(void*, int);
  void dispatch(void* job, Call call);
  void member(int k);  // a helper's loop
  void run_share(int k);

  const int size_;
  void* job_ = nullptr;
  Call call_ = nullptr;
  std::atomic<std::uint64_t> generation_{0};  // bumped once per job (and once to stop)
  std::atomic<int> remaining_{0};             // helpers still on the current job
  std::atomic<int> sleepers_{0};              // helpers asleep on generation_
  std::atomic<bool> stopping_{false};
  std::mutex error_mutex_;
  std::exception_ptr error_;
  std::vector<std::thread> helpers_;
};

}  // namespace aspectlab
