// comp and sheet on EXRs as other tools write them: views, a data window per part,
// luminance/chroma and deep files (io/foreign_exr_test_support.h).
#include <ImfRgbaFile.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "comp/comp_runner.h"
#include "comp/comp_test_support.h"
#include "comp/contact_sheet.h"
#include "core/error.h"
#include "io/exr_reader.h"
#include "io/exr_window_read.h"
#include "io/foreign_exr_test_support.h"

namespace pf {
namespace {

using comp_test::TempDir;
using foreign_exr::foreignValue;
using ::testing::HasSubstr;

// The output's single layer, in its data window.
std::vector<float> readOutput(const std::string& path, Box2i& window, size_t& channels) {
  auto file = ExrFile::open(path);
  const LayerInfo& layer = file->layers().at(0);
  std::vector<const ChannelInfo*> list;
  for (const ChannelInfo& c : layer.channels) list.push_back(&c);
  window = file->parts()[0].dataWindow;
  channels = list.size();
  std::vector<float> out;
  file->readChannels(list, 0, window.height(), out);
  return out;
}

std::string inputErrorOf(const CompOptions& options) {
  try {
    runComp(options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(CompForeign, ARecipeReadsLayersOfTheRightViewOverTheUnionOfTheirWindows) {
  TempDir dir;
  const std::string input = dir.file("stereo.exr");
  foreign_exr::writeStereoMultipart(input);
  // The same recipe twice: with a "view" key, and with the layers' labels.
  std::ofstream(dir.file("view.json")) << R"J({"operations": [
      {"op": "plus", "inputs": [{"name": "diffuse", "view": "right"},
                                {"name": "specular", "view": "right"}], "out": "sum"}]})J";
  std::ofstream(dir.file("label.json")) << R"J({"operations": [
      {"op": "plus", "inputs": ["diffuse (right)", "specular (right)"], "out": "sum"}]})J";
  const Box2i a = foreign_exr::stereoPartWindow(1, 1), b = foreign_exr::stereoPartWindow(1, 2);
  ASSERT_NE(a, b);
  for (const char* recipe : {"view.json", "label.json"}) {
    CompOptions options;
    options.input = input;
    options.output = dir.file("out.exr");
    options.recipeFile = dir.file(recipe);
    options.stripRows = 2;
    options.force = true;
    runComp(options);
    Box2i window;
    size_t nc = 0;
    const std::vector<float> out = readOutput(options.output, window, nc);
    EXPECT_EQ(window, unite(a, b)) << recipe;
    ASSERT_EQ(nc, 3u);
    int wrong = 0, onlyOne = 0;
    for (int y = window.minY; y < window.maxY; ++y)
      for (int x = window.minX; x < window.maxX; ++x)
        for (int c = 0; c < 3; ++c) {
          const float want = (a.contains(x, y) ? foreignValue(1, 1, c, x, y) : 0.f) +
                             (b.contains(x, y) ? foreignValue(1, 2, c, x, y) : 0.f);
          wrong +=
              out[(size_t(y - window.minY) * size_t(window.width()) + size_t(x - window.minX)) * 3 +
                  size_t(c)] != want;
          onlyOne += a.contains(x, y) != b.contains(x, y);
        }
    EXPECT_EQ(wrong, 0) << recipe;
    EXPECT_GT(onlyOne, 0);  // pixels where only one of the layers has data
  }

  // A view the file does not have names the key and lists the views' layers.
  std::ofstream(dir.file("middle.json")) << R"J({"operations": [
      {"op": "plus", "inputs": [{"name": "diffuse", "view": "middle"}, "specular"],
       "out": "sum"}]})J";
  CompOptions options;
  options.input = input;
  options.output = dir.file("middle.exr");
  options.recipeFile = dir.file("middle.json");
  EXPECT_THAT(inputErrorOf(options),
              ::testing::AllOf(HasSubstr("no layer named \"diffuse (middle)\""),
                               HasSubstr("diffuse (right) (R,G,B)")));
}

TEST(CompForeign, BareLayerNamesMeanTheDefaultViewOfASinglePartMultiViewFile) {
  TempDir dir;
  const std::string input = dir.file("multiview.exr");
  foreign_exr::writeMultiViewSinglePart(input);
  std::ofstream(dir.file("recipe.json")) << R"J({"operations": [
      {"op": "subtract", "a": "beauty (right)", "b": "beauty", "out": "delta"}]})J";
  CompOptions options;
  options.input = input;
  options.output = dir.file("out.exr");
  options.recipeFile = dir.file("recipe.json");
  runComp(options);
  Box2i window;
  size_t nc = 0;
  const std::vector<float> out = readOutput(options.output, window, nc);
  EXPECT_EQ(window, foreign_exr::multiViewWindow());
  ASSERT_EQ(nc, 4u);
  int wrong = 0;
  for (size_t i = 0; i < out.size(); ++i) wrong += out[i] != 100.f;  // right - left
  EXPECT_EQ(wrong, 0);
}

