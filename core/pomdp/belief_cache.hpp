// A direct-mapped table of what a bound last said at a belief, keyed by a 64-bit hash of the
// belief. HSVI's trials start from b0 and meet most beliefs many times; a bound that keeps its
// last answer needs only to try what changed since. Equal beliefs computed the same way have
// equal bits, so equal hashes. A slot holds one belief: a newer one with the same slot
// replaces it. Two different beliefs share a 64-bit key with odds of about 2^-64 per pair.
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/pomdp/pomdp.hpp"

namespace aspectlab::pomdp {

// splitmix64 over (state, value bits).
inline std::uint64_t belief_hash(const SparseVector& b) {
  std::uint64_t h = 0x9E3779B97F4A7C15ull * (b.size() + 1);
  for (std::size_t i = 0; i < b.size(); ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &b.value[i], sizeof bits);
    for (std::uint64_t x : {std::uint64_t(unsigned(b.index[i])), bits}) {
      h ^= x + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
      h ^= h >> 30;
      h *= 0xBF58476D1CE4E5B9ull;
      h ^= h >> 27;
      h *= 0x94D049BB133111EBull;
      h ^= h >> 31;
    }
  }
  return h;
}

// Entry is what the bound keeps; `epoch` lets the bound disown every slot at once (when it
// renumbers what the entries refer to) without touching them.
template <class Entry>
class BeliefCache {
 public:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t epoch = 0;
    Entry entry{};
  };
  static constexpr std::size_t kSlots = std::size_t{1} << 18;

  // The slot for `key`: holds that belief's entry if slot.key == key and slot.epoch is current.
  Slot& slot(std::uint64_t key) {
    if (slots_.empty()) slots_.resize(kSlots);  // on first use: a solve that never asks pays nothing
    return slots_[key & (kSlots - 1)];
  }
  std::size_t bytes() const { return slots_.size() * sizeof(Slot); }
  void clear() { std::vector<Slot>().swap(slots_); }

 private:
  std::vector<Slot> slots_;
};

}  // namespace aspectlab::pomdp
