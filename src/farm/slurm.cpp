// Slurm through its command-line tools.
#include "farm/slurm.h"

#include <sstream>

#include "core/error.h"
#include "farm/process.h"

namespace pf {
namespace {

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

}  // namespace

std::string SlurmScheduler::submit(const std::vector<std::string>& options,
                                   const std::string& script,
                                   const std::vector<std::string>& scriptArgs) {
  std::vector<std::string> argv{"sbatch", "--parsable"};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.push_back(script);
  argv.insert(argv.end(), scriptArgs.begin(), scriptArgs.end());
  const ProcessResult r = runProcess(argv);
  if (r.exitCode != 0)
    throw RuntimeError("sbatch failed (" + std::to_string(r.exitCode) +
                       "): " + trimmed(r.err.empty() ? r.out : r.err));
  // --parsable prints "ID" or "ID;CLUSTER".
  std::string id = trimmed(r.out);
  if (const size_t semi = id.find(';'); semi != std::string::npos) id.resize(semi);
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw RuntimeError("sbatch printed no job id: '" + trimmed(r.out) + "'");
  return id;
}

std::map<std::string, std::string> SlurmScheduler::queued(const std::vector<std::string>& jobs) {
  std::map<std::string, std::string> states;
  // One job per call: squeue fails for the whole list when one id is no longer known.
  for (const std::string& job : jobs) {
    if (job.empty()) continue;
    const ProcessResult r = runProcess({"squeue", "-h", "-r", "-j", job, "-o", "%i %T %r"});
    if (r.exitCode == -1) throw RuntimeError("cannot run squeue: " + r.out);
    if (r.exitCode != 0) continue;  // purged: not queued any more
    std::istringstream lines(r.out);
    std::string id, state, reason;
    while (lines >> id >> state >> reason)
      // Waiting on a job that failed or was cancelled: it will never start.
      states[id] = reason == "DependencyNeverSatisfied" ? "STUCK" : state;
  }
  return states;
}

void SlurmScheduler::cancel(const std::string& job) {
  const ProcessResult r = runProcess({"scancel", job});
  if (r.exitCode != 0) throw RuntimeError("scancel " + job + " failed: " + trimmed(r.err));
}

}  // namespace pf
