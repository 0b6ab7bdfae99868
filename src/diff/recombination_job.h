// The recombination check as a diff job: in each file, beauty RGB against the float sum of
// its lighting passes. Which channels those are is planned before (recombination.h).
#pragma once

#include <memory>

#include "diff/diff_job.h"
#include "diff/recombination.h"
#include "diff/thresholds.h"

namespace pf {

// Appends one RecombinationResult per plan (the reference's, then the new file's) to
// result.recombination. The job checks the files whose plan is possible; null when none is.
std::unique_ptr<DiffJob> planRecombinationJob(const RecombinationPlan& reference,
                                              const RecombinationPlan& actual,
                                              const RecombinationRule& rule, DiffResult& result);

}  // namespace pf
