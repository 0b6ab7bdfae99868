// What a pass means and how its pixels are stored: facts of the pass model that the EXR
// writer and reader, comp and diff all share.
#pragma once

#include <string>

namespace pf {

enum class PixelType { Half, Float };

// What a layer means; drives compression limits, diff thresholds and comp defaults.
enum class PassClass {
  Lighting,    // sums into beauty (ambient, diffuse, ...)
  LightGroup,  // per-light-group split of a lighting pass; sums to that pass
  Utility,     // occlusion, bent normals: shading helpers, not in the beauty sum
  Data,        // depth, N, P, uv, ids: always float and lossless
  Beauty,
};

const char* toString(PixelType t);
const char* toString(PassClass c);
PassClass passClassFromString(const std::string& s);  // throws InputError

}  // namespace pf
