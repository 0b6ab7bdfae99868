// The `chromaticities` attribute beside colorInteropID, from both writers, as OpenImageIO
// and OpenEXR's C++ API (Imf::Header) read it back.
#include "io/chromaticities.h"

#include <ImfMultiPartInputFile.h>
#include <ImfStandardAttributes.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "io/exr_strip_writer.h"
#include "io/exr_test_support.h"
#include "io/exr_writer.h"

namespace pf {
namespace {

using exr_test::makeTestImage;
using exr_test::TempDir;

const Chromaticities kAp1{0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, 0.32168f, 0.33767f};

struct PartChromaticities {
  std::string interopId;
  std::optional<Chromaticities> oiio;  // as OpenImageIO reports "chromaticities"
  std::optional<Chromaticities> imf;   // Imf::chromaticities(header)
};

std::vector<PartChromaticities> readBothWays(const std::string& path) {
  std::vector<PartChromaticities> parts;
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return parts;
  for (int s = 0; in->seek_subimage(s, 0); ++s) {
    PartChromaticities part;
    part.interopId = in->spec().get_string_attribute("colorInteropID");
    if (const OIIO::ParamValue* p = in->spec().find_attribute("chromaticities")) {
      EXPECT_EQ(p->type(), OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8));
      Chromaticities c;
      std::copy_n(static_cast<const float*>(p->data()), 8, c.begin());
      part.oiio = c;
    }
    parts.push_back(part);
  }
  in->geterror();  // the failed seek past the last part
  Imf::MultiPartInputFile file(path.c_str());
  EXPECT_EQ(size_t(file.parts()), parts.size());
  for (int p = 0; p < file.parts() && size_t(p) < parts.size(); ++p) {
    const Imf::Header& header = file.header(p);
    if (!Imf::hasChromaticities(header)) continue;
    const Imf::Chromaticities& c = Imf::chromaticities(header);
    parts[size_t(p)].imf = Chromaticities{c.red.x,  c.red.y,  c.green.x, c.green.y,
                                          c.blue.x, c.blue.y, c.white.x, c.white.y};
  }
  return parts;
}

// Colour parts carry the AP1 primaries, data parts none.
void expectAp1OnColourPartsOnly(const std::string& path, size_t expectedParts) {
  std::vector<PartChromaticities> parts = readBothWays(path);
  ASSERT_EQ(parts.size(), expectedParts) << path;
  for (size_t p = 0; p < parts.size(); ++p) {
    SCOPED_TRACE(path + " part " + std::to_string(p) + " " + parts[p].interopId);
    if (parts[p].interopId == "data") {
      EXPECT_FALSE(parts[p].oiio);
      EXPECT_FALSE(parts[p].imf);
      continue;
    }
    EXPECT_EQ(parts[p].interopId, "lin_ap1_scene");
    ASSERT_TRUE(parts[p].oiio);
    ASSERT_TRUE(parts[p].imf);
    EXPECT_EQ(*parts[p].oiio, kAp1);
    EXPECT_EQ(*parts[p].imf, kAp1);
  }
}

TEST(Chromaticities, KnownInteropIdsHaveTheirPrimariesDataAndUnknownNone) {
  EXPECT_EQ(chromaticitiesForInteropId("lin_ap1_scene"), kAp1);
  const auto ap0 = chromaticitiesForInteropId("lin_ap0_scene");
  ASSERT_TRUE(ap0);
  EXPECT_FLOAT_EQ((*ap0)[2], 0.0f);  // AP0 green is (0, 1)
  EXPECT_FLOAT_EQ((*ap0)[3], 1.0f);
  const auto rec709 = chromaticitiesForInteropId("lin_rec709_scene");
  ASSERT_TRUE(rec709);
  EXPECT_FLOAT_EQ((*rec709)[6], 0.3127f);  // D65
  EXPECT_EQ(chromaticitiesForInteropId("srgb_rec709_scene"), rec709);
  EXPECT_FALSE(chromaticitiesForInteropId("data"));
  EXPECT_FALSE(chromaticitiesForInteropId(""));
  EXPECT_FALSE(chromaticitiesForInteropId("Utility - Curve"));  // a space without an id
}

TEST(Chromaticities, SinglePartThroughOpenExrCore) {
  TempDir dir;
  writeExr(dir.file("zip.exr"), makeTestImage(), {.compression = "zip"});
  expectAp1OnColourPartsOnly(dir.file("zip.exr"), 1);
}

TEST(Chromaticities, SinglePartThroughTheStripWritersOiioPath) {
  TempDir dir;
  writeExr(dir.file("piz.exr"), makeTestImage(), {.compression = "piz"});
  expectAp1OnColourPartsOnly(dir.file("piz.exr"), 1);
}

TEST(Chromaticities, MultiPartColourPartsOnly) {
  TempDir dir;
  writeExr(dir.file("multi.exr"), makeTestImage(), {.multipart = true});
  expectAp1OnColourPartsOnly(dir.file("multi.exr"), makeTestImage().layers.size());
  // Lossy: the data passes move to a zip part "data", without primaries.
  writeExr(dir.file("lossy.exr"), makeTestImage(), {.compression = "dwaa"});
  expectAp1OnColourPartsOnly(dir.file("lossy.exr"), 2);
}

// OpenEXR refuses a multi-part file whose later part has chromaticities the first lacks:
// with a data part first, the colour parts after it go without, and the write succeeds.
TEST(Chromaticities, DataPartFirstMeansNoneInTheLaterParts) {
  TempDir dir;
  RenderImage image = makeTestImage();
  std::stable_partition(image.layers.begin(), image.layers.end(),
                        [](const ImageLayer& l) { return l.passClass == PassClass::Data; });
  image.layers.erase(
      std::remove_if(image.layers.begin(), image.layers.end(),
                     [](const ImageLayer& l) { return l.passClass == PassClass::Beauty; }),
      image.layers.end());
  ASSERT_EQ(image.layers.front().passClass, PassClass::Data);
  writeExr(dir.file("data-first.exr"), image, {.multipart = true});
  const std::vector<PartChromaticities> parts = readBothWays(dir.file("data-first.exr"));
  ASSERT_EQ(parts.size(), image.layers.size());
  EXPECT_EQ(parts.back().interopId, "lin_ap1_scene");
  for (const PartChromaticities& part : parts) {
    EXPECT_FALSE(part.oiio) << part.interopId;
    EXPECT_FALSE(part.imf) << part.interopId;
  }
}

TEST(Chromaticities, UnknownSpaceAndDataOnlyFilesHaveNone) {
  TempDir dir;
  RenderImage image = makeTestImage();
  image.colorInteropId = "my_studio_space";
  writeExr(dir.file("unknown.exr"), image, {});
  writeExr(dir.file("unknown-multi.exr"), image, {.multipart = true});
  for (const char* name : {"unknown.exr", "unknown-multi.exr"})
    for (const PartChromaticities& part : readBothWays(dir.file(name))) {
      EXPECT_FALSE(part.oiio) << name;
      EXPECT_FALSE(part.imf) << name;
    }
}

// A comp output keeps the primaries its input carried, on both strip-writer paths.
TEST(Chromaticities, StripWriterKeepsAnInputsOwnPrimaries) {
  TempDir dir;
  const Chromaticities rec709 = *chromaticitiesForInteropId("lin_rec709_scene");
  for (const char* compression : {"zip", "piz"}) {
    ExrStripSpec spec;
    spec.dataWindow = spec.displayWindow = Box2i::fromOriginSize(0, 0, 4, 2);
    spec.channelNames = {"R"};
    spec.channelTypes = {PixelType::Float};
    spec.compression = compression;
    spec.metadata.strings["colorInteropID"] = "lin_ap1_scene";
    spec.otherAttributes["chromaticities"] = chromaticitiesAttribute(rec709);
    const std::string path = dir.file(std::string("kept-") + compression + ".exr");
    ExrStripWriter writer(path, spec);
    const std::vector<float> rows(8, 0.5f);
    writer.writeRows(0, 2, rows.data());
    writer.commit();
    std::vector<PartChromaticities> parts = readBothWays(path);
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_EQ(parts[0].oiio, rec709) << compression;
    EXPECT_EQ(parts[0].imf, rec709) << compression;
  }
}

}  // namespace
}  // namespace pf
