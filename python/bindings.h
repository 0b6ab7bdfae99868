// The parts of the Python module `passforge` (module.cpp), one concern per file; each is a
// thin layer over library functions (docs/python.md).
#pragma once

#include <pybind11/pybind11.h>

namespace pf::python {

namespace py = pybind11;

void bindErrors(py::module_& m);  // errors.cpp: passforge.Error, InputError, RenderError
void bindRender(py::module_& m);  // render_binding.cpp: render()
void bindExr(py::module_& m);     // exr_binding.cpp: read(), info()
void bindComp(py::module_& m);    // comp_binding.cpp: comp()
void bindDiff(py::module_& m);    // diff_binding.cpp: diff()

}  // namespace pf::python
