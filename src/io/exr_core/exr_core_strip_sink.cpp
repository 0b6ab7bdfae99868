// Core writes the header, the chunk framing and the offset table; chunks are packed
// (per row, per channel in file order, little-endian), byte-transformed (zip_bytes.h) and
// deflated here, in parallel, then handed to Core in order.
#include "io/exr_core/exr_core_strip_sink.h"

#include <Imath/half.h>
#include <fmt/core.h>
#include <libdeflate.h>
#include <openexr.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <numeric>

#include "core/error.h"
#include "io/exr_compression.h"
#include "io/exr_core/exr_core_attributes.h"
#include "io/exr_core/exr_core_error.h"
#include "io/exr_core/zip_bytes.h"

namespace pf {
namespace {

static_assert(std::endian::native == std::endian::little, "EXR pixel data is little-endian");

// EXR's box2i has an inclusive max, Box2i an exclusive one.
exr_attr_box2i_t exrBox(const Box2i& box) {
  return {{{box.minX, box.minY}}, {{box.maxX - 1, box.maxY - 1}}};
}

constexpr int kDefaultZipLevel = 4;      // OpenEXR 3.1's (Imf::Header::zipCompressionLevel)
constexpr size_t kShortNameLength = 31;  // EXR names without the long-names flag

struct Compression {
  exr_compression_t type = EXR_COMPRESSION_ZIP;
  int level = kDefaultZipLevel;
  int linesPerChunk = 16;
};

// "none", "zips", "zip" or "zip:LEVEL" (1-9); false for anything else.
bool parseCompression(const std::string& name, Compression& out) {
  const size_t colon = name.find(':');
  const std::string base = name.substr(0, colon);
  if (base == "none" && colon == std::string::npos) {
    out = {EXR_COMPRESSION_NONE, 0, chunkRows(base)};
    return true;
  }
  if (base != "zip" && base != "zips") return false;
  out = {base == "zip" ? EXR_COMPRESSION_ZIP : EXR_COMPRESSION_ZIPS, kDefaultZipLevel,
         chunkRows(base)};
  if (colon == std::string::npos) return true;
  const std::string level = name.substr(colon + 1);
  if (level.size() != 1 || level[0] < '1' || level[0] > '9') return false;
  out.level = level[0] - '0';
  return true;
}

struct Deflater {
  libdeflate_compressor* compressor = nullptr;
  std::vector<uint8_t> split;
  explicit Deflater(int level) : compressor(libdeflate_alloc_compressor(level)) {}
  ~Deflater() { libdeflate_free_compressor(compressor); }
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;
};

}  // namespace

bool ExrCoreStripSink::supports(const ExrStripSpec& spec, std::string& why) {
  Compression compression;
  if (!parseCompression(spec.compression, compression)) {
    why = "compression " + spec.compression;
    return false;
  }
  return coreAttributesSupported(spec.metadata, spec.otherAttributes, why);
}

struct ExrCoreStripSink::Impl {
  std::string displayPath;
  exr_context_t context = nullptr;
  Compression compression;
  int dataY = 0, width = 0, height = 0;
  std::vector<size_t> fileOrder;  // file channel k is spec channel fileOrder[k]
  std::vector<bool> isHalf;       // per spec channel
  size_t rowBytes = 0;            // one stored row of every channel
  std::vector<float> pending;     // rows of the chunk being filled
  int pendingTop = 0;             // its first row
  int nextRow = 0;
  tbb::enumerable_thread_specific<Deflater> deflaters;

  explicit Impl(int level) : deflaters([level] { return Deflater(level); }) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw RuntimeError(fmt::format("cannot write EXR '{}': {}{}", displayPath, what,
                                   lastExrCoreError().empty() ? "" : ": " + lastExrCoreError()));
  }

  size_t channels() const { return isHalf.size(); }

