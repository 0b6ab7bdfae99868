// Fuzz target: the Python module's argument conversion (python/arguments.h), with the
// interpreter embedded. The input's bytes build Python objects (ints up to thousands of bits,
// every double, str with surrogates and NUL, bytes, containers nested and self-containing,
// dicts with odd keys, numpy arrays of any dtype and shape, numpy scalars, path-likes and
// numbers whose dunders raise) and pass them as the arguments of render, read, info, comp
// or diff, without rendering or reading anything. A finding is a crash, a sanitizer report,
// or anything but pf::InputError escaping the conversion (a Python exception included: the
// module would raise it raw).
#include <pybind11/embed.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz/fuzz_support.h"
#include "python/arguments.h"

namespace py = pybind11;

namespace {

// Objects Python code makes more easily than the C API: odd dtypes, raising dunders.
constexpr const char* kHelpers = R"(
import gc, os, pathlib
import numpy as np

DTYPES = ["float32", "float64", "float16", "longdouble", "int8", "uint8", "int64", "uint64",
          "bool", "complex64", "complex128", "object", "U3", "S2", "V4", "datetime64[s]",
          "timedelta64[ms]", [("a", "f4"), ("b", "i2")]]

def array(kind, shape, fill):
    a = np.zeros(tuple(shape), dtype=DTYPES[kind % len(DTYPES)])
    if a.size and fill and a.dtype.kind in "iufcb":
        a.flat[0] = fill[0] % 2 if a.dtype.kind == "b" else fill[0]
    return a

def scalar(kind, value):
    return [np.float32, np.float64, np.int64, np.uint8, np.bool_, np.complex128, np.str_,
            np.longdouble, np.float16, np.datetime64][kind % 10](value % 200)

class Raises:
    def __index__(self): raise OverflowError("index")
    def __float__(self): raise ValueError("float")
    def __repr__(self): raise RuntimeError("repr")
    def __str__(self): raise RuntimeError("str")
    def __fspath__(self): raise OSError("fspath")
    def __len__(self): raise TypeError("len")
    def __iter__(self): raise TypeError("iter")
    def __hash__(self): return 7
    def __eq__(self, other): raise TypeError("eq")

class PathOf:
    def __init__(self, value): self.value = value
    def __fspath__(self): return self.value

class Index:
    def __init__(self, value): self.value = value
    def __index__(self): return self.value

def recursive(kind):
    if kind % 2:
        l = [1]; l.append(l); return l
    d = {"a": 1}; d["self"] = d; return d

def deep(levels, dict_):
    v = 0
    for _ in range(levels):
        v = {"k": v} if dict_ else [v]
    return v
)";

const std::vector<std::string> kWords = {
    "",     "64x48",  "0x10", "1.5x2", "options.samples", "options.width",  "diffuse",
    "key",  "beauty", "=",    "a=b",   "/nonexistent",    "/dev/zero",      "sRGB",
    "ACES", "nan",    "-1",   "1e999", "\xc3\xa9",        "diffuse (right)"};

class ObjectMaker {
 public:
  ObjectMaker(const uint8_t* data, size_t size, py::object helpers)
      : data_(data), size_(size), helpers_(std::move(helpers)) {}

  bool empty() const { return pos_ >= size_; }
  uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint64_t word() {
    uint64_t w = 0;
    for (int i = 0; i < 8; ++i) w = (w << 8) | byte();
    return w;
  }
  std::string bytes(size_t most) {
    const size_t n = std::min<size_t>(byte() % (most + 1), size_ - std::min(pos_, size_));
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }

  // The helpers may refuse what the bytes ask for (a value a dtype cannot hold): that is
  // not the code under test, so it makes None.
  py::object make(int depth) {
    if (depth > 8) return py::int_(0);
    try {
      return makeOne(depth);
    } catch (const py::error_already_set&) {
      return py::none();
    }
  }

