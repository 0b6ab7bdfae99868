// The render command's settings and run, shared with the farm tasks (farm_command.cpp), which
// render one frame or tile of a job exactly as `passforge render` would.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace pf {

struct RenderArgs {
  std::string scene;
  std::string output;
  std::string preview;
  int threads = 0;
  std::vector<int> region;
  std::string resolution;
  int samples = 0;
  std::vector<std::string> overrides;
  std::string tile;          // --tile I/N
  std::string frames;        // --frames A-B[xS]
  std::optional<int> frame;  // --frame N
  bool skipExisting = false;
  bool quiet = false;
};

// The scene overrides a render applies: --set, then --samples and --resolution as
// options.* overrides (so they are part of the scene hash and judged like the file).
// Throws InputError for a malformed --resolution or --samples.
std::vector<std::string> renderOverrides(const RenderArgs& args);

// Renders what `args` asks for (a still, a frame, a sequence, a tile); returns the exit code.
// Throws InputError / RuntimeError like every command.
int runRender(const RenderArgs& args);

}  // namespace pf
