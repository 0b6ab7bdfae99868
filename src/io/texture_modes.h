// How a texture lookup wraps and filters: the texture cache's options, and what it hands
// the OpenImageIO module (io/oiio_module/oiio_library.h), which maps them to OIIO's.
#pragma once

namespace pf {

enum class TextureWrap { Periodic, Clamp, Black, Mirror };
enum class TextureFilter { SmartCubic, Bicubic, Bilinear, Closest };

}  // namespace pf
