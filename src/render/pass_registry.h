// The passes passforge can write, as data: name, channels, class, default
// pixel type and where the values come from. Adding a pass is one table row.
#pragma once

#include <string>
#include <vector>

#include "io/image_types.h"
#include "shading/terms.h"

namespace pf {

// Per-pixel geometric values of the pixel-center ray (data passes).
enum class DataField { Depth, Normal, Position, Uv, InstanceId, MaterialId };

struct PassDef {
  enum class Source { Beauty, Term, GroupTerm, Data };

  std::string name;
  std::vector<std::string> channels;
  PassClass passClass;
  PixelType defaultType;
  Source source;
  Term term = Term::Ambient;           // Source::Term / GroupTerm (Diffuse or Specular)
  DataField field = DataField::Depth;  // Source::Data
  int group = -1;                      // Source::GroupTerm
  std::string doc;
};

// Every built-in pass in canonical file order (beauty, lighting, utility, data).
const std::vector<PassDef>& builtinPasses();
const PassDef* findBuiltinPass(const std::string& name);

// The two light-group passes of a group: diffuse_<group>, specular_<group>.
std::vector<PassDef> lightGroupPasses(const std::string& group, int groupIndex);

}  // namespace pf
