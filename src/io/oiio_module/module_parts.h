// The module's parts, joined into one oiio::Library by library.cpp.
#pragma once

#include <OpenImageIO/imageio.h>

#include "io/oiio_module/oiio_library.h"

namespace pf::oiio {

OIIO::ImageSpec toSpec(const ImageLayout& layout);
ImageLayout fromSpec(const OIIO::ImageSpec& spec);

std::unique_ptr<ImageReader> openImageReader(const std::string& path, const std::string& format,
                                             std::string& error);
std::unique_ptr<ImageWriter> createImageWriter(const std::string& formatOrPath, std::string& error);
std::unique_ptr<TextureSystem> createOiioTextureSystem();
PrepareResult prepareTextureFile(const TexturePreparation& request, std::string& error);
int measureTextWidth(const std::string& text, int size, const std::string& font);
bool drawTextInto(float* rgba, int width, int height, int x, int y, const std::string& text,
                  int size, const std::string& font, const float color[4]);

}  // namespace pf::oiio
