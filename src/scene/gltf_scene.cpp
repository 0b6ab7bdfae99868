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
// Aspect ratios past this (either way) frame no lens's image: warned about.
constexpr double kMaxAspect = 64.0;

// Records where the document's values come from (no-op without origins).
struct Origins {
  GltfSceneOrigins* out;
  void add(std::string documentPrefix, std::string gltfPointer) const {
    if (out) out->prefixes.emplace_back(std::move(documentPrefix), std::move(gltfPointer));
  }
};

json matrix(const Mat4& m) {
  json out = json::array();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out.push_back(m[i][j]);
  return out;
}

json vec(const Vec3& v) {
  return json::array({v.x, v.y, v.z});
}

// The frame for an aspect ratio: its longer side kDefaultWidth, the other at least 1 pixel.
void frameSize(double aspect, int& width, int& height) {
  width = height = kDefaultWidth;
  const double shorter = aspect >= 1.0 ? kDefaultWidth / aspect : kDefaultWidth * aspect;
  const int side = static_cast<int>(std::clamp(std::round(shorter), 1.0, double(kDefaultWidth)));
  (aspect >= 1.0 ? height : width) = side;
}

// The camera, and the image size its aspect ratio asks for.
json camera(const GltfFile& file, json& options, Vec3& forward, const Origins& origins,
            std::vector<std::string>* warnings) {
  json cam;
  if (!file.cameras().empty()) {
    const GltfCamera& c = file.cameras().front();
    const std::string node = fmt::format("/nodes/{}", c.node);
    const std::string at = fmt::format("/cameras/{}", c.camera);
    origins.add("/camera", node);
    cam["matrix"] = matrix(c.cameraToWorld);
    if (c.orthographic) {
      cam["projection"] = "orthographic";
      cam["ortho_height"] = c.orthoHeight;
      origins.add("/camera/ortho_height", at + "/orthographic/ymag");
    } else {
      cam["fov"] = c.yfovDegrees;
      origins.add("/camera/fov", at + "/perspective/yfov");
    }
    if (c.aspectRatio > 0.f) {
      const std::string aspectAt =
          c.orthographic ? at + "/orthographic/xmag" : at + "/perspective/aspectRatio";
      int width, height;
      frameSize(c.aspectRatio, width, height);
      options["width"] = width;
      options["height"] = height;
      origins.add("/options/width", aspectAt);
      origins.add("/options/height", aspectAt);
      if (warnings && (c.aspectRatio > kMaxAspect || c.aspectRatio < 1.0 / kMaxAspect))
        warnings->push_back(fmt::format(
            "{}: the camera's aspect ratio {:g} is outside [1/{:g}, {:g}]; the frame is {} x {} "
            "pixels (its longer side is {}; --resolution or --set options.width=... sets "
            "another size)",
            file.locate(aspectAt).describe(), c.aspectRatio, kMaxAspect, kMaxAspect, width, height,
            kDefaultWidth));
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

json lights(const GltfFile& file, const Vec3& forward, const Origins& origins) {
  json out = json::array();
  for (const GltfLight& l : file.lights()) {
    const std::string doc = fmt::format("/lights/{}", out.size());
    const std::string source = fmt::format("/extensions/KHR_lights_punctual/lights/{}", l.light);
    origins.add(doc, fmt::format("/nodes/{}", l.node));
    origins.add(doc + "/color", source + "/color");
    origins.add(doc + "/intensity", source + "/intensity");
    origins.add(doc + "/cone", source + "/spot");
    origins.add(doc + "/penumbra", source + "/spot");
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

bool GltfSceneOrigins::find(const std::string& documentPointer, std::string& gltfPointer) const {
  size_t best = 0;
  bool found = false;
  for (const auto& [prefix, pointer] : prefixes) {
    const bool under =
        documentPointer.compare(0, prefix.size(), prefix) == 0 &&
        (documentPointer.size() == prefix.size() || documentPointer[prefix.size()] == '/');
    if (under && (!found || prefix.size() > best)) {
      best = prefix.size();
      gltfPointer = pointer;
      found = true;
    }
  }
  return found;
}

json gltfSceneDocument(const GltfFile& file, const std::string& path, GltfSceneOrigins* out,
                       std::vector<std::string>* warnings) {
  const Origins origins{out};
  json doc;
  json options = json::object();
  Vec3 forward;
  doc["camera"] = camera(file, options, forward, origins, warnings);
  doc["options"] = options;
  doc["lights"] = lights(file, forward, origins);

  const std::string fileName = std::filesystem::path(path).filename().string();
  json objects = json::array();
  std::vector<bool> used(file.meshNames().size(), false);
  for (const GltfMeshNode& n : file.meshNodes()) used[static_cast<size_t>(n.mesh)] = true;
  for (size_t m = 0; m < used.size(); ++m)
    if (used[m]) {
      origins.add(fmt::format("/objects/{}", objects.size()), fmt::format("/meshes/{}", m));
      objects.push_back({{"name", file.meshNames()[m]},
                         {"type", "gltf"},
                         {"file", fileName},
                         {"mesh", file.meshNames()[m]}});
    }
  json instances = json::array();
  for (const GltfMeshNode& n : file.meshNodes()) {
    origins.add(fmt::format("/instances/{}", instances.size()), fmt::format("/nodes/{}", n.node));
    instances.push_back({{"name", n.name},
                         {"object", file.meshNames()[static_cast<size_t>(n.mesh)]},
                         {"transform", {{"matrix", matrix(n.objectToWorld)}}}});
  }
  doc["objects"] = std::move(objects);
  doc["instances"] = std::move(instances);
  doc["outputs"] = {{"exr", std::filesystem::path(path).stem().string() + ".exr"}};
  return doc;
}

}  // namespace pf
