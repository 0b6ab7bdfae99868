// Light type tables: the common and falloff rows, the checked inputs of one
// light, and lookups by name.
#include "shading/light_type.h"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "core/error.h"
#include "core/exr_names.h"

namespace pf {
namespace {

bool isPassNameSafe(const std::string& s) {
  return std::all_of(s.begin(), s.end(),
                     [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}

// The rules of the common and falloff rows that no single row states.
void checkSharedRules(const LightInputs& in) {
  if (!isPassNameSafe(in.string("group")))
    in.fail("group",
            "a light group name may use only letters, digits and _ (it names passes such as "
            "diffuse_<group>)");
  const std::string group = in.string("group");
  if (!group.empty())
    if (const std::string why = exrNameProblem(group, kLightGroupChannelExtraBytes); !why.empty())
      in.fail("group", fmt::format("the light group name {} (it names passes such as "
                                   "specular_<group>.R)",
                                   why));
  if (in.declares("falloff") && in.string("falloff") == "linear" &&
      !(in.scalar("falloff_stop") > in.scalar("falloff_start")))
    in.fail("falloff_stop", "linear falloff needs falloff_stop greater than falloff_start");
}

}  // namespace

const std::vector<ParamDecl>& lightCommonParams() {
  static const std::vector<ParamDecl> rows{
      colorParam("color", Color(1.f, 1.f, 1.f, 1.f), "in the scene colour space"),
      scalarParam("intensity", 1.f, "multiplier of `color`"),
      booleanParam("shadows", true, "whether the light casts shadows"),
      stringParam("group", "",
                  "light-group name (letters, digits, `_`): gives passes `diffuse_<group>` / "
                  "`specular_<group>`, see [passes.md](passes.md)"),
  };
  return rows;
}

std::vector<ParamDecl> withFalloff(std::vector<ParamDecl> rows) {
  std::vector<ParamDecl> falloff{
      choiceParam("falloff", "none", {"none", "inverse_square", "linear"},
                  "intensity over distance (mental ray's default is none)"),
      scalarParam("falloff_start", 0.f, nonNegative(), "linear: full intensity up to here"),
      scalarParam("falloff_stop", 0.f, nonNegative(),
                  "linear: zero from here; must be greater than `falloff_start`"),
  };
  for (ParamDecl& d : falloff) rows.push_back(std::move(d));
  return rows;
}

LightInputs::LightInputs(std::string lightName, SourceLocation where, const LightType& type,
                         const std::map<std::string, ParamBinding>& given)
    : lightName_(std::move(lightName)), where_(std::move(where)) {
  auto add = [&](const ParamDecl& d) {
    auto it = given.find(d.name);
    Entry e{&d, d.defaultValue, where_, it != given.end()};
    e.value.type = d.type;
    if (e.isSet) {
      e.value = it->second.value;
      e.where = it->second.where;
    }
    entries_.push_back(std::move(e));
  };
  for (const ParamDecl& d : lightCommonParams()) add(d);
  for (const ParamDecl& d : type.params) add(d);
  for (const auto& [name, binding] : given)
    if (!declares(name))
      throw InputError(binding.where, fmt::format("light '{}': \"{}\" does not apply to a {} light",
                                                  lightName_, name, type.name));
  for (const Entry& e : entries_) {
    const std::string outside = paramValueError(*e.decl, e.value);
    if (!outside.empty())
      throw InputError(e.where, fmt::format("light '{}': {}", lightName_, outside));
  }
  checkSharedRules(*this);
  if (type.check) type.check(*this);
}

bool LightInputs::declares(std::string_view name) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const Entry& e) { return e.decl->name == name; });
}

const LightInputs::Entry& LightInputs::entry(std::string_view name) const {
  for (const Entry& e : entries_)
    if (e.decl->name == name) return e;
  throw std::logic_error(
      fmt::format("light '{}': no parameter \"{}\" in its type's table", lightName_, name));
}

bool LightInputs::isSet(std::string_view name) const {
  return entry(name).isSet;
}
float LightInputs::scalar(std::string_view name) const {
  return entry(name).value.scalar;
}
int LightInputs::integer(std::string_view name) const {
  return entry(name).value.integer;
}
bool LightInputs::boolean(std::string_view name) const {
  return entry(name).value.boolean;
}
Vec3 LightInputs::vector(std::string_view name) const {
  return entry(name).value.vector;
}
Color LightInputs::color(std::string_view name) const {
  return entry(name).value.color;
}
const std::string& LightInputs::string(std::string_view name) const {
  const Entry& e = entry(name);
  return e.decl->type == ParamType::Shader ? e.value.shader : e.value.string;
}

void LightInputs::fail(std::string_view name, const std::string& what) const {
  throw InputError(entry(name).where, fmt::format("light '{}': {}", lightName_, what));
}

const ParamDecl* LightType::findParam(std::string_view param) const {
  const ParamDecl* common = findByName(lightCommonParams(), param);
  return common ? common : findByName(params, param);
}

}  // namespace pf
