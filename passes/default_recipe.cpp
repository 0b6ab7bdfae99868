// The recipe that rebuilds beauty from the lighting passes, in the film's order.
#include "passes/default_recipe.h"

#include <nlohmann/json.hpp>

namespace pf {

std::string defaultRecipeJson(const std::vector<std::string>& lightingPassesInOrder) {
  using nlohmann::ordered_json;
  if (lightingPassesInOrder.empty()) {
    // Nothing to recombine: beauty as it is.
    ordered_json recipe = {
        {"passforge_recipe", 1},
        {"description", "no lighting passes were written: beauty as it is"},
        {"operations", {{{"op", "plus"}, {"inputs", {"beauty"}}, {"out", "comp"}}}},
        {"output", "comp"}};
    return recipe.dump(2);
  }
  ordered_json ops = ordered_json::array();
  ops.push_back({{"op", "plus"}, {"inputs", lightingPassesInOrder}, {"out", "rgb"}});
  ops.push_back({{"op", "copy_alpha"}, {"in", "rgb"}, {"from", "beauty"}, {"out", "comp"}});
  ordered_json recipe = {{"passforge_recipe", 1},
                         {"description", "beauty = sum of the lighting passes, alpha from beauty"},
                         {"operations", ops},
                         {"output", "comp"}};
  return recipe.dump(2);
}

}  // namespace pf
