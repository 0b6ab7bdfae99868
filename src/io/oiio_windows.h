// Data and display windows into an OIIO ImageSpec, for both EXR writers.
#pragma once

#include <OpenImageIO/imageio.h>

#include "core/box2i.h"

namespace pf {

inline void setOiioWindows(OIIO::ImageSpec& spec, const Box2i& data, const Box2i& display) {
  spec.x = data.minX;
  spec.y = data.minY;
  spec.width = data.width();
  spec.height = data.height();
  spec.full_x = display.minX;
  spec.full_y = display.minY;
  spec.full_width = display.width();
  spec.full_height = display.height();
}

}  // namespace pf