TEST(CompForeign, ALuminanceChromaFileCompositesAsRgb) {
  TempDir dir;
  const std::string input = dir.file("yc.exr");
  foreign_exr::writeLuminanceChroma(input);
  std::ofstream(dir.file("recipe.json")) << R"J({"operations": [
      {"op": "gain", "in": "beauty", "gain": 2, "out": "twice"}]})J";
  CompOptions options;
  options.input = input;
  options.output = dir.file("out.exr");
  options.recipeFile = dir.file("recipe.json");
  runComp(options);
  Box2i window;
  size_t nc = 0;
  const std::vector<float> out = readOutput(options.output, window, nc);
  const Box2i w = foreign_exr::ycWindow();
  EXPECT_EQ(window, w);
  ASSERT_EQ(nc, 4u);
  Imf::RgbaInputFile reference(input.c_str());
  std::vector<Imf::Rgba> expected(size_t(w.area()));
  reference.setFrameBuffer(expected.data() - w.minX - ptrdiff_t(w.minY) * w.width(), 1,
                           size_t(w.width()));
  reference.readPixels(w.minY, w.maxY - 1);
  int wrong = 0;
  for (size_t p = 0; p < expected.size(); ++p)
    wrong += out[p * 4] != 2.f * float(expected[p].r) ||
             out[p * 4 + 1] != 2.f * float(expected[p].g) ||
             out[p * 4 + 2] != 2.f * float(expected[p].b) || out[p * 4 + 3] != float(expected[p].a);
  EXPECT_EQ(wrong, 0);
}

TEST(CompForeign, ADeepFileIsRefusedClearly) {
  TempDir dir;
  const std::string input = dir.file("deep.exr");
  foreign_exr::writeDeep(input);
  CompOptions options;
  options.input = input;
  options.output = dir.file("out.exr");
  options.recipeText =
      R"J({"operations": [{"op": "gain", "in": "beauty", "gain": 2, "out": "x"}]})J";
  EXPECT_THAT(inputErrorOf(options), ::testing::AllOf(HasSubstr(input), HasSubstr("deep")));
  EXPECT_FALSE(std::filesystem::exists(options.output));
  SheetOptions sheet;
  sheet.input = input;
  sheet.output = dir.file("sheet.png");
  EXPECT_THROW(runSheet(sheet), InputError);
  EXPECT_FALSE(std::filesystem::exists(sheet.output));
}

TEST(SheetForeign, LabelsViewsAndSizesEachTileFromItsPartsWindow) {
  TempDir dir;
  const std::string input = dir.file("stereo.exr");
  foreign_exr::writeStereoMultipart(input);
  SheetOptions options;
  options.input = input;
  options.output = dir.file("sheet.png");
  const SheetReport report = runSheet(options);
  ASSERT_EQ(report.tiles.size(), 10u);
  EXPECT_EQ(report.tiles[0].layer, "beauty (left)");
  EXPECT_EQ(report.tiles[6].layer, "diffuse (right)");
  EXPECT_EQ(report.tiles[9].layer, "depth (right)");
  // Thumbnails are never enlarged: each tile is its part's window.
  for (int v = 0; v < 2; ++v)
    for (int l = 0; l < 5; ++l) {
      const SheetTile& t = report.tiles[size_t(v * 5 + l)];
      EXPECT_EQ(t.width, foreign_exr::stereoPartWindow(v, l).width()) << t.layer;
      EXPECT_EQ(t.height, foreign_exr::stereoPartWindow(v, l).height()) << t.layer;
    }
  // depth (right) holds Z = 100 + 40 + 0.5x + y/16 over x 5..14, y 3..7: its range.
  EXPECT_EQ(report.tiles[9].caption, "data | Z [142.7, 147.4]");

  options.input = dir.file("yc.exr");
  foreign_exr::writeLuminanceChroma(options.input);
  options.output = dir.file("yc.png");
  const SheetReport yc = runSheet(options);
  ASSERT_EQ(yc.tiles.size(), 1u);
  EXPECT_EQ(yc.tiles[0].layer, "beauty");
}

}  // namespace
}  // namespace pf
