// Lighting passes that a still render was asked for only through a group ("lighting",
// "light_groups") and that received nothing anywhere: the Cornell box has no ambient,
// reflection, refraction or indirect light, and writing them would add 16 black channels.
// They are left out; beauty still sums exactly (they were 0). A pass named on its own is
// always written, and shots keep every pass on every frame (one channel layout per
// sequence). docs/passes.md ("Black passes").
#pragma once

#include <string>
#include <vector>

#include "passes/pass_layout.h"

namespace pf {

// The attribute a tile carries instead (render --tile): the passes merge leaves out when
// they are black over the whole frame, comma-separated.
inline constexpr const char* kDropIfBlackAttribute = "passforge/dropIfBlack";

// The lighting and light-group passes of `layout` that no entry of `requested` names.
std::vector<std::string> passesDroppableWhenBlack(const PassLayout& layout,
                                                  const std::vector<std::string>& requested);

}  // namespace pf
