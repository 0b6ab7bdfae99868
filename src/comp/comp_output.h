// Where composited strips go: an EXR written strip by strip, or a display image (PNG,
// JPEG, TIFF) through an OCIO display/view. Both appear only on commit().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "io/color_manager.h"
#include "io/exr_strip_writer.h"

namespace pf {

class CompOutput {
 public:
  virtual ~CompOutput() = default;  // an uncommitted output leaves no file behind
  // Rows [y0, y1) of the data window, in order; the output channels interleaved.
  virtual void writeRows(int y0, int y1, const float* pixels) = 0;
  virtual void commit() = 0;
  // Strips must start on multiples of this (the dither pattern repeats every 8 rows).
  virtual int rowAlignment() const { return 1; }
  // Why an EXR output is written through OIIO, not the fast path; empty otherwise.
  virtual std::string fastPathNote() const { return {}; }
};

bool isExrPath(const std::string& path);

// Checks the extension (.exr, .png, .jpg/.jpeg, .tif/.tiff), the bit depth and that the
// destination is not an existing FIFO, device or directory, before any work.
// bits: 0 = the format's default (8; 16 for TIFF). Returns the bits to use.
int checkCompOutputPath(const std::string& path, int bits);

std::unique_ptr<CompOutput> openExrOutput(const std::string& path, const ExrStripSpec& spec);

struct DisplayOutputSettings {
  int width = 0, height = 0;
  std::vector<std::string> channels;  // of the strips handed to writeRows
  int bits = 8;
  std::shared_ptr<const ColorConversion> displayView;
};

// Shows R,G,B (by name; or the first three channels; one channel as gray); alpha is dropped
// (the beauty is premultiplied, already over black). InputError when there is nothing to show.
std::unique_ptr<CompOutput> openDisplayOutput(const std::string& path,
                                              const DisplayOutputSettings& settings);

}  // namespace pf
