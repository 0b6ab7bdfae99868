// Chooses the recipe comp applies: --recipe, the file's own, or the lighting sum.
#include "comp/recipe_source.h"

#include <fmt/core.h>

#include <algorithm>

#include "comp/recipe_parse.h"
#include "core/error.h"
#include "passes/default_recipe.h"
#include "passes/pass_registry.h"

namespace pf {
namespace {

const std::string* partString(const ExrFile& input, const std::string& name) {
  for (const PartInfo& part : input.parts()) {
    auto it = part.metadata.strings.find(name);
    if (it != part.metadata.strings.end()) return &it->second;
  }
  return nullptr;
}

}  // namespace

bool isPassforgeFile(const ExrFile& input) {
  return partString(input, "passforge/passes") != nullptr;
}

std::vector<std::string> lightingPassesOf(const ExrFile& input) {
  std::vector<std::string> lighting;
  for (const LayerInfo& layer : input.layers())
    if (layer.passClass == PassClass::Lighting) lighting.push_back(layer.name);
  std::vector<std::string> ordered;
  for (const std::string& name : lightingPassNamesInSumOrder())
    if (std::find(lighting.begin(), lighting.end(), name) != lighting.end())
      ordered.push_back(name);
  for (const std::string& name : lighting)
    if (std::find(ordered.begin(), ordered.end(), name) == ordered.end()) ordered.push_back(name);
  return ordered;
}

ChosenRecipe chooseRecipe(const ExrFile& input, const std::string& recipeFile) {
  ChosenRecipe chosen;
  if (!recipeFile.empty()) {
    chosen.recipe = loadRecipeFile(recipeFile, &chosen.json);
    return chosen;
  }
  if (const std::string* stored = partString(input, "passforge/recipe")) {
    chosen.json = *stored;
    chosen.recipe = parseRecipe(chosen.json, input.path() + ": passforge/recipe");
    return chosen;
  }
  if (!isPassforgeFile(input))
    throw InputError(fmt::format(
        "'{}' has no passforge metadata (passforge/recipe or passforge/passes), so there is no "
        "default recipe: give one with --recipe (see docs/compositing.md)",
        input.path()));
  chosen.json = defaultRecipeJson(lightingPassesOf(input));
  chosen.recipe = parseRecipe(chosen.json, "built-in default recipe");
  return chosen;
}

}  // namespace pf
