// The passforge/passes attribute: what the writer writes reads back, and every malformed
// attribute is refused with a reason.
#include "passes/pass_manifest.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

namespace pf {
namespace {

std::string reasonFor(const std::string& text) {
  try {
    readPassManifest(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(PassManifest, WritesKeysSortedAsEveryEarlierFileHasThem) {
  PassManifest m;
  m.entries.push_back({"beauty", PassClass::Beauty, {"R", "G", "B", "A"}, PixelType::Half});
  m.entries.push_back({"depth", PassClass::Data, {"Z"}, PixelType::Float});
  EXPECT_EQ(writePassManifest(m),
            R"([{"channels":["R","G","B","A"],"class":"beauty","name":"beauty","type":"half"},)"
            R"({"channels":["Z"],"class":"data","name":"depth","type":"float"}])");
}

TEST(PassManifest, ReadsBackWhatItWrote) {
  PassManifest m;
  m.entries.push_back({"diffuse", PassClass::Lighting, {"R", "G", "B"}, PixelType::Half});
  m.entries.push_back({"diffuse_key", PassClass::LightGroup, {"R", "G", "B"}, PixelType::Float});
  m.entries.push_back({"specular", PassClass::Lighting, {"R", "G", "B"}, PixelType::Float});
  const PassManifest back = readPassManifest(writePassManifest(m));
  ASSERT_EQ(back.entries.size(), 3u);
  EXPECT_EQ(back.entries[1].name, "diffuse_key");
  EXPECT_EQ(back.entries[1].passClass, PassClass::LightGroup);
  EXPECT_EQ(back.entries[0].type, PixelType::Half);
  EXPECT_EQ(back.entries[2].channels, (std::vector<std::string>{"R", "G", "B"}));
  EXPECT_EQ(back.lightingNames(), (std::vector<std::string>{"diffuse", "specular"}));
  ASSERT_NE(back.find("specular"), nullptr);
  EXPECT_EQ(back.find("nope"), nullptr);
}

TEST(PassManifest, TypeDefaultsToFloatAndUnknownKeysAreIgnored) {
  const PassManifest m =
      readPassManifest(R"([{"name":"z","class":"data","channels":["Z"],"future":1}])");
  ASSERT_EQ(m.entries.size(), 1u);
  EXPECT_EQ(m.entries[0].type, PixelType::Float);
}

TEST(PassManifest, RefusesEachMalformedAttributeWithItsReason) {
  EXPECT_EQ(reasonFor("{not json"), "it is not JSON");
  EXPECT_EQ(reasonFor(R"({"name":"x"})"), "it is not a JSON array of passes");
  EXPECT_EQ(reasonFor(R"([3])"),
            R"(entry 0 (3) is not {"name": ..., "class": ..., "channels": [...]})");
  EXPECT_EQ(reasonFor(R"([{"class":"data","channels":[]}])"),
            R"(entry 0 ({"channels":[],"class":"data"}) has no string "name")");
  EXPECT_NE(reasonFor(R"([{"name":"a","channels":[]}])").find("has no string \"class\""),
            std::string::npos);
  EXPECT_NE(reasonFor(R"([{"name":"a","class":"lightning","channels":[]}])")
                .find("has an unknown pass class 'lightning'"),
            std::string::npos);
  EXPECT_NE(reasonFor(R"([{"name":"a","class":"data"}])").find("has no \"channels\" array"),
            std::string::npos);
  EXPECT_NE(reasonFor(R"([{"name":"a","class":"data","channels":[1]}])")
                .find("has a channel that is not a string"),
            std::string::npos);
  EXPECT_NE(reasonFor(R"([{"name":"a","class":"data","channels":[],"type":"double"}])")
                .find("neither \"half\" nor \"float\""),
            std::string::npos);
  EXPECT_NE(reasonFor(R"([{"name":"a","class":"data","channels":[]},)"
                      R"({"name":"a","class":"data","channels":[]}])")
                .find("entry 1 ("),
            std::string::npos);
}

}  // namespace
}  // namespace pf
