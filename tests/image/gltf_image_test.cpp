// A glTF file rendered as a whole scene: its camera, its light and its pbrMetallicRoughness
// materials (flat, textured from an embedded PNG, emissive) against the documented mapping.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "image/render_helpers.h"
#include "scene/scene_file.h"
#include "shaders/registry.h"
#include "support/gltf_builder.h"
#include "support/temp_dir.h"

namespace pf::imagetest {
namespace {

using nlohmann::json;

// A quad in the XZ plane facing +Y, from x0 to x1 and z -0.5 to 0.5.
int quad(test::GltfBuilder& b, const std::string& name, float x0, float x1, int material) {
  const int pos = b.floats({x0, 0, -0.5f, x1, 0, -0.5f, x1, 0, 0.5f, x0, 0, 0.5f}, "VEC3");
  const int nrm = b.floats({0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0}, "VEC3");
  const int uv = b.floats({0, 0, 1, 0, 1, 1, 0, 1}, "VEC2");
  return b.mesh(name, {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}},
                b.indices({0, 2, 1, 0, 3, 2}), material);
}

// The bytes of a 4x4 PNG of one sRGB-encoded gray level.
std::string grayPng(const test::TempDir& dir, int level) {
  OIIO::ImageBuf image(OIIO::ImageSpec(4, 4, 3, OIIO::TypeDesc::UINT8));
  const float v = static_cast<float>(level) / 255.f;
  const float rgb[3] = {v, v, v};
  OIIO::ImageBufAlgo::fill(image, rgb);
  const std::string path = dir.file("gray.png");
  if (!image.write(path)) throw std::runtime_error("cannot write " + path);
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

double srgbToLinear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

// Three quads side by side seen from above by an orthographic camera, lit straight down by
// a directional light of 683 lux (intensity 1 in passforge's units).
std::string threeMaterials(const test::TempDir& dir) {
  test::GltfBuilder b;
  // Flat gray; ior 1 has no Fresnel reflection, so no highlight.
  json flat{
      {"name", "flat"},
      {"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.5, 0.5, 1}}, {"metallicFactor", 0}}},
      {"extensions", {{"KHR_materials_ior", {{"ior", 1.0}}}}}};
  // Textured: the PNG's gray 128 times the factor 0.5.
  json textured = flat;
  textured["name"] = "textured";
  textured["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  // Emissive: emission 0.25 at strength 2 over black.
  json glow{{"name", "glow"},
            {"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}, {"metallicFactor", 0}}},
            {"emissiveFactor", {0.25, 0.25, 0.25}},
            {"extensions",
             {{"KHR_materials_ior", {{"ior", 1.0}}},
              {"KHR_materials_emissive_strength", {{"emissiveStrength", 2}}}}}};
  b.doc["materials"] = {flat, textured, glow};
  const std::string png = grayPng(dir, 128);
  b.doc["images"] = {{{"bufferView", b.view(png.data(), png.size())}, {"mimeType", "image/png"}}};
  b.doc["textures"] = {{{"source", 0}}};
  quad(b, "left", -1.5f, -0.5f, 0);
  quad(b, "middle", -0.5f, 0.5f, 1);
  quad(b, "right", 0.5f, 1.5f, 2);
  b.doc["cameras"] = {
      {{"type", "orthographic"},
       {"orthographic", {{"xmag", 1.5}, {"ymag", 0.5}, {"znear", 0.1}, {"zfar", 10}}}}};
  b.doc["extensionsUsed"] = {"KHR_lights_punctual", "KHR_materials_ior",
                             "KHR_materials_emissive_strength"};
  b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "directional"}, {"intensity", 683}}};
  const float s = std::sqrt(0.5f);
  const json down{-s, 0, 0, s};  // -90 degrees about X: -Z turns to -Y
  std::vector<int> roots{
      b.node({{"name", "left"}, {"mesh", 0}}), b.node({{"name", "middle"}, {"mesh", 1}}),
      b.node({{"name", "right"}, {"mesh", 2}}),
      b.node({{"name", "top"}, {"camera", 0}, {"translation", {0, 2, 0}}, {"rotation", down}}),
      b.node({{"name", "sky"},
              {"rotation", down},
              {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}})};
  b.scene(roots);
  return b.writeGlb(dir.path().string(), "three");
}

TEST(GltfScene, MaterialsLightAndCameraFollowTheDocumentedMapping) {
  test::TempDir dir("pf-gltf-image-");
  const std::string path = threeMaterials(dir);
  SceneFile file = SceneFile::load(
      path, {"options.width=96", "options.height=32", "options.samples=1", "options.tile_size=16"},
      builtinShaders(), builtinLights());
  SceneDesc desc = file.at(1);
  ASSERT_EQ(desc.instances.size(), 3u);
  EXPECT_EQ(desc.instances[1].name, "middle");
  EXPECT_EQ(desc.camera.projection, "orthographic");
  EXPECT_FLOAT_EQ(desc.camera.orthoHeight, 1.f);
  ASSERT_EQ(desc.lights.size(), 1u);
  EXPECT_EQ(desc.lights[0].name, "sky");
  auto r = render(std::move(desc));

  // Lambert under a light of 1 straight down: the diffuse pass is the base colour.
  for (int y : {4, 16, 28}) {
    const Color left = r->rgb("diffuse", 16, y);
    EXPECT_TRUE(nearRel(left.r, 0.5, 1e-4, 1e-5));
    EXPECT_TRUE(nearRel(left.b, 0.5, 1e-4, 1e-5));
    const double texel = srgbToLinear(128.0 / 255.0) * 0.5;  // the factor is the gain
    EXPECT_TRUE(nearRel(r->rgb("diffuse", 48, y).g, texel, 2e-3, 1e-5));
    EXPECT_TRUE(nearRel(r->rgb("emission", 80, y).r, 0.5, 1e-5, 1e-6));
    EXPECT_EQ(r->rgb("diffuse", 80, y).r, 0.f);
    EXPECT_EQ(r->rgb("specular", 16, y).g, 0.f);  // ior 1: no highlight
  }
  // Orthographic from y = 2: depth 2 everywhere; P on the plane y = 0 under each pixel.
  EXPECT_TRUE(nearRel(r->at("depth", 40, 10, 0), 2.0, 1e-5, 1e-5));
  EXPECT_NEAR(r->at("P", 16, 16, 0), -1.5 + 16.5 * 3.0 / 96, 3.0 / 96);  // within the pixel
  EXPECT_NEAR(r->at("P", 16, 16, 1), 0.0, 1e-6);
  EXPECT_EQ(r->at("instance_id", 48, 16, 0), 2.f);  // instances in the file's node order
}

}  // namespace
}  // namespace pf::imagetest
