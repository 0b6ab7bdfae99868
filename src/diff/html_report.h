// The HTML report of `passforge diff`: DIR/index.html with one row per layer
// (reference / new / difference heat-map thumbnails, metrics, status, worst pixel) and
// the thumbnails as PNGs in DIR/thumbs/.
#pragma once

#include <string>
#include <vector>

#include "diff/diff_result.h"
#include "diff/thumbnail.h"
#include "io/color_manager.h"

namespace pf {

struct HtmlReportInputs {
  const DiffResult* result = nullptr;
  bool warnIsError = false;
  ThumbnailGeometry geometry;
  const std::vector<LayerThumbnail>* thumbnails = nullptr;  // matched to layers by name
  const ColorConversion* displayView = nullptr;             // for lighting thumbnails
  std::string viewDescription;                              // e.g. "sRGB / ACES 1.0 - SDR Video"
};

// Every file is written atomically. RuntimeError when one cannot be written.
void writeDiffHtml(const std::string& dir, const HtmlReportInputs& in);

// &, <, >, " and ' escaped.
std::string htmlEscape(const std::string& s);

}  // namespace pf
