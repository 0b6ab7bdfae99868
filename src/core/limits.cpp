// Raisable resource limits: one table, read from PASSFORGE_LIMIT_<NAME>.
#include "core/limits.h"

#include <fmt/core.h>
#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace pf {
namespace {

struct Unit {
  const char* name;
  double bytes;  // per unit
  double maxValue;
};

Unit unitOf(const LimitDef& def) {
  const std::string u = def.unit;
  if (u == "MiB") return {"MiB", double(uint64_t(1) << 20), double(uint64_t(1) << 30)};
  if (u == "GiB") return {"GiB", double(uint64_t(1) << 30), double(uint64_t(1) << 20)};
  if (u == "operations") return {"operations", 1.0, 1e9};
  return {"pixels", 1.0, 65536.0 * 65536.0};  // the resolution limit per side squared
}

// Reads "Name:   123 kB" lines of a /proc file.
uint64_t procKilobytes(const char* file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, key.size(), key) != 0 || line.size() <= key.size() ||
        line[key.size()] != ':')
      continue;
    std::istringstream value(line.substr(key.size() + 1));
    uint64_t kb = 0;
    value >> kb;
    return kb;
  }
  return 0;
}

}  // namespace

const std::vector<LimitDef>& limitTable() {
  static const std::vector<LimitDef> table = {
      {Limit::SceneFile, "scene_file", "MiB", 256,
       "size of a scene (or farm job) file; a 200 000-instance scene is 18 MiB"},
      {Limit::TextFile, "text_file", "MiB", 16, "size of a comp recipe or a diff thresholds file"},
      {Limit::ObjFile, "obj_file", "MiB", 4096,
       "size of an OBJ, MTL or glTF file (or glTF buffer)"},
      {Limit::Pixels, "pixels", "pixels", double(uint64_t(1) << 28),
       "pixels of one frame, width x height (16384x16384)"},
      {Limit::ImageMemory, "image_memory", "GiB", 16,
       "one EXR part decoded to 32-bit float, checked from its header before it is read"},
      {Limit::RenderMemory, "render_memory", "GiB", 0,
       "a render's pass buffers, estimated before rendering; 0: the memory this process can "
       "get (MemAvailable, and RLIMIT_AS when set)"},
      {Limit::RecipeOperations, "recipe_operations", "operations", 100000,
       "operations in one comp recipe, counted before any is parsed (20 000 on a 512x512 "
       "render: ~15 s, 100 MB)"},
  };
  return table;
}

const LimitDef& limitDef(Limit id) {
  for (const LimitDef& def : limitTable())
    if (def.id == id) return def;
  return limitTable().front();  // every enumerator is in the table
}

std::string limitVariable(Limit id) {
  std::string name = "PASSFORGE_LIMIT_";
  for (const char* c = limitDef(id).name; *c; ++c)
    name += static_cast<char>(std::toupper(static_cast<unsigned char>(*c)));
  return name;
}

namespace {

// Whether `text` is a plain decimal number, "4" or "0.25": strtod alone would also take
// "0x10", "inf", "1e-30" and leading spaces.
bool plainDecimal(const std::string& text) {
  size_t digits = 0, dots = 0;
  for (char c : text) {
    if (std::isdigit(static_cast<unsigned char>(c)))
      ++digits;
    else if (c == '.' && ++dots == 1)
      continue;
    else
      return false;
  }
  return digits > 0 && text.front() != '.' && text.back() != '.';
}

// The smallest limit that still limits: 1 KiB, or 1 pixel. Below it the amount in bytes
// rounded to 0, which read as "no limit" (--limit render_memory=1e-30).
double minimumOf(const Unit& unit) {
  return unit.bytes == 1.0 ? 1.0 : 1024.0 / unit.bytes;
}

// A number in the limit's unit, or InputError saying what `source` holds.
double parseLimit(const LimitDef& def, const std::string& text, const std::string& source) {
  const Unit unit = unitOf(def);
  const bool automatic = def.id == Limit::RenderMemory;  // 0: what the process can get
  const double minimum = minimumOf(unit);
  const double value = plainDecimal(text) ? std::strtod(text.c_str(), nullptr) : -1;
  if (!std::isfinite(value) || value < 0 || (value == 0 && !automatic) ||
      (value > 0 && value < minimum) || value > unit.maxValue)
    throw InputError(fmt::format(
        "{}: '{}' is not a number of {} for the {} limit: expected a decimal number{} from "
        "{:g}{} to {:g}, e.g. {}={}",
        source, text, unit.name, def.name, automatic ? " (0: what is available) or one" : "",
        minimum, unit.bytes == 1.0 ? "" : " (1 KiB)", unit.maxValue, def.name,
        def.defaultValue == 0 ? 4 : def.defaultValue));
  return value;
}

}  // namespace

double limitValue(Limit id) {
  const LimitDef& def = limitDef(id);
  const std::string variable = limitVariable(id);
  const char* text = std::getenv(variable.c_str());
  if (!text || !*text) return def.defaultValue;
  return parseLimit(def, text, variable);
}

uint64_t limitAmount(Limit id) {
  const double amount = limitValue(id) * unitOf(limitDef(id)).bytes;
  return amount >= 18446744073709551615.0 ? UINT64_MAX : static_cast<uint64_t>(amount);
}

std::string limitHint(Limit id) {
  const LimitDef& def = limitDef(id);
  return fmt::format("raise it with --limit {}=<{}> (or {})", def.name, def.unit,
                     limitVariable(id));
}

void applyLimitOption(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  const std::string name = assignment.substr(0, eq);
  for (const LimitDef& def : limitTable()) {
    if (name != def.name) continue;
    if (eq == std::string::npos)
      throw InputError(fmt::format("--limit '{}': expected NAME=VALUE, e.g. {}={}", assignment,
                                   def.name, def.defaultValue));
    const std::string value = assignment.substr(eq + 1);
    parseLimit(def, value, "--limit " + name);
    setenv(limitVariable(def.id).c_str(), value.c_str(), 1);
    return;
  }
  std::string names;
  for (const LimitDef& def : limitTable())
    names += (names.empty() ? "" : ", ") + std::string(def.name);
  throw InputError(
      fmt::format("--limit '{}': unknown limit '{}' (limits: {})", assignment, name, names));
}

uint64_t availableMemoryBytes() {
  uint64_t available = procKilobytes("/proc/meminfo", "MemAvailable") * 1024;
  rlimit as{};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    const uint64_t used = procKilobytes("/proc/self/status", "VmSize") * 1024;
    const uint64_t left = as.rlim_cur > used ? as.rlim_cur - used : 0;
    available = available == 0 ? left : std::min(available, left);
  }
  return available;
}

}  // namespace pf
