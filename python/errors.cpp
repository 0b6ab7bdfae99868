// The library's errors as Python exceptions, with the message the CLI prints after
// "passforge: error: ": pf::InputError (exit 2) -> passforge.InputError (a ValueError, with
// the location as attributes), pf::RuntimeError (exit 1) -> passforge.RenderError (a
// RuntimeError). Both derive from passforge.Error.
#include "core/error.h"
#include "python/bindings.h"
#include "python/results.h"

namespace pf::python {
namespace {

// Owned by the module for the life of the interpreter.
PyObject* gInputError = nullptr;
PyObject* gRenderError = nullptr;

PyObject* newException(const char* name, const char* doc, py::handle bases) {
  PyObject* type = PyErr_NewExceptionWithDoc(name, doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  return type;
}

// A message as str: bytes that are not UTF-8 (a file name from os.fsencode, a Latin-1 value)
// become U+FFFD, as the CLI prints them, instead of a UnicodeDecodeError in place of the error.
py::str text(const std::string& message) {
  PyObject* s = PyUnicode_DecodeUTF8(message.data(), Py_ssize_t(message.size()), "replace");
  if (!s) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(s);
}

void raiseInputError(const InputError& e) {
  py::object error = py::reinterpret_borrow<py::object>(gInputError)(text(e.what()));
  const SourceLocation& where = e.where();
  error.attr("message") = text(e.message());
  error.attr("file") = where.file.empty() ? py::object(py::none()) : pathToPython(where.file);
  error.attr("json_path") =
      where.jsonPath.empty() ? py::object(py::none()) : py::object(text(where.jsonPath));
  error.attr("line") = where.line > 0 ? py::object(py::int_(where.line)) : py::object(py::none());
  error.attr("column") =
      where.line > 0 ? py::object(py::int_(where.column)) : py::object(py::none());
  PyErr_SetObject(gInputError, error.ptr());
}

}  // namespace

void bindErrors(py::module_& m) {
  PyObject* base =
      newException("passforge.Error", "Any error of passforge.", py::handle(PyExc_Exception));
  gInputError = newException(
      "passforge.InputError",
      "Bad input (scene, recipe, thresholds, arguments, an unreadable input file): the CLI's "
      "exit code 2. str() is the CLI's message; .message is it without the location, which "
      ".file, .json_path, .line and .column hold (None when unknown).",
      py::make_tuple(py::handle(base), py::handle(PyExc_ValueError)));
  gRenderError = newException(
      "passforge.RenderError",
      "A failure while running (I/O, a file that cannot be written, a library error): the "
      "CLI's exit code 1.",
      py::make_tuple(py::handle(base), py::handle(PyExc_RuntimeError)));
  m.attr("Error") = py::reinterpret_borrow<py::object>(base);
  m.attr("InputError") = py::reinterpret_borrow<py::object>(gInputError);
  m.attr("RenderError") = py::reinterpret_borrow<py::object>(gRenderError);

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raiseInputError(e);
    } catch (const RuntimeError& e) {
      PyErr_SetObject(gRenderError, text(e.what()).ptr());
    }
  });
}

}  // namespace pf::python
