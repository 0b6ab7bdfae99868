// Farm job folders: the task layout, the scripts, job.json, and what a (re)submission plans
// from the files on disk and the queue.
#include <gtest/gtest.h>

#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "core/error.h"
#include "farm/farm_job.h"
#include "farm/farm_plan.h"
#include "support/temp_dir.h"

namespace pf {
namespace {

FarmJob threeFramesTwoTiles(const std::string& dir = "/jobs/shot") {
  FarmJob job;
  job.directory = dir;
  job.passforge = "/opt/pf/bin/passforge";
  job.scene = "/show/shot 010.json";
  job.frames = {1001, 1002, 1003};
  job.tiles = 2;
  job.output = dir + "/frames/shot.####.exr";
  job.sbatch.partition = "render";
  job.sbatch.cpusPerTask = 8;
  job.sbatch.extra = {"--account=show", "--qos=low"};
  return job;
}

TEST(FarmJob, TasksAreFrameMajorThenTile) {
  const FarmJob job = threeFramesTwoTiles();
  EXPECT_EQ(job.taskCount(), 6);
  EXPECT_EQ(job.task(0).frame, 1001);
  EXPECT_EQ(job.task(0).tile, 0);
  EXPECT_EQ(job.task(3).frame, 1002);
  EXPECT_EQ(job.task(3).tile, 1);
  EXPECT_EQ(job.task(5).frame, 1003);
  EXPECT_THROW(job.task(6), InputError);
  EXPECT_THROW(job.task(-1), InputError);
  EXPECT_EQ(job.framePath(1002), "/jobs/shot/frames/shot.1002.exr");
  EXPECT_EQ(job.tilePath(1002, 1), "/jobs/shot/tiles/1002/tile1of2.exr");
}

TEST(FarmJob, ScriptsRunPassforgeOnTheFolderWithTheStudiosOptions) {
  const FarmJob job = threeFramesTwoTiles();
  const std::string render = job.renderScript();
  EXPECT_EQ(render.rfind("#!/bin/bash\n", 0), 0u);
  for (const char* line :
       {"#SBATCH --partition=render\n", "#SBATCH --cpus-per-task=8\n", "#SBATCH --account=show\n",
        "#SBATCH --qos=low\n", "#SBATCH --output=/jobs/shot/logs/render-%A_%a.log\n",
        "exec /opt/pf/bin/passforge farm task /jobs/shot \"$SLURM_ARRAY_TASK_ID\"\n"})
    EXPECT_NE(render.find(line), std::string::npos) << line << " in\n" << render;
  EXPECT_EQ(render.find("--mem"), std::string::npos);  // not given, not written
  EXPECT_NE(job.mergeScript().find("exec /opt/pf/bin/passforge farm merge /jobs/shot \"$1\"\n"),
            std::string::npos);
}

TEST(FarmJob, ShellQuotingAndArrayLists) {
  EXPECT_EQ(shellQuote("/a/b.exr"), "/a/b.exr");
  EXPECT_EQ(shellQuote("shot 010"), "'shot 010'");
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuote(""), "''");
  EXPECT_EQ(arrayList({0, 1, 2, 3, 4, 5}), "0-5");
  EXPECT_EQ(arrayList({7, 3, 0, 8, 9, 3}), "0,3,7-9");
  EXPECT_EQ(arrayList({4}), "4");
}

TEST(FarmJob, JobJsonRoundTrips) {
  test::TempDir dir("pf-farm-");
  FarmJob job = threeFramesTwoTiles(dir.path());
  job.overrides = {"options.samples=2"};
  job.sceneHashes[1001] = "00000000deadbeef";
  job.submissions.push_back({"41", {0, 1, 2, 3, 4, 5}, {{1001, "42"}, {1002, "43"}}});
  job.save();
  const FarmJob back = FarmJob::load(dir.path());
  EXPECT_EQ(back.frames, job.frames);
  EXPECT_EQ(back.tiles, 2);
  EXPECT_EQ(back.scene, job.scene);
  EXPECT_EQ(back.overrides, job.overrides);
  EXPECT_EQ(back.sbatch.extra, job.sbatch.extra);
  EXPECT_EQ(back.sceneHashes.at(1001), "00000000deadbeef");
  ASSERT_EQ(back.submissions.size(), 1u);
  EXPECT_EQ(back.submissions[0].mergeJobs.at(1002), "43");
  EXPECT_THROW(FarmJob::load(dir.path().string() + "/missing"), InputError);
}

// job.json of `job` with `from` replaced by `to`; returns the 1-based line and column where
// `to` starts, for the expected location.
std::pair<int, int> editJobJson(const FarmJob& job, const std::string& from,
                                const std::string& to) {
  job.save();
  const std::string path = job.directory + "/job.json";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in " << s;
  s.replace(at, from.size(), to);
  std::ofstream(path) << s;
  const int line = 1 + static_cast<int>(std::count(s.begin(), s.begin() + long(at), '\n'));
  const size_t lineStart = s.rfind('\n', at);
  return {line, static_cast<int>(at - (lineStart == std::string::npos ? 0 : lineStart + 1)) + 1};
}

std::string loadError(const std::string& dir) {
  try {
    FarmJob::load(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FarmJob, JobJsonErrorsHaveFileLineAndColumn) {
  test::TempDir dir("pf-farm-");
  const FarmJob job = threeFramesTwoTiles(dir.path());
  const std::string path = job.directory + "/job.json";
  auto [line, column] = editJobJson(job, "\"tiles\": 2", "\"tiles\": \"2\"");
  EXPECT_EQ(loadError(dir.path()),
            fmt::format("{}:{}:{}: at /tiles: expected an integer, got \"2\"", path, line, column));
  std::tie(line, column) = editJobJson(job, "\"tiles\": 2", "\"tilse\": 2, \"tiles\": 2");
  EXPECT_EQ(loadError(dir.path()),
            fmt::format("{}:{}:{}: at /tilse: unknown key \"tilse\" in the farm job (did you "
                        "mean \"tiles\"?)",
                        path, line, column));
  std::tie(line, column) = editJobJson(job, "\"mem\": \"\"", "\"mme\": \"\"");
  EXPECT_EQ(loadError(dir.path()),
            fmt::format("{}:{}:{}: at /sbatch/mme: unknown key \"mme\" in sbatch (did you mean "
                        "\"mem\"?)",
                        path, line, column));
  editJobJson(job, "\"passforge_farm_job\": 1", "\"passforge_farm_job\": \"x\"");
  EXPECT_EQ(loadError(dir.path()), path + ":1:1: not a passforge farm job (passforge_farm_job: 1)");
}

TEST(FarmPlan, AFreshJobSubmitsEveryTaskAndAMergePerFrame) {
  const FarmJob job = threeFramesTwoTiles();
  const FarmPlan plan = planSubmission(job, {}, [](const std::string&) { return false; });
  EXPECT_EQ(plan.renderTasks, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(plan.merges.size(), 3u);
  EXPECT_TRUE(plan.merges.at(1002).empty());
  EXPECT_TRUE(plan.staleMerges.empty());
}

TEST(FarmPlan, ResumeSubmitsOnlyWhatIsMissing) {
  FarmJob job = threeFramesTwoTiles();
  job.submissions.push_back({"41", {0, 1, 2, 3, 4, 5}, {{1001, "42"}, {1002, "43"}, {1003, "44"}}});
  // Frame 1001 is merged; 1002 has tile 0 on disk, tile 1 cancelled, its merge stuck in the
  // queue; 1003's tile 0 still runs, tile 1 is on disk, its merge pending.
  const std::set<std::string> onDisk{job.framePath(1001), job.tilePath(1002, 0),
                                     job.tilePath(1003, 1)};
  const QueueStates queue{{"41_4", "RUNNING"}, {"43", "PENDING"}, {"44", "PENDING"}};
  const FarmPlan plan =
      planSubmission(job, queue, [&](const std::string& p) { return onDisk.count(p) > 0; });
  EXPECT_EQ(plan.renderTasks, std::vector<int>{3});
  ASSERT_EQ(plan.merges.size(), 1u);
  EXPECT_TRUE(plan.merges.at(1002).empty());
  EXPECT_EQ(plan.staleMerges, std::vector<std::string>{"43"});

  const std::vector<FrameState> states =
      frameStates(job, queue, [&](const std::string& p) { return onDisk.count(p) > 0; });
  ASSERT_EQ(states.size(), 3u);
  EXPECT_EQ(states[0].state, "done");
  EXPECT_EQ(states[0].tilesDone, 2);
  EXPECT_EQ(states[1].state, "pending");  // only its stuck merge is queued
  EXPECT_EQ(states[1].tilesDone, 1);
  EXPECT_EQ(states[2].state, "running");
  EXPECT_EQ(submittedJobs(job), (std::vector<std::string>{"41", "42", "43", "44"}));
}

TEST(FarmPlan, AFrameWithNothingQueuedAndTilesMissingIsFailedAndResubmitted) {
  FarmJob job = threeFramesTwoTiles();
  job.frames = {1001};
  job.submissions.push_back({"41", {0, 1}, {{1001, "42"}}});
  const auto nothing = [](const std::string&) { return false; };
  EXPECT_EQ(frameStates(job, {}, nothing)[0].state, "failed");
  const FarmPlan plan = planSubmission(job, {}, nothing);
  EXPECT_EQ(plan.renderTasks, (std::vector<int>{0, 1}));
  EXPECT_EQ(plan.merges.count(1001), 1u);
  // One tile per frame: the task writes the frame, no merge.
  job.tiles = 1;
  const FarmPlan single = planSubmission(job, {}, nothing);
  EXPECT_EQ(single.renderTasks, std::vector<int>{0});
  EXPECT_TRUE(single.merges.empty());
}

}  // namespace
}  // namespace pf
