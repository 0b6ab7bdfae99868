// Data and display windows into an OIIO image layout, for both EXR writers.
#pragma once

#include "core/box2i.h"
#include "io/oiio_module/oiio_library.h"

namespace pf {

inline void setOiioWindows(oiio::ImageLayout& layout, const Box2i& data, const Box2i& display) {
  layout.x = data.minX;
  layout.y = data.minY;
  layout.width = data.width();
  layout.height = data.height();
  layout.fullX = display.minX;
  layout.fullY = display.minY;
  layout.fullWidth = display.width();
  layout.fullHeight = display.height();
}

}  // namespace pf
