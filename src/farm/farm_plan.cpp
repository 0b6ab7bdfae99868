// What a job folder still needs, and how far each frame is.
#include "farm/farm_plan.h"

#include <algorithm>

namespace pf {
namespace {

// The queued "ID_TASK" of array task `index`, or "" when no submission has it queued.
std::string queuedTask(const FarmJob& job, const QueueStates& queue, int index) {
  for (const Submission& s : job.submissions) {
    if (s.renderJob.empty()) continue;
    if (std::find(s.renderTasks.begin(), s.renderTasks.end(), index) == s.renderTasks.end())
      continue;
    const std::string id = s.renderJob + "_" + std::to_string(index);
    if (queue.count(id)) return id;
  }
  return "";
}

std::vector<std::string> queuedMerges(const FarmJob& job, const QueueStates& queue, int frame) {
  std::vector<std::string> out;
  for (const Submission& s : job.submissions)
    if (auto it = s.mergeJobs.find(frame); it != s.mergeJobs.end() && queue.count(it->second))
      out.push_back(it->second);
  return out;
}

}  // namespace

FarmPlan planSubmission(const FarmJob& job, const QueueStates& queue, const IsComplete& complete) {
  FarmPlan plan;
  for (size_t fi = 0; fi < job.frames.size(); ++fi) {
    const int frame = job.frames[fi];
    if (complete(job.framePath(frame))) continue;  // a finished frame is never rendered again
    std::vector<std::string> waits;
    bool renders = false;
    for (int t = 0; t < job.tiles; ++t) {
      const int index = job.taskIndex(static_cast<int>(fi), t);
      if (job.tiles > 1 && complete(job.tilePath(frame, t))) continue;
      const std::string queued = queuedTask(job, queue, index);
      if (!queued.empty()) {
        waits.push_back(queued);
        continue;
      }
      plan.renderTasks.push_back(index);
      renders = true;
    }
    if (job.tiles == 1) continue;  // the task writes the frame itself
    const std::vector<std::string> merges = queuedMerges(job, queue, frame);
    // A queued merge waiting only on queued tiles stays; one that lost a tile (cancelled,
    // failed) can never start, so it is replaced by a merge on the new tiles.
    if (!merges.empty() && !renders) continue;
    plan.staleMerges.insert(plan.staleMerges.end(), merges.begin(), merges.end());
    plan.merges[frame] = waits;
  }
  return plan;
}

std::vector<FrameState> frameStates(const FarmJob& job, const QueueStates& queue,
                                    const IsComplete& complete) {
  std::vector<FrameState> states;
  for (size_t fi = 0; fi < job.frames.size(); ++fi) {
    FrameState s;
    s.frame = job.frames[fi];
    const bool done = complete(job.framePath(s.frame));
    std::vector<std::string> ids = queuedMerges(job, queue, s.frame);
    for (int t = 0; t < job.tiles; ++t) {
      if (done || (job.tiles > 1 && complete(job.tilePath(s.frame, t)))) ++s.tilesDone;
      const std::string q = queuedTask(job, queue, job.taskIndex(static_cast<int>(fi), t));
      if (!q.empty()) ids.push_back(q);
    }
    bool running = false, pending = false;
    for (const std::string& id : ids) {
      const std::string& st = queue.at(id);
      running = running || st == "RUNNING" || st == "COMPLETING" || st == "CONFIGURING";
      pending = pending || st == "PENDING" || st == "REQUEUED" || st == "SUSPENDED";
    }
    s.state = done ? "done" : running ? "running" : pending ? "pending" : "failed";
    states.push_back(s);
  }
  return states;
}

std::vector<std::string> submittedJobs(const FarmJob& job) {
  std::vector<std::string> ids;
  for (const Submission& s : job.submissions) {
    if (!s.renderJob.empty()) ids.push_back(s.renderJob);
    for (const auto& [frame, id] : s.mergeJobs) ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

}  // namespace pf
