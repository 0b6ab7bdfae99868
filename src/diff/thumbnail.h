// Small reference / new / error-heat-map images of each compared layer, built while the
// strips stream by, and turned into display images for the HTML report.
#pragma once

#include <string>
#include <vector>

#include "diff/metrics.h"
#include "io/color_manager.h"
#include "io/display_image.h"
#include "io/strip_channels.h"

namespace pf {

// Each thumbnail pixel covers a factor x factor box of the data window.
struct ThumbnailGeometry {
  int factor = 1;
  int width = 0, height = 0;
};
ThumbnailGeometry thumbnailGeometry(int dataWidth, int dataHeight, int maxSize);

// How a layer's values are shown.
enum class ThumbnailStyle {
  Display,   // scene-linear colour through the OCIO display/view (lighting, beauty)
  Unit,      // values clamped to [0, 1] (utility passes, uv)
  Normal,    // [-1, 1] mapped to [0, 1] (N, Normal)
  Range,     // the layer's finite min..max mapped to [0, 1] (depth, P, other data)
  Id,        // idColor() per id value, point-sampled (instance_id, material_id, ObjectID)
  CryptoId,  // cryptomatteIdColor() of the first-ranked id (R), point-sampled
};
// `channels`: the layer's short channel names (a lone "id" channel makes an id layer).
ThumbnailStyle thumbnailStyle(const std::string& layer, PassClass passClass,
                              const std::vector<std::string>& channels);

struct LayerThumbnail {
  std::string layer;
  ThumbnailStyle style = ThumbnailStyle::Display;
  int channels = 3;                      // of the layer's channels shown: 1 (grey), 2 or 3
  std::vector<float> reference, actual;  // width*height RGBA (alpha 1)
  std::vector<float> error;              // width*height: max pixel error in each box
};

LayerThumbnail makeLayerThumbnail(const std::string& layer, PassClass passClass,
                                  const std::vector<std::string>& channels,
                                  const ThumbnailGeometry& g);

// Adds data-window rows [row0, row0 + rows): row0 must be a multiple of g.factor and rows
// too unless the strip ends the image, so every box lies in one strip (strips can run
// in parallel). `pixelError` holds width*rows values from LayerAccumulator::add. The boxes
// are the means of io/strip_downsampler.h (the first pixel for ids), the error their max.
void accumulateThumbnail(LayerThumbnail& t, const ThumbnailGeometry& g, const StripChannels& ref,
                         const StripChannels& actual, const float* pixelError, int row0, int rows,
                         int width);

// Heat-map colour of an error relative to the fail level: black at 0, blue to cyan
// below the level, red at the level through yellow (10x) to white (100x); magenta for
// a NaN/Inf mismatch (+inf).
void heatColor(float error, float rgb[3]);

// 8-bit images of a thumbnail. `displayView` is used for the Display style only.
DisplayImage renderThumbnail(const LayerThumbnail& t, const ThumbnailGeometry& g, bool reference,
                             const ColorConversion& displayView);
DisplayImage renderHeatMap(const LayerThumbnail& t, const ThumbnailGeometry& g);

}  // namespace pf
