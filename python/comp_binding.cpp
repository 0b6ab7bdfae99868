// passforge.comp(): `passforge comp` on an EXR with a recipe file or dict (comp/comp_runner.h).
#include <fmt/core.h>
#include <pybind11/stl.h>

#include <optional>

#include "comp/comp_runner.h"
#include "python/bindings.h"
#include "python/convert.h"
#include "python/progress.h"

namespace pf::python {
namespace {

// {"diffuse": 1, "key": (1, 0.9, 0.8)} as --gain PASS=STOPS / PASS=R,G,B.
std::vector<std::string> gainOptions(const py::object& gains) {
  std::vector<std::string> out;
  if (gains.is_none()) return out;
  if (!py::isinstance<py::dict>(gains))
    throw py::type_error("gains must be a dict {pass: stops or (r, g, b)}");
  for (const auto& [key, value] : gains.cast<py::dict>()) {
    std::string option = py::str(key).cast<std::string>() + "=";
    if (py::isinstance<py::sequence>(value) && !py::isinstance<py::str>(value)) {
      std::string sep;
      for (py::handle v : value.cast<py::sequence>()) {
        option += sep + fmt::format("{}", v.cast<double>());
        sep = ",";
      }
    } else {
      option += fmt::format("{}", value.cast<double>());
    }
    out.push_back(option);
  }
  return out;
}

py::dict comp(const py::object& input, const py::object& output, const py::object& recipe,
              const py::object& gains, const std::string& display, const std::string& view,
              const py::object& ocio, int bits, int threads, bool force,
              const py::object& progress) {
  CompOptions options;
  options.input = pathOf(input);
  options.output = pathOf(output);
  if (py::isinstance<py::dict>(recipe)) {
    options.recipeText = jsonText(recipe);
    options.recipeName = "<recipe dict>";
  } else if (!recipe.is_none()) {
    options.recipeFile = pathOf(recipe);
  }
  options.gains = gainOptions(gains);
  options.display = display;
  options.view = view;
  if (!ocio.is_none()) options.colorConfig = pathOf(ocio);
  options.bits = bits;
  options.threads = threads;
  options.force = force;
  PythonProgress reporter(progress);
  options.onProgress = reporter.callback();

  CompReport report;
  {
    py::gil_scoped_release release;
    report = runComp(options);
  }
  reporter.rethrow();
  py::dict d;
  d["output"] = options.output;
  d["width"] = report.width;
  d["height"] = report.height;
  d["channels"] = py::cast(report.channels);
  d["layersRead"] = py::cast(report.layersRead);
  d["recipeOrigin"] = report.recipeOrigin;
  d["strips"] = report.strips;
  d["fastPathNotes"] = py::cast(report.fastPathNotes);
  return d;
}

}  // namespace

void bindComp(py::module_& m) {
  m.def("comp", &comp, py::arg("input"), py::arg("output"), py::arg("recipe") = py::none(),
        py::kw_only(), py::arg("gains") = py::none(), py::arg("display") = "", py::arg("view") = "",
        py::arg("ocio") = py::none(), py::arg("bits") = 0, py::arg("threads") = 0,
        py::arg("force") = false, py::arg("progress") = py::none(),
        R"(Recombines the passes of an EXR with a recipe, as `passforge comp` does
(docs/compositing.md), and writes `output` (.exr, or .png/.jpg/.tif through the OCIO view).

recipe    a recipe file, or a dict in the recipe format (its relative plate files resolve
          against the working directory); default: the file's own recipe
gains     --gain: {"diffuse": 1, "key": (1, 0.9, 0.8)} (stops, or linear R, G, B factors)
display, view, ocio, bits, threads, force   as the options of the same names
progress  called as progress(done, total) in rows written

Returns the report: output, width, height, channels, layersRead, recipeOrigin, strips,
fastPathNotes. Raises passforge.InputError / passforge.RenderError like the CLI's exit 2 / 1.)");
}

}  // namespace pf::python
