// Asking the memory for cache lines ahead of their use. prefetch_to_write takes a line over for
// writing: a plain x86-64 build turns __builtin_prefetch's write hint into a read prefetch,
// which leaves a line another core has read shared, so the write still waits for that core's
// copy to be invalidated (about 400 ns between this machine's far cores). PREFETCHW, where the
// processor has it (checked once), starts that wait early so that several overlap.
#pragma once
#include <cstddef>

#include "core/util/processor.hpp"

namespace aspectlab {

inline void prefetch_to_write(const void* p) {
#if defined(ASPECTLAB_PROCESSOR_CHECKS)
  if (kProcessorHasPrefetchw) {
    asm volatile("prefetchw %0" : : "m"(*static_cast<const char*>(p)));
    return;
  }
#endif
  __builtin_prefetch(p, 1);
}

// Every line of [p, p + bytes).
inline void prefetch_range_to_write(const void* p, std::size_t bytes) {
  const char* c = static_cast<const char*>(p);
  for (std::size_t i = 0; i < bytes; i += 64) prefetch_to_write(c + i);
  if (bytes > 0) prefetch_to_write(c + bytes - 1);
}

}  // namespace aspectlab
