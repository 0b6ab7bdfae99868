// The compositing recipe that rebuilds a passforge beauty from its lighting passes.
#pragma once

#include <string>
#include <vector>

namespace pf {

// Recipe JSON (see docs/compositing.md) that sums `lightingPassesInOrder` left to right
// into RGB and takes alpha from beauty's A. Summing in the renderer's order makes the
// result bit-identical to beauty for float passes. With no lighting passes it passes
// beauty through. The renderer stores it in the file's `passforge/recipe` attribute.
std::string defaultRecipeJson(const std::vector<std::string>& lightingPassesInOrder);

}  // namespace pf
