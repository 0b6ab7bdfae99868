// Library values to Python objects: JSON documents, windows, metadata, images as numpy arrays
// (the arguments' way in is python/convert.h).
#pragma once

#include <pybind11/numpy.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/box2i.h"
#include "io/exr_reader.h"
#include "io/image_types.h"
#include "python/bindings.h"

namespace pf::python {

// A JSON document as Python objects (dict, list, str, int, float, bool, None), through its
// text and json.loads; invalid UTF-8 in strings becomes U+FFFD, as the CLI prints it.
py::object toPython(const nlohmann::json& value);
py::object toPython(const nlohmann::ordered_json& value);

// A file name as str, as os.fsdecode makes it: bytes that are not UTF-8 become surrogate
// escapes, so the name round-trips to the same file (paths are taken through os.fsencode).
py::str pathToPython(const std::string& path);

// {"x", "y", "width", "height"}, as `passforge info --json` writes windows.
py::dict windowToPython(const Box2i& window);

// Header attributes as plain values: str, int, float, 4x4 nested lists (matrices, row by
// row), (numerator, denominator) tuples (rationals).
py::dict metadataToPython(const ImageMetadata& metadata);

// An H x W x C float32 array that takes over `pixels` (no copy).
py::array pixelsToNumpy(std::vector<float>&& pixels, int height, int width, int channels);

// {"name", "class", "channels": [short names], "types": ["half" | "float" per channel]}.
py::dict layerToPython(const std::string& name, PassClass passClass,
                       const std::vector<std::string>& channels,
                       const std::vector<PixelType>& types);

}  // namespace pf::python
