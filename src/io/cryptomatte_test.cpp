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

// Found by brute force over "object<N>" (three pairs below 180 000 names): distinct names
// whose MurmurHash3 ids are equal.
TEST(Cryptomatte, CollidingNamesAreFoundAndWarnedAboutWithAFewExamples) {
  EXPECT_EQ(cryptomatteIdHex(cryptomatteId("object87560")), "5ca0e763");
  EXPECT_EQ(cryptomatteIdHex(cryptomatteId("object154030")), "5ca0e763");
  EXPECT_EQ(cryptomatteIdHex(cryptomatteId("object45625")),
            cryptomatteIdHex(cryptomatteId("object170612")));
  EXPECT_EQ(cryptomatteIdHex(cryptomatteId("object13181")),
            cryptomatteIdHex(cryptomatteId("object176011")));

  // A name twice is one name; distinct names of distinct ids are no collision.
  EXPECT_TRUE(cryptomatteCollisions({"a", "a", "b", "object87560"}).empty());
  EXPECT_EQ(cryptomatteCollisionWarning("CryptoObject", {}), "");
  const std::vector<CryptomatteCollision> one =
      cryptomatteCollisions({"object154030", "a", "object87560", "object87560"});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].names, std::vector<std::string>({"object154030", "object87560"}));
  EXPECT_EQ(cryptomatteIdHex(one[0].id), "5ca0e763");
  EXPECT_EQ(cryptomatteCollisionWarning("CryptoObject", one),
            "CryptoObject: 1 id is shared by distinct names (32-bit hashes collide; a matte of one "
            "name selects the others too): \"object154030\" and \"object87560\" (id 5ca0e763)");

  // Capped: 2 examples of 3, then the count; names cut to 40 characters.
  const std::vector<CryptomatteCollision> three =
      cryptomatteCollisions({"object87560", "object154030", "object45625", "object170612",
                             "object13181", "object176011"});
  ASSERT_EQ(three.size(), 3u);
  const std::string warning = cryptomatteCollisionWarning("CryptoAsset", three, 2);
  EXPECT_EQ(warning.rfind("CryptoAsset: 3 ids are shared by distinct names", 0), 0u) << warning;
  EXPECT_NE(warning.find("; and 1 more"), std::string::npos) << warning;
  EXPECT_LT(warning.size(), 400u);
}

}  // namespace
}  // namespace pf
