// Seeded randomness (docs/architecture.md, "Randomness"): one root seed per trial; every generator
// is derived from it by stream number, so a trial replays exactly.
#pragma once
#include <cstdint>
#include <random>

namespace aspectlab {

using Rng = std::mt19937_64;

// SplitMix64 finaliser: a bijective mix, so distinct (root, stream) pairs give unrelated seeds.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

constexpr std::uint64_t derive_seed(std::uint64_t root, std::uint64_t stream) {
  return splitmix64(splitmix64(root) ^ (stream * 0xd1b54a32d192ed03ULL));
}

// The seed of trial i of a batch: 63 bits, so it is stored exactly as a signed SQLite integer
// and the trial replays from the stored value.
constexpr std::uint64_t trial_seed(std::uint64_t batch_root, std::uint64_t i) {
  return derive_seed(batch_root, i) >> 1;
}

// Named streams, so adding a consumer never shifts another's draws (the numbers are the ones the
// stored trials were drawn with: changing one changes what a seed gives).
enum class Stream : std::uint64_t {
  Presentation = 1,
  World = 2,  // the sim's placement of the object; a model world's draws
  Planner = 3,
  Filter = 4,
  Physics = 17,         // ODE's own random seed
  ObservedFrames = 23,  // the sensor noise of the frames observations read
  WatchedFrames = 29,   // the noise of frames streamed for a person (never read by the robot)
  SearchTrack = 31,     // the SEARCHTRACK experiment's learner
  Programs = 37,        // what the sim's programs draw (e.g. REACHGRASP's schemas)
  Exploration = 41,     // learning's random choice of skills
};

constexpr std::uint64_t stream_seed(std::uint64_t root, Stream s) {
  return derive_seed(root, static_cast<std::uint64_t>(s));
}
inline Rng make_rng(std::uint64_t root, Stream s) { return Rng(stream_seed(root, s)); }

}  // namespace aspectlab
