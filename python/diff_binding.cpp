// passforge.diff(): two EXRs compared pass by pass; the report `passforge diff --json` writes
// (diff/diff_engine.h, diff/json_report.h).
#include "core/error.h"
#include "diff/diff_engine.h"
#include "diff/json_report.h"
#include "diff/thresholds.h"
#include "python/arguments.h"
#include "python/bindings.h"
#include "python/progress.h"
#include "python/results.h"

namespace pf::python {
namespace {

py::object diff(const py::object& reference, const py::object& actual, const py::object& thresholds,
                const py::object& warn, const py::object& progress) {
  const DiffArguments a = diffArguments(reference, actual, thresholds, warn);
  DiffOptions options;
  options.referencePath = a.reference;
  options.newPath = a.actual;
  const std::string& configText = a.thresholdsText;
  const std::string& configPath = a.thresholdsFile;
  if (!configText.empty())
    options.thresholdsSource = "<thresholds dict>";
  else if (!configPath.empty())
    options.thresholdsSource = configPath;
  PythonProgress reporter(progressArgument(progress));
  options.onProgress = reporter.callback();

  nlohmann::ordered_json report;
  {
    py::gil_scoped_release release;
    const DiffThresholds limits =
        configText.empty()
            ? loadDiffThresholds(configPath)
            : applyDiffConfig(configText, options.thresholdsSource, defaultDiffThresholds());
    const DiffOutputs d = runDiff(options, limits);
    // The CLI reports an unreadable input and exits 4; here that is an exception.
    if (!d.result.readable) throw RuntimeError(d.result.error);
    report = diffReportJson(d.result, a.warn);
  }
  reporter.rethrow();
  return toPython(report);
}

}  // namespace

void bindDiff(py::module_& m) {
  m.def("diff", &diff, py::arg("reference"), py::arg("new"), py::arg("thresholds") = py::none(),
        py::kw_only(), py::arg("warn") = py::bool_(false), py::arg("progress") = py::none(),
        R"(Compares two EXRs pass by pass with per-class thresholds, as `passforge diff` does
(docs/diff.md).

thresholds  a thresholds JSON file (--config), or a dict in that format, applied over the
            built-in defaults
warn        --warn: warnings make the exit code 1
progress    called as progress(done, total) in rows compared

Returns the report `passforge diff --json` writes (schema passforge-diff/1) as a dict; its
"status" is pass, warn, fail or layout_mismatch and "exitCode" the CLI's exit code. Raises
passforge.InputError for bad thresholds and passforge.RenderError for an unreadable input.)");
}

}  // namespace pf::python
