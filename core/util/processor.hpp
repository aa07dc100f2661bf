// What this processor offers beyond the build's baseline x86-64, checked once at start-up, for
// the code that picks an instruction by it (GCC on x86-64; elsewhere nothing is assumed).
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define ASPECTLAB_PROCESSOR_CHECKS 1
#endif

namespace aspectlab {

#if defined(ASPECTLAB_PROCESSOR_CHECKS)
inline const bool kProcessorHasPrefetchw = [] {
  __builtin_cpu_init();
  return __builtin_cpu_supports("prfchw") != 0;
}();
inline const bool kProcessorHasAvx2 = [] {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") != 0;
}();
#else
inline constexpr bool kProcessorHasPrefetchw = false;
inline constexpr bool kProcessorHasAvx2 = false;
#endif

}  // namespace aspectlab
