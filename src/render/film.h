// Pass buffers for the data window. Tiles write disjoint pixels, so stores
// need no locking; the result does not depend on which thread wrote what.
#pragma once

#include <array>
#include <atomic>
#include <utility>
#include <vector>

#include "io/image_types.h"
#include "passes/pass_layout.h"
#include "passes/terms.h"

namespace pf {

// What the pixel-center ray found, for the data passes.
struct DataSample {
  bool hit = false;
  float depth = 0.f;
  Vec3 normal{0.f}, position{0.f};
  Vec2 uv{0.f, 0.f};
  int instanceId = 0;  // 1-based, 0 = none
  int materialId = 0;
  Vec2 motion{0.f, 0.f}, motionBack{0.f, 0.f};  // pixels, X right, Y up
};

// One pixel's Cryptomatte: per kind, (id, coverage) ranked by coverage, descending (ties
// by id bits), at most the layout's depth. Coverages are the pixel filter's weights of the
// samples that hit the name, normalised by all the pixel's weights: they sum to alpha.
struct CryptoPixel {
  std::array<std::vector<std::pair<float, float>>, kCryptoKindCount> ranked;
};

class Film {
 public:
  Film(const PassLayout& layout, int x0, int y0, int width, int height);

  // `terms` are already averaged over the pixel's samples; alpha is coverage.
  void store(int x, int y, const TermSink& terms, float alpha, const DataSample& data,
             const CryptoPixel& crypto);

  // Moves the buffers into image layers (the film is empty afterwards).
  std::vector<ImageLayer> takeLayers();
  // Lighting terms that were nonzero somewhere (to warn about unwritten ones).
  bool termWasNonzero(Term t) const { return nonzero_[static_cast<int>(t)].load(); }

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  const PassLayout& layout_;
  int x0_, y0_, width_, height_;
  std::vector<std::vector<float>> buffers_;  // one per layout pass
  std::vector<Term> lightingSumOrder_;       // the registry's lighting rows
  std::array<std::atomic<bool>, kTermCount> nonzero_{};
};

}  // namespace pf
