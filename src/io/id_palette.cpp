// The id palette: one display colour per integer id.
#include "io/id_palette.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/hash.h"

namespace pf {

std::array<float, 3> idColor(float id) {
  if (id == 0.f || !std::isfinite(id)) return {0.f, 0.f, 0.f};
  // mixBits(0) is 0, hence the +1 (the colours contact sheets always had); 8 bits a component.
  const uint64_t h = mixBits(uint64_t(std::llround(id)) + 1);
  std::array<float, 3> rgb;
  for (int k = 0; k < 3; ++k) rgb[k] = 0.25f + 0.75f * float((h >> (8 * k)) & 255) / 255.f;
  return rgb;
}

std::array<float, 3> cryptomatteIdColor(float id) {
  if (id == 0.f || !std::isfinite(id)) return {0.f, 0.f, 0.f};
  uint32_t bits;
  std::memcpy(&bits, &id, sizeof bits);
  const uint64_t h = mixBits(uint64_t(bits) + 1);
  std::array<float, 3> rgb;
  for (int k = 0; k < 3; ++k) rgb[k] = 0.25f + 0.75f * float((h >> (8 * k)) & 255) / 255.f;
  return rgb;
}

}  // namespace pf
