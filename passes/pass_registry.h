// The passes passforge can write, as data: name, channels, class, default
// pixel type and where the values come from. Adding a pass is one table row.
#pragma once

#include <string>
#include <vector>

#include "passes/pass_class.h"
#include "passes/terms.h"

namespace pf {

// Per-pixel geometric values of the pixel-center ray (data passes).
enum class DataField { Depth, Normal, Position, Uv, InstanceId, MaterialId, Motion, MotionBack };

// The names a Cryptomatte pass hashes: the instance's, its material's, its asset's.
enum class CryptoKind { Object, Material, Asset };
inline constexpr int kCryptoKindCount = 3;
inline constexpr int kDefaultCryptoDepth = 6;  // the specification's suggestion: 3 layers
inline constexpr int kMaxCryptoDepth = 32;

struct PassDef {
  enum class Source { Beauty, Term, GroupTerm, Data, Crypto };

  std::string name;
  std::vector<std::string> channels;
  PassClass passClass;
  PixelType defaultType;
  Source source;
  Term term = Term::Ambient;           // Source::Term / GroupTerm (Diffuse or Specular)
  DataField field = DataField::Depth;  // Source::Data
  // Source::Crypto: one row per kind (named crypto_object, ...); the layout expands it to
  // the rank layers <cryptoType>00, 01, ... of two ranks each (cryptoLayer = NN).
  CryptoKind crypto = CryptoKind::Object;
  std::string cryptoType{};
  int cryptoLayer = 0;
  // The row also has one pass per light group (<name>_<group>); its term must
  // have a per-group share in TermSink (hasLightGroupShare).
  bool splitByLightGroup = false;
  int group = -1;  // Source::GroupTerm
  std::string doc;
  // Written for its class's group name ("data", ...); false: only when named.
  bool inClassGroup = true;
};

// Every built-in pass in canonical file order (beauty, lighting, utility, data).
const std::vector<PassDef>& builtinPasses();
const PassDef* findBuiltinPass(const std::string& name);

// The Cryptomatte type name of a kind as written in the file ("CryptoObject", ...).
const std::string& cryptoTypeName(CryptoKind kind);

// The terms and names of the lighting rows, in the registry's order: the order
// beauty sums them in (Film) and comp's default recipe adds them in.
std::vector<Term> lightingTermsInSumOrder();
std::vector<std::string> lightingPassNamesInSumOrder();

// The light-group passes of a group, one per row split by light group, in
// registry order: diffuse_<group>, specular_<group>.
std::vector<PassDef> lightGroupPasses(const std::string& group, int groupIndex);

}  // namespace pf
