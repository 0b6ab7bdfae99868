// Which recipe `passforge comp` applies to a file: --recipe, else the one the renderer
// stored in `passforge/recipe`, else the built-in default for passforge renders.
#pragma once

#include <string>
#include <vector>

#include "comp/recipe.h"
#include "io/exr_reader.h"

namespace pf {

struct ChosenRecipe {
  Recipe recipe;
  std::string json;  // the recipe's text, recorded in the output's metadata
};

// InputError for a bad recipe, or for a file without passforge metadata and no recipeFile.
ChosenRecipe chooseRecipe(const ExrFile& input, const std::string& recipeFile);

// The layers of class lighting in the renderer's summing order (lightingPassNamesInSumOrder,
// then any others in file order).
std::vector<std::string> lightingPassesOf(const ExrFile& input);

// True when the file carries passforge's `passforge/passes` attribute.
bool isPassforgeFile(const ExrFile& input);

}  // namespace pf
