// A scene file read once and parsed one frame at a time.
#include "scene/scene_file.h"

#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/hash.h"
#include "scene/gltf_file.h"
#include "scene/gltf_scene.h"
#include "scene/scene_parse_internal.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<JsonSource> readSource(std::string text, std::string fileName,
                                       const std::vector<std::string>& overrides) {
  auto source = std::make_unique<JsonSource>(std::move(text), std::move(fileName));
  for (const std::string& o : overrides) source->applyOverride(o);
  return source;
}

std::string frameText(double frame) {
  return frame == static_cast<double>(static_cast<long long>(frame))
             ? std::to_string(static_cast<long long>(frame))
             : fmt::format("{:g}", frame);
}

// An error in the scene document made of a glTF file, moved to the glTF value it was made
// of (its pointer and line:column in the user's file); an override's error stays as it is.
InputError inGltfFile(const InputError& e, const GltfFile& gltf, const GltfSceneOrigins& origins) {
  const SourceLocation& where = e.where();
  if (where.file != gltf.path() || where.jsonPath.empty()) return e;
  std::string pointer;
  const SourceLocation located = origins.find(where.jsonPath, pointer)
                                     ? gltf.locate(pointer)
                                     : SourceLocation{gltf.path(), "", 0, 0};
  return InputError(
      located, fmt::format("{} (the scene made of the file: {})", e.message(), where.jsonPath));
}

}  // namespace

SceneFile::SceneFile(std::string text, std::string fileName, std::string directory,
                     const std::vector<std::string>& overrides, const ShaderRegistry& shaders,
                     const LightRegistry& lights)
    : source_(readSource(std::move(text), std::move(fileName), overrides)),
      directory_(std::move(directory)),
      shaders_(&shaders),
      lights_(&lights),
      animation_(*source_, shaders, lights) {
  // Options cannot be animated: any frame gives them, and with them the still frame.
  const std::vector<double> keys = animation_.keyFrames();
  still_ = parse(keys.empty() ? 1.0 : keys.front());
  options_ = still_.options;
  if (animation_.empty()) return;
  still_ = parse(stillFrame());
  for (double frame : keys) parse(frame);
}

SceneFile SceneFile::load(const std::string& path, const std::vector<std::string>& overrides,
                          const ShaderRegistry& shaders, const LightRegistry& lights) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(SourceLocation{path, "", 0, 0}, "no such scene file");
  if (isGltfPath(path)) {
    // A glTF scene: its document is generated, then read like a scene file beside it.
    const GltfFile gltf(path);
    GltfSceneOrigins origins;
    std::vector<std::string> warnings;
    const std::string document = gltfSceneDocument(gltf, path, &origins, &warnings).dump(1);
    try {
      SceneFile file(document, path, fs::path(path).parent_path().string(), overrides, shaders,
                     lights);
      file.warnings_ = std::move(warnings);
      return file;
    } catch (const InputError& e) {
      throw inGltfFile(e, gltf, origins);
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in.is_open()) throw InputError(SourceLocation{path, "", 0, 0}, "cannot read the scene file");
  std::stringstream text;
  text << in.rdbuf();
  return SceneFile(text.str(), path, fs::path(path).parent_path().string(), overrides, shaders,
                   lights);
}

SceneDesc SceneFile::at(double frame) const {
  if (animation_.empty() || frame == still_.frame) {
    SceneDesc desc = still_;
    desc.frame = frame;
    return desc;
  }
  return parse(frame);
}

SceneDesc SceneFile::parse(double frame) const {
  SceneDesc desc;
  if (animation_.empty()) {
    desc = parseSceneJson(*source_, source_->root(), directory_, *shaders_, *lights_);
    desc.sceneHash = fmt::format("{:016x}", hashBytes(source_->root().dump()));
  } else {
    const nlohmann::json root = animation_.evaluate(source_->root(), frame);
    try {
      desc = parseSceneJson(*source_, root, directory_, *shaders_, *lights_);
    } catch (const InputError& e) {
      // A value that is fine at its keys may leave its range between them: say when.
      if (!animation_.touches(e.where().jsonPath)) throw;
      throw InputError(e.where(), e.message() + " (at frame " + frameText(frame) + ")");
    }
    desc.sceneHash = fmt::format("{:016x}", hashBytes(root.dump()));
  }
  desc.frame = frame;
  return desc;
}

}  // namespace pf
