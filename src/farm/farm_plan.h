// What a job folder still needs, from the files on disk and the scheduler's queue: the
// plan of a submission (all of it at first, the missing part on --resume) and each
// frame's state for `farm status`. Pure functions of what they are given.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "farm/farm_job.h"

namespace pf {

// Queue states by "ID" or "ID_TASK" (Scheduler::queued).
using QueueStates = std::map<std::string, std::string>;
// Whether an EXR exists and reads back whole (exrReadsBackComplete, or a test's stand-in).
using IsComplete = std::function<bool(const std::string& path)>;

struct FarmPlan {
  std::vector<int> renderTasks;  // array indices to submit
  // Frames to merge once their tiles exist, with the queued tasks (ID_TASK) of earlier
  // submissions they must also wait for.
  std::map<int, std::vector<std::string>> merges;
  std::vector<std::string> staleMerges;  // queued merge jobs to cancel first
  bool empty() const { return renderTasks.empty() && merges.empty(); }
};

FarmPlan planSubmission(const FarmJob& job, const QueueStates& queue, const IsComplete& complete);

struct FrameState {
  int frame = 0;
  std::string state;  // done, running, pending, failed
  int tilesDone = 0;
};

std::vector<FrameState> frameStates(const FarmJob& job, const QueueStates& queue,
                                    const IsComplete& complete);

// Every job id the folder's submissions made (to ask the queue about).
std::vector<std::string> submittedJobs(const FarmJob& job);

}  // namespace pf
