// The render preview: beauty through an OCIO display/view as PNG/JPEG/TIFF.
#include "io/preview_writer.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"

namespace pf {

namespace {

const ImageLayer& beautyLayer(const std::string& path, const RenderImage& image) {
  const auto it = std::find_if(image.layers.begin(), image.layers.end(), [](const ImageLayer& l) {
    return l.passClass == PassClass::Beauty;
  });
  if (it == image.layers.end()) {
    throw InputError(fmt::format("'{}': the image has no beauty layer to preview", path));
  }
  return *it;
}

// The beauty's R, G, B[, A] channels as packed RGBA (alpha 1 when absent).
std::vector<float> beautyRgba(const std::string& path, const ImageLayer& beauty,
                              size_t pixelCount) {
  const size_t stride = beauty.channels.size();
  auto channelIndex = [&](const char* name) -> int {
    const auto it = std::find(beauty.channels.begin(), beauty.channels.end(), name);
    return it == beauty.channels.end() ? -1 : static_cast<int>(it - beauty.channels.begin());
  };
  const int source[4] = {channelIndex("R"), channelIndex("G"), channelIndex("B"),
                         channelIndex("A")};
  if (source[0] < 0 || source[1] < 0 || source[2] < 0) {
    throw InputError(
        fmt::format("'{}': beauty layer '{}' has no R, G, B channels", path, beauty.name));
  }
  if (beauty.pixels.size() != pixelCount * stride) {
    throw RuntimeError(fmt::format("'{}': beauty layer '{}' holds {} values, expected {}", path,
                                   beauty.name, beauty.pixels.size(), pixelCount * stride));
  }
  std::vector<float> rgba(pixelCount * 4);
  for (size_t p = 0; p < pixelCount; ++p) {
    for (int c = 0; c < 4; ++c) {
      rgba[p * 4 + c] = source[c] < 0 ? 1.f : beauty.pixels[p * stride + source[c]];
    }
  }
  return rgba;
}

}  // namespace

void writePreview(const std::string& path, const RenderImage& image, const ColorManager& cm,
                  const std::string& display, const std::string& view,
                  const QuantizeOptions& options) {
  checkDisplayImagePath(path, options.bits);  // before any work
  const ImageLayer& beauty = beautyLayer(path, image);
  const size_t pixelCount = static_cast<size_t>(image.dataWindow.width()) *
                            static_cast<size_t>(image.dataWindow.height());
  const std::vector<float> rgba = beautyRgba(path, beauty, pixelCount);
  const auto conversion = cm.displayView(display, view);
  writeDisplayImage(path, makeDisplayImage(rgba.data(), image.dataWindow.width(),
                                           image.dataWindow.height(), *conversion, options));
}

}  // namespace pf
