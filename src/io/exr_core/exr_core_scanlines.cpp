// OpenEXRCore parses the header and finds and reads the chunks (offset tables, validation,
// reconstruction of damaged tables); libdeflate inflates them; the rest is the format's
// fixed ZIP byte predictor and interleave (zip_bytes.h) and a row-by-row unpack ("Scan Lines" and
// "ZIP compression" in the OpenEXR file layout document). Core 3.1's own unpack is not
// used: asked for one half channel of a four-channel part it crashes or returns another
// channel's values (core_unpack_repro_test.cpp). A decompress_fn override would not spare
// zip_bytes.cpp either: the override must return predictor-decoded bytes, and Core 3.1 does
// not export its predictor. fast_path.h says when this folder can go.
#include "io/exr_core/exr_core_scanlines.h"

#include <Imath/half.h>
#include <fmt/core.h>
#include <libdeflate.h>
#include <openexr.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <mutex>
#include <string>
#include <unordered_map>

#include "io/exr_core/exr_core_error.h"
#include "io/exr_core/exr_core_header.h"
#include "io/exr_core/zip_bytes.h"

namespace pf {
namespace {

static_assert(std::endian::native == std::endian::little, "EXR pixel data is little-endian");

struct PartChannel {
  std::string name;
  exr_pixel_type_t type = EXR_PIXEL_FLOAT;
  bool subsampled = false;
};

struct PartLayout {
  bool scanline = false;
  exr_compression_t compression = EXR_COMPRESSION_NONE;
  int dataX = 0, dataY = 0, width = 0, height = 0, linesPerChunk = 1;
  std::vector<PartChannel> channels;  // in file (alphabetical) order, as Core numbers them
  // Name -> index into `channels`: reads look channels up by name, and a part of 30 000
  // channels (10 000 layers) made a linear search per channel quadratic in every strip.
  std::unordered_map<std::string, int> channelIndex;
};

// ZIP/ZIPS chunk: zlib stream -> predictor-coded bytes split in two halves -> pixel bytes.
bool inflateZipChunk(libdeflate_decompressor* inflater, const std::vector<uint8_t>& packed,
                     std::vector<uint8_t>& scratch, std::vector<uint8_t>& out) {
  const size_t size = out.size();
  scratch.resize(size);
  size_t got = 0;
  if (libdeflate_zlib_decompress(inflater, packed.data(), packed.size(), scratch.data(), size,
                                 &got) != LIBDEFLATE_SUCCESS ||
      got != size)
    return false;
  undoZipPredictor(scratch.data(), size);
  interleaveZipHalves(scratch.data(), size, out.data());
  return true;
}

// One row of one channel, little-endian half or float, to strided floats.
void unpackRow(const uint8_t* src, exr_pixel_type_t type, size_t width, size_t stride, float* dst) {
  if (type == EXR_PIXEL_HALF) {
    for (size_t x = 0; x < width; ++x) {
      uint16_t bits;
      std::memcpy(&bits, src + 2 * x, 2);
      dst[x * stride] = imath_half_to_float(bits);
    }
  } else {
    for (size_t x = 0; x < width; ++x) std::memcpy(&dst[x * stride], src + 4 * x, 4);
  }
}

// What decoding one chunk needs; kept between calls (a pool in CoreScanlines), since
// multi-megabyte buffers allocated per call cost more in page faults than the inflate.
struct DecodeBuffers {
  std::unique_ptr<libdeflate_decompressor, void (*)(libdeflate_decompressor*)> inflater{
      libdeflate_alloc_decompressor(), &libdeflate_free_decompressor};
  std::vector<uint8_t> packed, scratch, pixels;
};

class CoreScanlines final : public ExrCoreScanlines {
 public:
  CoreScanlines(exr_context_t context, std::vector<PartLayout> parts, std::string headerError)
      : context_(context), parts_(std::move(parts)), headerError_(std::move(headerError)) {}
  ~CoreScanlines() override { exr_finish(&context_); }

  bool readHeader(std::vector<ExrPartHeader>& parts, std::string& why) const override {
    if (!headerError_.empty()) {  // Core skipped what it could not parse; OIIO may not
      why = "OpenEXRCore reported '" + headerError_ + "' parsing it";
      return false;
    }
    return readCoreHeader(context_, parts, why);
  }

  bool handles(int part, const std::vector<ChannelTarget>& channels,
               std::string& why) const override {
    if (part < 0 || part >= int(parts_.size())) {
      why = "OpenEXRCore did not read the part's header";
      return false;
    }
    const PartLayout& layout = parts_[part];
    if (!layout.scanline) {
      why = "the part is tiled (the fast path reads scanline parts)";
      return false;
    }
    if (!decodable(layout.compression)) {
      why = "its compression is not none, zips or zip";
      return false;
    }
    for (const ChannelTarget& target : channels) {
      const int c = channelIndex(layout, target.name);
      if (c < 0 || layout.channels[c].subsampled || layout.channels[c].type == EXR_PIXEL_UINT) {
        why = "channel '" + target.name + "' is subsampled, uint or unknown to OpenEXRCore";
        return false;
      }
    }
    return true;
  }

