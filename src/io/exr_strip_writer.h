// A single-part scanline OpenEXR written strip by strip, for outputs too large to hold
// whole (the compositor's). Atomic like writeExr: rows go to a temporary file in the
// destination's directory, renamed over it by commit(), removed if never committed.
// none/zip/zips go through OpenEXRCore with libdeflate (exr_core_strip_sink.h); other
// compressions, and metadata that path cannot map, through OIIO.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/box2i.h"
#include "io/exr_reader.h"
#include "io/image_types.h"

namespace pf {

struct ExrStripSpec {
  Box2i dataWindow;
  Box2i displayWindow;
  std::vector<std::string> channelNames;  // EXR channel names, e.g. R, G, B, A
  std::vector<PixelType> channelTypes;    // one per channel
  std::string compression = "zip";  // any name OIIO's EXR writer takes: zip, zip:6, piz, dwaa...
  ImageMetadata metadata;
  std::map<std::string, AttributeText> otherAttributes;  // exact values, or parsed from text
};

class ExrStripWriter {
 public:
  // Opens the temporary file. InputError for an empty window or no channels,
  // RuntimeError when the file cannot be created.
  ExrStripWriter(const std::string& path, const ExrStripSpec& spec);
  ~ExrStripWriter();  // removes the temporary file unless committed
  ExrStripWriter(const ExrStripWriter&) = delete;
  ExrStripWriter& operator=(const ExrStripWriter&) = delete;

  // Rows [y0, y1) of the data window (relative to dataWindow.minY), in increasing order, all
  // channels interleaved as float. RuntimeError on I/O failure.
  void writeRows(int y0, int y1, const float* pixels);
  // Closes and renames into place; every row must have been written.
  void commit();
  // Why the file goes through OIIO rather than the OpenEXRCore fast path; empty when it
  // does not (for commands' --verbose).
  const std::string& fallbackReason() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
