// The passes one render writes: requested names and groups resolved against
// the registry once, before rendering (unrequested passes cost nothing).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "passes/pass_registry.h"

namespace pf {

struct PassLayoutRequest {
  std::vector<std::string>
      passes;  // names, or the groups "lighting", "utility", "data", "light_groups"
  std::map<std::string, PixelType> pixelTypes;
  std::vector<std::string> lightGroups;   // group names in index order
  int cryptoDepth = kDefaultCryptoDepth;  // ranks per Cryptomatte pass (outputs.crypto_depth)
};

// "" when `name` can name passes of a render: a group ("lighting", "utility", "data",
// "light_groups"), a registry row, or a light-group pass `<row>_<group>` (whose group the
// layout checks against the scene's). Else why not, with a did-you-mean: the scene parser
// says it at the name's place in the file.
std::string passNameProblem(const std::string& name);

class PassLayout {
 public:
  // Throws InputError naming an unknown pass and listing the valid ones.
  static PassLayout resolve(const PassLayoutRequest& request);

  const std::vector<PassDef>& passes() const { return passes_; }
  bool needsDataRay() const { return needsDataRay_; }
  bool needsMotion() const { return needsMotion_; }  // a motion pass is written
  bool needsCrypto() const { return needsCrypto_; }  // a Cryptomatte pass is written
  int cryptoDepth() const { return cryptoDepth_; }
  // The Cryptomatte kinds written, in registry order.
  std::vector<CryptoKind> cryptoKinds() const;
  // Lighting terms that contribute to beauty but are not written (a warning).
  std::vector<std::string> unwrittenLightingPasses() const;

 private:
  std::vector<PassDef> passes_;
  bool needsDataRay_ = false;
  bool needsMotion_ = false;
  bool needsCrypto_ = false;
  int cryptoDepth_ = kDefaultCryptoDepth;
};

}  // namespace pf
