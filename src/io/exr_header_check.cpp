// A bounds-checked scan of an EXR's headers, offset tables and chunk headers ("File
// Layout" in the OpenEXR documentation) that refuses, before any allocation that depends
// on the header, what the file cannot hold or passforge cannot read.
#include "io/exr_header_check.h"

#include <fmt/core.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <vector>

#include "core/error.h"
#include "core/limits.h"
#include "io/exr_compression.h"

namespace pf {
namespace {

constexpr uint32_t kMagic = 20000630;
constexpr uint32_t kTiledFlag = 0x200, kLongNamesFlag = 0x400, kNonImageFlag = 0x800,
                   kMultipartFlag = 0x1000;

// Random access to the file's bytes; false when [offset, offset + n) is past the end.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual uint64_t size() const = 0;
  virtual bool read(uint64_t offset, size_t n, uint8_t* dst) = 0;
};

class MemorySource final : public ByteSource {
 public:
  MemorySource(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint64_t size() const override { return size_; }
  bool read(uint64_t offset, size_t n, uint8_t* dst) override {
    if (offset > size_ || n > size_ - offset) return false;
    if (n) std::memcpy(dst, data_ + offset, n);
    return true;
  }

 private:
  const uint8_t* data_;
  size_t size_;
};

// Reads through a 64 KiB block cache: the header is read a few bytes at a time.
class FileSource final : public ByteSource {
 public:
  FileSource(std::FILE* file, uint64_t size) : file_(file), size_(size) {}
  ~FileSource() override { std::fclose(file_); }
  uint64_t size() const override { return size_; }
  bool read(uint64_t offset, size_t n, uint8_t* dst) override {
    if (offset > size_ || n > size_ - offset) return false;
    if (n == 0) return true;
    if (offset >= blockStart_ && offset + n <= blockStart_ + block_.size()) {
      std::memcpy(dst, block_.data() + (offset - blockStart_), n);
      return true;
    }
    if (n > kBlock) return readAt(offset, n, dst);
    block_.resize(size_t(std::min<uint64_t>(kBlock, size_ - offset)));
    blockStart_ = offset;
    if (!readAt(offset, block_.size(), block_.data())) {
      block_.clear();
      return false;
    }
    std::memcpy(dst, block_.data(), n);
    return true;
  }

 private:
  static constexpr size_t kBlock = 64 << 10;
  bool readAt(uint64_t offset, size_t n, uint8_t* dst) {
    if (offset > uint64_t(std::numeric_limits<off_t>::max())) return false;
    return fseeko(file_, off_t(offset), SEEK_SET) == 0 && std::fread(dst, 1, n, file_) == n;
  }
  std::FILE* file_;
  uint64_t size_;
  std::vector<uint8_t> block_;
  uint64_t blockStart_ = 0;
};

struct SampledChannel {
  std::string name;
  int32_t xSampling = 1, ySampling = 1;
};

// The layout Imf::RgbaOutputFile writes with WRITE_YC/WRITE_YCA (optionally under one layer
// prefix): Y and A at full resolution, RY and BY at half in x and y. Sets `prefix` to the
// layer prefix with its dot ("" for bare channels).
bool luminanceChromaPrefix(const std::vector<SampledChannel>& channels, std::string& prefix) {
  std::map<std::string, std::pair<int32_t, int32_t>> byShortName;
  bool first = true;
  for (const SampledChannel& c : channels) {
    const size_t dot = c.name.rfind('.');
    const std::string layer = dot == std::string::npos ? "" : c.name.substr(0, dot + 1);
    if (first) prefix = layer;
    first = false;
    if (layer != prefix) return false;
    byShortName[c.name.substr(layer.size())] = {c.xSampling, c.ySampling};
  }
  const std::pair<int32_t, int32_t> full{1, 1}, half{2, 2};
  auto has = [&](const char* n, std::pair<int32_t, int32_t> s) {
    auto it = byShortName.find(n);
    return it != byShortName.end() && it->second == s;
  };
  const size_t alpha = byShortName.count("A") ? 1 : 0;
  if (alpha && !has("A", full)) return false;
  if (has("Y", full) && has("RY", half) && has("BY", half)) return byShortName.size() == 3 + alpha;
  return false;
}

struct Part {
  std::string name;
  std::string type;  // the "type" attribute; "" when absent
  bool hasDataWindow = false, hasChannels = false, hasCompression = false, hasTiles = false;
  int32_t minX = 0, minY = 0, maxX = 0, maxY = 0;
  int compression = 0;
  uint32_t tileX = 0, tileY = 0;
  int levelMode = 0, roundingMode = 0;
  int64_t chunkCountAttribute = -1;  // -1: absent
  uint64_t channels = 0;
  uint64_t bytesPerPixel = 0;  // as stored: 2 per half channel, 4 per float or uint
  std::string subsampled;      // the first channel with x/y sampling other than 1, described
  std::vector<SampledChannel> sampledChannels;  // every channel with its sampling
  bool tiled = false;
  uint64_t chunks = 0;  // computed from the window and the compression or tiles
};

class Checker {
 public:
  Checker(std::string name, ByteSource& source, uint64_t maxImageBytes)
      : name_(std::move(name)), src_(source), maxImageBytes_(maxImageBytes) {}

