// Text for contact-sheet labels (OIIO renders it with FreeType).
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "io/oiio_module/module_parts.h"

namespace pf::oiio {

int measureTextWidth(const std::string& text, int size, const std::string& font) {
  const OIIO::ROI box = OIIO::ImageBufAlgo::text_size(text, size, font);
  if (!box.defined()) {
    (void)OIIO::geterror();  // the font did not load: keep this thread's error queue empty
    return -1;
  }
  return box.width();
}

bool drawTextInto(float* rgba, int width, int height, int x, int y, const std::string& text,
                  int size, const std::string& font, const float color[4]) {
  // Wraps the caller's pixels: nothing is copied.
  OIIO::ImageBuf canvas(OIIO::ImageSpec(width, height, 4, OIIO::TypeFloat), rgba);
  if (OIIO::ImageBufAlgo::render_text(canvas, x, y, text, size, font, {color, 4})) return true;
  (void)canvas.geterror();
  return false;
}

}  // namespace pf::oiio
