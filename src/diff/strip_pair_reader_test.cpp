// Comparing stored chunks (diff/strip_pair_reader.h) changes no reported figure: the JSON
// report, thumbnails and difference image of a diff with it equal those without it, on
// files where some chunks are byte-identical and some differ, single- and multi-part.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "diff/diff_engine.h"
#include "diff/diff_test_support.h"
#include "diff/json_report.h"

namespace pf {
namespace {

using difftest::at;
using difftest::makeRender;
using difftest::TempDir;
using difftest::write;

DiffOutputs diff(const std::string& a, const std::string& b, bool compareChunks, int stripRows) {
  DiffOptions o;
  o.referencePath = a;
  o.newPath = b;
  o.thumbnails = true;
  o.thumbnailSize = 16;
  o.differenceImage = true;
  o.stripRows = stripRows;
  o.compareStoredChunks = compareChunks;
  return runDiff(o, defaultDiffThresholds());
}

// Bit for bit (NaN equals NaN).
bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Every reported figure of the two runs is the same.
void expectSameOutputs(const DiffOutputs& fast, const DiffOutputs& slow) {
  EXPECT_EQ(diffReportJson(fast.result, false).dump(2), diffReportJson(slow.result, false).dump(2));
  ASSERT_EQ(fast.thumbnails.size(), slow.thumbnails.size());
  for (size_t t = 0; t < fast.thumbnails.size(); ++t) {
    EXPECT_TRUE(sameBits(fast.thumbnails[t].reference, slow.thumbnails[t].reference));
    EXPECT_TRUE(sameBits(fast.thumbnails[t].actual, slow.thumbnails[t].actual));
    EXPECT_TRUE(sameBits(fast.thumbnails[t].error, slow.thumbnails[t].error));
  }
  ASSERT_EQ(fast.difference.has_value(), slow.difference.has_value());
  if (fast.difference) {
    ASSERT_EQ(fast.difference->layers.size(), slow.difference->layers.size());
    for (size_t l = 0; l < fast.difference->layers.size(); ++l)
      EXPECT_TRUE(sameBits(fast.difference->layers[l].pixels, slow.difference->layers[l].pixels));
  }
}

// 40x64 (zip: 16 rows a chunk, so 4 chunks a part): NaN and Inf where both files hold them,
// in chunks that stay identical, and a change in diffuse (so beauty) in rows 20-22 only,
// plus a NaN the new file alone has there.
struct PartlyChangedPair {
  RenderImage reference, actual;
  PartlyChangedPair() : reference(makeRender(40, 64)) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    at(reference, "depth", 3, 2, 0) = nan;
    at(reference, "P", 7, 50, 1) = inf;
    at(reference, "diffuse", 1, 40, 0) = nan;  // beauty follows: NaN in both files
    difftest::recomputeBeauty(reference);
    actual = reference;
    for (int x = 5; x < 30; ++x) at(actual, "diffuse", x, 20 + x % 3, 1) += 0.25f;
    at(actual, "specular", 9, 21, 2) = nan;
    difftest::recomputeBeauty(actual);
  }
};

class StoredChunkCompare : public ::testing::TestWithParam<bool> {};

TEST_P(StoredChunkCompare, ReportsTheSameFiguresAsDecodingBothFiles) {
  const bool multipart = GetParam();
  TempDir dir;
  const PartlyChangedPair pair;
  const std::string a = dir.file("ref.exr"), b = dir.file("new.exr");
  write(a, pair.reference, multipart);
  write(b, pair.actual, multipart);
  // Whole chunks per strip (16), and strips that cut chunks (5, 24).
  for (int rows : {16, 5, 24}) {
    SCOPED_TRACE(rows);
    const DiffOutputs fast = diff(a, b, true, rows);
    const DiffOutputs slow = diff(a, b, false, rows);
    ASSERT_TRUE(fast.result.readable) << fast.result.error;
    EXPECT_EQ(fast.result.status, DiffStatus::Fail);  // the NaN mismatch, at least
    expectSameOutputs(fast, slow);
    // Both ways were taken: some strips copied, some decoded.
    EXPECT_GT(fast.storedChunks.identical, 0u);
    EXPECT_LT(fast.storedChunks.identical, fast.storedChunks.compared);
    EXPECT_EQ(slow.storedChunks.compared, 0u);
    EXPECT_FALSE(fast.result.storedChunkNote.empty());
  }
  // Figures that come from identical chunks only are still counted.
  const DiffOutputs fast = diff(a, b, true, 16);
  for (const LayerResult& l : fast.result.layers) {
    if (l.name == "depth") {
      EXPECT_EQ(l.channels[0].nanRef, 1u);
      EXPECT_EQ(l.channels[0].nanNew, 1u);
    }
    if (l.name == "P") {
      EXPECT_EQ(l.channels[1].infNew, 1u);
    }
  }
}

TEST_P(StoredChunkCompare, IdenticalFilesDecodeOnce) {
  TempDir dir;
  const PartlyChangedPair pair;
  const std::string a = dir.file("ref.exr"), b = dir.file("new.exr");
  write(a, pair.reference, GetParam());
  write(b, pair.reference, GetParam());
  const DiffOutputs fast = diff(a, b, true, 16);
  expectSameOutputs(fast, diff(a, b, false, 16));
  EXPECT_EQ(fast.result.status, DiffStatus::Pass);
  EXPECT_GT(fast.storedChunks.compared, 0u);
  EXPECT_EQ(fast.storedChunks.identical, fast.storedChunks.compared);
}

TEST_P(StoredChunkCompare, OtherStorageIsDecoded) {
  // zips stores one row a chunk: the layouts differ, nothing is compared by its bytes.
  TempDir dir;
  const PartlyChangedPair pair;
  const std::string a = dir.file("ref.exr"), b = dir.file("new.exr");
  write(a, pair.reference, GetParam(), "zip");
  write(b, pair.actual, GetParam(), "zips");
  const DiffOutputs fast = diff(a, b, true, 16);
  expectSameOutputs(fast, diff(a, b, false, 16));
  EXPECT_EQ(fast.storedChunks.compared, 0u);
}

TEST_P(StoredChunkCompare, CorruptChunkIsStillReported) {
  // One byte flipped in the new file's pixel data: its chunk no longer matches, is decoded
  // and fails as it would without the comparison.
  TempDir dir;
  const PartlyChangedPair pair;
  const std::string a = dir.file("ref.exr"), b = dir.file("new.exr");
  write(a, pair.reference, GetParam());
  write(b, pair.reference, GetParam());
  {
    std::fstream f(b, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(0, std::ios::end);
    const std::streamoff size = f.tellg();
    f.seekp(size - 200);  // inside the last chunk's deflate stream
    char c = 0;
    f.seekg(size - 200);
    f.get(c);
    f.seekp(size - 200);
    f.put(char(c ^ 0x5a));
  }
  const DiffOutputs fast = diff(a, b, true, 16);
  const DiffOutputs slow = diff(a, b, false, 16);
  ASSERT_EQ(fast.result.readable, slow.result.readable);
  if (slow.result.readable) {  // the chunk was stored uncompressed: a changed value
    expectSameOutputs(fast, slow);
    EXPECT_EQ(fast.result.status, DiffStatus::Fail);
  } else {
    EXPECT_EQ(fast.result.error, slow.result.error);
    EXPECT_NE(fast.result.error.find("new.exr"), std::string::npos) << fast.result.error;
  }
}

INSTANTIATE_TEST_SUITE_P(Parts, StoredChunkCompare, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "multipart" : "single_part"; });

}  // namespace
}  // namespace pf
