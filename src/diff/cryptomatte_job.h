// A Cryptomatte type found in both files, compared by name (cryptomatte_diff.h).
#pragma once

#include <string>
#include <vector>

#include "diff/cryptomatte_diff.h"
#include "diff/diff_job.h"
#include "diff/thresholds.h"

namespace pf {

// Whether `layerName` is a rank layer of one of the plans: compared by name, not value by
// value.
bool isCryptomatteRankLayer(const std::vector<CryptomattePlan>& plans,
                            const std::string& layerName);

// One job per plan, in order, each with its LayerResult appended to result.layers; a type
// its threshold skips gets its result, Skipped, and no job.
DiffJobs planCryptomatteJobs(const std::vector<CryptomattePlan>& plans,
                             const DiffThresholds& thresholds, DiffResult& result);

}  // namespace pf
