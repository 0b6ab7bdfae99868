// passforge.comp(): `passforge comp` on an EXR with a recipe file or dict (comp/comp_runner.h).
#include <pybind11/stl.h>

#include <utility>

#include "comp/comp_runner.h"
#include "python/arguments.h"
#include "python/bindings.h"
#include "python/progress.h"
#include "python/results.h"

namespace pf::python {
namespace {

py::dict comp(const py::object& input, const py::object& output, const py::object& recipe,
              const py::object& gains, const py::object& display, const py::object& view,
              const py::object& ocio, const py::object& bits, const py::object& threads,
              const py::object& force, const py::object& progress) {
  CompArguments a =
      compArguments(input, output, recipe, gains, display, view, ocio, bits, threads, force);
  CompOptions options;
  options.input = std::move(a.input);
  options.output = std::move(a.output);
  options.recipeFile = std::move(a.recipeFile);
  if (!a.recipeText.empty()) {
    options.recipeText = std::move(a.recipeText);
    options.recipeName = "<recipe dict>";
  }
  options.gains = std::move(a.gains);
  options.display = std::move(a.display);
  options.view = std::move(a.view);
  options.colorConfig = std::move(a.colorConfig);
  options.bits = a.bits;
  options.threads = a.threads;
  options.force = a.force;
  PythonProgress reporter(progressArgument(progress));
  options.onProgress = reporter.callback();

  CompReport report;
  {
    py::gil_scoped_release release;
    report = runComp(options);
  }
  reporter.rethrow();
  py::dict d;
  d["output"] = pathToPython(options.output);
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
        py::kw_only(), py::arg("gains") = py::none(), py::arg("display") = py::str(""),
        py::arg("view") = py::str(""), py::arg("ocio") = py::none(), py::arg("bits") = py::int_(0),
        py::arg("threads") = py::int_(0), py::arg("force") = py::bool_(false),
        py::arg("progress") = py::none(),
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