 private:
  py::object makeOne(int depth) {
    const uint8_t kind = byte();
    switch (kind % 24) {
      case 0:
        return py::none();
      case 1:
        return py::bool_((kind & 0x80) != 0);
      case 2:
        return py::int_(int8_t(byte()));
      case 3:
        return py::int_(int64_t(word()));
      case 4: {  // up to 15300 bits: past the 4300 digits str() of an int stops at
        py::object big = py::int_(1);
        big = big.attr("__lshift__")(py::int_(int(byte()) * 60));
        return big.attr("__add__")(py::int_(int8_t(byte())));
      }
      case 5: {
        const uint64_t w = word();
        double d;
        std::memcpy(&d, &w, sizeof d);
        return py::float_(d);
      }
      case 6: {
        const double special[] = {NAN, INFINITY, -INFINITY, -0.0, 1e308, 5e-324, 2.5, 0.5};
        return py::float_(special[byte() % 8]);
      }
      case 7: {  // bytes decoded as UTF-8 with lone surrogates, with U+FFFD, or as Latin-1
        const int mode = (kind / 24) % 4;
        const std::string raw = bytes(24);
        const char* errors[] = {"surrogateescape", "replace", "surrogatepass"};
        PyObject* s = mode == 3
                          ? PyUnicode_DecodeLatin1(raw.data(), Py_ssize_t(raw.size()), nullptr)
                          : PyUnicode_DecodeUTF8(raw.data(), Py_ssize_t(raw.size()), errors[mode]);
        if (!s) {
          PyErr_Clear();
          return py::str("");
        }
        return py::reinterpret_steal<py::object>(s);
      }
      case 8:
        return py::bytes(bytes(16));
      case 9:
      case 10: {
        const size_t n = byte() % 6;
        py::list items;
        for (size_t i = 0; i < n && !empty(); ++i)
          items.append(depth < 6 ? make(depth + 1) : py::int_(1));
        if (kind % 24 == 9) return py::tuple(items);
        return py::object(std::move(items));
      }
      case 11:
      case 12: {
        const size_t n = byte() % 5;
        py::dict d;
        for (size_t i = 0; i < n && !empty(); ++i) {
          py::object key = kind % 24 == 11 ? word_() : hashable();
          d[key] = depth < 6 ? make(depth + 1) : py::int_(1);
        }
        return py::object(std::move(d));
      }
      case 13: {
        py::list shape;
        const int dims = byte() % 4;
        for (int i = 0; i < dims; ++i) shape.append(byte() % 5);
        return helpers_.attr("array")(byte(), shape, py::bytes(bytes(4)));
      }
      case 14:
        return helpers_.attr("scalar")(byte(), int(byte()));
      case 15: {
        const uint8_t which = byte();
        if (which % 3 == 0) return py::module_::import("pathlib").attr("Path")(word_());
        return helpers_.attr("PathOf")(which % 3 == 1 ? word_() : make(depth + 1));
      }
      case 16:
        return helpers_.attr("Raises")();
      case 17:
        return helpers_.attr("recursive")(byte());
      case 18:
        return helpers_.attr("deep")(int(byte()) * 40, byte() & 1);
      case 19: {
        py::set s;
        s.add(hashable());
        return kind & 0x80 ? py::object(py::module_::import("builtins").attr("frozenset")(s))
                           : py::object(s);
      }
      case 20:
        return helpers_.attr("Index")(make(depth + 1));
      case 21:
        return py::module_::import("builtins").attr("print");  // a callable
      case 22:
        return py::module_::import("builtins").attr("bytearray")(py::bytes(bytes(8)));
      default:
        return word_();
    }
  }

  py::object word_() { return py::str(kWords[byte() % kWords.size()]); }
  py::object hashable() {
    switch (byte() % 5) {
      case 0:
        return word_();
      case 1:
        return py::int_(int8_t(byte()));
      case 2:
        return py::none();
      case 3:
        return py::make_tuple(word_(), 1);
      default:
        return py::float_(NAN);
    }
  }

  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
  py::object helpers_;
};

// The interpreter lives for the process: finalizing it at exit with numpy loaded is what
// the module's users never do either.
py::object& helpers() {
  static py::object* module = [] {
    static py::scoped_interpreter* interpreter = new py::scoped_interpreter();  // never finalized
    (void)interpreter;
    pf::python::prepareConversions();
    py::object m = py::module_::import("types").attr("ModuleType")("fuzz_helpers");
    py::exec(kHelpers, m.attr("__dict__"));
    return new py::object(m);
  }();
  return *module;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  py::object& m = helpers();
  static size_t runs = 0;
  if (++runs % 256 == 0) m.attr("gc").attr("collect")();  // self-containing objects
  ObjectMaker maker(data, size, m);
  const uint8_t function = maker.byte() % 6;
  // Each argument is a made object, or (one time in four) the default, so that later
  // arguments are reached past valid earlier ones.
  auto arg = [&](py::object fallback) -> py::object {
    if (maker.byte() % 4 == 0) return fallback;
    return maker.make(0);
  };
  const py::object none = py::none(), zero = py::int_(0), no = py::bool_(false);
  const py::object file = py::str("/nonexistent/in.exr"), empty = py::str("");
  auto convert = [&] {
    switch (function) {
      case 0: {
        py::object scene = arg(file), output = arg(none), preview = arg(none), samples = arg(none),
                   resolution = arg(none), threads = arg(zero), frame = arg(none),
                   region = arg(none), set = arg(none), baseDir = arg(none);
        pf::python::renderArguments(scene, output, preview, samples, resolution, threads, frame,
                                    region, set, baseDir);
        break;
      }
      case 1: {
        py::object path = arg(file), layers = arg(none);
        pf::python::readArguments(path, layers);
        break;
      }
      case 2:
        pf::python::infoArguments(arg(file));
        break;
      case 3: {
        py::object input = arg(file), output = arg(file), recipe = arg(none), gains = arg(none),
                   display = arg(empty), view = arg(empty), ocio = arg(none), bits = arg(zero),
                   threads = arg(zero), force = arg(no);
        pf::python::compArguments(input, output, recipe, gains, display, view, ocio, bits, threads,
                                  force);
        break;
      }
      case 4: {
        py::object reference = arg(file), actual = arg(file), thresholds = arg(none),
                   warn = arg(no);
        pf::python::diffArguments(reference, actual, thresholds, warn);
        break;
      }
      default:
        pf::python::progressArgument(arg(none));
        break;
    }
  };
  PF_FUZZ_GUARD("python_fuzz", false, convert());
  return 0;
}