  // Rows [top, top + rows) from `pixels` (interleaved floats) to the stored, compressed chunk.
  std::vector<uint8_t> encodeChunk(const float* pixels, int rows) {
    const size_t n = channels();
    std::vector<uint8_t> raw(rowBytes * size_t(rows));
    uint8_t* dst = raw.data();
    for (int y = 0; y < rows; ++y)
      for (size_t c : fileOrder) {
        const float* src = pixels + size_t(y) * size_t(width) * n + c;
        if (isHalf[c]) {
          for (int x = 0; x < width; ++x, dst += 2) {
            const uint16_t bits = imath_float_to_half(src[size_t(x) * n]);
            std::memcpy(dst, &bits, 2);
          }
        } else {
          for (int x = 0; x < width; ++x, dst += 4) std::memcpy(dst, &src[size_t(x) * n], 4);
        }
      }
    if (compression.type == EXR_COMPRESSION_NONE) return raw;

    Deflater& deflater = deflaters.local();
    if (!deflater.compressor) fail("out of memory for the compressor");
    deflater.split.resize(raw.size());
    splitZipHalves(raw.data(), raw.size(), deflater.split.data());
    applyZipPredictor(deflater.split.data(), raw.size());
    std::vector<uint8_t> packed(libdeflate_zlib_compress_bound(deflater.compressor, raw.size()));
    const size_t size = libdeflate_zlib_compress(deflater.compressor, deflater.split.data(),
                                                 raw.size(), packed.data(), packed.size());
    if (size == 0 || size >= raw.size()) return raw;  // incompressible: stored raw, as Imf does
    packed.resize(size);
    return packed;
  }

  // Encodes `count` whole chunks starting at row `top` in parallel, then writes them in order.
  void writeChunks(const float* pixels, int top, int count) {
    const size_t chunkValues = size_t(compression.linesPerChunk) * size_t(width) * channels();
    std::vector<std::vector<uint8_t>> chunks(static_cast<size_t>(count));
    tbb::parallel_for(0, count, [&](int k) {
      const int rows =
          std::min(compression.linesPerChunk, height - (top + k * compression.linesPerChunk));
      chunks[size_t(k)] = encodeChunk(pixels + size_t(k) * chunkValues, rows);
    });
    for (int k = 0; k < count; ++k) {
      const int y = dataY + top + k * compression.linesPerChunk;
      const std::vector<uint8_t>& chunk = chunks[size_t(k)];
      if (exr_write_scanline_chunk(context, 0, y, chunk.data(), chunk.size()) != EXR_ERR_SUCCESS)
        fail(fmt::format("rows {}-{}", y - dataY, y - dataY + compression.linesPerChunk));
    }
  }
};

