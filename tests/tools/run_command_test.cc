// ltsim run / batch / merge, run as the user runs them.

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <vector>
#include <string>

#include <gtest/gtest.h>

#include "tests/tools/ltsim_process.h"

namespace ltsim::tools {
namespace {

using testing::ltsim_command;
using testing::read_text;
using testing::run_ltsim;
using testing::run_shell;
using testing::TemporaryFolder;
using testing::write_text;

// A short crash: 30 N on the handle from 0.1 s, the wall 10 mm ahead along the tool.
std::string crash_yaml(const std::string& name, const std::string& extra = "",
                       const std::string& peak_F2_max_N = "100000") {
  return "name: " + name + R"(
duration: 0.6
wall: {preset: stiff500, distance_mm: 10, direction: [0, 0, 1]}
controller: {type: fmod}
safety_zone: {ctrldir: [0, 0, 1]}
operator:
  F1: [{t: 0.1, force: [0, 0, 30]}]
f_switch: [{t: 0.05, on: true}]
expect: {peak_F2_N: {max: )" + peak_F2_max_N + "}}\n" + extra;
}

TEST(RunCommand, WritesLogSummaryAndResults) {
  TemporaryFolder folder("run");
  write_text(folder.path() / "crash.yaml", crash_yaml("crash"));
  const auto result = run_ltsim("run " + (folder.path() / "crash.yaml").string() + " -o " + (folder.path() / "out").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string log = read_text(folder.path() / "out" / "crash" / "log.csv");
  // Header plus one row per control sample from t = 0 to 0.6 s: 0.6 / 0.004 + 1 = 151 rows.
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1 + 151);
  EXPECT_EQ(log.rfind("t_s,f_switch,F1x_N", 0), 0u);
  const std::string summary = read_text(folder.path() / "out" / "crash" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"ok\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"peak_F2_N\""), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(folder.path() / "out" / "results.csv"));
  // Nothing temporary left behind.
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder.path() / "out")) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST(RunCommand, FailedExpectBoundExitsOne) {
  TemporaryFolder folder("expect");
  write_text(folder.path() / "crash.yaml", crash_yaml("crash", "", "0.001"));
  const auto result = run_ltsim("run " + (folder.path() / "crash.yaml").string() + " -o " + (folder.path() / "out").string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("expect peak_F2_N"), std::string::npos) << result.output;
  EXPECT_NE(read_text(folder.path() / "out" / "crash" / "summary.json").find("\"pass\": false"), std::string::npos);
}

