// The resource limits a user may raise (or lower): sizes of input files, pixels, and the
// memory a read or a render may plan for. Each has a name, a unit and a default; the value
// in force comes from the environment variable PASSFORGE_LIMIT_<NAME>, which
// `passforge --limit NAME=VALUE` (any command) sets for the process and the processes it
// starts (farm tasks). Limits that protect the stack (JSON nesting) are fixed constants
// where they are checked; fixed limits that several places check are below. Table and
// messages: docs/reliability.md ("Limits").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pf {

enum class Limit {
  SceneFile,         // MiB: a scene (or farm job) file read whole
  TextFile,          // MiB: a recipe or a thresholds file
  ObjFile,           // MiB: an OBJ, MTL or glTF file, or a glTF buffer
  Pixels,            // megapixels of one frame (width x height)
  ImageMemory,       // GiB: one EXR part decoded to float, when it is read
  RenderMemory,      // GiB: a render's pass buffers; 0 = the memory this process can get
  RecipeOperations,  // operations in one comp recipe
};

// Fixed: frames in one range (--frames, a scene's options.frames, a farm job).
inline constexpr int kMaxFramesInRange = 1000000;
// Fixed: tiles of one frame on the farm (farm submit --tiles, a farm job).
inline constexpr int kMaxFarmTiles = 4096;

struct LimitDef {
  Limit id;
  const char* name;  // as typed after --limit
  const char* unit;  // "MiB", "GiB", "pixels", "operations"
  double defaultValue;
  const char* doc;
};

const std::vector<LimitDef>& limitTable();
const LimitDef& limitDef(Limit id);

// The value in force, in the limit's unit. Throws InputError naming the variable for a value
// that is not a number in the limit's range.
double limitValue(Limit id);
// limitValue in bytes (MiB, GiB) or pixels (megapixels), saturated to uint64.
uint64_t limitAmount(Limit id);

// "raise it with --limit NAME=<MiB> (or PASSFORGE_LIMIT_NAME)", for messages.
std::string limitHint(Limit id);

// The environment variable of a limit: PASSFORGE_LIMIT_ plus the name in capitals.
std::string limitVariable(Limit id);

// `--limit NAME=VALUE`: checks the name and the value, then sets the variable (overwriting
// one from the environment). Throws InputError listing the limits for an unknown name.
void applyLimitOption(const std::string& assignment);

// What this process can still allocate, in bytes: the smaller of MemAvailable
// (/proc/meminfo) and what RLIMIT_AS leaves over the current address space. 0 if unknown.
uint64_t availableMemoryBytes();

}  // namespace pf
