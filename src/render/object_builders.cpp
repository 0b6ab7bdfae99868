// The object builders: a build function per object type (scene/object_types.cpp reads them).
#include "render/object_builders.h"

#include <fmt/core.h>

#include <filesystem>

#include "core/error.h"
#include "core/json_source.h"
#include "core/registry.h"
#include "scene/obj_loader.h"
#include "scene/primitives.h"

namespace pf {

namespace {

std::string resolvePath(const ObjectBuildContext& context, const std::string& file) {
  std::filesystem::path p(file);
  return p.is_absolute()
             ? file
             : (std::filesystem::path(context.sceneDirectory) / p).lexically_normal().string();
}

void buildMesh(const ObjectDesc& o, ObjectBuildContext& context, Geometry& g) {
  g.mesh = loadObj(resolvePath(context, o.file));
}

// One mesh of a glTF file, or its whole scene flattened (`mesh` not given).
void buildGltf(const ObjectDesc& o, ObjectBuildContext& context, Geometry& g) {
  const std::string path = resolvePath(context, o.file);
  std::unique_ptr<GltfFile>& file = context.gltfFiles[path];
  if (!file) file = std::make_unique<GltfFile>(path);
  if (o.gltfMesh.empty()) {
    g.mesh = file->flattened();
    return;
  }
  const int mesh = file->findMesh(o.gltfMesh);
  if (mesh < 0) {
    // Names cut, and a few of them: a file can have thousands of meshes.
    const std::vector<std::string>& names = file->meshNames();
    std::string has;
    for (size_t k = 0; k < names.size() && k < 8; ++k)
      has += (k ? ", " : "") + jsonExcerpt(nlohmann::json(names[k]));
    if (names.size() > 8) has += fmt::format(" and {} more", names.size() - 8);
    throw InputError(o.where, fmt::format("{} has no mesh named {} (it has: {})",
                                          jsonExcerpt(nlohmann::json(o.file)),
                                          jsonExcerpt(nlohmann::json(o.gltfMesh)), has));
  }
  g.mesh = file->mesh(mesh);
}

void buildSphere(const ObjectDesc& o, ObjectBuildContext&, Geometry& g) {
  g.kind = Geometry::Kind::Sphere;
  g.radius = o.radius;
}

void buildQuad(const ObjectDesc& o, ObjectBuildContext&, Geometry& g) {
  g.mesh = makeQuad(o.size.x, o.size.y);
}

void buildBox(const ObjectDesc& o, ObjectBuildContext&, Geometry& g) {
  g.mesh = makeBox(o.boxSize);
}

}  // namespace

const std::vector<ObjectBuilder>& objectBuilders() {
  static const std::vector<ObjectBuilder> builders = {
      {"mesh", buildMesh}, {"gltf", buildGltf}, {"sphere", buildSphere},
      {"quad", buildQuad}, {"box", buildBox},
  };
  return builders;
}

const ObjectBuilder& objectBuilderFor(const ObjectDesc& object) {
  const ObjectBuilder* builder = findByName(objectBuilders(), object.type);
  if (!builder) throw InputError(object.where, "unknown object type '" + object.type + "'");
  return *builder;
}

}  // namespace pf