  ExrHeaderSummary run();

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw RuntimeError(fmt::format("cannot open EXR '{}': {}", name_, why));
  }
  [[noreturn]] void failPart(size_t p, const std::string& why) const {
    fail(fmt::format("part {}{}: {}", p,
                     parts_[p].name.empty() ? "" : " ('" + parts_[p].name + "')", why));
  }
  void need(uint64_t offset, size_t n, uint8_t* dst, const char* what) {
    if (!src_.read(offset, n, dst))
      fail(fmt::format("the header ends inside {} at byte {} (the file has {} bytes: truncated?)",
                       what, offset, src_.size()));
  }
  uint8_t byteAt(const char* what) {
    uint8_t b = 0;
    need(pos_, 1, &b, what);
    ++pos_;
    return b;
  }
  int32_t int32At(const char* what) {
    uint8_t b[4];
    need(pos_, 4, b, what);
    pos_ += 4;
    return int32_t(uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 |
                   uint32_t(b[3]) << 24);
  }
  // A null-terminated name of at most `maxLength` characters.
  std::string nameAt(size_t maxLength, const char* what) {
    std::string s;
    for (;;) {
      const uint8_t c = byteAt(what);
      if (c == 0) return s;
      if (s.size() == maxLength)
        fail(fmt::format("{} at byte {} is longer than {} characters", what, pos_ - s.size() - 1,
                         maxLength));
      s.push_back(char(c));
    }
  }
  void readHeader(Part& part);
  void readAttribute(Part& part, const std::string& attribute, const std::string& type,
                     uint64_t begin, uint64_t size);
  void checkPart(size_t p);
  void checkChunks(size_t p, uint64_t tableOffset);

  std::string name_;
  ByteSource& src_;
  uint64_t maxImageBytes_;
  uint64_t pos_ = 0;
  size_t maxNameLength_ = 31;
  bool multipart_ = false;
  bool luminanceChroma_ = false;
  std::string luminanceChromaLayer_;
  std::vector<Part> parts_;
};

int32_t int32From(const uint8_t* b) {
  return int32_t(uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 |
                 uint32_t(b[3]) << 24);
}

uint64_t uint64From(const uint8_t* b) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = v << 8 | b[i];
  return v;
}

// Products and sums that saturate at 2^63 instead of wrapping: a header may declare anything.
constexpr uint64_t kHuge = uint64_t(1) << 63;
uint64_t mul(uint64_t a, uint64_t b) {
  return a != 0 && b > kHuge / a ? kHuge : std::min(a * b, kHuge);
}
uint64_t add(uint64_t a, uint64_t b) {
  return std::min(a + std::min(b, kHuge), kHuge);
}

