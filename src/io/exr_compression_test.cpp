// The compression table against OpenEXR's own numbering (both of its APIs) and the chunk
// heights of its format.
#include "io/exr_compression.h"

#include <ImfCompression.h>
#include <gtest/gtest.h>
#include <openexr.h>

#include <string>

namespace pf {
namespace {

struct Expected {
  Imf::Compression imf;
  exr_compression_t core;
  const char* name;
  int linesPerChunk;
};

TEST(ExrCompression, EveryRowHasOpenExrsNumberAndChunkHeight) {
  const Expected expected[] = {
      {Imf::NO_COMPRESSION, EXR_COMPRESSION_NONE, "none", 1},
      {Imf::RLE_COMPRESSION, EXR_COMPRESSION_RLE, "rle", 1},
      {Imf::ZIPS_COMPRESSION, EXR_COMPRESSION_ZIPS, "zips", 1},
      {Imf::ZIP_COMPRESSION, EXR_COMPRESSION_ZIP, "zip", 16},
      {Imf::PIZ_COMPRESSION, EXR_COMPRESSION_PIZ, "piz", 32},
      {Imf::PXR24_COMPRESSION, EXR_COMPRESSION_PXR24, "pxr24", 16},
      {Imf::B44_COMPRESSION, EXR_COMPRESSION_B44, "b44", 32},
      {Imf::B44A_COMPRESSION, EXR_COMPRESSION_B44A, "b44a", 32},
      {Imf::DWAA_COMPRESSION, EXR_COMPRESSION_DWAA, "dwaa", 32},
      {Imf::DWAB_COMPRESSION, EXR_COMPRESSION_DWAB, "dwab", 256},
  };
  EXPECT_EQ(std::size(kExrCompressions), std::size(expected));
  for (const Expected& e : expected) {
    ASSERT_EQ(int(e.imf), int(e.core)) << e.name;
    const ExrCompression* row = exrCompressionNumbered(int(e.imf));
    ASSERT_NE(row, nullptr) << e.name;
    EXPECT_EQ(std::string(row->name), e.name);
    EXPECT_EQ(row->linesPerChunk, e.linesPerChunk) << e.name;
    EXPECT_EQ(exrCompressionNamed(e.name), row);
  }
  EXPECT_EQ(exrCompressionNumbered(int(Imf::NUM_COMPRESSION_METHODS)), nullptr);
  EXPECT_EQ(exrCompressionNamed("zip:9"), nullptr);
  EXPECT_EQ(exrCompressionNamed("ZIP"), nullptr);
}

TEST(ExrCompression, ChunkRowsReadsTheNameBeforeTheLevel) {
  EXPECT_EQ(chunkRows("zip"), 16);
  EXPECT_EQ(chunkRows("zip:9"), 16);
  EXPECT_EQ(chunkRows("dwaa:45"), 32);
  EXPECT_EQ(chunkRows("dwab"), 256);
  EXPECT_EQ(chunkRows("zips"), 1);
  EXPECT_EQ(chunkRows(""), 1);
  EXPECT_EQ(chunkRows("htj2k"), 1);  // a name OpenEXR 3.1 does not know
}

}  // namespace
}  // namespace pf
