// A farm job folder: settings, scripts and the task layout.
#include "farm/farm_job.h"

#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_text.h"
#include "core/error.h"
#include "core/frame_pattern.h"
#include "core/input_file.h"
#include "core/limits.h"

namespace pf {

using nlohmann::json;

FarmTask FarmJob::task(int index) const {
  if (index < 0 || index >= taskCount())
    throw InputError(
        fmt::format("task {} is not in this job (it has {} tasks: {} frames x {} "
                    "tiles)",
                    index, taskCount(), frames.size(), tiles));
  return FarmTask{index, frames[static_cast<size_t>(index / tiles)], index % tiles};
}

std::string FarmJob::framePath(int frame) const {
  return expandFramePattern(output, frame);
}

std::string FarmJob::tilePath(int frame, int tile) const {
  return fmt::format("{}/tiles/{:04d}/tile{}of{}.exr", directory, frame, tile, tiles);
}

std::string shellQuote(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTU"
                                              "VWXYZ0123456789_-./=:,+%@") == std::string::npos)
    return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string arrayList(std::vector<int> indices) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  std::string out;
  for (size_t i = 0; i < indices.size();) {
    size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    out += (out.empty() ? "" : ",") +
           (j == i ? std::to_string(indices[i]) : fmt::format("{}-{}", indices[i], indices[j]));
    i = j + 1;
  }
  return out;
}

namespace {

std::string sbatchHeader(const FarmJob& job, const std::string& name, const std::string& log) {
  std::string s = "#!/bin/bash\n";
  s += "# Written by passforge farm submit; see docs/farm.md.\n";
  s += "#SBATCH --job-name=" + shellQuote(name) + "\n";
  s += "#SBATCH --output=" + shellQuote(job.logDirectory() + "/" + log) + "\n";
  const SbatchSettings& b = job.sbatch;
  if (!b.partition.empty()) s += "#SBATCH --partition=" + shellQuote(b.partition) + "\n";
  if (b.cpusPerTask > 0) s += fmt::format("#SBATCH --cpus-per-task={}\n", b.cpusPerTask);
  if (!b.mem.empty()) s += "#SBATCH --mem=" + shellQuote(b.mem) + "\n";
  if (!b.time.empty()) s += "#SBATCH --time=" + shellQuote(b.time) + "\n";
  for (const std::string& arg : b.extra) s += "#SBATCH " + arg + "\n";
  return s;
}

}  // namespace

std::string FarmJob::renderScript() const {
  return sbatchHeader(*this, "passforge-render", "render-%A_%a.log") +
         "# One array task per frame x tile: passforge maps SLURM_ARRAY_TASK_ID to both.\n"
         "exec " +
         shellQuote(passforge) + " farm task " + shellQuote(directory) +
         " \"$SLURM_ARRAY_TASK_ID\"\n";
}

std::string FarmJob::mergeScript() const {
  return sbatchHeader(*this, "passforge-merge", "merge-%j.log") +
         "# Argument: the frame whose tiles to merge (submitted after its tiles, afterok).\n"
         "exec " +
         shellQuote(passforge) + " farm merge " + shellQuote(directory) + " \"$1\"\n";
}

void FarmJob::save() const {
  json j;
  j["passforge_farm_job"] = 1;
  j["passforge"] = passforge;
  j["scene"] = scene;
  j["frames"] = frames;
  j["tiles"] = tiles;
  j["overrides"] = overrides;
  j["resolution"] = resolution;
  j["samples"] = samples;
  j["output"] = output;
  j["sbatch"] = {{"partition", sbatch.partition},
                 {"cpus_per_task", sbatch.cpusPerTask},
                 {"mem", sbatch.mem},
                 {"time", sbatch.time},
                 {"extra", sbatch.extra}};
  json hashes = json::object();
  for (const auto& [frame, hash] : sceneHashes) hashes[std::to_string(frame)] = hash;
  j["scene_hashes"] = hashes;
  json subs = json::array();
  for (const Submission& s : submissions) {
    json merges = json::object();
    for (const auto& [frame, id] : s.mergeJobs) merges[std::to_string(frame)] = id;
    subs.push_back(
        {{"render_job", s.renderJob}, {"render_tasks", s.renderTasks}, {"merge_jobs", merges}});
  }
  j["submissions"] = subs;
  writeTextAtomically(directory + "/job.json", j.dump(2) + "\n");
}

FarmJob FarmJob::load(const std::string& directory) {
  const std::string path = directory + "/job.json";
  checkInputFile(path, "farm job file", Limit::SceneFile);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const json j = json::parse(text.str(), nullptr, false);
  if (!j.is_object() || j.value("passforge_farm_job", 0) != 1)
    throw InputError(path + ": not a passforge farm job (passforge_farm_job: 1)");
  FarmJob job;
  try {
    job.directory = directory;
    job.passforge = j.at("passforge").get<std::string>();
    job.scene = j.at("scene").get<std::string>();
    job.frames = j.at("frames").get<std::vector<int>>();
    job.tiles = j.at("tiles").get<int>();
    job.overrides = j.at("overrides").get<std::vector<std::string>>();
    job.resolution = j.at("resolution").get<std::string>();
    job.samples = j.at("samples").get<int>();
    job.output = j.at("output").get<std::string>();
    const json& b = j.at("sbatch");
    job.sbatch.partition = b.at("partition").get<std::string>();
    job.sbatch.cpusPerTask = b.at("cpus_per_task").get<int>();
    job.sbatch.mem = b.at("mem").get<std::string>();
    job.sbatch.time = b.at("time").get<std::string>();
    job.sbatch.extra = b.at("extra").get<std::vector<std::string>>();
    for (const auto& [frame, hash] : j.at("scene_hashes").items())
      job.sceneHashes[std::stoi(frame)] = hash.get<std::string>();
    for (const json& s : j.at("submissions")) {
      Submission sub;
      sub.renderJob = s.at("render_job").get<std::string>();
      sub.renderTasks = s.at("render_tasks").get<std::vector<int>>();
      for (const auto& [frame, id] : s.at("merge_jobs").items())
        sub.mergeJobs[std::stoi(frame)] = id.get<std::string>();
      job.submissions.push_back(std::move(sub));
    }
  } catch (const std::exception& e) {
    throw InputError(path + ": " + e.what());
  }
  if (job.tiles < 1 || job.tiles > kMaxFarmTiles || job.frames.empty() ||
      job.frames.size() > size_t(kMaxFramesInRange))
    throw InputError(
        fmt::format("{}: tiles must be 1..{} and frames not empty", path, kMaxFarmTiles));
  return job;
}

}  // namespace pf