std::string gib(uint64_t bytes) {
  return fmt::format("{:.1f} GiB", double(bytes) / double(uint64_t(1) << 30));
}

void Checker::readAttribute(Part& part, const std::string& attribute, const std::string& type,
                            uint64_t begin, uint64_t size) {
  auto value = [&](size_t n) {
    if (size < n)
      fail(fmt::format("attribute '{}' ({}) has {} bytes, fewer than the {} its type needs",
                       attribute, type, size, n));
    std::vector<uint8_t> bytes(n);
    need(begin, n, bytes.data(), "an attribute value");
    return bytes;
  };
  if (attribute == "dataWindow" && type == "box2i") {
    const std::vector<uint8_t> b = value(16);
    part.minX = int32From(&b[0]);
    part.minY = int32From(&b[4]);
    part.maxX = int32From(&b[8]);
    part.maxY = int32From(&b[12]);
    part.hasDataWindow = true;
  } else if (attribute == "compression" && type == "compression") {
    part.compression = value(1)[0];
    part.hasCompression = true;
  } else if (attribute == "tiles" && type == "tiledesc") {
    const std::vector<uint8_t> b = value(9);
    part.tileX = uint32_t(int32From(&b[0]));
    part.tileY = uint32_t(int32From(&b[4]));
    part.levelMode = b[8] & 0x0f;
    part.roundingMode = b[8] >> 4;
    part.hasTiles = true;
  } else if (attribute == "chunkCount" && type == "int") {
    part.chunkCountAttribute = int32From(value(4).data());
  } else if ((attribute == "type" || attribute == "name") && type == "string") {
    std::string s(size_t(std::min<uint64_t>(size, 256)), '\0');
    need(begin, s.size(), reinterpret_cast<uint8_t*>(s.data()), "an attribute value");
    (attribute == "type" ? part.type : part.name) = s;
  } else if (attribute == "channels" && type == "chlist") {
    // name\0, int32 pixel type, uint8 pLinear, 3 reserved, int32 xSampling, ySampling; "\0".
    const uint64_t end = begin + size;
    const uint64_t saved = pos_;
    pos_ = begin;
    for (;;) {
      if (pos_ >= end)
        fail(fmt::format("the channel list of part {} is not terminated", parts_.size()));
      const std::string channel = nameAt(std::max<size_t>(maxNameLength_, 255), "a channel name");
      if (channel.empty()) break;
      if (pos_ + 16 > end) fail(fmt::format("channel '{}' runs past its channel list", channel));
      const int32_t pixelType = int32At("a channel");
      pos_ += 4;
      const int32_t xs = int32At("a channel"), ys = int32At("a channel");
      if (pixelType < 0 || pixelType > 2)
        fail(fmt::format("channel '{}' has pixel type {} (0 uint, 1 half, 2 float)", channel,
                         pixelType));
      part.sampledChannels.push_back({channel, xs, ys});
      if ((xs != 1 || ys != 1) && part.subsampled.empty())
        part.subsampled = fmt::format("channel '{}' is subsampled {}x{}", channel, xs, ys);
      ++part.channels;
      part.bytesPerPixel += pixelType == 1 ? 2 : 4;
    }
    pos_ = saved;
    part.hasChannels = true;
  }
}

void Checker::readHeader(Part& part) {
  for (;;) {
    const std::string attribute = nameAt(maxNameLength_, "an attribute name");
    if (attribute.empty()) return;
    const std::string type = nameAt(maxNameLength_, "an attribute type name");
    const int32_t size = int32At("an attribute size");
    if (size < 0) fail(fmt::format("attribute '{}' has a negative size ({})", attribute, size));
    if (uint64_t(size) > src_.size() - pos_)
      fail(
          fmt::format("attribute '{}' ({} bytes) runs past the end of the file ({} bytes: "
                      "truncated?)",
                      attribute, size, src_.size()));
    const uint64_t begin = pos_;
    readAttribute(part, attribute, type, begin, uint64_t(size));
    pos_ = begin + uint64_t(size);
  }
}

