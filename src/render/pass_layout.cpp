// Resolves requested pass names and groups into the passes one render writes.
#include "render/pass_layout.h"

#include <algorithm>
#include <set>

#include "core/error.h"

namespace pf {

PassLayout PassLayout::resolve(const PassLayoutRequest& request) {
  std::vector<PassDef> candidates = builtinPasses();
  for (size_t g = 0; g < request.lightGroups.size(); ++g)
    for (PassDef& p : lightGroupPasses(request.lightGroups[g], static_cast<int>(g)))
      candidates.push_back(p);

  std::set<std::string> wanted;
  for (const std::string& name : request.passes) {
    bool matched = false;
    for (const PassDef& p : candidates) {
      bool inGroup =
          p.inClassGroup && ((name == "lighting" && p.passClass == PassClass::Lighting) ||
                             (name == "utility" && p.passClass == PassClass::Utility) ||
                             (name == "data" && p.passClass == PassClass::Data) ||
                             (name == "light_groups" && p.passClass == PassClass::LightGroup));
      if (inGroup || p.name == name) {
        wanted.insert(p.name);
        matched = true;
      }
    }
    if (!matched) {
      std::string valid = "lighting, utility, data, light_groups";
      for (const PassDef& p : candidates) valid += ", " + p.name;
      throw InputError("unknown pass '" + name + "' (valid: " + valid + ")");
    }
  }
  for (const auto& [name, type] : request.pixelTypes)
    if (!wanted.count(name))
      throw InputError("pixel type given for pass '" + name + "', which is not written");

  PassLayout layout;
  // Canonical order: the registry's, then light groups (beauty first).
  for (const PassDef& p : candidates) {
    if (!wanted.count(p.name)) continue;
    PassDef def = p;
    auto it = request.pixelTypes.find(p.name);
    if (it != request.pixelTypes.end()) {
      if (p.passClass == PassClass::Data && it->second == PixelType::Half)
        throw InputError("data pass '" + p.name + "' stays float (half would corrupt ids)");
      def.defaultType = it->second;
    }
    layout.needsDataRay_ = layout.needsDataRay_ || def.source == PassDef::Source::Data;
    layout.needsMotion_ = layout.needsMotion_ ||
                          (def.source == PassDef::Source::Data &&
                           (def.field == DataField::Motion || def.field == DataField::MotionBack));
    layout.passes_.push_back(def);
  }
  return layout;
}

std::vector<std::string> PassLayout::lightingPassNames() const {
  std::vector<std::string> names;
  for (const PassDef& p : passes_)
    if (p.passClass == PassClass::Lighting) names.push_back(p.name);
  return names;
}

std::vector<std::string> PassLayout::unwrittenLightingPasses() const {
  std::vector<std::string> missing;
  for (const PassDef& p : builtinPasses())
    if (p.passClass == PassClass::Lighting &&
        std::none_of(passes_.begin(), passes_.end(),
                     [&](const PassDef& w) { return w.name == p.name; }))
      missing.push_back(p.name);
  return missing;
}

}  // namespace pf
