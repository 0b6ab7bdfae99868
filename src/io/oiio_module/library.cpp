// The module's entry point: its parts as one oiio::Library.
#include "io/oiio_module/module_parts.h"

namespace pf::oiio {
namespace {

class OiioLibrary final : public Library {
 public:
  std::unique_ptr<ImageReader> openReader(const std::string& path, const std::string& format,
                                          std::string& error) const override {
    return openImageReader(path, format, error);
  }
  std::unique_ptr<ImageWriter> createWriter(const std::string& formatOrPath,
                                            std::string& error) const override {
    return createImageWriter(formatOrPath, error);
  }
  std::unique_ptr<TextureSystem> createTextureSystem() const override {
    return createOiioTextureSystem();
  }
  PrepareResult prepareTexture(const TexturePreparation& request,
                               std::string& error) const override {
    return prepareTextureFile(request, error);
  }
  int textWidth(const std::string& text, int size, const std::string& font) const override {
    return measureTextWidth(text, size, font);
  }
  bool drawText(float* rgba, int width, int height, int x, int y, const std::string& text, int size,
                const std::string& font, const float color[4]) const override {
    return drawTextInto(rgba, width, height, x, y, text, size, font, color);
  }
};

}  // namespace
}  // namespace pf::oiio

extern "C" __attribute__((visibility("default"))) const pf::oiio::Library* passforge_oiio_library(
    int interfaceVersion) {
  static const pf::oiio::OiioLibrary library;
  return interfaceVersion == pf::oiio::kInterfaceVersion ? &library : nullptr;
}
