// Shader inputs (literal or linked) and lookups in shader types and the registry.
#include "shading/shader.h"

#include <stdexcept>

#include "core/error.h"
#include "shading/shading_context.h"

namespace pf {

Color Input::color(ShadingContext& ctx) const {
  return link ? link->eval(ctx) : value.color;
}

float Input::scalar(ShadingContext& ctx) const {
  return link ? link->eval(ctx).average() : value.scalar;
}

Vec3 Input::vector(ShadingContext& ctx) const {
  if (!link) return value.vector;
  Color c = link->eval(ctx);
  return Vec3(c.r, c.g, c.b);
}

ShaderInputs::ShaderInputs(std::string nodeName, const std::vector<ParamDecl>& decls,
                           std::vector<Input> inputs)
    : nodeName_(std::move(nodeName)), decls_(&decls), inputs_(std::move(inputs)) {
  for (size_t i = 0; i < decls.size() && i < inputs_.size(); ++i) {
    if (inputs_[i].link) continue;
    std::string error = paramValueError(decls[i], inputs_[i].value);
    if (!error.empty()) throw InputError("shader '" + nodeName_ + "': " + error);
  }
}

const Input& ShaderInputs::get(std::string_view name) const {
  for (size_t i = 0; i < decls_->size(); ++i)
    if ((*decls_)[i].name == name) return inputs_[i];
  throw std::logic_error("shader parameter '" + std::string(name) + "' is not declared");
}

std::vector<Input> literalInputs(const std::vector<ParamDecl>& decls,
                                 const std::vector<NamedLiteral>& literals) {
  std::vector<Input> inputs(decls.size());
  for (size_t i = 0; i < decls.size(); ++i) inputs[i].value = decls[i].defaultValue;
  for (const NamedLiteral& literal : literals) {
    size_t i = 0;
    while (i < decls.size() && decls[i].name != literal.name) ++i;
    if (i == decls.size())
      throw std::logic_error("shader parameter '" + literal.name + "' is not declared");
    if (literal.value.type != decls[i].type)
      throw std::logic_error("shader parameter '" + literal.name + "' is " +
                             toString(decls[i].type) + ", not " + toString(literal.value.type));
    inputs[i].value = literal.value;
  }
  return inputs;
}

const ParamDecl* ShaderType::findParam(std::string_view param) const {
  return findByName(params, param);
}

}  // namespace pf
