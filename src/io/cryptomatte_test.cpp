// Cryptomatte ids and metadata against the specification's published values.
#include "io/cryptomatte.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "support/float_bits.h"

namespace pf {
namespace {

using pf::testing::bitsOf;

TEST(Cryptomatte, MurmurHashMatchesKnownValues) {
  EXPECT_EQ(murmurHash3_32(""), 0u);
  EXPECT_EQ(murmurHash3_32("hello"), 0x248bfa47u);
  EXPECT_EQ(murmurHash3_32("Hello, world!", 1234), 0xfaf6cdb3u);
  // The specification's manifest example.
  EXPECT_EQ(murmurHash3_32("bunny"), 0x13851a76u);
  EXPECT_EQ(murmurHash3_32("default"), 0x42c9679fu);
  EXPECT_EQ(murmurHash3_32("bunny_porcelain_mat"), 0xb24b26d4u);
}

TEST(Cryptomatte, FloatConversionFlipsBit23OfADenormalOrInfiniteExponent) {
  // Normal exponents are copied bit for bit.
  EXPECT_EQ(bitsOf(cryptomatteFloat(0x13851a76u)), 0x13851a76u);
  EXPECT_EQ(bitsOf(cryptomatteFloat(0xb24b26d4u)), 0xb24b26d4u);
  // "obj45" hashes to 0x00734d5c (exponent 0), "obj520" to 0x7fbb01ed (exponent 255).
  EXPECT_EQ(murmurHash3_32("obj45"), 0x00734d5cu);
  EXPECT_EQ(bitsOf(cryptomatteId("obj45")), 0x00f34d5cu);
  EXPECT_EQ(murmurHash3_32("obj520"), 0x7fbb01edu);
  EXPECT_EQ(bitsOf(cryptomatteId("obj520")), 0x7f3b01edu);
  EXPECT_TRUE(std::isnormal(cryptomatteId("obj45")));
  EXPECT_TRUE(std::isfinite(cryptomatteId("obj520")));
  EXPECT_EQ(bitsOf(cryptomatteFloat(0xff800000u)), 0xff000000u);  // -Inf's bits
}

TEST(Cryptomatte, KeyIsSevenHexDigitsOfTheTypeNameHash) {
  EXPECT_EQ(cryptomatteKey("CryptoObject"), "3ae39a5");
  EXPECT_EQ(cryptomatteKey("CryptoMaterial"), "be359d6");
  EXPECT_EQ(cryptomatteKey("CryptoAsset"), "f42029d");
}

TEST(Cryptomatte, ManifestIsSortedJsonOfFloatBits) {
  EXPECT_EQ(cryptomatteManifest({"default", "bunny", "bunny"}),
            R"({"bunny":"13851a76","default":"42c9679f"})");
  EXPECT_EQ(cryptomatteManifest({"obj45"}), R"({"obj45":"00f34d5c"})");
  EXPECT_EQ(cryptomatteManifest({}), "{}");
}

TEST(Cryptomatte, MetadataRoundTripsThroughTypes) {
  ImageMetadata md;
  addCryptomatteMetadata(md, "CryptoObject", {"bunny", "default"});
  addCryptomatteMetadata(md, "CryptoMaterial", {"bunny_porcelain_mat"});
  EXPECT_EQ(md.strings.at("cryptomatte/3ae39a5/name"), "CryptoObject");
  EXPECT_EQ(md.strings.at("cryptomatte/3ae39a5/hash"), "MurmurHash3_32");
  EXPECT_EQ(md.strings.at("cryptomatte/3ae39a5/conversion"), "uint32_to_float32");
  const std::vector<CryptomatteType> types = cryptomatteTypes(md);
  ASSERT_EQ(types.size(), 2u);
  EXPECT_EQ(types[0].name, "CryptoObject");  // key 3ae39a5 sorts before be359d6
  EXPECT_EQ(types[1].name, "CryptoMaterial");
  EXPECT_EQ(cryptomatteName(types[0], cryptomatteId("bunny")), "bunny");
  EXPECT_EQ(cryptomatteName(types[0], cryptomatteId("teapot")),
            "[" + cryptomatteIdHex(cryptomatteId("teapot")) + "]");
}

TEST(Cryptomatte, BadManifestIsReportedNotThrown) {
  ImageMetadata md;
  md.strings["cryptomatte/abc/name"] = "CryptoObject";
  md.strings["cryptomatte/abc/manifest"] = "{\"a\": 12, \"b\": \"13851a76\"";
  std::vector<CryptomatteType> types = cryptomatteTypes(md);
  ASSERT_EQ(types.size(), 1u);
  EXPECT_FALSE(types[0].manifestError.empty());
  md.strings["cryptomatte/abc/manifest"] = "{\"a\": 12, \"b\": \"13851a76\"}";
  types = cryptomatteTypes(md);
  EXPECT_NE(types[0].manifestError.find("'a'"), std::string::npos);
  EXPECT_EQ(types[0].namesById.at(0x13851a76u), "b");
  md.strings.erase("cryptomatte/abc/name");
  EXPECT_TRUE(cryptomatteTypes(md).empty());  // a type without a name is not one
}

TEST(Cryptomatte, RankLayersAreFoundWithOrWithoutViewLayerPrefix) {
  ImageMetadata md;
  addCryptomatteMetadata(md, "CryptoObject", {});
  md.strings["cryptomatte/f834d0a/name"] = "ViewLayer.CryptoMaterial";
  const std::vector<CryptomatteType> types = cryptomatteTypes(md);
  auto rank = cryptomatteRankLayer("CryptoObject02", types);
  ASSERT_TRUE(rank);
  EXPECT_EQ(types[rank->type].name, "CryptoObject");
  EXPECT_EQ(rank->index, 2);
  rank = cryptomatteRankLayer("ViewLayer.CryptoObject00", types);
  ASSERT_TRUE(rank);
  EXPECT_EQ(rank->index, 0);
  rank = cryptomatteRankLayer("CryptoMaterial01", types);
  ASSERT_TRUE(rank);
  EXPECT_EQ(types[rank->type].name, "ViewLayer.CryptoMaterial");
  EXPECT_FALSE(cryptomatteRankLayer("CryptoObject", types));
  EXPECT_FALSE(cryptomatteRankLayer("CryptoObject0", types));
  EXPECT_FALSE(cryptomatteRankLayer("XCryptoObject00", types));
  EXPECT_FALSE(cryptomatteRankLayer("CryptoAsset00", types));
  EXPECT_FALSE(cryptomatteRankLayer("00", types));
}

}  // namespace
}  // namespace pf
