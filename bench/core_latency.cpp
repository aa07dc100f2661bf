// core_latency: how long a cache line takes to go from one core to the other and back, the
// price of every hand-off in the solver's team (core/util/team.hpp). Two threads pass a counter
// to and fro through one atomic; prints the median round trip of a few runs in nanoseconds.
// On a VM the figure moves with where the host puts the two vCPUs (on this machine 85-440 ns
// within minutes), and bench/run_pomdp_threads.sh prints it beside each race.
//   core_latency [RUNS=5]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

namespace {

// One run: `trips` round trips of the line between this thread and another; ns per trip.
double round_trip_ns(long trips) {
  alignas(64) std::atomic<long> turn{0};
  std::thread other([&] {
    for (long i = 1; i < 2 * trips; i += 2) {
      while (turn.load(std::memory_order_acquire) != i) {}
      turn.store(i + 1, std::memory_order_release);
    }
  });
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < 2 * trips; i += 2) {
    while (turn.load(std::memory_order_acquire) != i) {}
    turn.store(i + 1, std::memory_order_release);
  }
  other.join();
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / double(trips);
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  std::vector<double> ns;
  for (int r = 0; r < runs; ++r) ns.push_back(round_trip_ns(500'000));
  std::sort(ns.begin(), ns.end());
  std::printf("%.0f\n", ns[ns.size() / 2]);
}
