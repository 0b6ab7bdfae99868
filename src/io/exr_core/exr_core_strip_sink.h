// Writes ExrStripWriter's file through OpenEXRCore for none/zips/zip, deflating chunks with
// libdeflate in parallel (at OpenEXR's default ZIP level 4, ~2x faster than zlib at the same
// size). ExrStripWriter uses it when supports() says so, and OIIO otherwise.
#pragma once

#include <memory>
#include <string>

#include "io/exr_strip_writer.h"

namespace pf {

class ExrCoreStripSink {
 public:
  // True for compression none, zips, zip or zip:LEVEL and metadata exr_core_attributes can
  // map; else `why` says what is not.
  static bool supports(const ExrStripSpec& spec, std::string& why);

  // Writes the header to `path`. RuntimeError (naming `displayPath`) on failure.
  ExrCoreStripSink(const std::string& path, const std::string& displayPath,
                   const ExrStripSpec& spec);
  ~ExrCoreStripSink();  // closes the file if finish() was not called
  ExrCoreStripSink(const ExrCoreStripSink&) = delete;
  ExrCoreStripSink& operator=(const ExrCoreStripSink&) = delete;

  // Rows [y0, y1) relative to the data window, in order, channels interleaved as float.
  void writeRows(int y0, int y1, const float* pixels);
  // Writes the last partial chunk and the offset table, and closes the file.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pf
