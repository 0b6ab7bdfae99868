// Runs a program (sbatch, squeue, scancel) and collects what it printed.
#pragma once

#include <string>
#include <vector>

namespace pf {

struct ProcessResult {
  int exitCode = -1;  // -1: could not start (out holds why)
  std::string out, err;
};

// Runs `argv` (argv[0] looked up in PATH) without a shell; waits for it.
ProcessResult runProcess(const std::vector<std::string>& argv);

}  // namespace pf
