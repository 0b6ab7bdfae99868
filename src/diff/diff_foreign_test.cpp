// runDiff on EXRs as other tools write them: a 10-part stereo file with a data window per
// part, compared view against view; views missing; deep files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diff/diff_engine.h"
#include "diff/diff_test_support.h"
#include "io/foreign_exr_test_support.h"

namespace pf {
namespace {

using difftest::TempDir;
using foreign_exr::foreignValue;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

DiffResult diff(const std::string& a, const std::string& b) {
  DiffOptions o;
  o.referencePath = a;
  o.newPath = b;
  o.thumbnails = true;
  o.differenceImage = true;
  o.stripRows = 3;  // strips that cut through the parts' windows
  return runDiff(o, defaultDiffThresholds()).result;
}

const LayerResult& layer(const DiffResult& r, const std::string& name) {
  for (const LayerResult& l : r.layers)
    if (l.name == name) return l;
  throw std::runtime_error("no layer result " + name);
}

TEST(DiffForeign, ComparesAStereoFileViewByViewEachLayerInItsWindow) {
  TempDir dir;
  const std::string ref = dir.file("ref.exr"), same = dir.file("same.exr");
  foreign_exr::writeStereoMultipart(ref);
  foreign_exr::writeStereoMultipart(same);
  const DiffResult r = diff(ref, same);
  ASSERT_TRUE(r.readable) << r.error;
  EXPECT_TRUE(r.layout.sizeMatch) << r.layout.sizeMessage;
  EXPECT_EQ(diffExitCode(r, true), kDiffPass);
  ASSERT_EQ(r.layers.size(), 10u);
  EXPECT_EQ(r.layers[6].name, "diffuse (right)");
  for (int v = 0; v < 2; ++v)
    for (int l = 0; l < 5; ++l) {
      const LayerResult& result = r.layers[size_t(v * 5 + l)];
      EXPECT_EQ(result.status, DiffStatus::Pass) << result.name;
      // Counted over its own window, not the 16x12 frame.
      EXPECT_EQ(result.pixels, uint64_t(foreign_exr::stereoPartWindow(v, l).area())) << result.name;
    }
  EXPECT_EQ(r.reference.dataWindow, foreign_exr::stereoDisplayWindow());

  // One pixel of the right eye's specular: that layer fails there, its left twin passes.
  const std::string changed = dir.file("changed.exr");
  foreign_exr::writeStereoMultipart(changed, 2, [](int v, int l, int c, int x, int y) {
    return foreignValue(v, l, c, x, y) +
           (v == 1 && l == 2 && c == 1 && x == 9 && y == 4 ? 100.f : 0.f);
  });
  const DiffResult c = diff(ref, changed);
  EXPECT_EQ(diffExitCode(c, true), kDiffFail);
  const LayerResult& spec = layer(c, "specular (right)");
  EXPECT_EQ(spec.status, DiffStatus::Fail);
  EXPECT_EQ(spec.failPixels, 1u);
  EXPECT_EQ(spec.worst.x, 9);
  EXPECT_EQ(spec.worst.y, 4);
  EXPECT_EQ(spec.worst.channel, "G");
  ASSERT_EQ(spec.worst.reference.size(), 1u);
  EXPECT_EQ(spec.worst.reference[0], foreignValue(1, 2, 1, 9, 4));
  EXPECT_EQ(layer(c, "specular (left)").status, DiffStatus::Pass);
  for (const LayerResult& l : c.layers)
    if (l.name != "specular (right)") {
      EXPECT_EQ(l.status, DiffStatus::Pass) << l.name;
    }
}

TEST(DiffForeign, AViewMissingInOneFileIsReportedLikeMissingLayers) {
  TempDir dir;
  const std::string ref = dir.file("ref.exr"), left = dir.file("left.exr");
  foreign_exr::writeStereoMultipart(ref);
  foreign_exr::writeStereoMultipart(left, 1);
  const DiffResult r = diff(ref, left);
  ASSERT_TRUE(r.readable) << r.error;
  EXPECT_THAT(r.layout.missingLayers,
              ElementsAre("beauty (right)", "diffuse (right)", "specular (right)",
                          "forward (right)", "depth (right)"));
  EXPECT_EQ(diffExitCode(r, true), kDiffLayoutMismatch);
  EXPECT_EQ(layer(r, "diffuse (left)").status, DiffStatus::Pass);
  const DiffResult back = diff(left, ref);
  EXPECT_EQ(back.layout.addedLayers.size(), 5u);
}

TEST(DiffForeign, LayerWindowsThatDifferAreComparedOverBothAndNoted) {
  TempDir dir;
  // The new file's depth (left) stops one column short of the reference's: 0 there.
  const std::string ref = dir.file("ref.exr"), cropped = dir.file("cropped.exr");
  foreign_exr::writeStereoMultipart(ref);
  foreign_exr::writeStereoMultipart(cropped, 2, foreignValue, [](int v, int l) {
    Box2i w = foreign_exr::stereoPartWindow(v, l);
    if (v == 0 && l == 4) --w.maxX;
    return w;
  });
  const DiffResult r = diff(ref, cropped);
  ASSERT_TRUE(r.readable) << r.error;
  EXPECT_TRUE(r.layout.sizeMatch) << r.layout.sizeMessage;
  const LayerResult& depth = layer(r, "depth (left)");
  const Box2i w = foreign_exr::stereoPartWindow(0, 4);
  EXPECT_EQ(depth.status, DiffStatus::Fail);
  EXPECT_EQ(depth.pixels, uint64_t(w.area()));
  EXPECT_EQ(depth.failPixels, uint64_t(w.height()));
  EXPECT_EQ(depth.worst.x, w.maxX - 1);
  ASSERT_EQ(depth.worst.actual.size(), 1u);
  EXPECT_EQ(depth.worst.actual[0], 0.f);
  EXPECT_THAT(depth.notes, ElementsAre("data window 9x5 at (3, 4) in the reference, 8x5 at (3, 4) "
                                       "in the new file: compared over both, 0 outside each"));
  EXPECT_EQ(layer(r, "depth (right)").status, DiffStatus::Pass);
}

TEST(DiffForeign, ADeepFileIsUnreadableWithAClearMessage) {
  TempDir dir;
  const std::string ref = dir.file("ref.exr"), deep = dir.file("deep.exr");
  foreign_exr::writeStereoMultipart(ref);
  foreign_exr::writeDeep(deep);
  const DiffResult r = diff(ref, deep);
  EXPECT_FALSE(r.readable);
  EXPECT_THAT(r.error, ::testing::AllOf(HasSubstr(deep), HasSubstr("deep")));
  EXPECT_EQ(diffExitCode(r, true), kDiffUnreadable);
}

}  // namespace
}  // namespace pf
