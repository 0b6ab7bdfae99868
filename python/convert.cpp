// Python arguments to C++ values, checked (python/convert.h).
#include "python/convert.h"

#include <fmt/core.h>

#include <cmath>

#include "core/error.h"

namespace pf::python {
namespace {

constexpr size_t kShownBytes = 60;  // of a value's repr in a message

// Python exceptions that say something about the process, not about the value.
bool isFatal(PyObject* type) {
  return PyErr_GivenExceptionMatches(type, PyExc_KeyboardInterrupt) ||
         PyErr_GivenExceptionMatches(type, PyExc_MemoryError) ||
         PyErr_GivenExceptionMatches(type, PyExc_SystemExit);
}

void rethrowIfFatal(const py::error_already_set& e) {
  if (isFatal(e.type().ptr())) throw;
}

// After a failed C API call: the pending error is dropped, unless it is fatal.
void clearUnlessFatal() {
  if (PyErr_Occurred() && isFatal(PyErr_Occurred())) throw py::error_already_set();
  PyErr_Clear();
}

bool isInstanceOf(py::handle value, const char* numpyType) {
  PyObject* numpy = PyImport_GetModule(py::str("numpy").ptr());  // only if imported
  if (!numpy) {
    clearUnlessFatal();
    return false;
  }
  py::object module = py::reinterpret_steal<py::object>(numpy);
  PyObject* type = PyObject_GetAttrString(module.ptr(), numpyType);
  if (!type) {
    clearUnlessFatal();
    return false;
  }
  const int is = PyObject_IsInstance(value.ptr(), type);
  Py_DECREF(type);
  if (is < 0) clearUnlessFatal();
  return is > 0;
}

bool isBool(py::handle value) {
  return PyBool_Check(value.ptr()) || isInstanceOf(value, "bool_");
}

// At most `bytes` bytes of UTF-8 text, cut at a character boundary.
std::string cut(std::string text, size_t bytes) {
  if (text.size() <= bytes) return text;
  size_t end = bytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  text.resize(end);
  return text + "...";
}

std::string typeName(py::handle value) {
  return Py_TYPE(value.ptr())->tp_name;
}

// str() of a Python exception for a message, or its type's name should that fail.
std::string exceptionText(const py::error_already_set& e) {
  py::object text = py::reinterpret_steal<py::object>(PyObject_Str(e.value().ptr()));
  Py_ssize_t size = 0;
  const char* utf8 = text ? PyUnicode_AsUTF8AndSize(text.ptr(), &size) : nullptr;
  if (!utf8) {
    clearUnlessFatal();
    return reinterpret_cast<PyTypeObject*>(e.type().ptr())->tp_name;
  }
  return std::string(utf8, size_t(size));
}

// numpy scalars and arrays are not JSON-serializable as such: their .tolist() is.
py::cpp_function makeJsonDefault() {
  return py::cpp_function([](py::handle o) -> py::object {
    if (isInstanceOf(o, "ndarray") || isInstanceOf(o, "generic")) return o.attr("tolist")();
    throw py::type_error(std::string("a ") + typeName(o) + " is not JSON-serializable");
  });
}

// json.dumps's `default` hook, made once by prepareConversions() and kept for the process: one
// made per call ended up in reference cycles (a failed dump's traceback holds the frames that
// hold it) until the next garbage collection, and its C++ record with it.
PyObject* gJsonDefault = nullptr;

// json.dumps of any value for the library's parsers; numpy values through .tolist().
std::string jsonText(py::handle value, const std::string& name, bool indent) {
  const py::object plain = gJsonDefault ? py::reinterpret_borrow<py::object>(gJsonDefault)
                                        : py::object(makeJsonDefault());
  try {
    py::object dumps = py::module_::import("json").attr("dumps");
    py::object text = indent
                          ? dumps(value, py::arg("indent") = 2, py::arg("default") = plain,
                                  py::arg("allow_nan") = false)
                          : dumps(value, py::arg("default") = plain, py::arg("allow_nan") = false);
    return text.cast<std::string>();  // ASCII: json.dumps escapes the rest
  } catch (const py::error_already_set& e) {
    // TypeError (an object JSON has no form for, a key of another type), ValueError (NaN,
    // a circular reference, an int past 4300 digits), RecursionError (deep nesting).
    rethrowIfFatal(e);
    throw InputError(
        fmt::format("{}: cannot be written as JSON: {}", name, cut(exceptionText(e), 200)));
  }
}

}  // namespace

void prepareConversions() {
  if (!gJsonDefault) gJsonDefault = makeJsonDefault().release().ptr();  // never freed
}

std::string shownValue(py::handle value) {
  std::string text;
  try {
    py::object shower = py::module_::import("reprlib").attr("Repr")();
    for (const char* limit : {"maxstring", "maxother", "maxlong"}) shower.attr(limit) = 40;
    for (const char* limit :
         {"maxlist", "maxtuple", "maxdict", "maxset", "maxfrozenset", "maxdeque", "maxarray"})
      shower.attr(limit) = 4;
    shower.attr("maxlevel") = 3;
    py::object shown = shower.attr("repr")(value);
    Py_ssize_t size = 0;
    const char* utf8 = PyUnicode_AsUTF8AndSize(shown.ptr(), &size);
    if (!utf8) throw py::error_already_set();
    text = cut(std::string(utf8, size_t(size)), kShownBytes);
  } catch (const py::error_already_set& e) {
    // A repr that fails: an int past str()'s 4300 digits, a __repr__ that raises.
    rethrowIfFatal(e);
    text = "<unprintable>";
  }
  return text + " (" + typeName(value) + ")";
}

void failArgument(const std::string& name, const std::string& form, py::handle value) {
  throw InputError(fmt::format("{}: expected {}, got {}", name, form, shownValue(value)));
}

long long integerArgument(py::handle value, const std::string& name, long long min, long long max,
                          const std::string& givenForm) {
  const std::string form =
      givenForm.empty() ? fmt::format("an integer from {} to {}", min, max) : givenForm;
  if (isBool(value) || !PyIndex_Check(value.ptr())) failArgument(name, form, value);
  py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!index) {
    clearUnlessFatal();
    failArgument(name, form, value);
  }
  int overflow = 0;
  const long long result = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (result == -1 && PyErr_Occurred()) clearUnlessFatal();
  if (overflow || (result == -1 && PyErr_Occurred()) || result < min || result > max)
    failArgument(name, form, value);
  return result;
}

