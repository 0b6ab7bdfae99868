// Python arguments to C++ values, checked. Every argument of every function of the module
// goes through one of these (python/arguments.cpp): a value of the wrong type, out of range or
// not representable is a pf::InputError (passforge.InputError) that names the argument (and
// the key or index inside it), the accepted form and the value it got, cut to a few dozen
// characters. Never pybind11's "Unable to cast ..." nor a raw Python TypeError. A Python
// exception that is no fault of the value (KeyboardInterrupt, MemoryError) passes through.
// With the GIL held.
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

namespace pf::python {

namespace py = pybind11;

// Once, when the module is imported (or the interpreter embedded): makes what the
// conversions keep for the process (json.dumps's hook for numpy values).
void prepareConversions();

// A value as it is shown in messages: a bounded repr (reprlib: at most 40 characters of a
// string, 4 items of a container, 3 levels) and its type, e.g. "(1.5, 2.5) (tuple)". Never
// raises, in bounded time whatever the value (a 10**100000 int, a 100000-deep list).
std::string shownValue(py::handle value);

// `name: expected FORM, got VALUE (TYPE)`.
[[noreturn]] void failArgument(const std::string& name, const std::string& form, py::handle value);

// An int (or a numpy integer, or anything with __index__, but not a bool) in [min, max].
// `form` for the message; "": "an integer from MIN to MAX".
long long integerArgument(py::handle value, const std::string& name, long long min, long long max,
                          const std::string& form = "");
// A real number (int, float, numpy integer or floating scalar; not a bool), finite.
double numberArgument(py::handle value, const std::string& name, const std::string& form);
// True or False (or numpy.bool_).
bool flagArgument(py::handle value, const std::string& name);
// A str that is valid Unicode (no lone surrogates), as UTF-8.
std::string textArgument(py::handle value, const std::string& name);
// str, bytes or os.PathLike, as the file system's bytes (os.fsencode: a str's surrogate
// escapes become the bytes they stand for); not empty, no NUL byte.
std::string pathArgument(py::handle value, const std::string& name);
std::optional<std::string> optionalPath(py::handle value, const std::string& name);  // None
// A list or tuple of str (not one str, whose characters would be taken as names).
std::vector<std::string> textListArgument(py::handle value, const std::string& name);
// A dict as JSON text for the library's parsers (json.dumps, indented by 2 so that
// line:column in their errors point at something readable; numpy scalars and arrays through
// .tolist()). Keys must be str; NaN and infinities are refused here, since JSON has none.
std::string jsonArgument(py::handle value, const std::string& name, bool indent = true);
// Any value as one line of JSON (a --set value), the same way.
std::string jsonValueArgument(py::handle value, const std::string& name);
// The items of a list, a tuple or a 1-d numpy array (through .tolist()); none for anything
// else (a str, a dict, a set, an array of other dimensions).
std::optional<std::vector<py::object>> sequenceItems(py::handle value);
// A callable, or None (an empty object).
py::object callableArgument(py::handle value, const std::string& name, const std::string& form);

// `name[KEY]` for a message about an item of a dict.
std::string itemName(const std::string& name, py::handle key);

// Whether `value` is a dict (a scene, recipe or thresholds given inline rather than a file).
bool isDict(py::handle value);

}  // namespace pf::python
