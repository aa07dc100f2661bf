// A fixed team of threads that run one job at a time together (fork-join): run(job) calls
// job(k) for every member k = 0..size-1, the caller being member 0, and returns when all have
// finished. Jobs come back to back in the solver (a few per belief node, each microseconds to
// milliseconds long), so between jobs a helper spins on the job counter for a while before it
// sleeps on it (C++20 atomic wait): handing out a job then costs a cache line, not a wake-up.
// An exception a member throws is rethrown by run() once every member has finished.
// for_each(count, grain, job) gives each member a home range of the items, the same part of them
// on every call (so its core's caches keep what that part reads from one call to the next), which
// it takes a grain at a time from the front; a member done with its own takes grains from the back
// of the others', so one that runs slower (its core shared) ends up with fewer. Work that goes
// with the items runs in the same job: after a member's items (for_each with `then`) when it
// needs them, before them (for_each_after) when it does not, so the grains even it out.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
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

  // What a member waiting on another's write does between two looks (a spin hint to the core).
  static void relax();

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

  // Calls job(k, i) for every item i in [0, count), member k taking grains of `grain` items from
  // its home range and then from the others'. Which member takes an item varies from run to run:
  // job(k, i) must give the same result whoever k is (k only picks the member's scratch).
  template <class Job>
  void for_each(std::size_t count, std::size_t grain, Job&& job) {
    for_each(count, grain, job, [](int) {});
  }
  // The same, and then(k) on every member once it finds no item left to take, in the same job:
  // work that depends on the items (a member waiting for one the other still holds) follows
  // them without a hand-off of its own. With one member, or no more items than a grain, the
  // caller does all: the items, then then(0).
  template <class Job, class Then>
  void for_each(std::size_t count, std::size_t grain, Job&& job, Then&& then) {
    for_each_between([](int) {}, count, grain, job, then);
  }
  // first(k) on every member before it takes an item, then the items, in one job: work that
  // does not touch the items, done by whichever member comes first (first claims it), with
  // the items then evened out by the grains the other members take. With one member, or no
  // more items than a grain, the caller does first(0), then the items.
  template <class First, class Job>
  void for_each_after(First&& first, std::size_t count, std::size_t grain, Job&& job) {
    for_each_between(first, count, grain, job, [](int) {});
  }

 private:
  template <class First, class Job, class Then>
  void for_each_between(First&& first, std::size_t count, std::size_t grain, Job&& job, Then&& then) {
    grain = std::max<std::size_t>(grain, 1);
    if (size_ == 1 || count <= grain) {
      first(0);
      for (std::size_t i = 0; i < count; ++i) job(0, i);
      then(0);
      return;
    }
    // A range's ends are 32 bits each: a longer job goes in windows of that many items.
    for (std::size_t begin_at = 0; begin_at < count; begin_at += kMaxRangeItems) {
      const std::size_t n = std::min(count - begin_at, kMaxRangeItems);
      const bool opening = begin_at == 0, last = begin_at + n == count;
      for (int k = 0; k < size_; ++k)
        ranges_[std::size_t(k)].ends.store(
            pack(n * std::size_t(k) / std::size_t(size_), n * std::size_t(k + 1) / std::size_t(size_)),
            std::memory_order_relaxed);
      run([&](int k) {
        if (opening) first(k);
        std::size_t begin, end;
        while (take(ranges_[std::size_t(k)], grain, true, begin, end))
          for (std::size_t i = begin; i < end; ++i) job(k, begin_at + i);
        for (int other = 1; other < size_; ++other)
          while (take(ranges_[std::size_t((k + other) % size_)], grain, false, begin, end))
            for (std::size_t i = begin; i < end; ++i) job(k, begin_at + i);
        if (last) then(k);
      });
    }
  }

  using Call = void (*)(void*, int);
  void dispatch(void* job, Call call);
  void member(int k);  // a helper's loop
  void run_share(int k);

  // A member's home range [front, back) of for_each's items, both ends in one word so that the
  // owner (at the front) and a helper (at the back) take their grains with one compare-exchange.
  struct alignas(64) Range {
    std::atomic<std::uint64_t> ends{0};
  };
  static constexpr std::size_t kMaxRangeItems = 0xffffffffu;
  static std::uint64_t pack(std::size_t front, std::size_t back) { return std::uint64_t(back) << 32 | front; }
  // A grain from the front (the owner) or the back (a helper) of r into [begin, end); false when
  // r is empty.
  static bool take(Range& r, std::size_t grain, bool front, std::size_t& begin, std::size_t& end);

  const int size_;
  std::unique_ptr<Range[]> ranges_;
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