  bool readRows(int part, int y0, int y1, const std::vector<ChannelTarget>& channels, size_t stride,
                float* out, std::string& error) const override;

  std::string storageLayout(int part) const override {
    if (part < 0 || part >= int(parts_.size())) return "";
    const PartLayout& layout = parts_[size_t(part)];
    if (!layout.scanline || !decodable(layout.compression)) return "";
    std::string text = fmt::format("scanline compression {} window {} {} {}x{} lines {} channels",
                                   int(layout.compression), layout.dataX, layout.dataY,
                                   layout.width, layout.height, layout.linesPerChunk);
    for (const PartChannel& c : layout.channels) {
      if (c.subsampled) return "";
      text += fmt::format(" {}:{}:{}", c.name.size(), c.name, int(c.type));  // unambiguous
    }
    return text;
  }

  bool storedChunks(int part, int y0, int y1, std::vector<uint64_t>& sizes,
                    std::vector<uint8_t>* bytes, std::string& error) const override;

 private:
  // The compressions readRows inflates itself.
  static bool decodable(exr_compression_t compression) {
    return compression == EXR_COMPRESSION_NONE || compression == EXR_COMPRESSION_ZIPS ||
           compression == EXR_COMPRESSION_ZIP;
  }

  static int channelIndex(const PartLayout& layout, const std::string& name) {
    const auto it = layout.channelIndex.find(name);
    return it == layout.channelIndex.end() ? -1 : it->second;
  }

  std::unique_ptr<DecodeBuffers> takeBuffers() const {
    std::lock_guard<std::mutex> lock(poolMutex_);
    if (pool_.empty()) return std::make_unique<DecodeBuffers>();
    std::unique_ptr<DecodeBuffers> buffers = std::move(pool_.back());
    pool_.pop_back();
    return buffers;
  }
  void returnBuffers(std::unique_ptr<DecodeBuffers> buffers) const {
    std::lock_guard<std::mutex> lock(poolMutex_);
    pool_.push_back(std::move(buffers));
  }

