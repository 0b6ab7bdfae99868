// What `passforge info` prints about an EXR: one JSON description (schema in
// docs/exr-layout.md) and a human-readable rendering of it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "io/exr_reader.h"

namespace pf {

// {"file", "parts": [...], "layers": [...]}; object keys come out sorted.
nlohmann::json describeExr(const ExrFile& file);

// describeExr of the file at `path`, opened as the user's input: InputError when it is
// missing, unreadable or not an EXR (`passforge info` exits 2).
nlohmann::json describeExrFile(const std::string& path);

// Aligned text grouped by part, layer and metadata, like `iinfo -v` but per layer.
std::string formatExrDescription(const nlohmann::json& description);

}  // namespace pf
