// FNV-1a, 64 bits: a short, stable fingerprint of a text (page-token filters, experiment keys,
// database names), the same on every machine and build. Not for anything an adversary picks.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace aspectlab {

inline std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

// The fingerprint as 16 hex digits.
inline std::string fnv1a_hex(std::string_view text) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
  return hex;
}

}  // namespace aspectlab