// Lines per chunk of a compression by OpenEXR's number; 0 for a number it does not define.
int linesPerChunk(int compression) {
  const ExrCompression* known = exrCompressionNumbered(compression);
  return known ? known->linesPerChunk : 0;
}

// Every channel of the part as 32-bit float, as the readers decode it.
uint64_t decodedBytes(const Part& part) {
  const uint64_t width = uint64_t(int64_t(part.maxX) - part.minX + 1);
  const uint64_t height = uint64_t(int64_t(part.maxY) - part.minY + 1);
  return mul(mul(mul(width, height), std::max<uint64_t>(part.channels, 1)), 4);
}

// How many times its packed size a chunk can grow when decoded, for the compressions
// whose bound is known: none stores raw bytes; RLE turns 2 bytes into at most 128; deflate
// (zips, zip, and pxr24's 24-bit values) grows 1032 times at most. 0: no bound checked
// (piz, b44, b44a, dwaa, dwab; the image-memory budget still holds).
uint64_t maxExpansion(int compression) {
  switch (compression) {
    case 0:
      return 1;
    case 1:
      return 64;
    case 2:
    case 3:
      return 1032;
    case 5:
      return 1376;  // 1032 * 4 / 3: 32-bit floats are stored as 24 bits
    default:
      return 0;
  }
}

const char* compressionName(int compression) {
  const ExrCompression* known = exrCompressionNumbered(compression);
  return known ? known->name : "unknown";
}

int64_t levelSize(int64_t size, int level, bool roundUp) {
  const int64_t s = roundUp ? (size + (int64_t(1) << level) - 1) >> level : size >> level;
  return std::max<int64_t>(s, 1);
}

int levelCount(int64_t size, bool roundUp) {
  int floorLog = 0;
  while ((int64_t(1) << (floorLog + 1)) <= size) ++floorLog;
  const bool exact = (int64_t(1) << floorLog) == size;
  return (roundUp && !exact ? floorLog + 1 : floorLog) + 1;
}