  exr_context_t context_;
  std::vector<PartLayout> parts_;
  std::string headerError_;  // the first error Core reported (and recovered from) in the header
  mutable std::mutex poolMutex_;
  mutable std::vector<std::unique_ptr<DecodeBuffers>> pool_;
};

bool CoreScanlines::readRows(int part, int y0, int y1, const std::vector<ChannelTarget>& channels,
                             size_t stride, float* out, std::string& error) const {
  const PartLayout& layout = parts_[part];
  const size_t width = size_t(layout.width);
  // Per file channel: its byte offset within a stored row and where it goes (-1: skipped).
  std::vector<size_t> rowOffset;
  std::vector<long> target(layout.channels.size(), -1);
  size_t rowBytes = 0;
  for (const PartChannel& channel : layout.channels) {
    rowOffset.push_back(rowBytes);
    rowBytes += width * (channel.type == EXR_PIXEL_HALF ? 2 : 4);
  }
  for (const ChannelTarget& t : channels)
    target[size_t(channelIndex(layout, t.name))] = long(t.offset);

  std::unique_ptr<DecodeBuffers> buffers = takeBuffers();
  std::vector<uint8_t>& packed = buffers->packed;
  std::vector<uint8_t>& pixels = buffers->pixels;
  lastExrCoreError().clear();
  const int firstChunk = y0 / layout.linesPerChunk * layout.linesPerChunk;
  for (int chunkY = firstChunk; chunkY < y1; chunkY += layout.linesPerChunk) {
    auto fail = [&](const std::string& why) {
      error = fmt::format("rows {}-{}: {}", chunkY, chunkY + layout.linesPerChunk,
                          lastExrCoreError().empty() ? why : lastExrCoreError());
      return false;
    };
    exr_chunk_info_t chunk;
    if (exr_read_scanline_chunk_info(context_, part, layout.dataY + chunkY, &chunk) !=
        EXR_ERR_SUCCESS)
      return fail("no chunk");
    if (chunk.height <= 0 || chunk.unpacked_size != size_t(chunk.height) * rowBytes)
      return fail("chunk size does not match the channel list");
    packed.resize(chunk.packed_size);
    if (exr_read_chunk(context_, part, &chunk, packed.data()) != EXR_ERR_SUCCESS)
      return fail("cannot read chunk");
    const uint8_t* raw = packed.data();
    if (chunk.packed_size != chunk.unpacked_size) {  // else stored raw (incompressible)
      if (layout.compression == EXR_COMPRESSION_NONE) return fail("chunk has the wrong size");
      pixels.resize(chunk.unpacked_size);
      if (!buffers->inflater ||
          !inflateZipChunk(buffers->inflater.get(), packed, buffers->scratch, pixels))
        return fail("corrupt zip data");
      raw = pixels.data();
    }
    const int top = chunk.start_y - layout.dataY;
    for (int y = std::max(top, y0); y < std::min(top + chunk.height, y1); ++y) {
      const uint8_t* row = raw + size_t(y - top) * rowBytes;
      float* dst = out + size_t(y - y0) * width * stride;
      for (size_t c = 0; c < layout.channels.size(); ++c)
        if (target[c] >= 0)
          unpackRow(row + rowOffset[c], layout.channels[c].type, width, stride,
                    dst + size_t(target[c]));
    }
  }
  returnBuffers(std::move(buffers));
  return true;
}

bool CoreScanlines::storedChunks(int part, int y0, int y1, std::vector<uint64_t>& sizes,
                                 std::vector<uint8_t>* bytes, std::string& error) const {
  sizes.clear();
  if (bytes) bytes->clear();
  if (part < 0 || part >= int(parts_.size()) || !parts_[size_t(part)].scanline) {
    error = "not a scanline part OpenEXRCore read";
    return false;
  }
  const PartLayout& layout = parts_[size_t(part)];
  if (y0 < 0 || y1 > layout.height || y0 > y1) {
    error = fmt::format("rows {}-{} are outside the data window (0-{})", y0, y1, layout.height);
    return false;
  }
  lastExrCoreError().clear();
  const int firstChunk = y0 / layout.linesPerChunk * layout.linesPerChunk;
  for (int chunkY = firstChunk; chunkY < y1; chunkY += layout.linesPerChunk) {
    // Core checks the offset (past the chunk table, inside the file), the leader (part number,
    // first row) and the packed size (at most the part's unpacked chunk size, inside the
    // file), so `packed_size` bounds what is allocated and read here.
    exr_chunk_info_t chunk;
    if (exr_read_scanline_chunk_info(context_, part, layout.dataY + chunkY, &chunk) !=
        EXR_ERR_SUCCESS) {
      error = fmt::format("rows {}-{}: {}", chunkY, chunkY + layout.linesPerChunk,
                          lastExrCoreError().empty() ? "no chunk" : lastExrCoreError());
      return false;
    }
    sizes.push_back(chunk.packed_size);
    if (!bytes) continue;
    const size_t at = bytes->size();
    bytes->resize(at + chunk.packed_size);
    if (exr_read_chunk(context_, part, &chunk, bytes->data() + at) != EXR_ERR_SUCCESS) {
      error = fmt::format("rows {}-{}: {}", chunkY, chunkY + layout.linesPerChunk,
                          lastExrCoreError().empty() ? "cannot read chunk" : lastExrCoreError());
      return false;
    }
  }
  return true;
}

}  // namespace

std::unique_ptr<ExrCoreScanlines> ExrCoreScanlines::open(const std::string& path) {
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = &captureExrCoreError;
  // Errors are kept, not printed: Core recovers from some (it drops an attribute it cannot
  // parse and reads on), and then its header is not the one OIIO's reader sees.
  exr_context_t context = nullptr;
  lastExrCoreError().clear();
  const exr_result_t started = exr_start_read(&context, path.c_str(), &init);
  const std::string headerError = lastExrCoreError();
  if (started != EXR_ERR_SUCCESS) {
    exr_finish(&context);
    return nullptr;
  }
  int count = 0;
  exr_get_count(context, &count);
  std::vector<PartLayout> parts(size_t(std::max(count, 0)));
  for (int p = 0; p < count; ++p) {
    PartLayout& layout = parts[size_t(p)];
    exr_storage_t storage;
    exr_attr_box2i_t window;
    const exr_attr_chlist_t* list = nullptr;
    int32_t lines = 0;
    if (exr_get_storage(context, p, &storage) != EXR_ERR_SUCCESS ||
        exr_get_compression(context, p, &layout.compression) != EXR_ERR_SUCCESS ||
        exr_get_data_window(context, p, &window) != EXR_ERR_SUCCESS ||
        exr_get_channels(context, p, &list) != EXR_ERR_SUCCESS || !list)
      continue;  // stays unhandled; OIIO reads (or rejects) it
    if (storage == EXR_STORAGE_SCANLINE &&
        exr_get_scanlines_per_chunk(context, p, &lines) == EXR_ERR_SUCCESS && lines > 0) {
      layout.scanline = true;
      layout.linesPerChunk = lines;
    }
    layout.dataX = window.min.x;
    layout.dataY = window.min.y;
    layout.width = window.max.x - window.min.x + 1;
    layout.height = window.max.y - window.min.y + 1;
    for (int c = 0; c < list->num_channels; ++c) {
      const exr_attr_chlist_entry_t& entry = list->entries[c];
      layout.channels.push_back({std::string(entry.name.str, size_t(entry.name.length)),
                                 entry.pixel_type, entry.x_sampling != 1 || entry.y_sampling != 1});
      layout.channelIndex.emplace(layout.channels.back().name, c);  // the first of a name
    }
  }
  return std::make_unique<CoreScanlines>(context, std::move(parts), headerError);
}

}  // namespace pf
