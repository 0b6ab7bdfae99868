// A farm job folder: settings, scripts and the task layout.
#include "farm/farm_job.h"

#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/atomic_text.h"
#include "core/error.h"
#include "core/frame_pattern.h"
#include "core/input_file.h"
#include "core/json_object_reader.h"
#include "core/json_source.h"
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

namespace {

std::vector<std::string> strings(const JsonNode& node) {
  node.expectArray("a list of strings");
  std::vector<std::string> out;
  for (size_t i = 0; i < node.size(); ++i) out.push_back(node[i].string());
  return out;
}

std::vector<int> integers(const JsonNode& node) {
  node.expectArray("a list of integers");
  std::vector<int> out;
  for (size_t i = 0; i < node.size(); ++i) out.push_back(node[i].integer());
  return out;
}

// {"1001": "..."}: strings by frame number.
std::map<int, std::string> stringsByFrame(const JsonNode& node) {
  if (!node.json().is_object())
    node.fail("expected an object of frame: string, got " + jsonExcerpt(node.json()));
  std::map<int, std::string> out;
  for (const std::string& key : node.keys()) {
    const JsonNode value = node[key];
    size_t used = 0;
    int frame = 0;
    try {
      frame = std::stoi(key, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != key.size()) value.fail("expected a frame number as the key");
    out[frame] = value.string();
  }
  return out;
}

}  // namespace

FarmJob FarmJob::load(const std::string& directory) {
  const std::string path = directory + "/job.json";
  const JsonSource source(readInputFile(path, "farm job file", Limit::SceneFile), path);
  const JsonNode rootNode(source, source.root(), "");
  const nlohmann::json& j = rootNode.json();
  if (!j.is_object() || !j.contains("passforge_farm_job") || j["passforge_farm_job"] != 1)
    rootNode.fail("not a passforge farm job (passforge_farm_job: 1)");
  JsonObjectReader root(rootNode, "the farm job");
  FarmJob job;
  job.directory = directory;
  root.declareKnown({"passforge_farm_job"});
  job.passforge = root.require("passforge").string();
  job.scene = root.require("scene").string();
  const JsonNode frames = root.require("frames");
  job.frames = integers(frames);
  const JsonNode tiles = root.require("tiles");
  job.tiles = tiles.integer();
  job.overrides = strings(root.require("overrides"));
  job.resolution = root.require("resolution").string();
  job.samples = root.require("samples").integer();
  job.output = root.require("output").string();
  JsonObjectReader b(root.require("sbatch"), "sbatch");
  job.sbatch.partition = b.require("partition").string();
  job.sbatch.cpusPerTask = b.require("cpus_per_task").integer();
  job.sbatch.mem = b.require("mem").string();
  job.sbatch.time = b.require("time").string();
  job.sbatch.extra = strings(b.require("extra"));
  b.reportUnread();
  job.sceneHashes = stringsByFrame(root.require("scene_hashes"));
  const JsonNode submissions = root.require("submissions");
  submissions.expectArray("a list of submissions");
  for (size_t i = 0; i < submissions.size(); ++i) {
    JsonObjectReader s(submissions[i], "a submission");
    Submission sub;
    sub.renderJob = s.require("render_job").string();
    sub.renderTasks = integers(s.require("render_tasks"));
    sub.mergeJobs = stringsByFrame(s.require("merge_jobs"));
    s.reportUnread();
    job.submissions.push_back(std::move(sub));
  }
  root.reportUnread();
  if (job.tiles < 1 || job.tiles > kMaxFarmTiles)
    tiles.fail(fmt::format("tiles must be 1..{}", kMaxFarmTiles));
  if (job.frames.empty() || job.frames.size() > size_t(kMaxFramesInRange))
    frames.fail(fmt::format("frames must not be empty (and at most {})", kMaxFramesInRange));
  return job;
}

}  // namespace pf
