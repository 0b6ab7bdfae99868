// Sine and cosine by Cephes' single-precision polynomials: within a few ulps of libm's,
// with no call and no branch, so loops over a batch of angles vectorize.
#pragma once

#include "core/math.h"

namespace pf {

// sin and cos of an angle x in [-pi/4, pi/4] (no range reduction).
inline void sinCosQuarterTurn(float x, float& s, float& c) {
  const float z = x * x;
  s = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) * z * x + x;
  c = ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z + 4.166664568298827e-2f) * z * z -
      0.5f * z + 1.f;
}

// sin and cos of 2 pi `turns` for turns in [0, 1]: the nearest quarter turn k, then the
// rest (pi/2) (4 turns - k), within [-pi/4, pi/4], rotated by k quarter turns. 4 turns - k
// is exact, so the argument carries one rounding.
inline void sinCosOfTurns(float turns, float& s, float& c) {
  const float quarters = 4.f * turns;
  const int k = static_cast<int>(quarters + 0.5f);  // nearest: quarters >= 0 (SSE2 vectorizes it)
  float rs, rc;
  sinCosQuarterTurn((kPi / 2.f) * (quarters - static_cast<float>(k)), rs, rc);
  const int quadrant = k & 3;
  // (sin, cos) of k pi/2 + x: (s, c), (c, -s), (-s, -c), (-c, s).
  const float sinPart = (quadrant & 1) ? rc : rs;
  const float cosPart = (quadrant & 1) ? rs : rc;
  s = (quadrant & 2) ? -sinPart : sinPart;
  c = ((quadrant + 1) & 2) ? -cosPart : cosPart;
}

}  // namespace pf
