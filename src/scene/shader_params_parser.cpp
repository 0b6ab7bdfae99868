// Shader node parameters: each value checked against the node type's table, and
// the connection graph checked for cycles.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "scene/scene_parse_internal.h"

namespace pf {
ParamBinding readParamBinding(const JsonNode& node, const ParamDecl& decl, const SceneRefs& refs) {
  ParamBinding b;
  b.value = decl.defaultValue;
  b.value.type = decl.type;
  b.where = node.where();
  if (node.json().is_object()) {
    if (!isConnectable(decl.type))
      node.fail(
          fmt::format("parameter \"{}\" ({}) cannot be connected to a shader node{}", decl.name,
                      toString(decl.type),
                      decl.type == ParamType::Shader ? "; give the node name as a string" : ""));
    JsonObjectReader connection(node, "a connection");
    b.connection = readReference(connection.require("connect"), refs.shaders);
    connection.reportUnread();
    return b;
  }
  switch (decl.type) {
    case ParamType::Color:
      b.value.color = node.color();
      break;
    case ParamType::Scalar:
      b.value.scalar = node.number();
      break;
    case ParamType::Integer:
      b.value.integer = node.integer();
      break;
    case ParamType::Boolean:
      b.value.boolean = node.boolean();
      break;
    case ParamType::Vector:
      b.value.vector = node.vec3();
      break;
    case ParamType::Transform:
      b.value.matrix = node.matrix();
      break;
    case ParamType::Shader:
      b.value.shader = b.connection = readReference(node, refs.shaders);
      break;
    case ParamType::LightArray:
      node.expectArray("a list of light names");
      b.value.lights.clear();
      for (size_t i = 0; i < node.size(); ++i)
        b.value.lights.push_back(readReference(node[i], refs.lights));
      break;
    case ParamType::ColorArray:
      node.expectArray("a list of colors");
      b.value.colors.clear();
      for (size_t i = 0; i < node.size(); ++i) b.value.colors.push_back(node[i].color());
      break;
    case ParamType::String:
      b.value.string = decl.choices.empty() ? node.string() : node.choice(decl.choices);
      break;
    case ParamType::File:
      b.value.string = readExistingFile(node, refs.directory);
      break;
  }
  // The table's range (choices were checked above, with a did-you-mean).
  const std::string outside = paramValueError(decl, b.value);
  if (!outside.empty()) node.fail(outside);
  return b;
}

namespace {

// Depth-first search over connections; a node met again while active closes a cycle.
class CycleFinder {
 public:
  explicit CycleFinder(const std::vector<ShaderDesc>& shaders) {
    for (const ShaderDesc& s : shaders) byName_[s.name] = &s;
  }

  void visit(const ShaderDesc& node) {
    state_[node.name] = State::Active;
    path_.push_back(node.name);
    for (const auto& [param, binding] : node.params) {
      auto target = byName_.find(binding.connection);
      if (binding.connection.empty() || target == byName_.end()) continue;
      State s = state_[binding.connection];
      if (s == State::Active) {
        auto first = std::find(path_.begin(), path_.end(), binding.connection);
        std::vector<std::string> cycle(first, path_.end());
        cycle.push_back(binding.connection);
        throw InputError(binding.where,
                         fmt::format("connection cycle: {}", fmt::join(cycle, " -> ")));
      }
      if (s == State::Unvisited) visit(*target->second);
    }
    path_.pop_back();
    state_[node.name] = State::Done;
  }

  bool visited(const std::string& name) { return state_[name] != State::Unvisited; }

 private:
  enum class State { Unvisited, Active, Done };
  std::map<std::string, const ShaderDesc*> byName_;
  std::map<std::string, State> state_;
  std::vector<std::string> path_;
};

}  // namespace

std::map<std::string, ParamBinding> readShaderParams(const JsonNode& params, const ShaderType& type,
                                                     const SceneRefs& refs) {
  JsonObjectReader reader(params, "the parameters of " + type.name);
  std::map<std::string, ParamBinding> out;
  for (const ParamDecl& decl : type.params)
    if (std::optional<JsonNode> node = reader.find(decl.name))
      out[decl.name] = readParamBinding(*node, decl, refs);
  reader.reportUnread();
  return out;
}

void checkLightShaders(const SceneDesc& scene, const ShaderRegistry& registry) {
  std::map<std::string, const ShaderDesc*> byName;
  for (const ShaderDesc& s : scene.shaders) byName[s.name] = &s;
  auto evaluatesLights = [&](const ShaderDesc& s) {
    const ShaderType* type = registry.find(s.type);
    return type && std::any_of(type->params.begin(), type->params.end(),
                               [](const ParamDecl& d) { return d.type == ParamType::LightArray; });
  };
  for (const LightDesc& light : scene.lights)
    for (const auto& [key, binding] : light.params) {
      // The nodes the light's shader reaches, through connections and shader parameters.
      std::vector<std::string> pending{binding.connection}, seen;
      while (!pending.empty()) {
        const std::string name = pending.back();
        pending.pop_back();
        auto node = byName.find(name);
        if (name.empty() || node == byName.end() ||
            std::find(seen.begin(), seen.end(), name) != seen.end())
          continue;
        seen.push_back(name);
        if (evaluatesLights(*node->second))
          throw InputError(
              binding.where,
              fmt::format("light '{}': its shader {} \"{}\" ({}), which evaluates lights: the "
                          "light would light itself without end; give a user light a shader "
                          "that does not sample lights, such as a mib_amb_occlusion",
                          light.name, name == binding.connection ? "is" : "reaches", name,
                          node->second->type));
        for (const auto& [param, b] : node->second->params) pending.push_back(b.connection);
      }
    }
}

void checkConnectionCycles(const std::vector<ShaderDesc>& shaders) {
  CycleFinder finder(shaders);
  for (const ShaderDesc& s : shaders)
    if (!finder.visited(s.name)) finder.visit(s);
}

}  // namespace pf
