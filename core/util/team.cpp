#include "core/util/team.hpp"

#include <stdexcept>
#include <string>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define ASPECTLAB_CPU_RELAX() _mm_pause()
#else
#define ASPECTLAB_CPU_RELAX() std::this_thread::yield()
#endif

namespace aspectlab {
namespace {

// Spins before a helper sleeps: a few hundred microseconds, longer than the solver's serial
// work between two jobs.
constexpr int kSpinsBeforeSleep = 20'000;
// Spins between the times a waiting thread gives its core away (a member descheduled on a busy
// machine then gets it back).
constexpr int kSpinsBeforeYield = 500;

}  // namespace

void Team::relax() { ASPECTLAB_CPU_RELAX(); }

Team::Team(int size) : size_(size), ranges_(size > 0 ? std::make_unique<Range[]>(std::size_t(size)) : nullptr) {
  if (size < 1) throw std::invalid_argument("a team needs one member or more, not " + std::to_string(size));
  helpers_.reserve(std::size_t(size - 1));
  for (int k = 1; k < size; ++k) helpers_.emplace_back([this, k] { member(k); });
}

Team::~Team() {
  stopping_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_seq_cst);
  generation_.notify_all();
  for (auto& h : helpers_) h.join();
}

bool Team::take(Range& r, std::size_t grain, bool front, std::size_t& begin, std::size_t& end) {
  std::uint64_t ends = r.ends.load(std::memory_order_relaxed);
  for (;;) {
    const std::size_t lo = ends & 0xffffffffu, hi = ends >> 32;
    if (lo >= hi) return false;
    const std::size_t n = std::min(grain, hi - lo);
    begin = front ? lo : hi - n;
    end = begin + n;
    if (r.ends.compare_exchange_weak(ends, front ? pack(end, hi) : pack(lo, begin), std::memory_order_relaxed))
      return true;
  }
}

void Team::run_share(int k) {
  try {
    call_(job_, k);
  } catch (...) {
    const std::lock_guard lock(error_mutex_);
    if (!error_) error_ = std::current_exception();
  }
}

void Team::dispatch(void* job, Call call) {
  job_ = job;
  call_ = call;
  remaining_.store(size_ - 1, std::memory_order_relaxed);
  // seq_cst with the helpers' sleepers_ increment: either they see the new generation before
  // sleeping, or this sees them asleep and wakes them.
  generation_.fetch_add(1, std::memory_order_seq_cst);
  if (sleepers_.load(std::memory_order_seq_cst) > 0) generation_.notify_all();
  run_share(0);
  for (int spins = 0; remaining_.load(std::memory_order_acquire) != 0; ++spins) {
    if (spins < kSpinsBeforeYield) {
      relax();
    } else {
      std::this_thread::yield();
      spins = 0;
    }
  }
  if (error_) {
    std::exception_ptr e;
    std::swap(e, error_);
    std::rethrow_exception(e);
  }
}

void Team::member(int k) {
  std::uint64_t seen = 0;
  for (;;) {
    std::uint64_t now = generation_.load(std::memory_order_acquire);
    for (int spins = 0; now == seen; now = generation_.load(std::memory_order_acquire)) {
      if (++spins < kSpinsBeforeSleep) {
        // Now and then give the core away: with more members than free cores, the one this
        // helper waits for may need it.
        if (spins % kSpinsBeforeYield == 0)
          std::this_thread::yield();
        else
          relax();
        continue;
      }
      sleepers_.fetch_add(1, std::memory_order_seq_cst);
      if (generation_.load(std::memory_order_seq_cst) == seen) generation_.wait(seen, std::memory_order_acquire);
      sleepers_.fetch_sub(1, std::memory_order_relaxed);
      spins = 0;
    }
    seen = now;
    if (stopping_.load(std::memory_order_relaxed)) return;
    run_share(k);
    remaining_.fetch_sub(1, std::memory_order_release);
  }
}

}  // namespace aspectlab
