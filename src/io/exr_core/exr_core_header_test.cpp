// The OpenEXRCore header reader against OpenImageIO's ImageSpec (the reference, as comp, diff
// and info printed it before): on every EXR the tests reach, both give the same parts,
// attributes (names, types, printed values, exact bytes) and channels in the same order.
#include "io/exr_core/exr_core_header.h"

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <ImfTiledOutputFile.h>

#include "io/exr_core/exr_core_error.h"
#include "io/exr_core/exr_core_scanlines.h"
#include "io/exr_core/fast_path.h"
#include "io/exr_every_attribute_test_support.h"
#include "io/exr_header_check.h"
#include "io/exr_oiio_header.h"
#include "io/oiio_loader.h"
#include "io/exr_reader.h"
#include "io/exr_test_support.h"
#include "io/exr_writer.h"
#include "io/foreign_exr_test_support.h"

namespace pf {
namespace {

namespace fs = std::filesystem;
using exr_test::TempDir;

std::string bitsOf(const void* data, size_t size) {
  std::string out;
  for (size_t i = 0; i < size; ++i)
    out += fmt::format("{:02x}", static_cast<const unsigned char*>(data)[i]);
  return out;
}

// Every field of a part header as text, floats by their bits: equal text, equal headers (and
// gtest prints the differing lines).
std::string describe(const ExrPartHeader& h) {
  const PartInfo& p = h.info;
  std::ostringstream s;
  auto box = [](const Box2i& b) {
    return fmt::format("{} {} {} {}", b.minX, b.minY, b.maxX, b.maxY);
  };
  s << "name '" << p.name << "' view '" << p.view << "' compression '" << p.compression << "'\n"
    << "data " << box(p.dataWindow) << " display " << box(p.displayWindow) << " tiled " << p.tiled
    << " tileHeight " << h.tileHeight << " deep " << h.deep << "\n";
  for (size_t c = 0; c < h.channelNames.size(); ++c)
    s << "channel " << c << " '" << h.channelNames[c] << "' " << toString(h.channelTypes[c])
      << "\n";
  const ImageMetadata& m = p.metadata;
  for (const auto& [k, v] : m.strings) s << "string " << k << " = '" << v << "'\n";
  for (const auto& [k, v] : m.ints) s << "int " << k << " = " << v << "\n";
  for (const auto& [k, v] : m.floats) s << "float " << k << " = " << bitsOf(&v, sizeof v) << "\n";
  for (const auto& [k, v] : m.matrices)
    s << "matrix " << k << " = " << bitsOf(v.getValue(), 16 * sizeof(float)) << "\n";
  for (const auto& [k, v] : m.rationals)
    s << "rational " << k << " = " << v[0] << "/" << v[1] << "\n";
  for (const auto& [k, v] : p.otherAttributes) {
    s << "other " << k << " type '" << v.type << "' value '" << v.value << "'";
    if (v.exact) {
      const AttributeValue& e = *v.exact;
      s << " exact " << e.baseType << " " << e.aggregate << " " << e.semantics << " "
        << e.arrayLength << " bytes " << bitsOf(e.bytes.data(), e.bytes.size()) << " strings";
      for (const std::string& str : e.strings) s << " '" << bitsOf(str.data(), str.size()) << "'";
    }
    s << "\n";
  }
  return s.str();
}

std::vector<std::string> describeAll(const std::vector<ExrPartHeader>& parts) {
  std::vector<std::string> out;
  for (const ExrPartHeader& p : parts) out.push_back(describe(p));
  return out;
}

std::vector<ExrPartHeader> oiioHeaders(const std::string& path) {
  std::string error;
  auto in = oiioLibrary().openReader(path, "", error);
  if (!in) throw std::runtime_error("OIIO cannot open " + path + ": " + error);
  return readOiioHeader(*in, path);
}

// False (with `why`) when Core declines the header; then OIIO's is used, which is fine.
bool coreHeaders(const std::string& path, std::vector<ExrPartHeader>& parts, std::string& why) {
  std::unique_ptr<ExrCoreScanlines> core = ExrCoreScanlines::open(path);
  if (!core) {
    why = "OpenEXRCore cannot open it: " + lastExrCoreError();
    return false;
  }
  return core->readHeader(parts, why);
}

// Both readers agree on `path`, and ExrFile::open takes Core's without opening an ImageInput.
void expectAgreement(const std::string& path, bool throughExrFile = true) {
  SCOPED_TRACE(path);
  std::vector<ExrPartHeader> core;
  std::string why;
  ASSERT_TRUE(coreHeaders(path, core, why)) << why;
  const std::vector<ExrPartHeader> oiio = oiioHeaders(path);
  EXPECT_EQ(describeAll(core), describeAll(oiio));
  if (!throughExrFile || !kExrCoreFastPath) return;
  std::unique_ptr<ExrFile> file = ExrFile::open(path);
  EXPECT_EQ(file->imageInputsOpened(), 0);
  EXPECT_TRUE(file->fallbackNotes().empty());
  ASSERT_EQ(file->parts().size(), core.size());
  for (size_t p = 0; p < core.size(); ++p) {
    ExrPartHeader fromFile = core[p];
    fromFile.info = file->parts()[p];
    EXPECT_EQ(describe(fromFile), describe(core[p]));
  }
}

std::vector<std::string> exrsIn(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file()) out.push_back(entry.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ExrCoreHeader, EveryAttributeTypeMatchesOiio) {
  TempDir tmp("pf-core-header-");
  const std::string path = (tmp.path() / "every.exr").string();
  foreign_exr::writeEveryAttributeType(path);
  expectAgreement(path);
  // Not vacuous: the file really carries those attributes, as OIIO names and types them.
  const std::vector<ExrPartHeader> oiio = oiioHeaders(path);
  ASSERT_EQ(oiio.size(), 3u);
  const PartInfo& scan = oiio[0].info;
  EXPECT_EQ(scan.otherAttributes.at("a_box2i").type, "float2i[2]");
  EXPECT_EQ(scan.otherAttributes.at("smpte:TimeCode").type, "timecode");
  EXPECT_EQ(scan.otherAttributes.at("a_stringvector").value, "\"a\", \"\", \"with space\", \"d\"");
  EXPECT_EQ(scan.metadata.strings.at("Copyright"), "owner");  // owner replaced "Copyright"
  EXPECT_EQ(scan.metadata.strings.at("a_nul_string"), "");
  EXPECT_EQ(scan.metadata.floats.at("YResolution"), 144.f);
  EXPECT_EQ(scan.metadata.rationals.at("a_rational_reduced")[1], 1000000000);
  EXPECT_EQ(scan.compression, "shadows compression");  // OIIO's own case-blind lookup
  // OIIO's order, not the file's alphabetical one.
  const std::vector<std::string> order = {"R",        "G",    "B",    "Y",        "real", "imag",
                                          "A",        "id",   "N.X",  "N.Y",      "N.Z",  "N.W",
                                          "aa.alpha", "aa.Z", "aa.z", "aa.Zback", "aa.zz"};
  EXPECT_EQ(oiio[0].channelNames, order);
  EXPECT_EQ(oiio[1].info.metadata.strings.at("textureformat"), "CubeFace Environment");
  EXPECT_EQ(oiio[1].info.metadata.ints.at("openexr:roundingmode"), 1);
  // What OIIO 2.4 drops, Core's reader drops too (each named, so a change shows here).
  for (const char* dropped :
       {"a_empty_string", "a_rational_dropped", "a_lineOrder", "a_deepImageState", "a_preview",
        "a_envmap", "a_patched_opaque", "lineOrder", "oiio:ColorSpace"}) {
    EXPECT_FALSE(scan.metadata.strings.count(dropped) || scan.otherAttributes.count(dropped) ||
                 scan.metadata.ints.count(dropped))
        << dropped;
  }
}

TEST(ExrCoreHeader, WritersOutputMatchesOiioInEveryCompressionAndLayout) {
  TempDir tmp("pf-core-header-");
  RenderImage image = exr_test::makeTestImage();
  image.metadata.rationals["framesPerSecond"] = {24000, 1001};
  image.metadata.strings["owner"] = "studio";
  for (const char* compression :
       {"none", "rle", "zips", "zip", "zip:9", "piz", "pxr24", "b44", "b44a", "dwaa:45", "dwab"})
    for (bool multipart : {false, true}) {
      const std::string path =
          (tmp.path() / fmt::format("{}-{}.exr",
                                    compression[0] == 'z'
                                        ? std::string(compression).replace(3, 1, "_")
                                        : compression,
                                    multipart))
              .string();
      writeExr(path, image, ExrWriteOptions{compression, multipart});
      expectAgreement(path);
    }
}

TEST(ExrCoreHeader, TiledAndMipMappedMatchOiio) {
  TempDir tmp("pf-core-header-");
  for (Imf::LevelMode mode : {Imf::ONE_LEVEL, Imf::MIPMAP_LEVELS, Imf::RIPMAP_LEVELS}) {
    Imf::Header h(37, 23);
    h.setTileDescription(Imf::TileDescription(16, 8, mode, Imf::ROUND_DOWN));
    h.compression() = Imf::PIZ_COMPRESSION;
    for (const char* c : {"R", "G", "B", "A"}) h.channels().insert(c, Imf::Channel(Imf::HALF));
    const std::string path = (tmp.path() / fmt::format("tiled-{}.exr", int(mode))).string();
    {
      Imf::TiledOutputFile out(path.c_str(), h);
      Imf::FrameBuffer empty;  // zeros
      out.setFrameBuffer(empty);
      for (int ly = 0; ly < out.numYLevels(); ++ly)
        for (int lx = 0; lx < out.numXLevels(); ++lx) {
          if (mode != Imf::RIPMAP_LEVELS && lx != ly) continue;
          out.writeTiles(0, out.numXTiles(lx) - 1, 0, out.numYTiles(ly) - 1, lx, ly);
        }
    }
    expectAgreement(path);
  }
}

TEST(ExrCoreHeader, ForeignFilesMatchOiio) {
  TempDir tmp("pf-core-header-");
  const std::string stereo = (tmp.path() / "stereo.exr").string();
  foreign_exr::writeStereoMultipart(stereo);
  expectAgreement(stereo);
  const std::string multiView = (tmp.path() / "multiview.exr").string();
  foreign_exr::writeMultiViewSinglePart(multiView);
  expectAgreement(multiView);
  // Deep files: both say deep (ExrFile then refuses it, in exr_header_check.cpp first).
  const std::string deep = (tmp.path() / "deep.exr").string();
  foreign_exr::writeDeep(deep);
  expectAgreement(deep, /*throughExrFile=*/false);
}

// What Core's reader declines, on purpose, and leaves to OIIO (ExrFile notes it): OIIO reads
// an empty string or float vector past its end, and refuses subsampled channels (passforge
// reads luminance/chroma files through Imf::RgbaInputFile before either).
TEST(ExrCoreHeader, DeclinesWhatOiioReadsDifferently) {
  TempDir tmp("pf-core-header-");
  const std::string yc = (tmp.path() / "yc.exr").string();
  foreign_exr::writeLuminanceChroma(yc);
  std::vector<ExrPartHeader> parts;
  std::string why;
  EXPECT_FALSE(coreHeaders(yc, parts, why));
  EXPECT_EQ(why, "part 0: a channel is subsampled");

  for (bool floats : {false, true}) {
    Imf::Header h(4, 2);
    h.channels().insert("R", Imf::Channel(Imf::HALF));
    if (floats)
      h.insert("empty", Imf::FloatVectorAttribute(std::vector<float>()));
    else
      h.insert("empty", Imf::StringVectorAttribute(std::vector<std::string>()));
    const std::string path = (tmp.path() / fmt::format("empty-{}.exr", floats)).string();
    {
      Imf::OutputFile out(path.c_str(), h);
      Imf::FrameBuffer none;
      out.setFrameBuffer(none);
      out.writePixels(2);
    }
    EXPECT_FALSE(coreHeaders(path, parts, why)) << path;
    EXPECT_EQ(why, fmt::format("part 0: attribute 'empty' is an empty {} vector",
                               floats ? "float" : "string"));
    if (!kExrCoreFastPath) continue;
    std::unique_ptr<ExrFile> file = ExrFile::open(path);
    EXPECT_EQ(file->imageInputsOpened(), 1);
    ASSERT_EQ(file->fallbackNotes().size(), 1u);
    EXPECT_EQ(file->fallbackNotes().front(), "the header: " + why);
  }
}

TEST(ExrCoreHeader, RegressionReferencesAndSharedEnvmapsMatchOiio) {
  size_t compared = 0;
  for (const std::string& path :
       exrsIn(fs::path(PASSFORGE_SOURCE_DIR) / "tests/regression/references")) {
    expectAgreement(path);
    ++compared;
  }
  EXPECT_GE(compared, 5u);
  const fs::path envmaps = fs::path(PASSFORGE_SHARED_DIR) / "envmaps";
  if (!fs::is_directory(envmaps)) GTEST_SKIP() << "no shared envmaps at " << envmaps;
  for (const std::string& path : exrsIn(envmaps))
    if (path.ends_with(".exr")) expectAgreement(path);
}

// Hostile headers: every fuzz seed the header check and OIIO accept gives the same header
// through Core, or Core declines it; Core's reader never reads what the check refused.
TEST(ExrCoreHeader, FuzzCorpusMatchesOiioOrIsDeclined) {
  size_t compared = 0, declined = 0;
  for (const std::string& path : exrsIn(fs::path(PASSFORGE_SOURCE_DIR) / "fuzz/corpus/exr")) {
    SCOPED_TRACE(path);
    try {
      (void)checkExrFile(path, maxImageMemoryBytes());
    } catch (const std::exception&) {
      continue;
    }
    std::vector<ExrPartHeader> oiio;
    try {
      oiio = oiioHeaders(path);
    } catch (const std::exception&) {
      continue;
    }
    std::vector<ExrPartHeader> core;
    std::string why;
    if (!coreHeaders(path, core, why)) {
      ++declined;
      continue;
    }
    EXPECT_EQ(describeAll(core), describeAll(oiio));
    ++compared;
  }
  std::printf("fuzz corpus: %zu headers compared, %zu declined by OpenEXRCore\n", compared,
              declined);
  EXPECT_GE(compared, 10u);
}

// ExrFile opens no ImageInput for a zip file, reads pixels without one, and opens one only
// for the first read of a tiled part.
TEST(ExrCoreHeader, ExrFileOpensOiioOnlyForFallbackReads) {
  if (!kExrCoreFastPath) GTEST_SKIP() << "the OpenEXRCore fast path is off";
  TempDir tmp("pf-core-header-");
  const std::string zip = (tmp.path() / "zip.exr").string();
  writeExr(zip, exr_test::makeTestImage(), ExrWriteOptions{"zip", false});
  std::unique_ptr<ExrFile> file = ExrFile::open(zip);
  std::vector<const ChannelInfo*> all;
  for (const LayerInfo& layer : file->layers())
    for (const ChannelInfo& c : layer.channels) all.push_back(&c);
  std::vector<float> out;
  file->readChannels(all, 0, file->parts()[0].dataWindow.height(), out);
  EXPECT_EQ(file->imageInputsOpened(), 0);

  const std::string piz = (tmp.path() / "piz.exr").string();
  writeExr(piz, exr_test::makeTestImage(), ExrWriteOptions{"piz", false});
  file = ExrFile::open(piz);
  EXPECT_EQ(file->imageInputsOpened(), 0);
  all.clear();
  for (const LayerInfo& layer : file->layers())
    for (const ChannelInfo& c : layer.channels) all.push_back(&c);
  file->readChannels(all, 0, 3, out);
  file->readChannels(all, 3, 5, out);
  EXPECT_EQ(file->imageInputsOpened(), 1);  // opened once, then reused
}

}  // namespace
}  // namespace pf