ExrCoreStripSink::ExrCoreStripSink(const std::string& path, const std::string& displayPath,
                                   const ExrStripSpec& spec) {
  Compression compression;
  std::string why;
  if (!parseCompression(spec.compression, compression))
    throw RuntimeError(fmt::format("cannot write EXR '{}': compression '{}' is not none/zip/zips",
                                   displayPath, spec.compression));
  impl_ = std::make_unique<Impl>(compression.level);
  Impl& impl = *impl_;
  impl.displayPath = displayPath;
  impl.compression = compression;
  impl.dataY = spec.dataWindow.minY;
  impl.width = spec.dataWindow.width();
  impl.height = spec.dataWindow.height();
  lastExrCoreError().clear();

  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  init.error_handler_fn = &captureExrCoreError;
  if (exr_start_write(&impl.context, path.c_str(), EXR_WRITE_FILE_DIRECTLY, &init) !=
      EXR_ERR_SUCCESS)
    impl.fail("cannot create the file");
  // Names over 31 bytes (Blender's "cycles.ViewLayer.synchronization_time") are legal since
  // OpenEXR 2 but need the long-names flag, which Core refuses them without. Set only then,
  // as OpenEXR's own writer does: readers before 1.7 refuse a file with the flag.
  size_t longestName = longestCoreAttributeName(spec.metadata, spec.otherAttributes);
  for (const std::string& name : spec.channelNames)
    longestName = std::max(longestName, name.size());
  if (longestName > kShortNameLength &&
      exr_set_longname_support(impl.context, 1) != EXR_ERR_SUCCESS)
    impl.fail("cannot allow names longer than 31 bytes");
  int part = 0;
  const exr_attr_box2i_t data = exrBox(spec.dataWindow);
  const exr_attr_box2i_t display = exrBox(spec.displayWindow);
  const exr_attr_v2f_t center{{{0.f, 0.f}}};
  if (exr_add_part(impl.context, nullptr, EXR_STORAGE_SCANLINE, &part) != EXR_ERR_SUCCESS ||
      exr_initialize_required_attr(impl.context, part, &data, &display, 1.f, &center, 1.f,
                                   EXR_LINEORDER_INCREASING_Y,
                                   compression.type) != EXR_ERR_SUCCESS ||
      // Core 3.1.5 loses both windows given to exr_initialize_required_attr (its cached
      // data window stays 0-based, the display window becomes the data window): set again.
      exr_set_data_window(impl.context, part, &data) != EXR_ERR_SUCCESS ||
      exr_set_display_window(impl.context, part, &display) != EXR_ERR_SUCCESS)
    impl.fail("cannot set up the header");
  for (size_t c = 0; c < spec.channelNames.size(); ++c) {
    const bool half = spec.channelTypes[c] == PixelType::Half;
    impl.isHalf.push_back(half);
    if (exr_add_channel(impl.context, part, spec.channelNames[c].c_str(),
                        half ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT, EXR_PERCEPTUALLY_LOGARITHMIC, 1,
                        1) != EXR_ERR_SUCCESS)
      impl.fail("cannot add channel '" + spec.channelNames[c] + "'");
    impl.rowBytes += size_t(spec.dataWindow.width()) * (half ? 2 : 4);
  }
  // EXR stores channels sorted by name; Core keeps them so.
  impl.fileOrder.resize(spec.channelNames.size());
  std::iota(impl.fileOrder.begin(), impl.fileOrder.end(), size_t(0));
  std::sort(impl.fileOrder.begin(), impl.fileOrder.end(),
            [&](size_t a, size_t b) { return spec.channelNames[a] < spec.channelNames[b]; });
  if (!setCoreAttributes(impl.context, part, spec.metadata, spec.otherAttributes, why))
    impl.fail("cannot write attribute '" + why + "'");
  if (exr_write_header(impl.context) != EXR_ERR_SUCCESS) impl.fail("cannot write the header");
}

ExrCoreStripSink::~ExrCoreStripSink() {
  if (impl_ && impl_->context) exr_finish(&impl_->context);
}

void ExrCoreStripSink::writeRows(int y0, int y1, const float* pixels) {
  Impl& impl = *impl_;
  const int lines = impl.compression.linesPerChunk;
  const size_t rowValues = size_t(impl.width) * impl.channels();
  impl.nextRow = y1;
  // Top up a partly filled chunk first.
  if (!impl.pending.empty()) {
    const int have = int(impl.pending.size() / rowValues);
    const int take = std::min(y1 - y0, lines - have);
    impl.pending.insert(impl.pending.end(), pixels, pixels + size_t(take) * rowValues);
    pixels += size_t(take) * rowValues;
    y0 += take;
    if (have + take < lines && impl.pendingTop + have + take < impl.height) return;
    impl.writeChunks(impl.pending.data(), impl.pendingTop, 1);
    impl.pending.clear();
  }
  // Whole chunks straight from the caller's rows (and the short last one).
  int whole = (y1 - y0) / lines;
  if (y1 == impl.height && (y1 - y0) % lines != 0) ++whole;
  if (whole > 0) impl.writeChunks(pixels, y0, whole);
  const int done = std::min(y1, y0 + whole * lines);
  if (done < y1) {
    impl.pendingTop = done;
    impl.pending.assign(pixels + size_t(done - y0) * rowValues,
                        pixels + size_t(y1 - y0) * rowValues);
  }
}

void ExrCoreStripSink::finish() {
  Impl& impl = *impl_;
  if (!impl.pending.empty()) {
    impl.writeChunks(impl.pending.data(), impl.pendingTop, 1);
    impl.pending.clear();
  }
  const exr_result_t result = exr_finish(&impl.context);
  impl.context = nullptr;
  if (result != EXR_ERR_SUCCESS) impl.fail("closing");
}

}  // namespace pf
