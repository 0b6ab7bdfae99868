// passforge farm: a shot on a Slurm cluster. `submit` writes a job folder and submits one
// array task per frame x tile plus a merge job per frame; `status` reads the queue and the
// files; `task` and `merge` are what the jobs run (docs/farm.md).
#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "cmd/command.h"
#include "cmd/render_run.h"
#include "core/atomic_output.h"
#include "core/atomic_text.h"
#include "core/error.h"
#include "core/frame_pattern.h"
#include "core/limits.h"
#include "farm/farm_job.h"
#include "farm/farm_plan.h"
#include "farm/slurm.h"
#include "io/exr_complete.h"
#include "io/exr_writer.h"
#include "merge/tile_merge.h"
#include "scene/scene_file.h"
#include "shaders/registry.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

struct FarmArgs {
  // submit
  std::string scene, frames, output, jobDir, resume, resolution;
  int tiles = 1, samples = 0;
  std::vector<std::string> overrides;
  SbatchSettings sbatch;
  bool dryRun = false;
  // status
  std::string statusDir;
  bool wait = false;
  int timeout = 0;
  // task / merge
  std::string taskDir;
  int taskIndex = 0;
  std::string mergeDir;
  int mergeFrame = 0;
};

std::string absolute(const std::string& path) {
  return fs::absolute(path).lexically_normal().string();
}

// The passforge binary the jobs run: this one.
std::string selfPath() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("passforge") : self.string();
}

// The evaluated scene of every frame, checked before anything is submitted: a bad scene
// fails here (exit 2), not on the farm.
void evaluateFrames(FarmJob& job) {
  // The same overrides the tasks' renders apply (render_run.h), checked the same way.
  RenderArgs render;
  render.overrides = job.overrides;
  render.resolution = job.resolution;
  render.samples = job.samples;
  const std::vector<std::string> overrides = renderOverrides(render);
  const bool perFrame = hasFramePattern(job.scene);
  std::optional<SceneFile> shared;
  if (!perFrame)
    shared.emplace(SceneFile::load(job.scene, overrides, builtinShaders(), builtinLights()));
  for (int frame : job.frames) {
    if (perFrame) {
      SceneFile file = SceneFile::load(expandFramePattern(job.scene, frame), overrides,
                                       builtinShaders(), builtinLights());
      job.sceneHashes[frame] = file.at(frame).sceneHash;
    } else {
      job.sceneHashes[frame] = shared->at(frame).sceneHash;
    }
  }
}

// A job script: written whole (never half a script for sbatch to run), then executable.
void writeScript(const std::string& path, const std::string& text) {
  writeTextAtomically(path, text);
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
}

// Submits what `plan` lists; prints the sbatch calls (and only prints them on a dry run).
void submitPlan(FarmJob& job, const FarmPlan& plan, Scheduler& scheduler, bool dryRun) {
  Submission sub;
  for (const std::string& stale : plan.staleMerges) {
    fmt::print("scancel {}   (a merge that waits on a lost tile)\n", stale);
    if (!dryRun) scheduler.cancel(stale);
  }
  if (!plan.renderTasks.empty()) {
    const std::string array = "--array=" + arrayList(plan.renderTasks);
    fmt::print("sbatch {} {}\n", array, job.renderScriptPath());
    sub.renderJob = dryRun ? "RENDER" : scheduler.submit({array}, job.renderScriptPath(), {});
    sub.renderTasks = plan.renderTasks;
  }
  for (const auto& [frame, waits] : plan.merges) {
    std::vector<std::string> deps = waits;
    for (size_t fi = 0; fi < job.frames.size(); ++fi) {
      if (job.frames[fi] != frame) continue;
      for (int t = 0; t < job.tiles; ++t) {
        const int index = job.taskIndex(static_cast<int>(fi), t);
        if (std::find(plan.renderTasks.begin(), plan.renderTasks.end(), index) !=
            plan.renderTasks.end())
          deps.push_back(sub.renderJob + "_" + std::to_string(index));
      }
    }
    std::vector<std::string> options;
    if (!deps.empty()) {
      std::string d = "--dependency=afterok";
      for (const std::string& id : deps) d += ":" + id;
      options.push_back(d);
    }
    fmt::print("sbatch {}{}{} {}\n", options.empty() ? "" : options[0], options.empty() ? "" : " ",
               job.mergeScriptPath(), frame);
    sub.mergeJobs[frame] =
        dryRun ? "MERGE"
               : scheduler.submit(options, job.mergeScriptPath(), {std::to_string(frame)});
  }
  if (dryRun) return;
  if (!sub.renderJob.empty() || !sub.mergeJobs.empty()) job.submissions.push_back(sub);
  job.save();
  fmt::print("submitted: render job {} ({} tasks), {} merge jobs{}\n",
             sub.renderJob.empty() ? "-" : sub.renderJob, sub.renderTasks.size(),
             sub.mergeJobs.size(), plan.empty() ? " (nothing left to do)" : "");
  for (const auto& [frame, id] : sub.mergeJobs) fmt::print("merge job {}: frame {}\n", id, frame);
}

