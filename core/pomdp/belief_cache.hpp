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
#include "core/util/prefetch.hpp"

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
// renumbers what the entries refer to) without touching them. The table starts small and,
// while beliefs keep pushing each other out, doubles up to kMaxSlots, starting empty again
// (it only ever holds what can be computed afresh).
template <class Entry>
class BeliefCache {
 public:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t epoch = 0;
    Entry entry{};
  };
  static constexpr std::size_t kMinSlots = std::size_t{1} << 12, kMaxSlots = std::size_t{1} << 18;

  // The slot for `key`: holds that belief's entry if slot.key == key and slot.epoch is current;
  // the caller then writes the belief's entry there.
  Slot& slot(std::uint64_t key) {
    if (slots_.empty()) slots_.resize(kMinSlots);
    Slot* s = &slots_[key & (slots_.size() - 1)];
    if (s->key != key && s->key != 0 && ++evictions_ > slots_.size() && slots_.size() < kMaxSlots) {
      const std::size_t n = 2 * slots_.size();
      std::vector<Slot>(n).swap(slots_);
      evictions_ = 0;
      s = &slots_[key & (n - 1)];
    }
    return *s;
  }
  // The slot `key` would have, without counting an eviction or growing (for reads made while
  // others read the same table); nullptr before the first write.
  const Slot* find(std::uint64_t key) const { return slots_.empty() ? nullptr : &slots_[key & (slots_.size() - 1)]; }
  // Asks the memory for key's slot ahead of a write to it (filing a batch of answers in order
  // then waits for one slot's line at a time no longer) or, `to_write` false, ahead of a look-up
  // on another thread than the one that wrote it (its line comes over while that thread works).
  void prefetch(std::uint64_t key, bool to_write = true) const {
    if (slots_.empty()) return;
    const Slot* s = &slots_[key & (slots_.size() - 1)];
    if (to_write)
      prefetch_to_write(s);
    else
      __builtin_prefetch(s, 0);
  }
  std::size_t bytes() const { return slots_.size() * sizeof(Slot); }
  void clear() {
    std::vector<Slot>().swap(slots_);
    evictions_ = 0;
  }

 private:
  std::vector<Slot> slots_;
  std::size_t evictions_ = 0;
};

}  // namespace aspectlab::pomdp