void Checker::checkPart(size_t p) {
  Part& part = parts_[p];
  if (!part.hasDataWindow) failPart(p, "the header has no dataWindow");
  if (!part.hasChannels) failPart(p, "the header has no channels");
  if (!part.hasCompression) failPart(p, "the header has no compression");
  if (part.type == "deepscanline" || part.type == "deeptile")
    failPart(p, fmt::format("the part is deep ({}), which passforge does not read", part.type));
  if (!part.subsampled.empty()) {
    std::string prefix;
    if (!luminanceChromaPrefix(part.sampledChannels, prefix))
      failPart(p, part.subsampled +
                      " and the channels are not a luminance/chroma image (Y, RY, BY and "
                      "optionally A); passforge reads other channels only sampled 1x1");
    if (multipart_)
      failPart(p,
               "a luminance/chroma (Y, RY, BY) part in a multi-part file; passforge reads "
               "luminance/chroma images only as single-part files");
    if (part.tiled)
      failPart(p,
               "a tiled luminance/chroma (Y, RY, BY) image; passforge reads them only as "
               "scanline files");
    luminanceChroma_ = true;
    luminanceChromaLayer_ = prefix;
  }
  const int64_t width = int64_t(part.maxX) - part.minX + 1;
  const int64_t height = int64_t(part.maxY) - part.minY + 1;
  const std::string window =
      fmt::format("data window ({},{})-({},{})", part.minX, part.minY, part.maxX, part.maxY);
  if (width <= 0 || height <= 0) failPart(p, fmt::format("the {} is empty or inverted", window));
  if (width > std::numeric_limits<int32_t>::max() || height > std::numeric_limits<int32_t>::max())
    failPart(p, fmt::format("the {} is {}x{}, over 2^31-1 pixels a side", window, width, height));
  const int lines = linesPerChunk(part.compression);
  if (lines == 0) failPart(p, fmt::format("unknown compression {}", part.compression));

  if (part.tiled) {
    if (!part.hasTiles) failPart(p, "the part is tiled but has no tiles attribute");
    if (part.tileX == 0 || part.tileY == 0 ||
        part.tileX > uint32_t(std::numeric_limits<int32_t>::max()) ||
        part.tileY > uint32_t(std::numeric_limits<int32_t>::max()))
      failPart(p, fmt::format("the tile size {}x{} is not positive", int32_t(part.tileX),
                              int32_t(part.tileY)));
    if (part.levelMode > 2 || part.roundingMode > 1)
      failPart(p, fmt::format("unknown tile level mode {} or rounding mode {}", part.levelMode,
                              part.roundingMode));
    const bool up = part.roundingMode == 1;
    auto tilesOf = [](int64_t size, uint32_t tile) { return (size + tile - 1) / int64_t(tile); };
    uint64_t chunks = 0;
    if (part.levelMode == 0) {
      chunks = mul(uint64_t(tilesOf(width, part.tileX)), uint64_t(tilesOf(height, part.tileY)));
    } else if (part.levelMode == 1) {
      const int levels = levelCount(std::max(width, height), up);
      for (int l = 0; l < levels; ++l)
        chunks = add(chunks, mul(uint64_t(tilesOf(levelSize(width, l, up), part.tileX)),
                                 uint64_t(tilesOf(levelSize(height, l, up), part.tileY))));
    } else {
      const int xLevels = levelCount(width, up), yLevels = levelCount(height, up);
      for (int ly = 0; ly < yLevels; ++ly)
        for (int lx = 0; lx < xLevels; ++lx)
          chunks = add(chunks, mul(uint64_t(tilesOf(levelSize(width, lx, up), part.tileX)),
                                   uint64_t(tilesOf(levelSize(height, ly, up), part.tileY))));
    }
    part.chunks = chunks;
  } else {
    part.chunks = uint64_t((height + lines - 1) / lines);
  }
  if (part.chunkCountAttribute >= 0 && uint64_t(part.chunkCountAttribute) != part.chunks)
    failPart(p, fmt::format("its chunkCount attribute says {} chunks, but the {} ({}x{}) needs {}",
                            part.chunkCountAttribute, window, width, height, part.chunks));
  if (multipart_ && part.chunkCountAttribute < 0)
    failPart(p, "a part of a multi-part file without a chunkCount attribute");
  // Every chunk takes at least its offset-table entry and a chunk header of 8 bytes or more.
  if (part.chunks > src_.size() / 16)
    failPart(p, fmt::format("the {} ({}x{}) needs {} chunks; a file of {} bytes cannot hold them "
                            "(truncated, or a damaged header?)",
                            window, width, height, part.chunks, src_.size()));
  const uint64_t decoded = decodedBytes(part);
  if (decoded > maxImageBytes_)
    failPart(p, fmt::format("the {} ({}x{}, {} channels) decodes to {}, over the image-memory "
                            "limit of {} ({})",
                            window, width, height, part.channels, gib(decoded), gib(maxImageBytes_),
                            limitHint(Limit::ImageMemory)));
}

