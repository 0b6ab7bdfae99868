// Tests of the contact sheet: layout, labels and per-class thumbnails.
#include "comp/contact_sheet.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>

#include "comp/comp_test_support.h"
#include "core/error.h"
#include "io/exr_writer.h"
#include "io/id_palette.h"

namespace pf {
namespace {

namespace fs = std::filesystem;
using comp_test::TempDir;

struct Picture {
  int width = 0, height = 0, channels = 0;
  std::vector<uint8_t> pixels;
  const uint8_t* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * channels]; }
};

Picture readPng(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(OIIO::geterror());
  Picture p{in->spec().width, in->spec().height, in->spec().nchannels, {}};
  p.pixels.resize(size_t(p.width) * p.height * p.channels);
  in->read_image(0, 0, 0, p.channels, OIIO::TypeUInt8, p.pixels.data());
  return p;
}

const SheetTile& tileOf(const SheetReport& report, const std::string& layer) {
  for (const SheetTile& t : report.tiles)
    if (t.layer == layer) return t;
  throw std::runtime_error("no tile " + layer);
}

// A passforge render plus a depth ramp (0 at the left, 63 at the right) and an id pass with
// two ids (left half 1, right half 7).
RenderImage sheetImage() {
  RenderImage image = comp_test::makePassforgeImage(64, 32, PixelType::Float);
  for (ImageLayer& l : image.layers)
    if (l.name == "depth")
      for (int p = 0; p < 64 * 32; ++p) l.pixels[p] = float(p % 64);
  ImageLayer ids{"instance_id", {"X"}, PixelType::Float, PassClass::Data, {}};
  for (int p = 0; p < 64 * 32; ++p) ids.pixels.push_back(p % 64 < 32 ? 1.f : 7.f);
  image.layers.push_back(ids);
  return image;
}

TEST(ContactSheet, OneLabeledTilePerLayer) {
  TempDir dir;
  writeExr(dir.file("in.exr"), sheetImage(), {});
  SheetOptions options;
  options.input = dir.file("in.exr");
  options.output = dir.file("sheet.png");
  SheetReport report = runSheet(options);
  EXPECT_EQ(report.layers, 12);
  ASSERT_EQ(report.tiles.size(), 12u);
  EXPECT_EQ(report.tiles[0].layer, "beauty");
  EXPECT_TRUE(report.labeled) << "no font: install fonts-dejavu-core";
  Picture sheet = readPng(dir.file("sheet.png"));
  EXPECT_EQ(sheet.width, report.width);
  EXPECT_EQ(sheet.height, report.height);

  // Thumbnails are never enlarged: the 64x32 layers stay 64x32.
  const SheetTile& depth = tileOf(report, "depth");
  EXPECT_EQ(depth.width, 64);
  EXPECT_EQ(depth.height, 32);
  // Data passes are remapped from their range, which the label states.
  EXPECT_EQ(depth.caption, "data | Z [0, 63]");
  const uint8_t* left = sheet.at(depth.x, depth.y + 10);
  const uint8_t* right = sheet.at(depth.x + 63, depth.y + 10);
  EXPECT_LE(left[0], 1);
  EXPECT_GE(right[0], 254);
  EXPECT_EQ(left[0], left[1]);  // one channel shows as gray

  // Ids: one flat color per id, different ids differ.
  const SheetTile& ids = tileOf(report, "instance_id");
  EXPECT_EQ(ids.caption, "data | ids 1..7");
  const uint8_t* a = sheet.at(ids.x + 2, ids.y + 2);
  const uint8_t* b = sheet.at(ids.x + 12, ids.y + 20);
  const uint8_t* c = sheet.at(ids.x + 60, ids.y + 2);
  EXPECT_TRUE(std::equal(a, a + 3, b));
  EXPECT_FALSE(std::equal(a, a + 3, c));

  EXPECT_EQ(tileOf(report, "diffuse").caption.rfind("lighting | R,G,B (float)", 0), 0u);

  // Something was drawn under each tile (the label), unlike the empty background.
  const SheetTile& first = report.tiles[0];
  int bright = 0;
  for (int y = first.y + first.height; y < first.y + first.height + 36 && y < sheet.height; ++y)
    for (int x = first.x; x < first.x + first.width; ++x) bright += sheet.at(x, y)[0] > 128;
  EXPECT_GT(bright, 20);
}

TEST(ContactSheet, LightingGoesThroughTheViewTransform) {
  TempDir dir;
  RenderImage image = comp_test::makePassforgeImage(16, 16, PixelType::Float);
  for (ImageLayer& l : image.layers)
    if (l.name == "emission") std::fill(l.pixels.begin(), l.pixels.end(), 0.18f);
  writeExr(dir.file("in.exr"), image, {});
  SheetOptions options;
  options.input = dir.file("in.exr");
  options.output = dir.file("sheet.png");
  SheetReport report = runSheet(options);
  Picture sheet = readPng(dir.file("sheet.png"));
  const SheetTile& emission = tileOf(report, "emission");
  const uint8_t* px = sheet.at(emission.x + 8, emission.y + 8);
  // 18% gray is neither left linear (46) nor clipped; a display transform lifts it.
  EXPECT_GT(px[0], 60);
  EXPECT_LT(px[0], 200);
}

// The id tile uses the shared palette (io/id_palette.h), as the diff thumbnails do.
TEST(ContactSheet, IdTilesUseTheIdPalette) {
  TempDir dir;
  writeExr(dir.file("in.exr"), sheetImage(), {});
  SheetOptions options;
  options.input = dir.file("in.exr");
  options.output = dir.file("sheet.png");
  SheetReport report = runSheet(options);
  Picture sheet = readPng(dir.file("sheet.png"));
  const SheetTile& ids = tileOf(report, "instance_id");
  const std::array<float, 3> one = idColor(1.f), seven = idColor(7.f);
  const uint8_t* left = sheet.at(ids.x + 2, ids.y + 2);
  const uint8_t* right = sheet.at(ids.x + 60, ids.y + 2);
  for (int k = 0; k < 3; ++k) {  // the sheet dithers: within one step of the exact value
    EXPECT_NEAR(left[k], one[k] * 255.f, 1.f) << k;
    EXPECT_NEAR(right[k], seven[k] * 255.f, 1.f) << k;
  }
  EXPECT_EQ(left[0], 87);  // idColor(1) red is exactly 87/255: no dither step
}

TEST(ContactSheet, BadInputIsAnInputErrorAndWritesNothing) {
  TempDir dir;
  std::ofstream(dir.file("text.exr")) << "not an exr";
  SheetOptions options;
  options.input = dir.file("text.exr");
  options.output = dir.file("sheet.png");
  EXPECT_THROW(runSheet(options), InputError);
  options.input = dir.file("missing.exr");
  EXPECT_THROW(runSheet(options), InputError);
  writeExr(dir.file("in.exr"), comp_test::makePassforgeImage(8, 8, PixelType::Float), {});
  options.input = dir.file("in.exr");
  options.output = dir.file("sheet.exr");
  EXPECT_THROW(runSheet(options), InputError);
  EXPECT_FALSE(fs::exists(dir.file("sheet.png")));
  EXPECT_FALSE(fs::exists(dir.file("sheet.exr")));
}

}  // namespace
}  // namespace pf
