#include "shading/shader.h"

#include <stdexcept>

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

const Input& ShaderInputs::get(std::string_view name) const {
  for (size_t i = 0; i < decls_->size(); ++i)
    if ((*decls_)[i].name == name) return inputs_[i];
  throw std::logic_error("shader parameter '" + std::string(name) + "' is not declared");
}

const ParamDecl* ShaderType::findParam(std::string_view param) const {
  for (const ParamDecl& d : params)
    if (d.name == param) return &d;
  return nullptr;
}

const ShaderType* ShaderRegistry::find(std::string_view name) const {
  for (const ShaderType* t : types_)
    if (t->name == name) return t;
  return nullptr;
}

}  // namespace pf
