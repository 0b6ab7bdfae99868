// A float's bit pattern, for tests that compare results to the bit (signs of zero,
// NaN payloads, identical renders).
#pragma once

#include <cstdint>
#include <cstring>

namespace pf::testing {

inline uint32_t bitsOf(float f) {
  uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

}  // namespace pf::testing
