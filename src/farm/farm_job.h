// A farm job folder (passforge farm submit): the evaluated settings in job.json, the sbatch
// scripts, where tiles and frames go, and which array task renders which frame and tile.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pf {

// The sbatch options a studio sets for its cluster (docs/farm.md).
struct SbatchSettings {
  std::string partition, mem, time;
  int cpusPerTask = 0;             // 0: the cluster's default
  std::vector<std::string> extra;  // --sbatch-arg, verbatim (e.g. --account=show, --qos=low)
};

// One sbatch call of a submission: the render array and the merge jobs per frame.
struct Submission {
  std::string renderJob;                 // "" when no render task was needed
  std::vector<int> renderTasks;          // the array indices submitted
  std::map<int, std::string> mergeJobs;  // frame -> job id
};

struct FarmTask {
  int index = 0;  // the Slurm array index
  int frame = 0;
  int tile = 0;
};

struct FarmJob {
  std::string directory;  // absolute
  std::string passforge;  // the binary the tasks run (absolute)
  std::string scene;      // absolute; may hold a frame placeholder (a scene per frame)
  std::vector<int> frames;
  int tiles = 1;
  std::vector<std::string> overrides;  // --set, for every frame
  std::string resolution;              // --resolution, "" = the scene's
  int samples = 0;                     // --samples, 0 = the scene's
  std::string output;                  // the merged frames, with a frame placeholder
  SbatchSettings sbatch;
  std::map<int, std::string> sceneHashes;  // frame -> passforge/sceneHash at submit time
  std::vector<Submission> submissions;

  int taskCount() const { return static_cast<int>(frames.size()) * tiles; }
  // Task `index` of the render array; throws InputError when there is none.
  FarmTask task(int index) const;
  int taskIndex(int frameIndex, int tile) const { return frameIndex * tiles + tile; }
  std::string framePath(int frame) const;
  std::string tilePath(int frame, int tile) const;
  std::string logDirectory() const { return directory + "/logs"; }
  std::string renderScriptPath() const { return directory + "/render.sbatch"; }
  std::string mergeScriptPath() const { return directory + "/merge.sbatch"; }

  // The scripts: each task and merge runs passforge on this folder.
  std::string renderScript() const;
  std::string mergeScript() const;

  // job.json, written atomically; read back with every field checked (InputError naming
  // the file).
  void save() const;
  static FarmJob load(const std::string& directory);
};

// `word` quoted for a POSIX shell when it needs it.
std::string shellQuote(const std::string& word);

// "0-5" or "0,3,7-9": Slurm's --array list of `indices` (sorted, unique).
std::string arrayList(std::vector<int> indices);

}  // namespace pf