double numberArgument(py::handle value, const std::string& name, const std::string& form) {
  py::object number = py::reinterpret_borrow<py::object>(value);
  // A 0-d numpy array of a real type is its item.
  if (isInstanceOf(value, "ndarray")) {
    try {
      if (value.attr("ndim").cast<int>() == 0) number = value.attr("item")();
    } catch (const py::error_already_set& e) {
      rethrowIfFatal(e);
      failArgument(name, form, value);
    } catch (const py::cast_error&) {
      failArgument(name, form, value);
    }
  }
  PyObject* o = number.ptr();
  const bool real =
      !isBool(number) && (PyLong_Check(o) || PyFloat_Check(o) || isInstanceOf(number, "integer") ||
                          isInstanceOf(number, "floating"));
  if (!real) failArgument(name, form, value);
  const double result = PyFloat_AsDouble(o);
  if (result == -1.0 && PyErr_Occurred()) {
    clearUnlessFatal();  // an int too large for a double
    failArgument(name, form, value);
  }
  if (!std::isfinite(result)) failArgument(name, form, value);
  return result;
}

bool flagArgument(py::handle value, const std::string& name) {
  if (!isBool(value)) failArgument(name, "True or False", value);
  const int truth = PyObject_IsTrue(value.ptr());
  if (truth < 0) {
    clearUnlessFatal();
    failArgument(name, "True or False", value);
  }
  return truth > 0;
}

