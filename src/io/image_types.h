// Plain data exchanged between the renderer, the EXR writer/reader, comp and diff.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/box2i.h"
#include "core/math.h"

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

// One pass as written: EXR channel names are "<name>.<channel>", except beauty
// which is written as plain R, G, B, A (the Nuke/Arnold convention).
struct ImageLayer {
  std::string name;
  std::vector<std::string> channels;  // short names: R,G,B[,A] / Z / X,Y,Z / U,V / id
  PixelType type = PixelType::Float;
  PassClass passClass = PassClass::Lighting;
  std::vector<float> pixels;  // data window, scanline order, channels interleaved

  std::string exrChannelName(size_t c) const;
};

// Typed EXR header attributes written into every part.
struct ImageMetadata {
  std::map<std::string, std::string> strings;
  std::map<std::string, int> ints;
  std::map<std::string, float> floats;
  std::map<std::string, Mat4> matrices;
  // Numerator and denominator, e.g. framesPerSecond 24000/1001 (EXR's `rational`).
  std::map<std::string, std::array<int, 2>> rationals;
};

struct RenderImage {
  Box2i displayWindow;  // the full frame (origin (0, 0) in renders)
  Box2i dataWindow;     // the pixels held (a --region render: part of the frame)
  std::vector<ImageLayer> layers;
  ImageMetadata metadata;
  std::string colorInteropId;  // of the working space, for color layers
};

}  // namespace pf
