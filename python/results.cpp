// Library values to Python objects.
#include "python/results.h"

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

py::str pathToPython(const std::string& path) {
  PyObject* name = PyUnicode_DecodeFSDefaultAndSize(path.data(), Py_ssize_t(path.size()));
  if (!name) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(name);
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
