// The OpenEXRCore + libdeflate strip writer against OIIO's EXR writer: the same spec
// written both ways must read back with the same windows, channels, pixels and attributes.
#include "io/exr_core/exr_core_strip_sink.h"

#include <Imath/half.h>
#include <ImfChannelList.h>
#include <ImfDoubleAttribute.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <ImfStringVectorAttribute.h>
#include <ImfVecAttribute.h>
#include <gtest/gtest.h>
#include <openexr.h>

#include <cstring>
#include <random>
#include <regex>

#include "io/exr_reader.h"
#include "io/exr_strip_writer.h"
#include "io/exr_test_support.h"

namespace pf {
namespace {

using exr_test::TempDir;

constexpr int kWidth = 23, kHeight = 41;  // 41 rows: two whole 16-row chunks and a short one

ExrStripSpec richSpec(const std::string& compression) {
  ExrStripSpec spec;
  spec.dataWindow = Box2i::fromOriginSize(-2, 3, kWidth, kHeight);
  spec.displayWindow = Box2i::fromOriginSize(0, 0, 30, 50);
  spec.channelNames = {"R", "G", "B", "A", "depth.Z"};  // not in the file's (sorted) order
  spec.channelTypes = {PixelType::Half, PixelType::Half, PixelType::Half, PixelType::Float,
                       PixelType::Float};
  spec.compression = compression;
  spec.metadata.strings["passforge/comp/input"] = "in.exr";
  spec.metadata.strings["Copyright"] = "the studio";  // EXR "owner"
  spec.metadata.strings["ImageDescription"] = "a test";
  spec.metadata.ints["passforge/nonFinite"] = 4;
  spec.metadata.floats["screenWindowWidth"] = 1.5f;  // a required attribute
  spec.metadata.floats["ExposureTime"] = 0.02f;      // EXR "expTime"
  spec.metadata.matrices["worldToCamera"] =
      Mat4(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
  spec.otherAttributes["screenWindowCenter"] = {"float2", "0.5, 0.25"};
  // Type names as the reader reports them (OIIO's), of types OIIO can parse back.
  spec.otherAttributes["custom/v3f"] = {"vector", "1, 2.5, -3"};
  spec.otherAttributes["custom/color"] = {"color", "0.25, 0.5, 1"};
  spec.otherAttributes["custom/m33"] = {"matrix33", "1, 0, 0, 0, 2, 0, 0, 0, 3"};
  spec.otherAttributes["custom/double"] = {"double", "0.125"};
  spec.otherAttributes["custom/box"] = {"box2i", "0, 1, 10, 20"};
  spec.otherAttributes["custom/floats"] = {"float[3]", "1, 2, 3"};
  spec.otherAttributes["chromaticities"] = {"float[8]",
                                            "0.64, 0.33, 0.3, 0.6, 0.15, 0.06, 0.3127, 0.329"};
  return spec;
}

// Smooth values, or random bits (finite) that deflate cannot shrink.
std::vector<float> makePixels(bool noise) {
  std::mt19937 random(3);
  std::vector<float> pixels(size_t(kWidth) * kHeight * 5);
  for (size_t i = 0; i < pixels.size(); ++i) {
    uint32_t bits = uint32_t(random());
    if ((bits & 0x7f800000u) == 0x7f800000u) bits ^= 0x40000000u;
    float value;
    std::memcpy(&value, &bits, 4);
    // Half channels (R, G, B) get values a half holds exactly, so both writers agree.
    if (i % 5 < 3) {
      uint16_t halfBits = uint16_t(bits);
      if ((halfBits & 0x7c00u) == 0x7c00u) halfBits ^= 0x4000u;  // no Inf/NaN
      value = imath_half_to_float(halfBits);
    }
    pixels[i] = noise ? value : 0.5f + 0.25f * float(i % 13) - 0.125f * float(i % 3);
  }
  return pixels;
}

// Writes in strips of `strip` rows (not a multiple of the chunk height).
void writeStrips(const std::string& path, const ExrStripSpec& spec,
                 const std::vector<float>& pixels, int strip) {
  ExrStripWriter writer(path, spec);
  for (int y = 0; y < kHeight; y += strip) {
    const int end = std::min(kHeight, y + strip);
    writer.writeRows(y, end, pixels.data() + size_t(y) * kWidth * 5);
  }
  writer.commit();
}

std::vector<float> readAll(const ExrFile& file) {
  std::vector<const ChannelInfo*> channels;
  for (const LayerInfo& layer : file.layers())
    for (const ChannelInfo& c : layer.channels) channels.push_back(&c);
  std::vector<float> out;
  file.readChannels(channels, 0, file.parts()[0].dataWindow.height(), out);
  return out;
}

// Everything a reader sees, except the compression itself.
void expectSameFile(const std::string& path, const std::string& referencePath) {
  auto file = ExrFile::open(path);
  auto reference = ExrFile::open(referencePath);
  const PartInfo& a = file->parts()[0];
  const PartInfo& b = reference->parts()[0];
  EXPECT_EQ(a.dataWindow.minX, b.dataWindow.minX);
  EXPECT_EQ(a.dataWindow.minY, b.dataWindow.minY);
  EXPECT_EQ(a.dataWindow.width(), b.dataWindow.width());
  EXPECT_EQ(a.dataWindow.height(), b.dataWindow.height());
  EXPECT_EQ(a.displayWindow.minX, b.displayWindow.minX);
  EXPECT_EQ(a.displayWindow.minY, b.displayWindow.minY);
  EXPECT_EQ(a.displayWindow.width(), b.displayWindow.width());
  EXPECT_EQ(a.displayWindow.height(), b.displayWindow.height());
  // Both writers stamp DateTime with the time of writing, which may differ by a second.
  auto undated = [](std::map<std::string, std::string> strings) {
    strings.erase("DateTime");
    return strings;
  };
  EXPECT_EQ(undated(a.metadata.strings), undated(b.metadata.strings));
  ASSERT_TRUE(a.metadata.strings.count("DateTime"));
  EXPECT_TRUE(std::regex_match(a.metadata.strings.at("DateTime"),
                               std::regex(R"(\d{4}:\d\d:\d\d \d\d:\d\d:\d\d)")));
  EXPECT_EQ(a.metadata.ints, b.metadata.ints);
  EXPECT_EQ(a.metadata.floats, b.metadata.floats);
  EXPECT_EQ(a.metadata.matrices, b.metadata.matrices);
  ASSERT_EQ(a.otherAttributes.size(), b.otherAttributes.size());
  for (const auto& [name, text] : b.otherAttributes) {
    // OIIO's writer turns a 3-float array into a v3f; Core keeps EXR's float vector.
    if (name == "custom/floats") {
      EXPECT_EQ(a.otherAttributes.at(name).type, "float[3]");
      EXPECT_EQ(a.otherAttributes.at(name).value, "1, 2, 3");
      continue;
    }
    ASSERT_TRUE(a.otherAttributes.count(name)) << name;
    EXPECT_EQ(a.otherAttributes.at(name).type, text.type) << name;
    EXPECT_EQ(a.otherAttributes.at(name).value, text.value) << name;
  }
  ASSERT_EQ(file->layers().size(), reference->layers().size());
  for (size_t l = 0; l < file->layers().size(); ++l) {
    const LayerInfo& la = file->layers()[l];
    const LayerInfo& lb = reference->layers()[l];
    EXPECT_EQ(la.name, lb.name);
    ASSERT_EQ(la.channels.size(), lb.channels.size());
    for (size_t c = 0; c < la.channels.size(); ++c) {
      EXPECT_EQ(la.channels[c].fullName, lb.channels[c].fullName);
      EXPECT_EQ(la.channels[c].type, lb.channels[c].type);
    }
  }
  EXPECT_EQ(readAll(*file), readAll(*reference));
}

TEST(ExrCoreStripSink, SupportsNoneZipAndZipsAndTheRichSpec) {
  std::string why;
  for (const char* compression : {"none", "zip", "zips", "zip:1", "zip:9"})
    EXPECT_TRUE(ExrCoreStripSink::supports(richSpec(compression), why))
        << compression << " " << why;
  for (const char* compression : {"piz", "dwaa", "rle", "zip:0", "zip:x", "none:3"})
    EXPECT_FALSE(ExrCoreStripSink::supports(richSpec(compression), why)) << compression;
}

TEST(ExrCoreStripSink, MatchesOiiosWriterForEachCompression) {
  TempDir dir;
  const std::vector<float> pixels = makePixels(false);
  // piz is lossless and not Core's here: ExrStripWriter writes it through OIIO.
  writeStrips(dir.file("oiio.exr"), richSpec("piz"), pixels, 7);
  for (const char* compression : {"zip", "zips", "none", "zip:9"}) {
    const std::string path = dir.file(std::string("core-") + compression + ".exr");
    writeStrips(path, richSpec(compression), pixels, 5);
    SCOPED_TRACE(compression);
    expectSameFile(path, dir.file("oiio.exr"));
    EXPECT_EQ(ExrFile::open(path)->parts()[0].compression,
              std::string(compression).substr(0, std::string(compression).find(':')));
  }
}

TEST(ExrCoreStripSink, WholeImageInOneStripAndIncompressibleChunks) {
  TempDir dir;
  const std::vector<float> pixels = makePixels(true);
  writeStrips(dir.file("oiio.exr"), richSpec("piz"), pixels, kHeight);
  writeStrips(dir.file("core.exr"), richSpec("zip"), pixels, kHeight);
  expectSameFile(dir.file("core.exr"), dir.file("oiio.exr"));

  // A chunk deflate could not shrink is stored raw, as the format requires.
  exr_context_t context = nullptr;
  exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
  ASSERT_EQ(exr_start_read(&context, dir.file("core.exr").c_str(), &init), EXR_ERR_SUCCESS);
  bool anyRaw = false;
  for (int y = 3; y < 3 + kHeight; y += 16) {
    exr_chunk_info_t chunk;
    ASSERT_EQ(exr_read_scanline_chunk_info(context, 0, y, &chunk), EXR_ERR_SUCCESS);
    anyRaw |= chunk.packed_size == chunk.unpacked_size;
  }
  exr_finish(&context);
  EXPECT_TRUE(anyRaw);
}

TEST(ExrCoreStripSink, OpenEXRsOwnLibraryReadsTheFileWithEXRNames) {
  TempDir dir;
  writeStrips(dir.file("core.exr"), richSpec("zip"), makePixels(false), 16);
  Imf::InputFile in(dir.file("core.exr").c_str());
  const auto* owner = in.header().findTypedAttribute<Imf::StringAttribute>("owner");
  ASSERT_NE(owner, nullptr);
  EXPECT_EQ(owner->value(), "the studio");
  EXPECT_EQ(in.header().findTypedAttribute<Imf::StringAttribute>("Copyright"), nullptr);
  EXPECT_FLOAT_EQ(in.header().screenWindowWidth(), 1.5f);
  EXPECT_EQ(in.header().dataWindow().min.y, 3);
  EXPECT_EQ(in.header().displayWindow().max.x, 29);
  EXPECT_TRUE(in.isComplete());
}

TEST(ExrCoreStripSink, AttributesItCannotMapGoThroughOiioAndAreKept) {
  TempDir dir;
  ExrStripSpec spec = richSpec("zip");
  spec.otherAttributes["custom/ints"] = {"int[3]", "1, 2, 3"};
  std::string why;
  EXPECT_FALSE(ExrCoreStripSink::supports(spec, why));
  EXPECT_EQ(why, "custom/ints");
  writeStrips(dir.file("out.exr"), spec, makePixels(false), 9);
  auto file = ExrFile::open(dir.file("out.exr"));
  ASSERT_TRUE(file->parts()[0].otherAttributes.count("custom/ints"));
  EXPECT_EQ(file->parts()[0].otherAttributes.at("custom/ints").value, "1, 2, 3");
}

TEST(ExrCoreStripSink, OnlyIncreasingLineOrderIsCores) {
  ExrStripSpec spec = richSpec("zip");
  std::string why;
  spec.metadata.strings["openexr:lineOrder"] = "increasingY";
  EXPECT_TRUE(ExrCoreStripSink::supports(spec, why));
  spec.metadata.strings["openexr:lineOrder"] = "decreasingY";
  EXPECT_FALSE(ExrCoreStripSink::supports(spec, why));
}

// Attributes OIIO prints in forms it cannot parse back (v2i "float2i", rational
// "rational2i", string arrays, timecodes without their flags) survive a read and a write
// exactly, through both writers: OpenEXR's own library is the judge.
TEST(ExrCoreStripSink, AttributesSurviveExactlyFromOpenEXRToOpenEXR) {
  TempDir dir;
  const std::string source = dir.file("source.exr");
  Imf::Header header(4, 3);
  header.channels().insert("R", Imf::Channel(Imf::FLOAT));
  header.insert("custom/v2i", Imf::V2iAttribute(Imath::V2i(3, -4)));
  header.insert("custom/v3i", Imf::V3iAttribute(Imath::V3i(1, 2, 3)));
  header.insert("custom/v2d", Imf::V2dAttribute(Imath::V2d(0.5, 0.25)));
  header.insert("custom/double", Imf::DoubleAttribute(0.125));
  header.insert("custom/strings", Imf::StringVectorAttribute({"a", "bc"}));
  Imf::addFramesPerSecond(header, Imf::Rational(24000, 1001));
  Imf::TimeCode timeCode(1, 2, 3, 4, true);  // drop frame: a flag OIIO's text drops
  timeCode.setUserData(0xabcd);
  Imf::addTimeCode(header, timeCode);
  Imf::addKeyCode(header, Imf::KeyCode(1, 2, 3, 4, 5, 4, 64));
  Imf::addOwner(header, "the studio");
  std::vector<float> pixels(12, 0.5f);
  {
    Imf::OutputFile out(source.c_str(), header);
    Imf::FrameBuffer frame;
    frame.insert("R", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(pixels.data()), 4, 16));
    out.setFrameBuffer(frame);
    out.writePixels(3);
  }

  const PartInfo part = ExrFile::open(source)->parts()[0];
  for (const char* compression : {"zip", "piz"}) {  // Core's writer, then OIIO's
    SCOPED_TRACE(compression);
    ExrStripSpec spec;
    spec.dataWindow = spec.displayWindow = Box2i::fromOriginSize(0, 0, 4, 3);
    spec.channelNames = {"R"};
    spec.channelTypes = {PixelType::Float};
    spec.compression = compression;
    spec.metadata = part.metadata;
    spec.otherAttributes = part.otherAttributes;
    std::string why;
    EXPECT_EQ(ExrCoreStripSink::supports(spec, why), std::string(compression) == "zip") << why;
    const std::string path = dir.file(std::string("out-") + compression + ".exr");
    {
      ExrStripWriter writer(path, spec);
      writer.writeRows(0, 3, pixels.data());
      writer.commit();
    }
    Imf::InputFile in(path.c_str());
    const Imf::Header& h = in.header();
    ASSERT_NE(h.findTypedAttribute<Imf::V2iAttribute>("custom/v2i"), nullptr);
    EXPECT_EQ(h.typedAttribute<Imf::V2iAttribute>("custom/v2i").value(), Imath::V2i(3, -4));
    ASSERT_NE(h.findTypedAttribute<Imf::V3iAttribute>("custom/v3i"), nullptr);
    EXPECT_EQ(h.typedAttribute<Imf::V3iAttribute>("custom/v3i").value(), Imath::V3i(1, 2, 3));
    ASSERT_NE(h.findTypedAttribute<Imf::V2dAttribute>("custom/v2d"), nullptr);
    EXPECT_EQ(h.typedAttribute<Imf::V2dAttribute>("custom/v2d").value(), Imath::V2d(0.5, 0.25));
    ASSERT_NE(h.findTypedAttribute<Imf::DoubleAttribute>("custom/double"), nullptr);
    EXPECT_EQ(h.typedAttribute<Imf::DoubleAttribute>("custom/double").value(), 0.125);
    ASSERT_NE(h.findTypedAttribute<Imf::StringVectorAttribute>("custom/strings"), nullptr);
    EXPECT_EQ(h.typedAttribute<Imf::StringVectorAttribute>("custom/strings").value(),
              (Imf::StringVector{"a", "bc"}));
    ASSERT_TRUE(Imf::hasFramesPerSecond(h));
    EXPECT_EQ(Imf::framesPerSecond(h).n, 24000);
    EXPECT_EQ(Imf::framesPerSecond(h).d, 1001u);
    ASSERT_TRUE(Imf::hasTimeCode(h));
    EXPECT_EQ(Imf::timeCode(h).timeAndFlags(), timeCode.timeAndFlags());
    EXPECT_EQ(Imf::timeCode(h).userData(), 0xabcdu);
    ASSERT_TRUE(Imf::hasKeyCode(h));
    EXPECT_EQ(Imf::keyCode(h).perfsPerCount(), 64);
    EXPECT_EQ(Imf::keyCode(h).count(), 4);
    ASSERT_TRUE(Imf::hasOwner(h));
    EXPECT_EQ(Imf::owner(h), "the studio");
  }
}

}  // namespace
}  // namespace pf
