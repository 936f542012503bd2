#include "tools/harness/merge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tests/support/ltsim_process.h"
#include "tools/harness/results.h"
#include "tools/scenario/sweep.h"

namespace ltsim::tools {
namespace {

using testing::TemporaryFolder;
using testing::write_text;

TEST(IndexRanges, RunsOfConsecutiveIndicesBecomeRanges) {
  EXPECT_EQ(index_ranges({0, 1, 2, 5, 7, 8, 9}), "0-2, 5, 7-9");
  EXPECT_EQ(index_ranges({4}), "4");
  EXPECT_EQ(index_ranges({3, 4}), "3-4");
  EXPECT_EQ(index_ranges({}), "");
  // Beyond max_ranges: how many and their span.
  EXPECT_EQ(index_ranges({0, 1, 2, 5, 7, 8, 12}, 2), "0-2, 5, ... (7 in all, from 0 to 12)");
  EXPECT_EQ(index_ranges({0, 1, 2, 5}, 2), "0-2, 5");
  std::vector<std::size_t> every_other;
  for (std::size_t i = 1; i < 20000; i += 2) every_other.push_back(i);
  const std::string listed = index_ranges(every_other);
  EXPECT_EQ(listed.rfind("1, 3, 5, ", 0), 0u) << listed;
  EXPECT_NE(listed.find(", 39, ... (10000 in all, from 1 to 19999)"), std::string::npos) << listed;
}

// A batch of a.yaml, a 3 x 2 sweep, and b.yaml, a single scenario: 7 scenarios, as the sweep
// expansion orders them (the last key fastest).
std::vector<Scenario> batch_scenarios() {
  std::vector<Scenario> scenarios;
  for (std::size_t i = 0; i < 6; ++i) {
    Scenario s;
    s.source_file = "a.yaml";
    s.variant_index = i;
    s.variant_count = 6;
    s.sweep_point = {{"operator.F1_scale", std::to_string(i / 2 + 1)}, {"wall.preset", i % 2 ? "stiff500" : "soft10"}};
    s.name = variant_name("a", s.sweep_point);
    scenarios.push_back(s);
  }
  Scenario b;
  b.source_file = "b.yaml";
  b.name = "b";
  scenarios.push_back(b);
  return scenarios;
}

// Results with figures that differ per scenario, and a failure reason that needs CSV quoting;
// the scenario `rotating` (if any) with its rotational figures, as a controller.rotational run.
std::vector<RunResult> results_of(const std::vector<Scenario>& scenarios,
                                  std::optional<std::size_t> rotating = std::nullopt) {
  std::vector<RunResult> results;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    RunResult r = result_of(scenarios[i]);
    for (const std::string& figure : summary_figure_names()) r.figures[figure] = 0.25 * i + 1.0 / 3.0;
    if (rotating == i) {
      r.rotational = true;
      for (const std::string& figure : rotational_summary_figure_names()) r.figures[figure] = 0.5 * i + 0.125;
    }
    if (i == 3) {
      r.failed = true;
      r.failure_reason = "solver blew up at t = 0.2 s, \"qacc\" bad,\nstopped";
    }
    results.push_back(r);
  }
  return results;
}

class MergeTest : public ::testing::Test {
 protected:
  MergeTest() : folder_("merge") {}

  // Shard k of n as `ltsim batch --shard k/n` writes it.
  MergeInput shard(int k, int n) {
    const Shard selected{k, n};
    const std::vector<RunResult> results = select_shard(results_of(batch_, rotating_), selected);
    const std::string path = (folder_.path() / ("shard" + std::to_string(k) + ".csv")).string();
    write_text(path, results_csv(results, swept_keys(batch_)));
    return {path, batch_manifest(batch_, std::to_string(k) + "/" + std::to_string(n))};
  }

  std::string unsharded() const { return results_csv(results_of(batch_, rotating_), swept_keys(batch_)); }

