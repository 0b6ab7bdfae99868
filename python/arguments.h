// The arguments of each function of the module, checked and converted (python/convert.h)
// into plain C++ values before anything is read or rendered. Kept apart from the bindings so
// that the fuzz target fuzz_python (fuzz/python_fuzz.cpp) calls exactly this code without
// rendering. Each throws pf::InputError naming the argument; nothing else, except a fatal
// Python exception (KeyboardInterrupt, MemoryError). With the GIL held.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "python/convert.h"

namespace pf::python {

struct RenderArguments {
  std::string scenePath;  // a scene file, or
  std::string sceneText;  // a scene dict as JSON text
  std::string baseDir;    // a dict's relative files resolve against it; "" = the working dir
  std::optional<std::string> output, preview;
  int samples = 0;         // 0: the scene's
  std::string resolution;  // "WxH"; "": the scene's
  int threads = 0;         // 0: every core (core/thread_count.h)
  std::optional<int> frame;
  std::optional<std::array<int, 4>> region;  // x0, y0, x1, y1
  std::vector<std::string> overrides;        // `set` as --set KEY=VALUE, VALUE its JSON
};

RenderArguments renderArguments(py::handle scene, py::handle output, py::handle preview,
                                py::handle samples, py::handle resolution, py::handle threads,
                                py::handle frame, py::handle region, py::handle set,
                                py::handle baseDir);

struct ReadArguments {
  std::string path;
  std::optional<std::vector<std::string>> layers;  // none: every layer
};

ReadArguments readArguments(py::handle path, py::handle layers);

// info(path): the file.
std::string infoArguments(py::handle path);

struct CompArguments {
  std::string input, output;
  std::string recipeFile;          // "": the input's own recipe, or
  std::string recipeText;          // a recipe dict as JSON text
  std::vector<std::string> gains;  // --gain PASS=STOPS / PASS=R,G,B
  std::string display, view, colorConfig;
  int bits = 0;
  int threads = 0;
  bool force = false;
};

CompArguments compArguments(py::handle input, py::handle output, py::handle recipe,
                            py::handle gains, py::handle display, py::handle view, py::handle ocio,
                            py::handle bits, py::handle threads, py::handle force);

struct DiffArguments {
  std::string reference, actual;
  std::string thresholdsFile;  // "": the built-in thresholds, or
  std::string thresholdsText;  // a thresholds dict as JSON text
  bool warn = false;
};

DiffArguments diffArguments(py::handle reference, py::handle actual, py::handle thresholds,
                            py::handle warn);

// progress=: a callable taking (done, total), or None.
py::object progressArgument(py::handle progress);

}  // namespace pf::python
