// The console summary of `passforge diff`: one line per layer, the reasons of each
// warning or failure (layer, metric, pixel, values), and the final verdict.
#pragma once

#include <string>

#include "diff/diff_result.h"

namespace pf {

std::string diffTextReport(const DiffResult& r, bool warnIsError, bool verbose);

}  // namespace pf
