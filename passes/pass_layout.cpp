// Resolves requested pass names and groups into the passes one render writes.
#include "passes/pass_layout.h"

#include <algorithm>
#include <set>

#include <fmt/core.h>

#include "core/error.h"
#include "core/json_source.h"

namespace pf {

namespace {

const std::vector<std::string> kPassGroupNames = {"lighting", "utility", "data", "light_groups"};

}  // namespace

std::string passNameProblem(const std::string& name) {
  std::vector<std::string> names = kPassGroupNames;
  for (const PassDef& p : builtinPasses()) {
    if (p.name == name) return "";
    if (p.splitByLightGroup && name.size() > p.name.size() + 1 && name.rfind(p.name + "_", 0) == 0)
      return "";
    names.push_back(p.name);
  }
  if (std::find(kPassGroupNames.begin(), kPassGroupNames.end(), name) != kPassGroupNames.end())
    return "";
  return "unknown pass \"" + name + "\"" + didYouMean(name, names) +
         " (passforge passes lists them)";
}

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
    if (!matched && name == "light_groups")
      throw InputError(
          "pass group 'light_groups' is empty: the scene has no light groups (give lights a "
          "\"group\", or leave 'light_groups' out of outputs.passes)");
    if (!matched) {
      std::string valid = "lighting, utility, data, light_groups";
      for (const PassDef& p : candidates) valid += ", " + p.name;
      throw InputError("unknown pass '" + name + "' (valid: " + valid + ")");
    }
  }
  for (const auto& [name, type] : request.pixelTypes)
    if (!wanted.count(name))
      throw InputError("pixel type given for pass '" + name + "', which is not written");

  if (request.cryptoDepth < 1 || request.cryptoDepth > kMaxCryptoDepth)
    throw InputError(fmt::format("Cryptomatte depth {} is not between 1 and {} ranks",
                                 request.cryptoDepth, kMaxCryptoDepth));
  PassLayout layout;
  layout.cryptoDepth_ = request.cryptoDepth;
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
    if (def.source == PassDef::Source::Crypto) {
      // Two ranks per RGBA layer: <type>00 holds ranks 0 and 1 (id in R/B, coverage in G/A).
      layout.needsCrypto_ = true;
      for (int l = 0; 2 * l < request.cryptoDepth; ++l) {
        PassDef rank = def;
        rank.name = fmt::format("{}{:02d}", def.cryptoType, l);
        rank.cryptoLayer = l;
        layout.passes_.push_back(rank);
      }
      continue;
    }
    layout.passes_.push_back(def);
  }
  return layout;
}

std::vector<CryptoKind> PassLayout::cryptoKinds() const {
  std::vector<CryptoKind> kinds;
  for (const PassDef& p : passes_)
    if (p.source == PassDef::Source::Crypto && p.cryptoLayer == 0) kinds.push_back(p.crypto);
  return kinds;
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
