// Fuzz target: the scene parser with one `--set` override. The input's first line is the
// override (an empty line: none), the rest is the scene text; relative paths in the scene
// resolve against examples/ so seeds from there find their OBJs and textures.
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz/fuzz_support.h"
#include "scene/scene_parser.h"
#include "shaders/registry.h"
#include "shading/light_type.h"
#include "shading/shader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t newline = input.find('\n');
  std::vector<std::string> overrides;
  std::string text = input;
  if (newline != std::string::npos) {
    if (newline > 0) overrides.push_back(input.substr(0, newline));
    text = input.substr(newline + 1);
  }
  PF_FUZZ_GUARD("scene_fuzz", false,
                pf::parseSceneText(text, "fuzz.json", PASSFORGE_SOURCE_DIR "/examples", overrides,
                                   pf::builtinShaders(), pf::builtinLights()));
  return 0;
}
