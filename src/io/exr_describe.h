// What `passforge info` prints about an EXR: one JSON description (schema in
// docs/exr-layout.md) and a human-readable rendering of it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "io/exr_reader.h"

namespace pf {

// {"file", "parts": [...], "layers": [...]}; object keys come out sorted.
nlohmann::json describeExr(const ExrFile& file);

// Aligned text grouped by part, layer and metadata, like `iinfo -v` but per layer.
std::string formatExrDescription(const nlohmann::json& description);

}  // namespace pf