int runSubmit(const FarmArgs& args) {
  SlurmScheduler slurm;
  if (!args.resume.empty()) {
    FarmJob job = FarmJob::load(absolute(args.resume));
    const FarmPlan plan =
        planSubmission(job, slurm.queued(submittedJobs(job)), exrReadsBackComplete);
    fmt::print("resume {}: {} render tasks, {} merges to submit\n", job.directory,
               plan.renderTasks.size(), plan.merges.size());
    submitPlan(job, plan, slurm, args.dryRun);
    return 0;
  }
  if (args.scene.empty() || args.frames.empty())
    throw InputError("farm submit needs SCENE and --frames (or --resume DIR)");
  FarmJob job;
  job.scene = absolute(args.scene);
  job.frames = parseFrameRange(args.frames, "--frames");
  if (args.tiles < 1 || args.tiles > kMaxFarmTiles)
    throw InputError(fmt::format("--tiles must be 1..{}", kMaxFarmTiles));
  job.tiles = args.tiles;
  job.overrides = args.overrides;
  job.resolution = args.resolution;
  job.samples = args.samples;
  job.sbatch = args.sbatch;
  const std::string stem = fs::path(expandFramePattern(args.scene, 0)).stem().string();
  job.directory = absolute(args.jobDir.empty() ? "farm-" + stem : args.jobDir);
  job.output =
      absolute(args.output.empty() ? job.directory + "/frames/" + stem + ".####.exr" : args.output);
  if (job.frames.size() > 1 && !hasFramePattern(job.output))
    throw InputError("-o '" + args.output +
                     "': several frames need a frame placeholder, e.g. -o shot.####.exr");
  if (fs::path(job.output).extension() != ".exr")
    throw InputError("-o '" + job.output + "': the frames are EXRs (name them .exr)");
  if (fs::exists(job.directory + "/job.json"))
    throw InputError("job folder " + job.directory +
                     " already holds a job: continue it with --resume, or give another --job-dir");
  job.passforge = selfPath();
  evaluateFrames(job);

  if (args.dryRun) {
    fmt::print("# {}\n{}\n# {}\n{}\n", job.renderScriptPath(), job.renderScript(),
               job.mergeScriptPath(), job.mergeScript());
    submitPlan(job, planSubmission(job, {}, [](const std::string&) { return false; }), slurm, true);
    return 0;
  }
  // Folders that cannot be made are bad input (exit 2, named), as for every output.
  createOutputFolder((fs::path(job.logDirectory()) / ".").string());
  createOutputFolder((fs::path(job.directory) / "tiles" / ".").string());
  createOutputFolder(job.output);
  writeScript(job.renderScriptPath(), job.renderScript());
  writeScript(job.mergeScriptPath(), job.mergeScript());
  job.save();
  submitPlan(job, planSubmission(job, {}, exrReadsBackComplete), slurm, false);
  return 0;
}