void Checker::checkChunks(size_t p, uint64_t tableOffset) {
  const Part& part = parts_[p];
  const uint64_t firstChunk = [&] {
    uint64_t end = tableOffset;
    for (size_t q = p; q < parts_.size(); ++q) end += parts_[q].chunks * 8;
    return end;
  }();
  const size_t header = (multipart_ ? 4 : 0) + (part.tiled ? 20 : 8);
  const int64_t width = int64_t(part.maxX) - part.minX + 1;
  const int64_t height = int64_t(part.maxY) - part.minY + 1;
  std::vector<uint8_t> table(size_t(part.chunks) * 8);
  need(tableOffset, table.size(), table.data(), "the chunk offset table");
  uint8_t h[24];
  for (uint64_t c = 0; c < part.chunks; ++c) {
    const uint64_t offset = uint64From(&table[size_t(c) * 8]);
    auto chunkFail = [&](const std::string& why) {
      failPart(p, fmt::format("chunk {} of {} (data window {}x{}): {}", c, part.chunks, width,
                              height, why));
    };
    if (offset == 0) chunkFail("its offset-table entry is 0 (the writer did not finish the file)");
    if (offset < firstChunk || offset > src_.size() || src_.size() - offset < header)
      chunkFail(
          fmt::format("its offset-table entry points at byte {}, outside the chunks "
                      "(bytes {}-{} of the file)",
                      offset, firstChunk, src_.size()));
    if (!src_.read(offset, header, h)) chunkFail("its chunk header cannot be read");
    const uint8_t* q = h;
    if (multipart_) {
      const int32_t partNumber = int32From(q);
      q += 4;
      if (partNumber != int32_t(p))
        chunkFail(fmt::format("the chunk at byte {} belongs to part {}", offset, partNumber));
    }
    uint64_t chunkWidth = 0, chunkHeight = 0;  // of the pixels the chunk decodes to
    if (!part.tiled) {
      const int32_t y = int32From(q);
      if (y < part.minY || y > part.maxY)
        chunkFail(fmt::format("the chunk at byte {} starts at row {}, outside the data window",
                              offset, y));
      q += 4;
      chunkWidth = uint64_t(width);
      chunkHeight =
          uint64_t(std::min<int64_t>(linesPerChunk(part.compression), int64_t(part.maxY) - y + 1));
    } else {
      const int32_t tx = int32From(q), ty = int32From(q + 4), lx = int32From(q + 8),
                    ly = int32From(q + 12);
      q += 16;
      const bool up = part.roundingMode == 1;
      const int xLevels =
          part.levelMode == 0
              ? 1
              : levelCount(part.levelMode == 1 ? std::max(width, height) : width, up);
      const int yLevels = part.levelMode == 0   ? 1
                          : part.levelMode == 1 ? xLevels
                                                : levelCount(height, up);
      if (lx < 0 || ly < 0 || lx >= xLevels || ly >= yLevels || (part.levelMode == 1 && lx != ly))
        chunkFail(
            fmt::format("the tile at byte {} is of level ({},{}), which the part does not have",
                        offset, lx, ly));
      const int64_t levelW = levelSize(width, lx, up), levelH = levelSize(height, ly, up);
      const int64_t x0 = int64_t(tx) * part.tileX, y0 = int64_t(ty) * part.tileY;
      if (tx < 0 || ty < 0 || x0 >= levelW || y0 >= levelH)
        chunkFail(fmt::format("the tile at byte {} is tile ({},{}), outside its level ({}x{})",
                              offset, tx, ty, levelW, levelH));
      chunkWidth = uint64_t(std::min<int64_t>(part.tileX, levelW - x0));
      chunkHeight = uint64_t(std::min<int64_t>(part.tileY, levelH - y0));
    }
    const int32_t packed = int32From(q);
    if (packed < 0 || uint64_t(packed) > src_.size() - offset - header)
      chunkFail(
          fmt::format("the chunk at byte {} holds {} bytes, past the end of the file ({} "
                      "bytes: truncated?)",
                      offset, packed, src_.size()));
    const uint64_t unpacked = mul(mul(chunkWidth, chunkHeight), part.bytesPerPixel);
    const uint64_t expansion = maxExpansion(part.compression);
    const bool tooSmall = part.compression == 0
                              ? uint64_t(packed) != unpacked
                              : expansion && unpacked > add(mul(uint64_t(packed), expansion), 64);
    if (tooSmall)
      chunkFail(
          fmt::format("the chunk at byte {} holds {} bytes, which {} cannot decode to the {} "
                      "bytes of {}x{} pixels the header declares (at most {}:1)",
                      offset, packed, compressionName(part.compression), unpacked, chunkWidth,
                      chunkHeight, expansion));
  }
}

