// Library values to Python objects and back.
#include "python/convert.h"

#include <pybind11/stl.h>

namespace pf::python {
namespace {

template <typename Json>
py::object jsonToPython(const Json& value) {
  const std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return py::module_::import("json").attr("loads")(text);
}

}  // namespace

py::object toPython(const nlohmann::json& value) {
  return jsonToPython(value);
}

py::object toPython(const nlohmann::ordered_json& value) {
  return jsonToPython(value);
}

std::string jsonText(py::handle value, bool indent) {
  // numpy scalars and arrays are not JSON-serializable as such: their .tolist() is.
  py::cpp_function plain([](py::handle o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();
    throw py::type_error(std::string("a ") +
                         std::string(py::str(py::type::of(o).attr("__name__"))) +
                         " is not JSON-serializable");
  });
  py::object dumps = py::module_::import("json").attr("dumps");
  py::object text = indent ? dumps(value, py::arg("indent") = 2, py::arg("default") = plain)
                           : dumps(value, py::arg("default") = plain);
  return text.cast<std::string>();
}

std::string pathOf(py::handle path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

py::dict windowToPython(const Box2i& w) {
  py::dict d;
  d["x"] = w.minX;
  d["y"] = w.minY;
  d["width"] = w.width();
  d["height"] = w.height();
  return d;
}

py::dict metadataToPython(const ImageMetadata& m) {
  py::dict d;
  for (const auto& [name, value] : m.strings) d[py::str(name)] = value;
  for (const auto& [name, value] : m.ints) d[py::str(name)] = value;
  for (const auto& [name, value] : m.floats) d[py::str(name)] = value;
  for (const auto& [name, value] : m.rationals)
    d[py::str(name)] = py::make_tuple(value[0], value[1]);
  for (const auto& [name, value] : m.matrices) {
    py::list rows;
    for (int r = 0; r < 4; ++r) {
      py::list row;
      for (int c = 0; c < 4; ++c) row.append(value[r][c]);
      rows.append(row);
    }
    d[py::str(name)] = rows;
  }
  return d;
}

py::array pixelsToNumpy(std::vector<float>&& pixels, int height, int width, int channels) {
  auto* owned = new std::vector<float>(std::move(pixels));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<float>*>(p); });
  return py::array_t<float>({py::ssize_t(height), py::ssize_t(width), py::ssize_t(channels)},
                            owned->data(), owner);
}

py::dict layerToPython(const std::string& name, PassClass passClass,
                       const std::vector<std::string>& channels,
                       const std::vector<PixelType>& types) {
  py::list typeNames;
  for (PixelType t : types) typeNames.append(toString(t));
  py::dict d;
  d["name"] = name;
  d["class"] = toString(passClass);
  d["channels"] = py::cast(channels);
  d["types"] = typeNames;
  return d;
}

}  // namespace pf::python