std::string textArgument(py::handle value, const std::string& name) {
  const char* form = "text (a str of valid Unicode, without NUL characters)";
  if (!PyUnicode_Check(value.ptr())) failArgument(name, form, value);
  Py_ssize_t size = 0;
  const char* utf8 = PyUnicode_AsUTF8AndSize(value.ptr(), &size);  // fails on lone surrogates
  if (!utf8) {
    clearUnlessFatal();
    failArgument(name, form, value);
  }
  std::string text(utf8, size_t(size));
  if (text.find('\0') != std::string::npos) failArgument(name, form, value);
  return text;
}

std::string pathArgument(py::handle value, const std::string& name) {
  const char* form = "a path (a non-empty str, bytes or os.PathLike, without NUL)";
  PyObject* o = value.ptr();
  if (!PyUnicode_Check(o) && !PyBytes_Check(o) && !PyObject_HasAttrString(o, "__fspath__"))
    failArgument(name, form, value);
  std::string path;
  try {
    py::object bytes = py::module_::import("os").attr("fsencode")(value);
    if (!PyBytes_Check(bytes.ptr())) failArgument(name, form, value);
    path = std::string(PyBytes_AS_STRING(bytes.ptr()), size_t(PyBytes_GET_SIZE(bytes.ptr())));
  } catch (const py::error_already_set& e) {
    // __fspath__ raising or returning something else; a str that cannot be encoded.
    rethrowIfFatal(e);
    failArgument(name, form, value);
  }
  if (path.empty() || path.find('\0') != std::string::npos) failArgument(name, form, value);
  return path;
}

std::optional<std::string> optionalPath(py::handle value, const std::string& name) {
  if (value.is_none()) return std::nullopt;
  return pathArgument(value, name);
}

std::vector<std::string> textListArgument(py::handle value, const std::string& name) {
  if (!PyList_Check(value.ptr()) && !PyTuple_Check(value.ptr()))
    failArgument(name, "a list or tuple of str", value);
  std::vector<std::string> texts;
  const py::sequence items = py::reinterpret_borrow<py::sequence>(value);
  for (size_t i = 0; i < items.size(); ++i)
    texts.push_back(textArgument(items[i], fmt::format("{}[{}]", name, i)));
  return texts;
}

std::string jsonArgument(py::handle value, const std::string& name, bool indent) {
  if (!isDict(value)) failArgument(name, "a dict", value);
  return jsonText(value, name, indent);
}

std::string jsonValueArgument(py::handle value, const std::string& name) {
  return jsonText(value, name, false);
}

std::optional<std::vector<py::object>> sequenceItems(py::handle value) {
  py::object list = py::reinterpret_borrow<py::object>(value);
  if (isInstanceOf(value, "ndarray")) {
    try {
      if (value.attr("ndim").cast<int>() != 1) return std::nullopt;
      list = value.attr("tolist")();
    } catch (const py::error_already_set& e) {
      rethrowIfFatal(e);
      return std::nullopt;
    } catch (const py::cast_error&) {
      return std::nullopt;
    }
  }
  if (!PyList_Check(list.ptr()) && !PyTuple_Check(list.ptr())) return std::nullopt;
  std::vector<py::object> items;
  for (py::handle item : list) items.push_back(py::reinterpret_borrow<py::object>(item));
  return items;
}

std::string itemName(const std::string& name, py::handle key) {
  std::string shown = shownValue(key);
  shown.resize(shown.rfind(" ("));  // the repr, without the type
  return name + "[" + shown + "]";
}
py::object callableArgument(py::handle value, const std::string& name, const std::string& form) {
  if (value.is_none()) return py::none();
  if (!PyCallable_Check(value.ptr())) failArgument(name, form, value);
  return py::reinterpret_borrow<py::object>(value);
}

bool isDict(py::handle value) {
  return PyDict_Check(value.ptr());
}

}  // namespace pf::python
