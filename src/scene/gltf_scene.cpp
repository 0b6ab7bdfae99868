// A glTF file's camera, lights and mesh nodes as a passforge scene document.
#include "scene/gltf_scene.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "scene/gltf_file.h"

namespace pf {
namespace {

using json = nlohmann::json;

// Photometric glTF units (candela, lux) to passforge's radiometric ones: 683 lm/W.
constexpr double kLumensPerWatt = 683.0;
constexpr int kDefaultWidth = 640;
constexpr float kFramingFovDegrees = 40.f;

json matrix(const Mat4& m) {
  json out = json::array();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out.push_back(m[i][j]);
  return out;
}

json vec(const Vec3& v) {
  return json::array({v.x, v.y, v.z});
}

// The camera, and the image size its aspect ratio asks for.
json camera(const GltfFile& file, json& options, Vec3& forward) {
  json cam;
  if (!file.cameras().empty()) {
    const GltfCamera& c = file.cameras().front();
    cam["matrix"] = matrix(c.cameraToWorld);
    if (c.orthographic) {
      cam["projection"] = "orthographic";
      cam["ortho_height"] = c.orthoHeight;
    } else {
      cam["fov"] = c.yfovDegrees;
    }
    if (c.aspectRatio > 0.f) {
      const float height = std::round(static_cast<float>(kDefaultWidth) / c.aspectRatio);
      options["width"] = kDefaultWidth;
      options["height"] = static_cast<int>(std::clamp(height, 1.f, 16384.f));
    }
    forward = normalize(transformDir(c.cameraToWorld, Vec3(0.f, 0.f, -1.f)));
    return cam;
  }
  // No camera: look at the meshes from +Z (glTF's front), framing their bounding sphere.
  Vec3 lo(-1.f), hi(1.f);
  file.bounds(lo, hi);
  const Vec3 center = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * length(hi - lo), 1e-3f);
  const float distance = 1.1f * radius / std::sin(0.5f * kFramingFovDegrees * kPi / 180.f);
  cam["eye"] = vec(center + Vec3(0.f, 0.f, distance));
  cam["target"] = vec(center);
  cam["fov"] = kFramingFovDegrees;
  forward = Vec3(0.f, 0.f, -1.f);
  return cam;
}

json lights(const GltfFile& file, const Vec3& forward) {
  json out = json::array();
  for (const GltfLight& l : file.lights()) {
    json light{{"name", l.name},
               {"type", l.type},
               {"color", json::array({l.color.r, l.color.g, l.color.b})},
               {"intensity", l.intensity / kLumensPerWatt}};
    if (l.type == "directional") {
      light["direction"] = vec(l.direction);
    } else {
      light["position"] = vec(l.position);
      light["falloff"] = "inverse_square";
    }
    if (l.type == "spot") {
      light["direction"] = vec(l.direction);
      light["cone"] = 2.f * l.outerConeDegrees;
      light["penumbra"] = l.outerConeDegrees - l.innerConeDegrees;
    }
    out.push_back(std::move(light));
  }
  if (out.empty())  // a headlight, so an unlit file still shows its shapes
    out.push_back({{"name", "headlight"}, {"type", "directional"}, {"direction", vec(forward)}});
  return out;
}

}  // namespace

json gltfSceneDocument(const GltfFile& file, const std::string& path) {
  json doc;
  json options = json::object();
  Vec3 forward;
  doc["camera"] = camera(file, options, forward);
  doc["options"] = options;
  doc["lights"] = lights(file, forward);

  const std::string fileName = std::filesystem::path(path).filename().string();
  json objects = json::array();
  std::vector<bool> used(file.meshNames().size(), false);
  for (const GltfMeshNode& n : file.meshNodes()) used[static_cast<size_t>(n.mesh)] = true;
  for (size_t m = 0; m < used.size(); ++m)
    if (used[m])
      objects.push_back({{"name", file.meshNames()[m]},
                         {"type", "gltf"},
                         {"file", fileName},
                         {"mesh", file.meshNames()[m]}});
  json instances = json::array();
  for (const GltfMeshNode& n : file.meshNodes())
    instances.push_back({{"name", n.name},
                         {"object", file.meshNames()[static_cast<size_t>(n.mesh)]},
                         {"transform", {{"matrix", matrix(n.objectToWorld)}}}});
  doc["objects"] = std::move(objects);
  doc["instances"] = std::move(instances);
  doc["outputs"] = {{"exr", std::filesystem::path(path).stem().string() + ".exr"}};
  return doc;
}

}  // namespace pf
