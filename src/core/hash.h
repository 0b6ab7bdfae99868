// Integer hashing for deterministic sample keys (no thread or time input).
#pragma once

#include <cstdint>
#include <string_view>

namespace pf {

inline uint64_t mixBits(uint64_t v) {  // splitmix64 finalizer
  v ^= v >> 31;
  v *= 0x7fb5d329728ea185ull;
  v ^= v >> 27;
  v *= 0x81dadef4bc2dd44dull;
  v ^= v >> 33;
  return v;
}

inline uint64_t hashCombine(uint64_t seed, uint64_t value) {
  return mixBits(seed ^ (value + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2)));
}

template <typename... Ts>
uint64_t hashValues(uint64_t first, Ts... rest) {
  uint64_t h = mixBits(first + 0x2545f4914f6cdd1dull);
  ((h = hashCombine(h, static_cast<uint64_t>(rest))), ...);
  return h;
}

// FNV-1a over bytes: fixed by its definition, so the same on every host and compiler
// (std::hash is not).
inline uint64_t hashBytes(std::string_view bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace pf
