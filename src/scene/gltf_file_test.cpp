// Tests of the glTF reader: node transforms, attributes, cameras, lights and materials read
// from files built here, the scene document made of them, and hostile files.
#include "scene/gltf_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.h"
#include "scene/gltf_scene.h"
#include "support/gltf_builder.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

using nlohmann::json;

constexpr float kEps = 1e-5f;

void expectNear(const Vec3& a, const Vec3& b, float eps = kEps) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

// One triangle (0,0,0) (1,0,0) (0,1,0) facing +Z with uvs, under a parent translated by
// (1, 2, 3) and a child rotated +90 degrees about Y and scaled by 2.
test::GltfBuilder hierarchy() {
  test::GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  const int nrm = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int uv = b.floats({0, 0, 1, 0, 0, 0.25f}, "VEC2");
  const int tan = b.floats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, "VEC4");
  b.mesh("tri", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}, {"TANGENT", tan}},
         b.indices({0, 1, 2}));
  const float s = std::sqrt(0.5f);
  const int child =
      b.node({{"name", "child"}, {"mesh", 0}, {"rotation", {0, s, 0, s}}, {"scale", {2, 2, 2}}});
  const int root = b.node({{"name", "root"}, {"translation", {1, 2, 3}}, {"children", {child}}});
  b.scene({root});
  return b;
}

TEST(GltfFile, NodeTransformsApplyScaleThenRotationThenTheParent) {
  test::TempDir dir("pf-gltf-");
  GltfFile file(hierarchy().writeGltf(dir.path().string(), "h"));
  ASSERT_EQ(file.meshNodes().size(), 1u);
  EXPECT_EQ(file.meshNodes()[0].name, "child");
  const TriangleMesh flat = file.flattened();
  ASSERT_EQ(flat.positions.size(), 3u);
  // p -> 2p -> rotate +90 about Y ((x, y, z) -> (z, y, -x)) -> + (1, 2, 3).
  expectNear(flat.positions[0], Vec3(1, 2, 3));
  expectNear(flat.positions[1], Vec3(1, 2, 1));
  expectNear(flat.positions[2], Vec3(1, 4, 3));
  expectNear(transformPoint(file.meshNodes()[0].objectToWorld, Vec3(1, 0, 0)), Vec3(1, 2, 1));
  // The normal +Z turns to +X (and stays unit length under the scale); the tangent +X to -Z.
  ASSERT_EQ(flat.normals.size(), 3u);
  expectNear(flat.normals[0], Vec3(1, 0, 0));
  ASSERT_EQ(flat.tangents.size(), 3u);
  expectNear(normalize(flat.tangents[1]), Vec3(0, 0, -1));
  // glTF's v runs down the image, passforge's up.
  ASSERT_EQ(flat.uvs.size(), 3u);
  EXPECT_FLOAT_EQ(flat.uvs[0].y, 1.f);
  EXPECT_FLOAT_EQ(flat.uvs[2].y, 0.75f);
  // mesh() is the mesh in its own space.
  const TriangleMesh own = file.mesh(file.findMesh("tri"));
  expectNear(own.positions[1], Vec3(1, 0, 0));
  EXPECT_EQ(file.findMesh("nope"), -1);
}

