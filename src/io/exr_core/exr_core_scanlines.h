// Decodes scanline EXR parts through OpenEXRCore, inflating ZIP chunks with libdeflate.
// Decoding dominates comp and diff (70% of their time through OIIO/Imf, whose zlib inflate
// is the bottleneck); this path decodes the same chunks ~2.3x faster and straight into the
// caller's interleaved buffer. ExrFile uses it where it applies and falls back to OIIO
// everywhere else (tiled parts, other compressions, uint channels, any failure).
// Unpacking assumes a little-endian host, as OpenEXR's byte order is.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/exr_part_header.h"

namespace pf {

// Where one decoded channel goes: out[pixel * stride + offset].
struct ChannelTarget {
  std::string name;  // full EXR channel name
  size_t offset = 0;
};

class ExrCoreScanlines {
 public:
  // nullptr when OpenEXRCore cannot parse the file's header (the OIIO path then reports
  // why, naming the file).
  static std::unique_ptr<ExrCoreScanlines> open(const std::string& path);
  virtual ~ExrCoreScanlines() = default;

  // Every part's header as OpenImageIO's reader describes it (exr_core_header.h), from the
  // header Core parsed at open; false with `why` when it cannot be described that way.
  virtual bool readHeader(std::vector<ExrPartHeader>& parts, std::string& why) const = 0;

  // True when `part` is a scanline part compressed with none, zips or zip and every
  // named channel exists there as half or float; else `why` says which is not.
  virtual bool handles(int part, const std::vector<ChannelTarget>& channels,
                       std::string& why) const = 0;
  bool handles(int part, const std::vector<ChannelTarget>& channels) const {
    std::string why;
    return handles(part, channels, why);
  }

  // Decodes rows [y0, y1) (relative to the data window's top) of `channels` of `part` as
  // float into `out` (width * (y1 - y0) pixels of `stride` floats; other slots untouched).
  // Safe to call from several threads at once. Returns false with `error` set when a chunk
  // cannot be read or decoded (a truncated or corrupt file).
  virtual bool readRows(int part, int y0, int y1, const std::vector<ChannelTarget>& channels,
                        size_t stride, float* out, std::string& error) const = 0;

  // How `part` stores its rows, as text: two parts (of any files) with the same text decode
  // equal chunk bytes to equal values (scanline storage, compression, data window, lines per
  // chunk, channel names and types). "" for a part handles() would refuse whatever the
  // channels: those are never compared by their bytes.
  virtual std::string storageLayout(int part) const = 0;

  // The stored chunks holding rows [y0, y1) (relative to the data window's top) of `part`, in
  // order: their packed sizes, and their packed bytes one after another into `bytes` unless
  // it is null. OpenEXRCore has checked each chunk's offset and size against the file and the
  // part's chunk size before anything is read. Returns false with `error` set when a chunk
  // cannot be found or read.
  virtual bool storedChunks(int part, int y0, int y1, std::vector<uint64_t>& sizes,
                            std::vector<uint8_t>* bytes, std::string& error) const = 0;
};

}  // namespace pf
