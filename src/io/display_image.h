// Display-referred 8/16-bit images: working-space RGBA floats through a display/view
// conversion, clamped to [0,1] and quantized; written as PNG / JPEG / TIFF.
// Shared by the render preview, the compositor's display outputs and the contact sheet.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/atomic_output.h"
#include "io/color_manager.h"

namespace pf {

struct QuantizeOptions {
  int bits = 8;            // 8 or 16
  bool dither = false;     // 8x8 ordered (Bayer) dither, keyed by pixel position: deterministic
  bool keepAlpha = false;  // 4 channels instead of 3; alpha is clamped and quantized as is,
                           // color stays as given (no un-premultiply)
};

struct DisplayImage {
  int width = 0, height = 0;
  int channels = 3;              // 3 (RGB) or 4 (RGBA)
  int bits = 8;                  // 8: values 0..255, 16: values 0..65535
  std::vector<uint16_t> values;  // scanline order, channels interleaved
};

// `rgba` holds width*height RGBA floats in the working space; it is not modified.
// NaN maps to 0. Throws InputError for bits other than 8 or 16.
DisplayImage makeDisplayImage(const float* rgba, int width, int height,
                              const ColorConversion& displayView,
                              const QuantizeOptions& options = {});

// Checks that `path` has a supported extension (.png .jpg .jpeg .tif .tiff) for `bits`
// (JPEG is 8-bit only); throws InputError otherwise.
void checkDisplayImagePath(const std::string& path, int bits);

// Writes the file format given by the extension, atomically (temp file in the same
// directory, then rename). JPEG drops alpha. InputError for a bad extension,
// RuntimeError for I/O failures.
// `stale`: AlreadyRemoved when the caller swept the folder (removeStaleTempFilesIn).
void writeDisplayImage(const std::string& path, const DisplayImage& image,
                       StaleTemporaries stale = StaleTemporaries::Remove);

// Writes a display image a band of rows at a time, for images too large to hold whole (the
// contact sheet of 10 000 layers is 700 x 170 000 pixels: 1.9 GB as RGBA floats). The same
// quantization and dither as makeDisplayImage (keyed by the row in the whole image); the
// file appears only on commit(), atomically; destroyed uncommitted, nothing is left.
class DisplayImageStream {
 public:
  // Checks the name and the destination (InputError) before anything is written.
  DisplayImageStream(const std::string& path, int width, int height,
                     const QuantizeOptions& options);
  ~DisplayImageStream();
  DisplayImageStream(const DisplayImageStream&) = delete;
  DisplayImageStream& operator=(const DisplayImageStream&) = delete;

  // Rows [y0, y1) as display-referred RGBA floats (no conversion), each band after the last.
  void writeRows(int y0, int y1, const float* rgba);
  // After the last row: closes the file and renames it over the destination.
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
