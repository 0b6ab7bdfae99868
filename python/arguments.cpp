// The arguments of the module's functions, checked and converted (python/arguments.h).
#include "python/arguments.h"

#include <fmt/core.h>

#include <climits>

#include "core/error.h"
#include "core/thread_count.h"

namespace pf::python {
namespace {

int intArgument(py::handle value, const std::string& name) {
  return int(integerArgument(value, name, INT_MIN, INT_MAX));
}

int threadsArgument(py::handle value) {
  const std::string form = fmt::format("an integer from 0 (every core) to {}", kMaxThreads);
  return checkedThreadCount(integerArgument(value, "threads", LLONG_MIN, LLONG_MAX, form),
                            "threads");
}

// A key of `set` or `gains`: text that the KEY=VALUE form it becomes can carry.
std::string keyArgument(py::handle key, const std::string& name, const std::string& form) {
  const std::string where = name + " key";
  if (!PyUnicode_Check(key.ptr())) failArgument(where, form, key);
  const std::string text = textArgument(key, where);
  if (text.empty() || text.find('=') != std::string::npos) failArgument(where, form, key);
  return text;
}

// "WxH", or a (width, height) pair of integers, as the text --resolution takes.
std::string resolutionArgument(py::handle resolution) {
  if (resolution.is_none()) return "";
  if (PyUnicode_Check(resolution.ptr())) return textArgument(resolution, "resolution");
  const std::string form =
      fmt::format("\"WxH\" or (width, height) of integers from 1 to {}", INT_MAX);
  const auto items = sequenceItems(resolution);
  if (!items || items->size() != 2) failArgument("resolution", form, resolution);
  try {
    const long long width = integerArgument((*items)[0], "resolution", 1, INT_MAX);
    const long long height = integerArgument((*items)[1], "resolution", 1, INT_MAX);
    return fmt::format("{}x{}", width, height);
  } catch (const InputError&) {
    failArgument("resolution", form, resolution);  // the whole pair, in the accepted form
  }
}

std::optional<std::array<int, 4>> regionArgument(py::handle region) {
  if (region.is_none()) return std::nullopt;
  const std::string form = "(x0, y0, x1, y1) of integers";
  const auto items = sequenceItems(region);
  if (!items || items->size() != 4) failArgument("region", form, region);
  std::array<int, 4> corners{};
  try {
    for (size_t i = 0; i < 4; ++i) corners[i] = intArgument((*items)[i], "region");
  } catch (const InputError&) {
    failArgument("region", form, region);
  }
  return corners;
}

// `set` as --set KEY=VALUE overrides: VALUE is the JSON of the Python value.
std::vector<std::string> setArgument(py::handle set) {
  std::vector<std::string> overrides;
  if (set.is_none()) return overrides;
  if (!isDict(set))
    failArgument("set", "a dict of scene keys (\"options.samples\") to values", set);
  const std::string keyForm = "a scene key such as \"options.samples\" (a str, without '=')";
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(set)) {
    const std::string name = keyArgument(key, "set", keyForm);
    overrides.push_back(name + "=" + jsonValueArgument(value, itemName("set", key)));
  }
  return overrides;
}

// `gains` {"diffuse": 1, "key": (1, 0.9, 0.8)} as --gain PASS=STOPS / PASS=R,G,B.
std::vector<std::string> gainsArgument(py::handle gains) {
  std::vector<std::string> options;
  if (gains.is_none()) return options;
  if (!isDict(gains)) failArgument("gains", "a dict {pass: stops or (r, g, b)}", gains);
  const std::string form = "stops (a finite number) or linear (r, g, b) factors";
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(gains)) {
    const std::string pass = keyArgument(key, "gains", "a pass name (a str, without '=')");
    const std::string name = itemName("gains", key);
    std::string option = pass + "=";
    if (const auto items = sequenceItems(value)) {
      if (items->size() != 3) failArgument(name, form, value);
      std::string separator;
      for (const py::object& factor : *items) {
        option += separator + fmt::format("{}", numberArgument(factor, name, form));
        separator = ",";
      }
    } else {
      option += fmt::format("{}", numberArgument(value, name, form));
    }
    options.push_back(option);
  }
  return options;
}

// A JSON document given as a dict (into `text`) or as a file (into `path`); None leaves both
// empty when `optional`, else it is refused as a path.
void dictOrFileArgument(py::handle value, const std::string& name, bool optional, std::string& text,
                        std::string& path) {
  if (isDict(value))
    text = jsonArgument(value, name);
  else if (!optional || !value.is_none())
    path = pathArgument(value, name);
}

}  // namespace

RenderArguments renderArguments(py::handle scene, py::handle output, py::handle preview,
                                py::handle samples, py::handle resolution, py::handle threads,
                                py::handle frame, py::handle region, py::handle set,
                                py::handle baseDir) {
  RenderArguments a;
  dictOrFileArgument(scene, "scene", false, a.sceneText, a.scenePath);
  if (!baseDir.is_none()) a.baseDir = pathArgument(baseDir, "base_dir");
  a.output = optionalPath(output, "output");
  a.preview = optionalPath(preview, "preview");
  if (!samples.is_none()) a.samples = int(integerArgument(samples, "samples", 1, INT_MAX));
  a.resolution = resolutionArgument(resolution);
  a.threads = threadsArgument(threads);
  if (!frame.is_none()) a.frame = intArgument(frame, "frame");
  a.region = regionArgument(region);
  a.overrides = setArgument(set);
  return a;
}

ReadArguments readArguments(py::handle path, py::handle layers) {
  ReadArguments a;
  a.path = pathArgument(path, "path");
  if (!layers.is_none()) a.layers = textListArgument(layers, "layers");
  return a;
}

std::string infoArguments(py::handle path) {
  return pathArgument(path, "path");
}

CompArguments compArguments(py::handle input, py::handle output, py::handle recipe,
                            py::handle gains, py::handle display, py::handle view, py::handle ocio,
                            py::handle bits, py::handle threads, py::handle force) {
  CompArguments a;
  a.input = pathArgument(input, "input");
  a.output = pathArgument(output, "output");
  dictOrFileArgument(recipe, "recipe", true, a.recipeText, a.recipeFile);
  a.gains = gainsArgument(gains);
  a.display = textArgument(display, "display");
  a.view = textArgument(view, "view");
  if (!ocio.is_none()) a.colorConfig = pathArgument(ocio, "ocio");
  a.bits = intArgument(bits, "bits");
  a.threads = threadsArgument(threads);
  a.force = flagArgument(force, "force");
  return a;
}

DiffArguments diffArguments(py::handle reference, py::handle actual, py::handle thresholds,
                            py::handle warn) {
  DiffArguments a;
  a.reference = pathArgument(reference, "reference");
  a.actual = pathArgument(actual, "new");
  dictOrFileArgument(thresholds, "thresholds", true, a.thresholdsText, a.thresholdsFile);
  a.warn = flagArgument(warn, "warn");
  return a;
}

py::object progressArgument(py::handle progress) {
  return callableArgument(progress, "progress", "a callable taking (done, total), or None");
}

}  // namespace pf::python
