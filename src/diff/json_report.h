// The JSON report of `passforge diff` (schema "passforge-diff/1", docs/diff.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "diff/diff_result.h"

namespace pf {

// "unreadable", "layout_mismatch", "fail", "warn" or "pass".
std::string overallStatus(const DiffResult& r);

// Keys keep the documented order. Non-finite numbers become the strings "NaN", "Inf", "-Inf" (JSON
// has no such numbers).
nlohmann::ordered_json diffReportJson(const DiffResult& r, bool warnIsError);

// Writes the report atomically. RuntimeError when the file cannot be written.
void writeDiffJson(const std::string& path, const DiffResult& r, bool warnIsError);

}  // namespace pf
