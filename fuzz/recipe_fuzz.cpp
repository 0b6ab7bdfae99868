// Fuzz target: the comp recipe parser (recipe JSON to a Recipe).
#include <cstdint>
#include <string>

#include "comp/recipe_parse.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  PF_FUZZ_GUARD("recipe_fuzz", false, pf::parseRecipe(text, "fuzz-recipe.json", "/nonexistent"));
  return 0;
}
