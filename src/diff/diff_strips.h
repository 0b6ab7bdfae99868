// Runs the jobs of a diff over the strips of both files: strips in parallel, each job adding
// a strip to a partial of its own, then each job's partials merged in strip order and
// finished.
#pragma once

#include "core/box2i.h"
#include "core/progress.h"
#include "diff/diff_job.h"
#include "diff/strip_pair_reader.h"

namespace pf {

struct StripRun {
  Box2i frame;        // the data window compared
  int stripRows = 1;  // rows a strip
  // The reads list the same channels of both files slot by slot: a strip is first scanned
  // for slots bit-identical in both (the usual case in a regression run).
  bool scanIdentical = false;
  bool progress = false;  // rows compared, on stderr
  ProgressCallback onProgress = nullptr;
};

// Throws RuntimeError as the reader does; `result` then holds no job's figures.
void runDiffJobs(const DiffJobs& jobs, const DiffReads& reads, const StripPairReader& reader,
                 const StripRun& run, DiffResult& result);

}  // namespace pf
