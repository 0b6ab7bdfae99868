// Plain data exchanged between the renderer, the EXR writer/reader, comp and diff.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/box2i.h"
#include "core/math.h"
#include "passes/pass_class.h"

namespace pf {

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

// The names of the lighting-class layers, in file order (what comp's default recipe adds).
std::vector<std::string> lightingLayerNames(const std::vector<ImageLayer>& layers);

// Removes the layers named in `candidates` whose every value is 0 and returns their names
// (the black-pass rule, passes/black_passes.h, applied to pixels).
std::vector<std::string> dropBlackLayers(std::vector<ImageLayer>& layers,
                                         const std::vector<std::string>& candidates);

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