ExrHeaderSummary Checker::run() {
  uint8_t start[8];
  if (!src_.read(0, 8, start))
    fail(fmt::format("not an OpenEXR file ({} bytes, fewer than a header)", src_.size()));
  if (uint32_t(int32From(start)) != kMagic) fail("not an OpenEXR file (no magic number)");
  const uint32_t version = uint32_t(int32From(start + 4));
  if ((version & 0xff) != 2)
    fail(fmt::format("OpenEXR file version {} (passforge reads version 2)", version & 0xff));
  if (version & kLongNamesFlag) maxNameLength_ = 255;
  multipart_ = (version & kMultipartFlag) != 0;
  if ((version & kNonImageFlag) && !multipart_)
    fail("the file holds deep data, which passforge does not read");
  pos_ = 8;
  for (;;) {
    if (multipart_ && !parts_.empty()) {
      uint8_t next = 0;
      need(pos_, 1, &next, "the list of part headers");
      if (next == 0) {
        ++pos_;
        break;
      }
    }
    Part part;
    readHeader(part);
    part.tiled = multipart_ ? part.type == "tiledimage" || part.type == "deeptile"
                            : (version & kTiledFlag) != 0;
    parts_.push_back(std::move(part));
    if (!multipart_) break;
    if (parts_.size() > src_.size() / 16) fail("more part headers than the file can hold");
  }
  if (parts_.empty()) fail("the file has no part headers");

  ExrHeaderSummary summary;
  summary.parts = int(parts_.size());
  summary.headerBytes = pos_;
  uint64_t chunks = 0;
  for (size_t p = 0; p < parts_.size(); ++p) {
    checkPart(p);
    chunks = add(chunks, parts_[p].chunks);
    summary.decodedBytes = std::max(summary.decodedBytes, decodedBytes(parts_[p]));
  }
  if (chunks > (src_.size() - pos_) / 8)
    fail(
        fmt::format("the chunk offset tables ({} entries for {} part{}, {}x{} data window in "
                    "part 0) run past the end of the file ({} bytes: truncated?)",
                    chunks, parts_.size(), parts_.size() == 1 ? "" : "s",
                    int64_t(parts_[0].maxX) - parts_[0].minX + 1,
                    int64_t(parts_[0].maxY) - parts_[0].minY + 1, src_.size()));
  summary.chunks = chunks;
  summary.luminanceChroma = luminanceChroma_;
  summary.luminanceChromaLayer = luminanceChromaLayer_;
  uint64_t table = pos_;
  for (size_t p = 0; p < parts_.size(); ++p) {
    checkChunks(p, table);
    table += parts_[p].chunks * 8;
  }
  return summary;
}

}  // namespace

uint64_t maxImageMemoryBytes() {
  return limitAmount(Limit::ImageMemory);
}

ExrHeaderSummary checkExrFile(const std::string& path, uint64_t maxImageBytes) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw RuntimeError(fmt::format("cannot open EXR '{}': {}", path, ec.message()));
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file)
    throw RuntimeError(fmt::format("cannot open EXR '{}': {}", path, std::strerror(errno)));
  FileSource source(file, size);
  return Checker(path, source, maxImageBytes).run();
}

ExrHeaderSummary checkExrBytes(const std::string& name, const uint8_t* data, size_t size,
                               uint64_t maxImageBytes) {
  MemorySource source(data, size);
  return Checker(name, source, maxImageBytes).run();
}

}  // namespace pf
