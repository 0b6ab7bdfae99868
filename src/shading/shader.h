// The shader seam: a shader knows its parameter table and how to evaluate; it
// knows nothing of JSON, EXR or threads.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/color.h"
#include "core/registry.h"
#include "shading/param.h"

namespace pf {

class ShadingContext;
class Shader;
class ColorManager;
class TextureCache;

// One resolved parameter: a literal (or the declared default) or a link to the
// node that feeds it. Shaders read inputs once per eval, not per light.
struct Input {
  ParamValue value;
  const Shader* link = nullptr;   // connected node, or the node of a shader-typed param
  std::vector<int> lightIndices;  // LightArray: indices into the scene's lights
  bool isSet = false;             // given in the scene (not the default)

  Color color(ShadingContext& ctx) const;
  float scalar(ShadingContext& ctx) const;  // a linked color gives its RGB average
  Vec3 vector(ShadingContext& ctx) const;   // a linked color gives (r, g, b)
  int integer() const { return value.integer; }
  bool boolean() const { return value.boolean; }
};

class ShaderInputs {
 public:
  // Throws InputError ("shader '<node>': ...") when a literal is outside its
  // declaration's choices or range (paramValueError): factories never see one.
  ShaderInputs(std::string nodeName, const std::vector<ParamDecl>& decls,
               std::vector<Input> inputs);
  // `name` must be in the shader's table (a programming error otherwise).
  // ShaderInputs lives only while the factory runs: shaders keep copies.
  const Input& get(std::string_view name) const;
  const std::string& nodeName() const { return nodeName_; }

 private:
  std::string nodeName_;
  const std::vector<ParamDecl>* decls_;
  std::vector<Input> inputs_;
};

// Inputs for a node generated in code rather than read from a scene: every
// parameter at its default, then `literals` by name (isSet stays false). A
// name the table does not declare, or a value of another type, throws
// std::logic_error: renaming a parameter breaks the code that fills it at its
// first run instead of leaving the value silently at its default.
struct NamedLiteral {
  std::string name;
  ParamValue value;
};
std::vector<Input> literalInputs(const std::vector<ParamDecl>& decls,
                                 const std::vector<NamedLiteral>& literals);

// What a shader factory may use besides its inputs.
struct ShaderBuildContext {
  std::string sceneDirectory;  // relative texture and environment paths resolve here
  const ColorManager* color = nullptr;
  TextureCache* textures = nullptr;
  int lightCount = 0;
};

class Shader {
 public:
  virtual ~Shader() = default;
  virtual Color eval(ShadingContext& ctx) const = 0;
  // True when eval() reports its whole result as lighting terms (illumination
  // and glossy shaders). Otherwise a root material's result lands in `emission`.
  virtual bool writesLightingTerms() const { return false; }

  const std::string& name() const { return name_; }
  uint64_t nodeId() const { return nodeId_; }  // stable hash of the name: keys sample patterns
  void setIdentity(std::string name, uint64_t id) {
    name_ = std::move(name);
    nodeId_ = id;
  }

 private:
  std::string name_;
  uint64_t nodeId_ = 0;
};

// A shader type: its table and factory. The factory may throw InputError for
// invalid values (e.g. a light-list mode); the builder adds where it came from.
struct ShaderType {
  std::string name;
  std::string summary;
  std::vector<ParamDecl> params;
  std::unique_ptr<Shader> (*create)(const ShaderInputs& inputs, const ShaderBuildContext& build);

  const ParamDecl* findParam(std::string_view param) const;
};

using ShaderRegistry = Registry<ShaderType>;

}  // namespace pf
