// Primaries of the Color Interop Forum spaces passforge names in colorInteropID.
#include "io/chromaticities.h"

#include <OpenImageIO/typedesc.h>

#include <cstring>
#include <map>

namespace pf {
namespace {

constexpr float kAcesWhite[2] = {0.32168f, 0.33767f};  // the ACES white (about D60)
constexpr float kD65[2] = {0.3127f, 0.3290f};

constexpr Chromaticities withWhite(float rx, float ry, float gx, float gy, float bx, float by,
                                   const float (&white)[2]) {
  return {rx, ry, gx, gy, bx, by, white[0], white[1]};
}

}  // namespace

std::optional<Chromaticities> chromaticitiesForInteropId(const std::string& interopId) {
  // Primaries from SMPTE ST 2065-1 (AP0), S-2014-004 (AP1), ITU-R BT.709, SMPTE EG 432-1
  // (P3-D65) and ITU-R BT.2020. sRGB shares Rec.709's: the attribute says nothing of the
  // transfer function.
  static const std::map<std::string, Chromaticities> kKnown = {
      {"lin_ap0_scene", withWhite(0.7347f, 0.2653f, 0.0f, 1.0f, 0.0001f, -0.0770f, kAcesWhite)},
      {"lin_ap1_scene", withWhite(0.713f, 0.293f, 0.165f, 0.830f, 0.128f, 0.044f, kAcesWhite)},
      {"lin_rec709_scene", withWhite(0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, kD65)},
      {"srgb_rec709_scene", withWhite(0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, kD65)},
      {"lin_p3d65_scene", withWhite(0.680f, 0.320f, 0.265f, 0.690f, 0.150f, 0.060f, kD65)},
      {"lin_rec2020_scene", withWhite(0.708f, 0.292f, 0.170f, 0.797f, 0.131f, 0.046f, kD65)},
  };
  if (auto it = kKnown.find(interopId); it != kKnown.end()) return it->second;
  return std::nullopt;
}

AttributeText chromaticitiesAttribute(const Chromaticities& c) {
  AttributeValue exact;
  exact.baseType = OIIO::TypeDesc::FLOAT;
  exact.aggregate = OIIO::TypeDesc::SCALAR;
  exact.semantics = OIIO::TypeDesc::NOSEMANTICS;
  exact.arrayLength = static_cast<int>(c.size());
  exact.bytes.resize(sizeof(float) * c.size());
  std::memcpy(exact.bytes.data(), c.data(), exact.bytes.size());
  std::string text;
  for (float v : c) text += (text.empty() ? "" : ", ") + std::to_string(v);
  return AttributeText{"float[8]", text, exact};
}

}  // namespace pf
