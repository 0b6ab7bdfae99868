// The render preview: the beauty layer through an OCIO display/view as an 8-bit (or
// 16-bit) PNG, JPEG or TIFF covering the data window.
#pragma once

#include <string>

#include "io/color_manager.h"
#include "io/display_image.h"
#include "io/image_types.h"

namespace pf {

// display/view "" pick the ColorManager's defaults. Alpha is dropped unless
// options.keepAlpha (the beauty is premultiplied, i.e. already over black).
// InputError for an unsupported extension or an image without a beauty layer.
void writePreview(const std::string& path, const RenderImage& image, const ColorManager& cm,
                  const std::string& display, const std::string& view,
                  const QuantizeOptions& options = {});

}  // namespace pf
