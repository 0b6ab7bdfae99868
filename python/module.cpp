// The Python module `passforge`: render, read, info, comp and diff (docs/python.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "python/bindings.h"
#include "python/convert.h"

namespace {

// numpy is imported, and pybind11's handle on its C API made, while the module is imported
// (one thread, under the import lock). Made later, on the first array a call returns, the
// handle is a function-local static: a second thread that needs it blocks on the static's
// guard holding the GIL, while the first, inside that static's `import numpy`, waits for the
// GIL: both hang forever (two threads' first render, or a render and `import numpy`).
void importNumpy() {
  pybind11::module_::import("numpy");
  pybind11::array_t<float> warm(0);  // npy_api::get() and the float32 dtype
  (void)warm;
}

}  // namespace

PYBIND11_MODULE(passforge, m) {
  m.doc() =
      "passforge: multi-pass renderer, compositor and pass-wise diff for multilayer OpenEXR "
      "(docs/python.md)";
  importNumpy();
  pf::python::prepareConversions();
  m.attr("__version__") = PASSFORGE_VERSION;
  pf::python::bindErrors(m);
  pf::python::bindRender(m);
  pf::python::bindExr(m);
  pf::python::bindComp(m);
  pf::python::bindDiff(m);
}