TEST(GltfFile, ReadsTheCameraAndThePunctualLights) {
  test::TempDir dir("pf-gltf-");
  test::GltfBuilder b = hierarchy();
  b.doc["cameras"] = {{{"type", "perspective"},
                       {"perspective", {{"yfov", 0.5}, {"aspectRatio", 2.0}, {"znear", 0.1}}}}};
  b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  b.doc["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"type", "point"}, {"color", {1, 0.5, 0.25}}, {"intensity", 683}},
      {{"type", "spot"},
       {"intensity", 100},
       {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.4}}}},
      {{"type", "directional"}, {"intensity", 2}}};
  const float s = std::sqrt(0.5f);
  const int cam = b.node({{"name", "cam"}, {"camera", 0}, {"translation", {0, 0, 5}}});
  b.node({{"name", "bulb"},
          {"translation", {1, 2, 3}},
          {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  b.node({{"name", "cone"},
          {"translation", {0, 4, 0}},
          {"rotation", {-s, 0, 0, s}},
          {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
  b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
  b.scene({cam, cam + 1, cam + 2, cam + 3});  // the mesh hierarchy is not in the scene
  GltfFile file(b.writeGltf(dir.path().string(), "cl"));

  ASSERT_EQ(file.cameras().size(), 1u);
  const GltfCamera& c = file.cameras()[0];
  EXPECT_EQ(c.name, "cam");
  EXPECT_NEAR(c.yfovDegrees, 0.5 * 180.0 / M_PI, 1e-4);
  EXPECT_FLOAT_EQ(c.aspectRatio, 2.f);
  expectNear(transformPoint(c.cameraToWorld, Vec3(0.f)), Vec3(0, 0, 5));

  ASSERT_EQ(file.lights().size(), 3u);
  const GltfLight& point = file.lights()[0];
  EXPECT_EQ(point.name, "bulb");  // the node's name
  EXPECT_EQ(point.type, "point");
  EXPECT_FLOAT_EQ(point.intensity, 683.f);
  EXPECT_FLOAT_EQ(point.color.g, 0.5f);
  expectNear(point.position, Vec3(1, 2, 3));
  const GltfLight& spot = file.lights()[1];
  // -90 degrees about X turns the light's -Z to -Y: it shines down.
  expectNear(spot.direction, Vec3(0, -1, 0));
  EXPECT_NEAR(spot.outerConeDegrees, 0.4 * 180.0 / M_PI, 1e-4);
  EXPECT_EQ(file.lights()[2].name, "light2");
  expectNear(file.lights()[2].direction, Vec3(0, 0, -1));

  // As a scene: photometric units over 683 lm/W, inverse-square, the spot's full cone.
  const json scene = gltfSceneDocument(file, "dir/cl.gltf");
  EXPECT_EQ(scene["options"]["width"], 640);
  EXPECT_EQ(scene["options"]["height"], 320);
  EXPECT_NEAR(scene["camera"]["fov"].get<double>(), 0.5 * 180.0 / M_PI, 1e-4);
  const json& lights = scene["lights"];
  ASSERT_EQ(lights.size(), 3u);
  EXPECT_DOUBLE_EQ(lights[0]["intensity"].get<double>(), 1.0);
  EXPECT_EQ(lights[0]["falloff"], "inverse_square");
  EXPECT_NEAR(lights[1]["cone"].get<double>(), 2 * 0.4 * 180.0 / M_PI, 1e-4);
  EXPECT_NEAR(lights[1]["penumbra"].get<double>(), 0.2 * 180.0 / M_PI, 1e-4);
  EXPECT_EQ(lights[2]["type"], "directional");
  EXPECT_EQ(scene["outputs"]["exr"], "cl.exr");
  EXPECT_TRUE(scene["instances"].empty());  // the mesh node is not in the scene
}

TEST(GltfFile, ReadsPbrMaterialsWithTheirExtensions) {
  test::TempDir dir("pf-gltf-");
  test::GltfBuilder b = hierarchy();
  b.doc["materials"] = {{{"name", "paint"},
                         {"pbrMetallicRoughness",
                          {{"baseColorFactor", {0.5, 0.25, 0.125, 1}},
                           {"metallicFactor", 0.25},
                           {"roughnessFactor", 0.5}}},
                         {"emissiveFactor", {1, 0.5, 0}},
                         {"extensions",
                          {{"KHR_materials_specular",
                            {{"specularFactor", 0.5}, {"specularColorFactor", {1, 0.5, 0.25}}}},
                           {"KHR_materials_ior", {{"ior", 1.33}}},
                           {"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}}},
                        {{"name", "paint"}}};  // a second of the same name, all defaults
  b.doc["meshes"][0]["primitives"][0]["material"] = 1;
  GltfFile file(b.writeGltf(dir.path().string(), "m"));
  const TriangleMesh m = file.flattened();
  ASSERT_EQ(m.materials.size(), 2u);
  ASSERT_EQ(m.materialSlots, std::vector<int>({1}));
  const GltfMaterial& g = std::get<GltfMaterial>(m.materials[0]);
  EXPECT_EQ(g.name, "paint");
  EXPECT_FLOAT_EQ(g.baseColor.g, 0.25f);
  EXPECT_FLOAT_EQ(g.metallic, 0.25f);
  EXPECT_FLOAT_EQ(g.roughness, 0.5f);
  EXPECT_FLOAT_EQ(g.specularColor.r, 0.5f);
  EXPECT_FLOAT_EQ(g.specularColor.b, 0.125f);
  EXPECT_FLOAT_EQ(g.ior, 1.33f);
  EXPECT_FLOAT_EQ(g.emission.r, 4.f);
  EXPECT_FLOAT_EQ(g.emission.g, 2.f);
  const GltfMaterial& d = std::get<GltfMaterial>(m.materials[1]);
  EXPECT_EQ(d.name, "paint.2");  // names are unique
  EXPECT_FLOAT_EQ(d.baseColor.r, 1.f);
  EXPECT_FLOAT_EQ(d.metallic, 1.f);  // glTF's defaults
  EXPECT_FLOAT_EQ(d.ior, 1.5f);
  EXPECT_TRUE(d.emission.isBlack());
}

TEST(GltfFile, ReadsStripsFansAndGlbWithAnEmbeddedImage) {
  test::TempDir dir("pf-gltf-");
  test::GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3");
  b.mesh("strip", {{"POSITION", pos}}, -1, 0, 5);
  b.mesh("fan", {{"POSITION", pos}}, b.indices({0, 1, 3, 2}), -1, 6);
  const std::string png("\x89PNG\r\n\x1a\n-not-decoded-here-", 26);
  const int image = b.view(png.data(), png.size());
  b.doc["images"] = {{{"bufferView", image}, {"mimeType", "image/png"}}};
  b.doc["textures"] = {{{"source", 0}}};
  b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  b.node({{"mesh", 0}});
  b.node({{"mesh", 1}});
  b.scene({0, 1});
  GltfFile file(b.writeGlb(dir.path().string(), "sf"));
  const TriangleMesh strip = file.mesh(0);
  // A strip keeps every triangle's winding: (0 1 2), (2 1 3).
  EXPECT_EQ(strip.indices, std::vector<uint32_t>({0, 1, 2, 2, 1, 3}));
  EXPECT_EQ(file.mesh(1).indices, std::vector<uint32_t>({0, 1, 3, 0, 3, 2}));
  const GltfMaterial& g = std::get<GltfMaterial>(strip.materials[0]);
  ASSERT_TRUE(g.baseColorTexture.bytes);
  EXPECT_EQ(*g.baseColorTexture.bytes, png);
  EXPECT_EQ(g.baseColorTexture.extension, ".png");
  EXPECT_EQ(file.meshNames(), std::vector<std::string>({"strip", "fan"}));
  Vec3 lo, hi;
  ASSERT_TRUE(file.bounds(lo, hi));
  expectNear(hi, Vec3(1, 1, 0));
}

// The message of the InputError reading the file `edit` makes of a valid one throws.
template <typename Edit>
std::string errorOf(Edit edit) {
  test::TempDir dir("pf-gltf-");
  test::GltfBuilder b = hierarchy();
  edit(b, dir);
  try {
    GltfFile file(b.writeGltf(dir.path().string(), "bad"));
    file.flattened();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GltfFile, RefusesHostileFilesNamingWhatIsWrong) {
  using B = test::GltfBuilder;
  using D = test::TempDir;
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99;
            }).find("accessor 99 is not in the file"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["bufferViews"][0]["byteLength"] = 1u << 30;
            }).find("runs past the end of buffer 0"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["accessors"][0]["count"] = 1000000;
            }).find("1000000 elements run past the end of buffer view 0"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) { b.doc["nodes"][0]["children"] = {1}; }).find("reached twice"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["nodes"][1]["children"] = {1};
            }).find("node 1 is reached twice"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["nodes"][1]["children"] = {7};
            }).find("node 7 is not in the file"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["meshes"][0]["primitives"][0]["indices"] = b.indices({0, 1, 40000});
            }).find("index 40000 is outside its 3 vertices"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["accessors"][0]["sparse"] = {
                  {"count", 1},
                  {"indices", {{"bufferView", 0}, {"componentType", 5123}}},
                  {"values", {{"bufferView", 0}}}};
            }).find("sparse accessors are not supported"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
            }).find("requires extension KHR_draco_mesh_compression"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["meshes"][0]["primitives"][0]["material"] = 3;
            }).find("material 3 is not in the file"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["nodes"][1]["rotation"] = {0, 0, 0, 0};
            }).find("rotation quaternion is zero"),
            std::string::npos);
  EXPECT_NE(errorOf([](B& b, D&) {
              b.doc["nodes"][1]["translation"] = {1e300, 0, 0};
            }).find("vertex 0 is not finite in world space"),
            std::string::npos);
  // A buffer that is a device is never read (it would never end).
  const std::string device = errorOf([](B&, D& dir) {
    std::filesystem::remove(dir.file("bad.bin"));
    std::filesystem::create_symlink("/dev/zero", dir.file("bad.bin"));
  });
  EXPECT_NE(device.find("bad.bin : cannot read the glTF file: it is a character device"),
            std::string::npos)
      << device;
  // Not glTF at all, and a file that is not there.
  test::TempDir dir("pf-gltf-");
  std::ofstream(dir.file("junk.glb")) << "glTF\x02\x00\x00\x00 truncated";
  EXPECT_THROW(GltfFile(dir.file("junk.glb")), InputError);
  EXPECT_THROW(GltfFile(dir.file("missing.gltf")), InputError);
}

TEST(GltfFile, TellsGltfPathsByExtension) {
  EXPECT_TRUE(isGltfPath("a/b.glb"));
  EXPECT_TRUE(isGltfPath("B.GLTF"));
  EXPECT_FALSE(isGltfPath("scene.json"));
  EXPECT_FALSE(isGltfPath("gltf"));
}

}  // namespace
}  // namespace pf
