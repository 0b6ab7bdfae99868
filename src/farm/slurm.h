// The scheduler seam: submit, ask what is queued, cancel. SlurmScheduler runs the real
// sbatch, squeue and scancel; nothing else in passforge talks to Slurm.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace pf {

class Scheduler {
 public:
  virtual ~Scheduler() = default;
  // Submits `script` with `options` and `scriptArgs`; returns the job id. RuntimeError with
  // sbatch's message when it refuses.
  virtual std::string submit(const std::vector<std::string>& options, const std::string& script,
                             const std::vector<std::string>& scriptArgs) = 0;
  // The state (PENDING, RUNNING, ...) of every queued job and array task among `jobs`, by
  // "ID" or "ID_TASK"; STUCK for a job whose dependency can never be met. Jobs the
  // scheduler no longer knows are absent.
  virtual std::map<std::string, std::string> queued(const std::vector<std::string>& jobs) = 0;
  virtual void cancel(const std::string& job) = 0;
};

class SlurmScheduler : public Scheduler {
 public:
  std::string submit(const std::vector<std::string>& options, const std::string& script,
                     const std::vector<std::string>& scriptArgs) override;
  std::map<std::string, std::string> queued(const std::vector<std::string>& jobs) override;
  void cancel(const std::string& job) override;
};

}  // namespace pf
