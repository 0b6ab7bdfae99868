// Compares passforge's reading of a glTF that Blender exported (export_scene.py) with what
// Blender said of the same scene (its truth JSON), and the render of that glTF with the
// geometry: every pixel an instance covers has its position inside that object's bounds.
// Usage: gltf_blender_check SCENE.glb TRUTH.json RENDER.exr. Prints a line per check; exits
// 1 when one fails.
#include <OpenImageIO/imagebuf.h>
#include <fmt/core.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "scene/gltf_file.h"

namespace {

using nlohmann::json;
using pf::Vec3;

int failures = 0;

void check(bool ok, const std::string& what) {
  fmt::print("{} {}\n", ok ? "PASS" : "FAIL", what);
  if (!ok) ++failures;
}

Vec3 vec(const json& j) {
  return Vec3(j[0].get<float>(), j[1].get<float>(), j[2].get<float>());
}

bool near(const Vec3& a, const Vec3& b, float eps) {
  return std::abs(a.x - b.x) <= eps && std::abs(a.y - b.y) <= eps && std::abs(a.z - b.z) <= eps;
}

std::string shown(const Vec3& v) {
  return fmt::format("({:.6f}, {:.6f}, {:.6f})", v.x, v.y, v.z);
}

struct Bounds {
  Vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
  void add(const Vec3& p) {
    lo = Vec3(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
    hi = Vec3(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
  }
  bool contains(const Vec3& p, float eps) const {
    return p.x >= lo.x - eps && p.y >= lo.y - eps && p.z >= lo.z - eps && p.x <= hi.x + eps &&
           p.y <= hi.y + eps && p.z <= hi.z + eps;
  }
};

void checkCamera(const pf::GltfFile& file, const json& truth) {
  check(file.cameras().size() == 1, "one camera");
  if (file.cameras().empty()) return;
  const pf::GltfCamera& c = file.cameras()[0];
  const Vec3 position = pf::transformPoint(c.cameraToWorld, Vec3(0.f));
  const Vec3 forward = pf::transformDir(c.cameraToWorld, Vec3(0, 0, -1));
  const Vec3 up = pf::transformDir(c.cameraToWorld, Vec3(0, 1, 0));
  check(near(position, vec(truth["position"]), 1e-5f), "camera position " + shown(position));
  check(near(forward, vec(truth["forward"]), 1e-5f), "camera forward " + shown(forward));
  check(near(up, vec(truth["up"]), 1e-5f), "camera up " + shown(up));
  check(std::abs(c.yfovDegrees - truth["yfov_degrees"].get<double>()) < 1e-3,
        fmt::format("camera vertical fov {:.4f} degrees", c.yfovDegrees));
  check(std::abs(c.aspectRatio - truth["aspect"].get<double>()) < 1e-4,
        fmt::format("camera aspect {:.4f}", c.aspectRatio));
}

void checkLights(const pf::GltfFile& file, const json& truth) {
  const std::map<std::string, std::string> types{
      {"POINT", "point"}, {"SPOT", "spot"}, {"SUN", "directional"}};
  check(file.lights().size() == truth["lights"].size(), "every light");
  for (const auto& [name, t] : truth["lights"].items()) {
    const pf::GltfLight* light = nullptr;
    for (const pf::GltfLight& l : file.lights())
      if (l.name == name) light = &l;
    check(light != nullptr, "light '" + name + "' by its Blender name");
    if (!light) continue;
    check(light->type == types.at(t["type"]), "light '" + name + "' type " + light->type);
    if (light->type != "directional")
      check(near(light->position, vec(t["position"]), 1e-5f),
            "light '" + name + "' position " + shown(light->position));
    if (light->type != "point")
      check(near(light->direction, vec(t["direction"]), 1e-5f),
            "light '" + name + "' direction " + shown(light->direction));
    if (light->type == "spot")
      check(std::abs(2 * light->outerConeDegrees - truth["spot_size_degrees"].get<double>()) < 1e-3,
            fmt::format("spot cone {:.4f} degrees", 2 * light->outerConeDegrees));
  }
}

// Each mesh node's world bounds against Blender's; returns them by instance id.
std::map<int, std::pair<std::string, Bounds>> checkMeshes(const pf::GltfFile& file,
                                                          const json& truth) {
  std::map<int, std::pair<std::string, Bounds>> byId;
  check(file.meshNodes().size() == truth["vertices"].size(), "every mesh object");
  for (size_t k = 0; k < file.meshNodes().size(); ++k) {
    const pf::GltfMeshNode& n = file.meshNodes()[k];
    if (!truth["vertices"].contains(n.name)) {
      check(false, "mesh node '" + n.name + "' is a Blender object");
      continue;
    }
    Bounds expected, got;
    for (const json& v : truth["vertices"][n.name]) expected.add(vec(v));
    for (const Vec3& p : file.mesh(n.mesh).positions)
      got.add(pf::transformPoint(n.objectToWorld, p));
    check(near(got.lo, expected.lo, 1e-5f) && near(got.hi, expected.hi, 1e-5f),
          "'" + n.name + "' world bounds " + shown(got.lo) + " - " + shown(got.hi));
    byId[static_cast<int>(k) + 1] = {n.name, expected};
  }
  return byId;
}

void checkRender(const std::string& exr,
                 const std::map<int, std::pair<std::string, Bounds>>& byId) {
  OIIO::ImageBuf image(exr);
  if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    check(false, "read " + exr + ": " + image.geterror());
    return;
  }
  const OIIO::ImageSpec& spec = image.spec();
  const int id = spec.channelindex("instance_id.X"), px = spec.channelindex("P.X");
  check(id >= 0 && px >= 0, "the render has instance_id and P");
  if (id < 0 || px < 0) return;
  std::map<int, int> covered, outside;
  for (OIIO::ImageBuf::ConstIterator<float> it(image); !it.done(); ++it) {
    const int instance = static_cast<int>(it[id]);
    auto found = byId.find(instance);
    if (found == byId.end()) continue;
    ++covered[instance];
    if (!found->second.second.contains(Vec3(it[px], it[px + 1], it[px + 2]), 1e-4f))
      ++outside[instance];
  }
  for (const auto& [instance, entry] : byId)
    check(covered[instance] > 0 && outside[instance] == 0,
          fmt::format("'{}' covers {} pixels, {} outside its bounds", entry.first,
                      covered[instance], outside[instance]));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    fmt::print(stderr, "usage: gltf_blender_check SCENE.glb TRUTH.json RENDER.exr\n");
    return 2;
  }
  try {
    const pf::GltfFile file(argv[1]);
    const json truth = json::parse(std::ifstream(argv[2]));
    checkCamera(file, truth["camera"]);
    checkLights(file, truth);
    checkRender(argv[3], checkMeshes(file, truth));
  } catch (const std::exception& e) {
    fmt::print("FAIL {}\n", e.what());
    return 1;
  }
  fmt::print("{} failed\n", failures);
  return failures ? 1 : 0;
}