int runStatus(const FarmArgs& args) {
  const FarmJob job = FarmJob::load(absolute(args.statusDir));
  SlurmScheduler slurm;
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    const std::vector<FrameState> states =
        frameStates(job, slurm.queued(submittedJobs(job)), exrReadsBackComplete);
    std::map<std::string, int> counts;
    for (const FrameState& s : states) ++counts[s.state];
    const bool settled = counts["running"] == 0 && counts["pending"] == 0;
    const double waited =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!args.wait || settled || (args.timeout > 0 && waited > args.timeout)) {
      for (const FrameState& s : states)
        fmt::print("frame {:>6}  {:<8} tiles {}/{}  {}\n", s.frame, s.state, s.tilesDone, job.tiles,
                   job.framePath(s.frame));
      fmt::print("{} frames: {} done, {} running, {} pending, {} failed\n", states.size(),
                 counts["done"], counts["running"], counts["pending"], counts["failed"]);
      if (!settled) return 3;
      return counts["failed"] > 0 ? 3 : 0;
    }
    std::this_thread::sleep_for(std::chrono::seconds(2));
  }
}

// The CPUs Slurm gave this task, for --threads.
int slurmCpus() {
  for (const char* name : {"SLURM_CPUS_PER_TASK", "SLURM_CPUS_ON_NODE"})
    if (const char* v = std::getenv(name); v && std::atoi(v) > 0) return std::atoi(v);
  return 0;
}

int runTask(const FarmArgs& args) {
  const FarmJob job = FarmJob::load(absolute(args.taskDir));
  const FarmTask task = job.task(args.taskIndex);
  if (exrReadsBackComplete(job.framePath(task.frame))) {
    fmt::print("frame {} is done ({}): nothing to render\n", task.frame, job.framePath(task.frame));
    return 0;
  }
  RenderArgs render;
  render.scene = job.scene;
  render.frame = task.frame;
  render.output = job.tiles > 1 ? job.tilePath(task.frame, task.tile) : job.framePath(task.frame);
  if (job.tiles > 1) render.tile = fmt::format("{}/{}", task.tile, job.tiles);
  render.preview = "none";
  render.overrides = job.overrides;
  render.resolution = job.resolution;
  render.samples = job.samples;
  render.threads = slurmCpus();
  render.skipExisting = true;  // a tile a previous task finished is not rendered again
  fmt::print("task {}: frame {} tile {}/{} with {} threads -> {}\n", task.index, task.frame,
             task.tile, job.tiles, render.threads, render.output);
  return runRender(render);
}

int runMergeFrame(const FarmArgs& args) {
  const FarmJob job = FarmJob::load(absolute(args.mergeDir));
  const std::string out = job.framePath(args.mergeFrame);
  if (exrReadsBackComplete(out)) {
    fmt::print("frame {} is done ({})\n", args.mergeFrame, out);
    return 0;
  }
  std::vector<std::string> tiles;
  for (int t = 0; t < job.tiles; ++t) tiles.push_back(job.tilePath(args.mergeFrame, t));
  ExrWriteOptions writeOptions;
  RenderImage frame = mergeTiles(tiles, writeOptions);
  auto hash = job.sceneHashes.find(args.mergeFrame);
  const std::string tileHash = frame.metadata.strings["passforge/sceneHash"];
  if (hash != job.sceneHashes.end() && hash->second != tileHash)
    throw InputError(
        fmt::format("frame {}: the tiles are of scene {}, the job's is {} (the scene "
                    "changed since submit?)",
                    args.mergeFrame, tileHash, hash->second));
  writeExr(out, frame, writeOptions);
  fmt::print("merged {} tiles into {}\n", tiles.size(), out);
  return 0;
}

}  // namespace

