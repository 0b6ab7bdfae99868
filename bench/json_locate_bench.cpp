// JsonSource on a scene of N instances, written on one line (as exporters do) and
// pretty-printed: parsing with the position index, then locating every value as the scene
// parser does. The baseline is the old column count (from the line start, per lookup) on a
// sample of the same lookups, extrapolated. Usage: json_locate_bench [instances=200000]
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/json_source.h"

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

json sceneWith(int instances) {
  json scene = {{"options", {{"width", 8}, {"height", 8}, {"samples", 1}}},
                {"camera", {{"eye", {0, 1, 30}}, {"target", {0, 0, 0}}, {"fov", 40}}},
                {"objects", {{{"name", "ball"}, {"type", "sphere"}, {"radius", 0.05}}}},
                {"outputs", {{"exr", "big.exr"}, {"passes", {"beauty"}}}}};
  json& list = scene["instances"] = json::array();
  for (int i = 0; i < instances; ++i)
    list.push_back({{"name", "i" + std::to_string(i)},
                    {"object", "ball"},
                    {"material", "red"},
                    {"transform", {{"translate", {(i % 400) * 0.1 - 20, (i / 400) * 0.1, 0}}}}});
  return scene;
}

void collectPointers(const json& v, const std::string& path, std::vector<std::string>& out) {
  out.push_back(path);
  if (v.is_object())
    for (const auto& item : v.items())
      collectPointers(item.value(), path + "/" + pf::escapeJsonPointer(item.key()), out);
  else if (v.is_array())
    for (size_t i = 0; i < v.size(); ++i)
      collectPointers(v[i], path + "/" + std::to_string(i), out);
}

// The column as lineColumn counted it before: code points from the line start.
int oldColumn(const std::string& text, size_t offset) {
  size_t start = text.rfind('\n', offset == 0 ? 0 : offset - 1);
  start = start == std::string::npos ? 0 : start + 1;
  int column = 1;
  for (size_t i = start; i < offset; ++i)
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;
  return column;
}

void run(const char* layout, const std::string& text) {
  auto t0 = Clock::now();
  const pf::JsonSource source(text, "scene.json");
  const double parse = secondsSince(t0);

  std::vector<std::string> pointers;
  collectPointers(source.root(), "", pointers);
  long checksum = 0;
  auto t1 = Clock::now();
  for (const std::string& p : pointers) checksum += source.locate(p).column;
  const double locate = secondsSince(t1);

  // The old way on every 1000th lookup, scaled to all of them.
  const size_t step = 1000;
  auto t2 = Clock::now();
  size_t sampled = 0;
  for (size_t i = 0; i < pointers.size(); i += step, ++sampled) {
    const size_t offset = source.offsetOf(pointers[i]);
    checksum += oldColumn(text, offset == SIZE_MAX ? 0 : offset);
  }
  const double oldLocate =
      secondsSince(t2) * double(pointers.size()) / double(std::max<size_t>(sampled, 1));

  const long lines = std::count(text.begin(), text.end(), '\n') + 1;
  fmt::print("| {} | {:.1f} MiB | {} | {} | {:.2f} s | {:.2f} s | {:.0f} s (est.) |\n", layout,
             double(text.size()) / double(1 << 20), lines, pointers.size(), parse, locate,
             oldLocate);
  if (checksum == 42) fmt::print("\n");  // keeps the loops
}

}  // namespace

int main(int argc, char** argv) {
  const int instances = argc > 1 ? std::atoi(argv[1]) : 200000;
  const json scene = sceneWith(instances);
  fmt::print("JsonSource, {} instances\n\n", instances);
  fmt::print(
      "| layout | size | lines | values | parse + index | locate all | locate all, old column "
      "count |\n|---|---|---|---|---|---|---|\n");
  run("one line", scene.dump());
  run("pretty (indent 2)", scene.dump(2));
  return 0;
}