TEST(RunCommand, BadScenarioIsRefusedBeforeAnythingRuns) {
  TemporaryFolder folder("bad");
  write_text(folder.path() / "bad.yaml", "name: bad\nduration: 1\nwall: {stifness_N_per_mm: 10}\n");
  const auto result = run_ltsim("run " + (folder.path() / "bad.yaml").string() + " -o " + (folder.path() / "out").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("bad.yaml:3:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("stiffness_N_per_mm"), std::string::npos) << result.output;  // did you mean
  EXPECT_FALSE(std::filesystem::exists(folder.path() / "out" / "bad"));
}

TEST(RunCommand, ANameTooLongForItsStagingFolderIsRefusedAtLoad) {
  TemporaryFolder folder("long_name");
  // 221 = NAME_MAX (255) - 1 - the longest staging suffix .tmp-PID-N (33).
  const std::string longest(221, 'n');
  write_text(folder.path() / "a.yaml", crash_yaml(longest));
  write_text(folder.path() / "b.yaml", crash_yaml(longest + "n"));
  const std::string out = " --no-log -o " + (folder.path() / "out").string();
  const auto refused = run_ltsim("run " + (folder.path() / "b.yaml").string() + out);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("b.yaml:1:7: error: name: '" + longest + "n' is longer than 221 characters"),
            std::string::npos)
      << refused.output;
  const auto accepted = run_ltsim("run " + (folder.path() / "a.yaml").string() + out);
  EXPECT_EQ(accepted.exit_code, 0) << accepted.output;
  EXPECT_TRUE(std::filesystem::exists(folder.path() / "out" / longest / "summary.json"));
}

TEST(RunCommand, RunThatBlowsUpIsReportedAsFailedWithTimeAndReason) {
  TemporaryFolder folder("blowup");
  // 1e300 N on the tool: the accelerations overflow and MuJoCo flags bad qacc.
  write_text(folder.path() / "blowup.yaml", R"(name: blowup
duration: 0.5
controller: {type: impedance}
disturbance:
  F2: [{t: 0.2, force: [1e300, 0, 0]}]
)");
  const auto result = run_ltsim("run " + (folder.path() / "blowup.yaml").string() + " -o " + (folder.path() / "out").string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  const std::string summary = read_text(folder.path() / "out" / "blowup" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("at t = 0.2"), std::string::npos) << summary;
}

// MuJoCo's warning goes to the summary and to stderr, not to MUJOCO_LOG.TXT in the working folder;
// the summary's record is the run's own, whatever the number of workers.
TEST(RunCommand, MujocoWarningsGoToTheSummaryAndStderrNotToALogFile) {
  TemporaryFolder folder("mujoco_warning");
  const std::string blowup = R"(duration: 0.5
controller: {type: impedance}
disturbance:
  F2: [{t: 0.2, force: [1e300, 0, 0]}]
)";
  write_text(folder.path() / "a.yaml", "name: blowup_a\n" + blowup);
  write_text(folder.path() / "b.yaml", "name: blowup_b\n" + blowup);
  write_text(folder.path() / "c.yaml", crash_yaml("quiet"));
  const auto run_in_folder = [&](const std::string& jobs) {
    return run_shell("cd " + folder.path().string() + " && " +
                     ltsim_command("batch . --no-log -j " + jobs + " -o out" + jobs));
  };
  const auto one = run_in_folder("1");
  EXPECT_EQ(one.exit_code, 1) << one.output;
  EXPECT_FALSE(std::filesystem::exists(folder.path() / "MUJOCO_LOG.TXT"));
  EXPECT_NE(one.output.find("ltsim: MuJoCo warning (blowup_a): "), std::string::npos) << one.output;
  const std::string summary = read_text(folder.path() / "out1" / "blowup_a" / "summary.json");
  EXPECT_NE(summary.find("\"mujoco_warnings\": [\"BADQACC: bad number in qacc (1 time"), std::string::npos)
      << summary;
  EXPECT_NE(read_text(folder.path() / "out1" / "quiet" / "summary.json").find("\"mujoco_warnings\": []"),
            std::string::npos);
  EXPECT_EQ(run_in_folder("3").exit_code, 1);
  for (const char* name : {"blowup_a", "blowup_b", "quiet"}) {
    const auto warnings = [&](const std::string& out) {
      const std::string text = read_text(folder.path() / out / name / "summary.json");
      const std::size_t start = text.find("\"mujoco_warnings\"");
      return text.substr(start, text.find('\n', start) - start);
    };
    EXPECT_EQ(warnings("out1"), warnings("out3")) << name;
  }
}

TEST(BatchCommand, BadFileIsReportedAndTheOthersStillRun) {
  TemporaryFolder folder("batch_bad");
  write_text(folder.path() / "a.yaml", crash_yaml("a"));
  write_text(folder.path() / "b.yaml", "name: b\nduration: -1\n");
  const auto result = run_ltsim("batch " + folder.path().string() + " -j 2 -o " + (folder.path() / "out").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("b.yaml:2:"), std::string::npos) << result.output;
  EXPECT_TRUE(std::filesystem::exists(folder.path() / "out" / "a" / "summary.json"));
  const std::string table = read_text(folder.path() / "out" / "results.csv");
  EXPECT_NE(table.find("\na,ok,"), std::string::npos) << table;
}

// Same scenario, same seed: byte-identical logs whatever -j is (noise on, so the seed matters).
TEST(BatchCommand, ResultsDoNotDependOnTheNumberOfWorkers) {
  TemporaryFolder folder("batch_j");
  for (const char* name : {"a", "b", "c"}) {
    write_text(folder.path() / (std::string(name) + ".yaml"),
               crash_yaml(name, "sensors: {noise_N: 0.3, deadband_N: 0.5}\nseed: 3\n"));
  }
  ASSERT_EQ(run_ltsim("batch " + folder.path().string() + " -j 1 -o " + (folder.path() / "j1").string()).exit_code, 0);
  ASSERT_EQ(run_ltsim("batch " + folder.path().string() + " -j 2 -o " + (folder.path() / "j2").string()).exit_code, 0);
  for (const char* name : {"a", "b", "c"}) {
    const std::string log1 = read_text(folder.path() / "j1" / name / "log.csv");
    EXPECT_FALSE(log1.empty());
    EXPECT_EQ(log1, read_text(folder.path() / "j2" / name / "log.csv")) << name;
  }
}

TEST(BatchCommand, ShardsPartitionASweepAndMergeJoinsThem) {
  TemporaryFolder folder("shard");
  write_text(folder.path() / "s.yaml", crash_yaml("s", "sweep: {operator.F1_scale: [0.5, 1, 1.5]}\n"));
  const std::string file = (folder.path() / "s.yaml").string();
  ASSERT_EQ(run_ltsim("batch " + file + " --shard 1/2 -o " + (folder.path() / "k1").string()).exit_code, 0);
  ASSERT_EQ(run_ltsim("batch " + file + " --shard 2/2 -o " + (folder.path() / "k2").string()).exit_code, 0);
  const auto merged = run_ltsim("merge " + (folder.path() / "k1" / "results.csv").string() + " " +
                                (folder.path() / "k2" / "results.csv").string() + " -o " +
                                (folder.path() / "all.csv").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  const std::string all = read_text(folder.path() / "all.csv");
  EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), 1 + 3) << all;
  EXPECT_EQ(run_ltsim("batch " + file + " --shard 3/2").exit_code, 2);
}

