// A Python progress callable behind the library's ProgressCallback (core/progress.h).
#pragma once

#include <exception>

#include "core/progress.h"
#include "python/bindings.h"

namespace pf::python {

// Calls `callable(done, total)` from whichever thread does the work, holding the GIL for the
// call, at most once per 1/1000 of the total and always at the end. An exception the
// callable raises stops further calls and is raised by rethrow() when the work is over (it
// cannot stop the work: the library's threads do not expect one).
class PythonProgress {
 public:
  explicit PythonProgress(py::object callable);  // None: no callback
  PythonProgress(const PythonProgress&) = delete;
  PythonProgress& operator=(const PythonProgress&) = delete;

  // Empty for None. Valid while this object lives.
  ProgressCallback callback();
  // With the GIL held, after the work: raises what the callable raised, if anything.
  void rethrow();

 private:
  void call(size_t done, size_t total);

  py::object callable_;
  size_t lastStep_ = 0;
  bool called_ = false;
  std::exception_ptr error_;
};

}  // namespace pf::python
