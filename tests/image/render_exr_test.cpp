// A real render of the bundled Cornell example written to EXR and read back
// with OpenImageIO directly: names, pixel types, parts, windows, metadata.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/exr_writer.h"
#include "render/render_job.h"
#include "scene/scene_parser.h"
#include "shaders/registry.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("pf-render-exr-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

SceneDesc cornell(const std::vector<std::string>& extra) {
  std::vector<std::string> overrides{"options.width=40", "options.height=30", "options.samples=1",
                                     "lights.ceiling.samples=1"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return loadSceneFile(PASSFORGE_SOURCE_DIR "/examples/cornell.json", overrides, builtinShaders(),
                       builtinLights());
}

TEST(RenderExr, SinglePartLayersTypesAndMetadata) {
  SceneDesc d = cornell({"outputs.pixel_types={\"diffuse\": \"half\"}"});
  RenderJobOptions o;
  o.region = Region{4, 2, 36, 28};
  RenderJobResult r = runRenderJob(d, o, builtinShaders());
  fs::path file = tempDir() / "single.exr";
  writeExr(file.string(), r.image, ExrWriteOptions{"piz", false});

  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.full_width, 40);
  EXPECT_EQ(spec.full_height, 30);
  EXPECT_EQ(spec.x, 4);
  EXPECT_EQ(spec.y, 2);
  EXPECT_EQ(spec.width, 32);
  EXPECT_EQ(spec.height, 26);
  EXPECT_EQ(spec.get_string_attribute("compression"), "piz");
  std::map<std::string, OIIO::TypeDesc> channels;
  for (int c = 0; c < spec.nchannels; ++c) channels[spec.channelnames[c]] = spec.channelformat(c);
  for (const char* name : {"R", "G", "B", "A", "ambient.R", "specular.B", "background.G", "depth.Z",
                           "N.X", "P.Z", "uv.U", "uv.V", "uv.A", "instance_id.X", "material_id.X"})
    EXPECT_TRUE(channels.count(name)) << name;
  EXPECT_EQ(channels["diffuse.R"], OIIO::TypeDesc::HALF);
  EXPECT_EQ(channels["ambient.R"], OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(channels["depth.Z"], OIIO::TypeDesc::FLOAT);

  const OIIO::ParamValue* w2c = spec.find_attribute("worldToCamera", OIIO::TypeMatrix44);
  ASSERT_TRUE(w2c);
  EXPECT_TRUE(spec.find_attribute("worldToNDC", OIIO::TypeMatrix44));
  EXPECT_EQ(spec.get_string_attribute("colorInteropID"), "lin_ap1_scene");
  EXPECT_TRUE(spec.find_attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8)));
  EXPECT_EQ(spec.get_string_attribute("software"), "passforge " PASSFORGE_VERSION);
  auto recipe = nlohmann::json::parse(spec.get_string_attribute("passforge/recipe"));
  EXPECT_FALSE(recipe.empty());
  auto passes = nlohmann::json::parse(spec.get_string_attribute("passforge/passes"));
  EXPECT_EQ(passes[0]["name"], "beauty");
  EXPECT_EQ(spec.get_int_attribute("passforge/samples"), 1);
}

TEST(RenderExr, MultipartAndLossyCompressionKeepDataLossless) {
  SceneDesc d = cornell({});
  RenderJobResult r = runRenderJob(d, RenderJobOptions{}, builtinShaders());
  fs::path multi = tempDir() / "multi.exr";
  writeExr(multi.string(), r.image, ExrWriteOptions{"zip", true});
  auto in = OIIO::ImageInput::open(multi.string());
  ASSERT_TRUE(in);
  std::vector<std::string> parts;
  for (int s = 0; in->seek_subimage(s, 0); ++s)
    parts.push_back(in->spec().get_string_attribute("name"));
  EXPECT_EQ(parts.front(), "rgba");
  EXPECT_NE(std::find(parts.begin(), parts.end(), "diffuse"), parts.end());
  EXPECT_NE(std::find(parts.begin(), parts.end(), "depth"), parts.end());
  EXPECT_EQ(parts.size(), r.image.layers.size());

  fs::path lossy = tempDir() / "lossy.exr";
  writeExr(lossy.string(), r.image, ExrWriteOptions{"dwab", false});
  auto li = OIIO::ImageInput::open(lossy.string());
  ASSERT_TRUE(li);
  bool sawData = false;
  for (int s = 0; li->seek_subimage(s, 0); ++s) {
    const OIIO::ImageSpec& spec = li->spec();
    if (spec.get_string_attribute("name") == "data") {
      sawData = true;
      EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
      // depth read back bit-exact
      int z = spec.channelindex("depth.Z");
      ASSERT_GE(z, 0);
      std::vector<float> depth(static_cast<size_t>(spec.width) * spec.height);
      ASSERT_TRUE(li->read_image(s, 0, z, z + 1, OIIO::TypeDesc::FLOAT, depth.data()));
      const ImageLayer* ref = nullptr;
      for (const ImageLayer& l : r.image.layers)
        if (l.name == "depth") ref = &l;
      ASSERT_TRUE(ref);
      EXPECT_EQ(depth, ref->pixels);
    }
  }
  EXPECT_TRUE(sawData);
}

}  // namespace
}  // namespace pf
