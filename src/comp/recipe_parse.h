// Reads recipe JSON into a Recipe. Every error is an InputError naming the origin,
// line:column and the JSON path (core/json_source.h).
#pragma once

#include <string>

#include "comp/recipe.h"

namespace pf {

// `origin` names the recipe in messages; relative `file` operands resolve against baseDir.
Recipe parseRecipe(const std::string& jsonText, const std::string& origin,
                   const std::string& baseDir = "");

// Reads and parses a recipe file; relative plate files resolve against its directory.
// `text`, when given, receives the file's contents.
Recipe loadRecipeFile(const std::string& path, std::string* text = nullptr);

}  // namespace pf
