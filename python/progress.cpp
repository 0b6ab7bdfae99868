// Progress callbacks into Python: the GIL is taken for each call only.
#include "python/progress.h"

#include <utility>

namespace pf::python {

PythonProgress::PythonProgress(py::object callable) : callable_(std::move(callable)) {
  if (!callable_.is_none() && !PyCallable_Check(callable_.ptr()))
    throw py::type_error("progress must be a callable taking (done, total), or None");
}

ProgressCallback PythonProgress::callback() {
  if (callable_.is_none()) return {};
  return [this](size_t done, size_t total) { call(done, total); };
}

// The library serializes the calls (ProgressReporter holds its lock), so the members need
// no lock of their own.
void PythonProgress::call(size_t done, size_t total) {
  const size_t step = total ? done * 1000 / total : 1000;
  if (called_ && step == lastStep_ && done != total) return;
  called_ = true;
  lastStep_ = step;
  py::gil_scoped_acquire gil;
  if (error_) return;
  try {
    callable_(done, total);
  } catch (...) {
    error_ = std::current_exception();
  }
}

void PythonProgress::rethrow() {
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace pf::python
