// ExrFile on EXRs written as other tools write them: a 10-part stereo file with a data
// window per part, a single-part multi-view file, a luminance/chroma file and a deep file.
#include <ImfRgbaFile.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "io/exr_describe.h"
#include "io/exr_reader.h"
#include "io/exr_test_support.h"
#include "io/exr_window_read.h"
#include "io/foreign_exr_test_support.h"

namespace pf {
namespace {

using exr_test::TempDir;
using foreign_exr::foreignValue;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<std::string> labels(const ExrFile& file) {
  std::vector<std::string> out;
  for (const LayerInfo& layer : file.layers()) out.push_back(layerLabel(layer));
  return out;
}

std::vector<const ChannelInfo*> channelsOf(const LayerInfo& layer) {
  std::vector<const ChannelInfo*> out;
  for (const ChannelInfo& c : layer.channels) out.push_back(&c);
  return out;
}

// Every pixel of every layer of view v against foreignValue, in the layer's own window.
void expectStereoValues(const ExrFile& file, int v, const std::vector<int>& layerIndices,
                        bool perPartWindows) {
  const std::vector<foreign_exr::ForeignLayer> all = foreign_exr::stereoLayers();
  for (int l : layerIndices) {
    const std::string name = all[size_t(l)].name.empty() ? "beauty" : all[size_t(l)].name;
    const LayerInfo* layer = file.findLayer(name, foreign_exr::viewName(v));
    ASSERT_NE(layer, nullptr) << name << " " << v;
    std::vector<std::string> shortNames;
    for (const ChannelInfo& c : layer->channels) shortNames.push_back(c.shortName);
    EXPECT_EQ(shortNames, all[size_t(l)].channels);
    const Box2i w =
        perPartWindows ? foreign_exr::stereoPartWindow(v, l) : foreign_exr::multiViewWindow();
    EXPECT_EQ(layer->dataWindow, w) << name;
    std::vector<float> pixels;
    file.readChannels(channelsOf(*layer), 0, w.height(), pixels);
    const size_t nc = layer->channels.size();
    ASSERT_EQ(pixels.size(), size_t(w.area()) * nc);
    int wrong = 0;
    for (int y = w.minY; y < w.maxY; ++y)
      for (int x = w.minX; x < w.maxX; ++x)
        for (size_t c = 0; c < nc; ++c)
          wrong += pixels[(size_t(y - w.minY) * size_t(w.width()) + size_t(x - w.minX)) * nc + c] !=
                   foreignValue(v, l, int(c), x, y);
    EXPECT_EQ(wrong, 0) << layerLabel(*layer);
  }
}

TEST(ExrForeignRead, ReadsATenPartStereoFileWithAWindowPerPart) {
  TempDir dir;
  const std::string path = dir.file("stereo.exr");
  foreign_exr::writeStereoMultipart(path);
  auto file = ExrFile::open(path);
  ASSERT_EQ(file->parts().size(), 10u);
  EXPECT_EQ(file->parts()[6].view, "right");
  EXPECT_THAT(file->views(), ElementsAre("left", "right"));
  EXPECT_THAT(labels(*file),
              ElementsAre("beauty (left)", "diffuse (left)", "specular (left)", "forward (left)",
                          "depth (left)", "beauty (right)", "diffuse (right)", "specular (right)",
                          "forward (right)", "depth (right)"));
  EXPECT_EQ(file->findLayer("beauty")->passClass, PassClass::Beauty);
  EXPECT_EQ(file->findLayer("beauty", "right")->passClass, PassClass::Beauty);
  EXPECT_EQ(file->findLayer("diffuse"), file->findLayer("diffuse", "left"));  // the default view
  EXPECT_EQ(file->findLayer("diffuse", "middle"), nullptr);
  for (int v = 0; v < 2; ++v) expectStereoValues(*file, v, {0, 1, 2, 3, 4}, true);

  // Channels of parts with different windows in one read: the union, 0 outside each part.
  const std::vector<const ChannelInfo*> mixed = {&file->findLayer("diffuse", "left")->channels[1],
                                                 &file->findLayer("forward", "right")->channels[0]};
  EXPECT_THAT(
      [&] {
        std::vector<float> out;
        file->readChannels(mixed, 0, 1, out);
      },
      ::testing::ThrowsMessage<RuntimeError>(HasSubstr("another data window")));
  const Box2i frame = unionOfWindows(*file, mixed);
  const Box2i a = foreign_exr::stereoPartWindow(0, 1), b = foreign_exr::stereoPartWindow(1, 3);
  EXPECT_EQ(frame, unite(a, b));
  std::vector<float> out;
  readChannelsInWindow(*file, mixed, frame, 0, frame.height(), out);
  ASSERT_EQ(out.size(), size_t(frame.area()) * 2);
  int wrong = 0, zeros = 0;
  for (int y = frame.minY; y < frame.maxY; ++y)
    for (int x = frame.minX; x < frame.maxX; ++x) {
      const float* px =
          &out[(size_t(y - frame.minY) * size_t(frame.width()) + size_t(x - frame.minX)) * 2];
      const float wantA = a.contains(x, y) ? foreignValue(0, 1, 1, x, y) : 0.f;
      const float wantB = b.contains(x, y) ? foreignValue(1, 3, 0, x, y) : 0.f;
      wrong += (px[0] != wantA) + (px[1] != wantB);
      zeros += !a.contains(x, y);
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(zeros, 0);  // the windows really differ
}

TEST(ExrForeignRead, ReadsASinglePartMultiViewFileWithViewPrefixedChannels) {
  TempDir dir;
  const std::string path = dir.file("multiview.exr");
  foreign_exr::writeMultiViewSinglePart(path);
  auto file = ExrFile::open(path);
  ASSERT_EQ(file->parts().size(), 1u);
  EXPECT_THAT(file->views(), ElementsAre("left", "right"));
  EXPECT_THAT(labels(*file), ElementsAre("beauty (left)", "diffuse (left)", "forward (left)",
                                         "beauty (right)", "diffuse (right)", "forward (right)"));
  EXPECT_EQ(file->findLayer("diffuse", "right")->channels[0].fullName, "diffuse.right.R");
  EXPECT_EQ(file->findLayer("beauty", "right")->channels[3].fullName, "right.A");
  for (int v = 0; v < 2; ++v) expectStereoValues(*file, v, {0, 1, 3}, false);
}

TEST(ExrForeignRead, ReadsALuminanceChromaFileAsRgbThroughRgbaInputFile) {
  TempDir dir;
  const std::string path = dir.file("yc.exr");
  foreign_exr::writeLuminanceChroma(path);
  auto file = ExrFile::open(path);
  ASSERT_EQ(file->layers().size(), 1u);
  const LayerInfo& layer = file->layers()[0];
  EXPECT_EQ(layer.name, "beauty");
  EXPECT_EQ(layer.passClass, PassClass::Beauty);
  std::vector<std::string> names;
  for (const ChannelInfo& c : layer.channels) names.push_back(c.shortName);
  EXPECT_THAT(names, ElementsAre("R", "G", "B", "A"));
  const Box2i w = foreign_exr::ycWindow();
  EXPECT_EQ(file->parts()[0].dataWindow, w);

  // OpenEXR's own conversion, pixel for pixel; and within 1% of what was written.
  Imf::RgbaInputFile reference(path.c_str());
  std::vector<Imf::Rgba> expected(size_t(w.area()));
  reference.setFrameBuffer(expected.data() - w.minX - ptrdiff_t(w.minY) * w.width(), 1,
                           size_t(w.width()));
  reference.readPixels(w.minY, w.maxY - 1);
  std::vector<float> rows;
  file->readChannels(channelsOf(layer), 2, 5, rows);  // a strip, not the whole image
  int differs = 0;
  double worst = 0;
  for (int y = 2; y < 5; ++y)
    for (int x = 0; x < w.width(); ++x) {
      const Imf::Rgba& e = expected[size_t(y) * size_t(w.width()) + size_t(x)];
      const float* got = &rows[(size_t(y - 2) * size_t(w.width()) + size_t(x)) * 4];
      differs += got[0] != float(e.r) || got[1] != float(e.g) || got[2] != float(e.b) ||
                 got[3] != float(e.a);
      const Imf::Rgba written = foreign_exr::ycColor(x + w.minX, y + w.minY);
      worst = std::max(worst, std::abs(double(got[0]) / double(float(written.r)) - 1));
      worst = std::max(worst, std::abs(double(got[2]) / double(float(written.b)) - 1));
    }
  EXPECT_EQ(differs, 0);
  EXPECT_LT(worst, 0.01);
}

TEST(ExrForeignRead, RefusesADeepFileNamingIt) {
  TempDir dir;
  const std::string path = dir.file("deep.exr");
  foreign_exr::writeDeep(path);
  EXPECT_THAT([&] { ExrFile::open(path); }, ::testing::ThrowsMessage<RuntimeError>(::testing::AllOf(
                                                HasSubstr(path), HasSubstr("deep"))));
}

TEST(ExrForeignRead, InfoShowsTheViewsOfPartsAndLayers) {
  TempDir dir;
  const std::string path = dir.file("stereo.exr");
  foreign_exr::writeStereoMultipart(path);
  const nlohmann::json d = describeExrFile(path);
  EXPECT_EQ(d.at("views"), nlohmann::json({"left", "right"}));
  EXPECT_EQ(d.at("parts")[7].at("view"), "right");
  EXPECT_EQ(d.at("parts")[7].at("name"), "specular.right");
  EXPECT_EQ(d.at("layers")[6].at("name"), "diffuse");
  EXPECT_EQ(d.at("layers")[6].at("view"), "right");
  const std::string text = formatExrDescription(d);
  EXPECT_THAT(text, HasSubstr("views: left (default), right\n"));
  EXPECT_THAT(text, HasSubstr("part 8 \"forward.right\": view right, zip, scanline, data window "
                              "(4,2) 10x6"));
  EXPECT_THAT(text, HasSubstr("  diffuse (right)   lighting"));

  // A single-view file shows no views, as before.
  const std::string yc = dir.file("yc.exr");
  foreign_exr::writeLuminanceChroma(yc);
  const nlohmann::json m = describeExrFile(yc);
  EXPECT_FALSE(m.contains("views"));
  EXPECT_FALSE(m.at("layers")[0].contains("view"));
  EXPECT_THAT(formatExrDescription(m), ::testing::Not(HasSubstr("views:")));
}

}  // namespace
}  // namespace pf