// results.csv without the columns that time the run on this machine (wall_s, realtime_factor),
// the only ones two runs of the same scenarios may differ in.
std::string without_timing_columns(const std::string& table) {
  std::istringstream in(table);
  std::vector<std::string> names;  // from the header, the first line
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::stringstream fields(line);
    std::size_t i = 0;
    for (std::string field; std::getline(fields, field, ','); ++i) {
      if (names.size() <= i) names.push_back(field);
      if (names[i] != "wall_s" && names[i] != "realtime_factor") out += field + ",";
    }
    out += "\n";
  }
  return out;
}

TEST(ResumeOption, FinishesAPartialBatchAndGivesTheResultsOfAFullRun) {
  TemporaryFolder folder("resume");
  write_text(folder.path() / "s.yaml", crash_yaml("s", "sweep: {operator.F1_scale: [0.5, 1, 1.5], seed: [1, 2]}\n"));
  const std::string file = (folder.path() / "s.yaml").string();
  ASSERT_EQ(run_ltsim("batch " + file + " -j 2 -o " + (folder.path() / "full").string()).exit_code, 0);
  const std::string partial = (folder.path() / "partial").string();
  // A batch stopped part way: one shard's variants done, one of them since lost.
  ASSERT_EQ(run_ltsim("batch " + file + " --shard 1/2 -o " + partial).exit_code, 0);
  std::filesystem::remove_all(folder.path() / "partial" / "s__operator.F1_scale=0.5__seed=1");
  const auto kept_summary = folder.path() / "partial" / "s__operator.F1_scale=1__seed=1" / "summary.json";
  const std::string kept_text = read_text(kept_summary);
  const auto resumed = run_ltsim("batch " + file + " -j 2 --resume -o " + partial);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("ltsim: --resume: 2 kept, 4 to run"), std::string::npos) << resumed.output;
  EXPECT_EQ(read_text(kept_summary), kept_text);  // kept, not run again
  const std::string full_table = read_text(folder.path() / "full" / "results.csv");
  const std::string resumed_table = read_text(folder.path() / "partial" / "results.csv");
  EXPECT_EQ(std::count(full_table.begin(), full_table.end(), '\n'), 1 + 6) << full_table;
  EXPECT_EQ(without_timing_columns(resumed_table), without_timing_columns(full_table));
  for (const auto& entry : std::filesystem::directory_iterator(folder.path() / "full")) {
    if (!entry.is_directory()) continue;
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(read_text(entry.path() / "log.csv"), read_text(folder.path() / "partial" / name / "log.csv")) << name;
  }
  const auto again = run_ltsim("run " + file + " --resume -o " + partial);
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("ltsim: --resume: 6 kept, 0 to run"), std::string::npos) << again.output;
  EXPECT_EQ(read_text(folder.path() / "partial" / "results.csv"), resumed_table);
}

TEST(ResumeOption, RunsAgainWhatTheConfigurationNoLongerMatches) {
  TemporaryFolder folder("resume_changed");
  write_text(folder.path() / "a.yaml", crash_yaml("a"));
  write_text(folder.path() / "b.yaml", crash_yaml("b"));
  const std::string out = " -o " + (folder.path() / "out").string();
  ASSERT_EQ(run_ltsim("batch " + folder.path().string() + out).exit_code, 0);
  // An explicit default is the same configuration; another value is not.
  write_text(folder.path() / "a.yaml", crash_yaml("a", "timing: {Ts: 0.004}\n"));
  write_text(folder.path() / "b.yaml", crash_yaml("b", "timing: {delay_samples: 2}\n"));
  auto result = run_ltsim("batch " + folder.path().string() + " --resume" + out);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("ltsim: --resume: 1 kept, 1 to run"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("] b ok"), std::string::npos) << result.output;
  // A summary without log.csv is not complete while logs are kept.
  std::filesystem::remove(folder.path() / "out" / "a" / "log.csv");
  result = run_ltsim("batch " + folder.path().string() + " --resume" + out);
  EXPECT_NE(result.output.find("ltsim: --resume: 1 kept, 1 to run"), std::string::npos) << result.output;
  EXPECT_TRUE(std::filesystem::exists(folder.path() / "out" / "a" / "log.csv"));
}

}  // namespace
}  // namespace ltsim::tools
