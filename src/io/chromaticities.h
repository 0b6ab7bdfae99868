// The primaries and white point of a working space, as the EXR `chromaticities` attribute
// that readers older than `colorInteropID` understand (docs/exr-layout.md).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "io/exr_reader.h"

namespace pf {

// red x y, green x y, blue x y, white x y: CIE 1931 xy, the attribute's order.
using Chromaticities = std::array<float, 8>;

// The primaries of a Color Interop Forum id ("lin_ap1_scene" -> ACES AP1 with the ACES
// white). nullopt for "data" and for ids this table does not know: then no attribute is
// written rather than a guess.
std::optional<Chromaticities> chromaticitiesForInteropId(const std::string& interopId);

// The attribute as the writers take it: EXR type chromaticities, OIIO type float[8].
AttributeText chromaticitiesAttribute(const Chromaticities& c);

}  // namespace pf
