// The `passforge/passes` EXR attribute: which layers a file holds, in the writer's order,
// with their class, channels and pixel type. One writer and one strict reader, used by the
// EXR writer and reader, comp, merge and diff alike.
#pragma once

#include <string>
#include <vector>

#include "passes/pass_class.h"

namespace pf {

inline constexpr const char* kPassManifestAttribute = "passforge/passes";

struct PassManifestEntry {
  std::string name;
  PassClass passClass = PassClass::Lighting;
  std::vector<std::string> channels;  // short names: R, G, B, A / Z / ...
  PixelType type = PixelType::Float;
};

struct PassManifest {
  std::vector<PassManifestEntry> entries;  // the file's layer order

  const PassManifestEntry* find(const std::string& name) const;
  // The lighting entries' names in manifest order (what beauty sums, what comp adds).
  std::vector<std::string> lightingNames() const;
};

// The attribute's text: a compact JSON array of {"channels", "class", "name", "type"}. Names
// that are not UTF-8 (merged from foreign files) have their bad bytes replaced.
std::string writePassManifest(const PassManifest& manifest);

// Parses the attribute's text. Throws InputError saying what is wrong ("it is not JSON",
// "it is not a JSON array of passes", "entry 3 ...: ..."), without the attribute's name:
// the caller says where it was. Every entry needs a string "name" (listed once), a known
// "class" and a "channels" array of strings; "type" is "half" or "float" (default float).
// Other keys are ignored, so newer writers can add some.
PassManifest readPassManifest(const std::string& text);

}  // namespace pf