  std::vector<Scenario> batch_ = batch_scenarios();
  std::optional<std::size_t> rotating_;
  TemporaryFolder folder_;
};

// merge_results with what it writes collected: the text when the merge is complete, else none.
struct Merged {
  MergeResult result;
  std::optional<std::string> csv;
};
Merged merge(const std::vector<MergeInput>& inputs, bool allow_partial) {
  Merged merged;
  std::string text;
  merged.result = merge_results(inputs, allow_partial, [&text](std::string_view piece) { text += piece; });
  if (merged.result.complete) merged.csv = std::move(text);
  return merged;
}

TEST_F(MergeTest, ShardsInAnyOrderGiveTheUnshardedFileByteForByte) {
  const Merged merged = merge({shard(3, 3), shard(1, 3), shard(2, 3)}, false);
  ASSERT_TRUE(merged.result.errors.empty()) << merged.result.errors.front().format();
  EXPECT_TRUE(merged.result.gaps.empty());
  ASSERT_TRUE(merged.csv);
  EXPECT_EQ(*merged.csv, unsharded());
  // The quoted failure reason survived reading and writing.
  EXPECT_NE(merged.csv->find("\"solver blew up at t = 0.2 s, \"\"qacc\"\" bad,\nstopped\""), std::string::npos);
}

// b.yaml (scenario 6, shard 1 of 3) rotates: only shard 1's table has the rotational figures,
// the merged one has them as ltsim batch writes them, empty in the other runs' rows.
TEST_F(MergeTest, ShardsWithAndWithoutARotatingRunGiveTheUnshardedFileByteForByte) {
  rotating_ = 6;
  const Merged merged = merge({shard(2, 3), shard(1, 3), shard(3, 3)}, false);
  ASSERT_TRUE(merged.result.errors.empty()) << merged.result.errors.front().format();
  ASSERT_TRUE(merged.csv);
  EXPECT_NE(merged.csv->find(rotational_summary_figure_names().front()), std::string::npos);
  EXPECT_EQ(*merged.csv, unsharded());
}

TEST_F(MergeTest, HeadersThatDifferInMoreThanTheRotationalFiguresAreRefused) {
  rotating_ = 6;
  MergeInput rotating = shard(1, 3);
  MergeInput other = shard(2, 3);
  std::string text = testing::read_text(other.csv_path);
  text.replace(text.find("peak_F2_N"), 9, "peak_F9_N");
  write_text(other.csv_path, text);
  const Merged merged = merge({rotating, other, shard(3, 3)}, false);
  ASSERT_FALSE(merged.result.errors.empty());
  EXPECT_NE(merged.result.errors.front().format().find("header differs"), std::string::npos);
}

TEST_F(MergeTest, MissingShardIsRefusedNamingTheVariantsItHeld) {
  // Shard 3 of 3 holds the batch's scenarios 2 and 5 (index mod 3 = 2): a.yaml's variants 2 and 5.
  const Merged merged = merge({shard(1, 3), shard(2, 3)}, false);
  EXPECT_TRUE(merged.result.errors.empty());
  EXPECT_FALSE(merged.csv);
  ASSERT_EQ(merged.result.gaps.size(), 1u);
  EXPECT_EQ(merged.result.gaps[0].file, "a.yaml");
  EXPECT_EQ(merged.result.gaps[0].message.rfind("missing variant indices 2, 5 of 6", 0), 0u) << merged.result.gaps[0].message;

  const Merged partial = merge({shard(1, 3), shard(2, 3)}, true);
  ASSERT_TRUE(partial.csv);
  EXPECT_EQ(partial.result.gaps.size(), 1u);  // still reported, as a warning
  const std::string whole = unsharded();
  EXPECT_EQ(std::count(partial.csv->begin(), partial.csv->end(), '\n'),
            std::count(whole.begin(), whole.end(), '\n') - 2);
}

TEST_F(MergeTest, TheSameShardTwiceIsRefusedNamingTheDuplicates) {
  // Shard 1 of 2 holds scenarios 0, 2, 4, 6: a.yaml's 0, 2, 4 and b.yaml's only one. Shard 2 is
  // missing too: a.yaml's 1, 3, 5.
  const MergeInput first = shard(1, 2);
  const Merged merged = merge({first, first}, false);
  EXPECT_FALSE(merged.csv);
  ASSERT_EQ(merged.result.gaps.size(), 3u);
  EXPECT_EQ(merged.result.gaps[0].message.rfind("missing variant indices 1, 3, 5 of 6", 0), 0u) << merged.result.gaps[0].message;
  EXPECT_EQ(merged.result.gaps[1].message.rfind("duplicate variant indices 0, 2, 4 of 6", 0), 0u) << merged.result.gaps[1].message;
  EXPECT_EQ(merged.result.gaps[2].file, "b.yaml");
  EXPECT_EQ(merged.result.gaps[2].message.rfind("duplicate variant indices 0 of 1", 0), 0u) << merged.result.gaps[2].message;
}

TEST_F(MergeTest, ShardsOfDifferentBatchesAreRefused) {
  MergeInput other = shard(2, 2);
  other.manifest.files.back().variant_count = 2;
  const Merged merged = merge({shard(1, 2), other}, false);
  ASSERT_EQ(merged.result.errors.size(), 1u);
  EXPECT_NE(merged.result.errors[0].format().find("a shard of another batch"), std::string::npos) << merged.result.errors[0].format();
  EXPECT_FALSE(merged.csv);
}

TEST_F(MergeTest, RowOfAVariantTheBatchDoesNotHaveIsAnErrorAtItsField) {
  MergeInput input = shard(1, 1);
  write_text(input.csv_path, "name,status,scenario_file,variant_index\nx,ok,a.yaml,6\n");
  const Merged merged = merge({input}, false);
  ASSERT_EQ(merged.result.errors.size(), 1u);
  EXPECT_EQ(merged.result.errors[0].format(),
            input.csv_path + ":2:13: error: variant_index: expected a variant index in 0..5, got '6'");
}

TEST_F(MergeTest, BatchJsonRoundTrips) {
  const BatchManifest manifest = batch_manifest(batch_, "2/3");
  const std::string path = (folder_.path() / "batch.json").string();
  write_text(path, batch_json(manifest));
  const Loaded<BatchManifest> loaded = load_batch_json(path);
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().format();
  EXPECT_EQ(loaded.value->shard, "2/3");
  ASSERT_EQ(loaded.value->files.size(), 2u);
  EXPECT_EQ(loaded.value->files[0].scenario_file, "a.yaml");
  EXPECT_EQ(loaded.value->files[0].variant_count, 6u);
  EXPECT_EQ(loaded.value->files[1].variant_count, 1u);
}

// batch.json is read with the one YAML reader (JSON is YAML): every problem is reported at once,
// each at its FILE:LINE:COL and key path. The columns are those of the text below (1-based).
TEST_F(MergeTest, BadBatchJsonNamesEachProblemAtItsPlaceAndKey) {
  const std::string path = (folder_.path() / "batch.json").string();
  write_text(path,
             "{\"shard\": \"2-3\",\n"
             " \"files\": [{\"scenario_file\": \"a.yaml\", \"variant_count\": 0},\n"
             "           {\"scenario_fil\": \"b.yaml\", \"variant_count\": 1}]}\n");
  const Loaded<BatchManifest> loaded = load_batch_json(path);
  ASSERT_FALSE(loaded.ok());
  std::vector<std::string> errors;
  for (const InputError& error : loaded.errors) errors.push_back(error.format());
  const auto has = [&errors](const std::string& start) {
    return std::any_of(errors.begin(), errors.end(), [&start](const std::string& e) { return e.rfind(start, 0) == 0; });
  };
  std::string all;
  for (const std::string& e : errors) all += e + "\n";
  EXPECT_TRUE(has(path + ":1:11: error: shard: expected K/N")) << all;
  EXPECT_TRUE(has(path + ":2:57: error: files[0].variant_count: must be >= 1")) << all;
  EXPECT_TRUE(has(path + ":3:13: error: files[1].scenario_fil: unknown key 'scenario_fil' (did you mean 'scenario_file'?)"))
      << all;
  EXPECT_TRUE(has(path + ":3:12: error: files[1].scenario_file: missing required key 'scenario_file'")) << all;
  EXPECT_EQ(errors.size(), 4u) << all;
}

TEST_F(MergeTest, BatchJsonOfAnotherShapeSaysWhatItExpects) {
  const std::string path = (folder_.path() / "batch.json").string();
  write_text(path, "[1, 2]\n");
  Loaded<BatchManifest> loaded = load_batch_json(path);
  ASSERT_EQ(loaded.errors.size(), 1u);
  EXPECT_EQ(loaded.errors[0].format().rfind(path + ":1:1: error: expected an object {\"shard\"", 0), 0u)
      << loaded.errors[0].format();
  write_text(path, "{\"shard\": \"1/1\", \"files\": {\"a.yaml\": 1}}\n");
  loaded = load_batch_json(path);
  ASSERT_EQ(loaded.errors.size(), 1u);
  EXPECT_EQ(loaded.errors[0].format().rfind(path + ":1:27: error: files: expected a list", 0), 0u)
      << loaded.errors[0].format();
  write_text(path, "{\"files\": []}\n");
  loaded = load_batch_json(path);
  ASSERT_EQ(loaded.errors.size(), 1u);
  EXPECT_EQ(loaded.errors[0].format(), path + ":1:1: error: shard: missing required key 'shard'");
}

// The lines are found by name in the shards' files and written in the merged order: the first
// line of a name wins, a last line without its end is not a line, a name no file has stops the
// writing with an error, and so does a file that cannot be read.
TEST(MergeSummaryLines, WritesEachNamesFirstLineInTheMergedOrder) {
  TemporaryFolder folder("merge_summary_lines");
  const std::string a = (folder.path() / "a.jsonl").string();
  const std::string b = (folder.path() / "b.jsonl").string();
  write_text(a, "{\"name\": \"v0\", \"x\": 1}\n{\"name\": \"v2\", \"x\": 3}\n{\"name\": \"v0\", \"x\": 9}\n");
  write_text(b, "{\"name\": \"v1\", \"x\": 2}\n{\"name\": \"v3\", \"x\": 4}");
  std::string out;
  const auto append = [&out](std::string_view line) { out += line; };
  EXPECT_TRUE(merge_summary_lines({a, b}, {"v0", "v1", "v2"}, append).empty());
  EXPECT_EQ(out, "{\"name\": \"v0\", \"x\": 1}\n{\"name\": \"v1\", \"x\": 2}\n{\"name\": \"v2\", \"x\": 3}\n");
  out.clear();
  const std::vector<InputError> missing = merge_summary_lines({a, b}, {"v2", "v3"}, append);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0].message, "no summaries.jsonl line for 'v3', which a results.csv has");
  EXPECT_EQ(out, "{\"name\": \"v2\", \"x\": 3}\n");  // written before the error: the caller discards it
  const std::vector<InputError> unreadable =
      merge_summary_lines({a, (folder.path() / "none.jsonl").string()}, {"v0"}, append);
  ASSERT_EQ(unreadable.size(), 1u);
  EXPECT_EQ(unreadable[0].file, (folder.path() / "none.jsonl").string());
  EXPECT_NE(unreadable[0].message.find("ltsim batch --summaries-jsonl writes summaries.jsonl"), std::string::npos);
}

}  // namespace
}  // namespace ltsim::tools
