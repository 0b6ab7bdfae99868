// The Python module `passforge`: render, read, info, comp and diff (docs/python.md).
#include <pybind11/pybind11.h>

#include "python/bindings.h"

PYBIND11_MODULE(passforge, m) {
  m.doc() =
      "passforge: multi-pass renderer, compositor and pass-wise diff for multilayer OpenEXR "
      "(docs/python.md)";
  m.attr("__version__") = PASSFORGE_VERSION;
  pf::python::bindErrors(m);
  pf::python::bindRender(m);
  pf::python::bindExr(m);
  pf::python::bindComp(m);
  pf::python::bindDiff(m);
}
