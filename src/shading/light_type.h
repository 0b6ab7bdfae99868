// Light types declared once: each type's parameter table (keys, types,
// defaults, ranges, docs), the checks between values that no single row can
// state, and its create function. The tables drive scene parsing and
// validation, `passforge lights` and docs/light-reference.md.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/registry.h"
#include "passes/light_groups.h"
#include "shading/light.h"
#include "shading/param.h"

namespace pf {

class Shader;
struct LightType;

// One light's values by the names of its table (the common rows, then its
// type's): what the scene gave, else the row's default. Constructing it checks
// everything the table states: each value's choices and range, linear falloff's
// start and stop, the group name, and the type's own `check`.
class LightInputs {
 public:
  // Throws InputError ("light '<name>': ...") at the offending value, or at
  // `where` (the light) for a value that was not given.
  LightInputs(std::string lightName, SourceLocation where, const LightType& type,
              const std::map<std::string, ParamBinding>& given);

  bool declares(std::string_view name) const;
  bool isSet(std::string_view name) const;  // given in the scene, not the default
  // `name` must be a row of the light's table (std::logic_error otherwise).
  float scalar(std::string_view name) const;
  int integer(std::string_view name) const;
  bool boolean(std::string_view name) const;
  Vec3 vector(std::string_view name) const;
  Color color(std::string_view name) const;
  const std::string& string(std::string_view name) const;  // String, File; Shader: the node name

  // Throws InputError "light '<name>': <what>" at the value of `name`, or at
  // the light when that value was not given.
  [[noreturn]] void fail(std::string_view name, const std::string& what) const;
  const std::string& lightName() const { return lightName_; }

 private:
  struct Entry {
    const ParamDecl* decl;
    ParamValue value;
    SourceLocation where;
    bool isSet;
  };
  const Entry& entry(std::string_view name) const;

  std::string lightName_;
  SourceLocation where_;
  std::vector<Entry> entries_;
};

// What a create function may use besides its inputs.
struct LightBuild {
  LightCommon common;  // color x intensity (working space), falloff, shadows, sample id
  // The built shader node of a name, or null when there is none (user lights).
  std::function<const Shader*(const std::string& name)> findShader;
};

// The create function of a light class constructed from (inputs, common).
template <class L>
std::unique_ptr<Light> createLightOf(const LightInputs& in, const LightBuild& build) {
  return std::make_unique<L>(in, build.common);
}

struct LightType {
  std::string name;
  std::string summary;
  std::vector<ParamDecl> params;  // the keys of this type beyond lightCommonParams()
  // What no single row states, e.g. a penumbra inside the cone; fails through
  // inputs.fail. Null when the rows say it all.
  void (*check)(const LightInputs& inputs) = nullptr;
  // May throw InputError through inputs.fail (e.g. a user light's unknown shader).
  std::unique_ptr<Light> (*create)(const LightInputs& inputs, const LightBuild& build) = nullptr;

  // A row of this type's table or of the common one; null when neither has it.
  const ParamDecl* findParam(std::string_view param) const;
};

using LightRegistry = Registry<LightType>;

// The rows every light type has: color, intensity, shadows, group.
const std::vector<ParamDecl>& lightCommonParams();
// `rows` followed by the rows of a light at a position: falloff,
// falloff_start, falloff_stop.
std::vector<ParamDecl> withFalloff(std::vector<ParamDecl> rows);

}  // namespace pf