CommandAction setupFarmCommand(CLI::App& sub) {
  auto args = std::make_shared<FarmArgs>();
  sub.require_subcommand(1);
  CLI::App* submit = sub.add_subcommand("submit", "Write a job folder and submit it to Slurm");
  submit->add_option("scene", args->scene, "Scene file ('shot.####.json': one per frame)");
  submit->add_option("--frames", args->frames, "Frames START-END[xSTEP]")->type_name("A-B[xS]");
  submit->add_option("--tiles", args->tiles, "Bands per frame, merged after (default 1)")
      ->transform(decimalInteger());
  submit->add_option("-o,--output", args->output,
                     "Merged frames, e.g. shot.####.exr (default: JOB/frames/SCENE.####.exr)");
  submit->add_option("--job-dir", args->jobDir, "The job folder (default: ./farm-SCENE)");
  submit
      ->add_option("--resume", args->resume,
                   "Resubmit only the failed or missing tasks of job folder DIR")
      ->type_name("DIR");
  submit->add_option("--partition", args->sbatch.partition, "Slurm partition");
  submit
      ->add_option("--cpus-per-task", args->sbatch.cpusPerTask,
                   "CPUs per task (the task's --threads)")
      ->transform(decimalInteger());
  submit->add_option("--mem", args->sbatch.mem, "Memory per task, e.g. 8G");
  submit->add_option("--time", args->sbatch.time, "Time limit per task, e.g. 2:00:00");
  submit
      ->add_option("--sbatch-arg", args->sbatch.extra,
                   "Any other sbatch option, e.g. --sbatch-arg=--account=show (repeatable)")
      ->allow_extra_args(false);
  submit->add_option("--set", args->overrides, "Scene override for every frame (as render)")
      ->type_name("KEY=VALUE");
  submit->add_option("--resolution", args->resolution, "As render --resolution")->type_name("WxH");
  submit->add_option("--samples", args->samples, "As render --samples")
      ->transform(decimalInteger());
  submit->add_flag("--dry-run", args->dryRun, "Print the scripts and sbatch calls, submit nothing");

  CLI::App* status = sub.add_subcommand("status", "Frames done, running, pending or failed");
  status->add_option("dir", args->statusDir, "The job folder")->required();
  status->add_flag("--wait", args->wait, "Wait until nothing is running or pending");
  status->add_option("--timeout", args->timeout, "With --wait: give up after S seconds")
      ->transform(decimalInteger());

  CLI::App* task = sub.add_subcommand("task", "Render array task N of a job (run by Slurm)");
  task->add_option("dir", args->taskDir, "The job folder")->required();
  task->add_option("index", args->taskIndex, "SLURM_ARRAY_TASK_ID")
      ->transform(decimalInteger())
      ->required();

  CLI::App* merge =
      sub.add_subcommand("merge", "Merge the tiles of frame F of a job (run by Slurm)");
  merge->add_option("dir", args->mergeDir, "The job folder")->required();
  merge->add_option("frame", args->mergeFrame, "The frame")
      ->transform(decimalInteger())
      ->required();

  sub.footer(
      "Examples:\n"
      "  passforge farm submit shot.json --frames 1001-1048 --tiles 4 --partition render \\\n"
      "      --cpus-per-task 16 --mem 16G --time 2:00:00 --job-dir /shows/x/farm/shot010\n"
      "  passforge farm status /shows/x/farm/shot010\n"
      "  passforge farm submit --resume /shows/x/farm/shot010\n"
      "status exits 0 when every frame is done, 3 while frames run or when some failed.\n"
      "See docs/farm.md.");
  return [args, submit, status, task, merge] {
    if (submit->parsed()) return runSubmit(*args);
    if (status->parsed()) return runStatus(*args);
    if (task->parsed()) return runTask(*args);
    if (merge->parsed()) return runMergeFrame(*args);
    return 2;
  };
}

}  // namespace pf
