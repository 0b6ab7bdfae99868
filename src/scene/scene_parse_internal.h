// Pieces of the scene parser shared by its source files (not a public interface).
#pragma once

#include <map>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/json_object_reader.h"
#include "core/json_source.h"
#include "scene/scene_desc.h"
#include "shading/light_type.h"
#include "shading/shader.h"

namespace pf {

// The names one section declares, for reference checks ("unknown light ...").
struct NameList {
  explicit NameList(std::string kind) : what(std::move(kind)) {}
  std::string what;                // "light", "shader node", ...
  std::vector<std::string> names;  // in scene order, for "did you mean"
  bool contains(const std::string& name) const { return index.count(name) != 0; }
  void add(const std::string& name) {
    names.push_back(name);
    index.insert(name);
  }

 private:
  // Exporters write scenes of 10^5 instances: a lookup must not scan the list.
  std::unordered_set<std::string> index;
};

// What a part of the scene may refer to, and how to resolve its files.
struct SceneRefs {
  NameList lights{"light"};
  NameList shaders{"shader node"};
  NameList materials{"material"};
  NameList objects{"object"};
  std::string directory;  // absolute; relative file names resolve against it
};

// A name that must be in `list`; fails with the closest one otherwise.
std::string readReference(const JsonNode& node, const NameList& list);

// A file name resolved against `directory`; fails (showing the resolved path) when
// no such file exists.
std::string readExistingFile(const JsonNode& node, const std::string& directory);

// An optional number that must be positive ("<key> must be positive, got <v>").
void readPositive(JsonObjectReader& item, const std::string& key, float& out);

// One value written for the parameter `decl`: a literal of its type (within
// its choices and range), or a connection to a shader node.
ParamBinding readParamBinding(const JsonNode& node, const ParamDecl& decl, const SceneRefs& refs);

// The "params" object of a shader node of `type`, checked against its table.
std::map<std::string, ParamBinding> readShaderParams(const JsonNode& params, const ShaderType& type,
                                                     const SceneRefs& refs);

// Throws InputError at the closing connection of the first cycle: "a -> b -> a".
void checkConnectionCycles(const std::vector<ShaderDesc>& shaders);

// A light's shader (a user light's) is evaluated while lights are sampled, so
// nothing it reaches may evaluate lights itself (a shader type with a light
// list): that would recurse without end. Throws InputError at the light's value.
void checkLightShaders(const SceneDesc& scene, const ShaderRegistry& registry);

// The scene in `root` (the source's own JSON, or one frame of it) as plain data; locations
// come from `source`.
SceneDesc parseSceneJson(const JsonSource& source, const nlohmann::json& root,
                         const std::string& directory, const ShaderRegistry& shaders,
                         const LightRegistry& lights);

// `directory` made absolute and normal, without a trailing slash.
std::string absoluteDirectory(const std::string& directory);

}  // namespace pf
