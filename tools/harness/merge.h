#pragma once
// Joining the results of a batch's shards (`ltsim merge`). Every batch writes DIR/batch.json
// beside DIR/results.csv: its shard and the scenario files of the whole batch (before sharding),
// each with its variant count. From these merge knows the rows the shards must hold together:
// variant 0..count-1 of each file, each once. It writes them in the unsharded batch's order
// (file order, then variant index), so the merged results.csv is the unsharded batch's.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tools/scenario/scenario.h"
#include "tools/scenario/scenario_loader.h"

namespace ltsim::tools {

struct BatchFile {
  std::string scenario_file;  // as given to the batch (Scenario::source_file)
  std::size_t variant_count = 1;
};

struct BatchManifest {
  std::string shard = "1/1";  // K/N
  std::vector<BatchFile> files;
};

// The files of `scenarios`, the whole batch's expanded list before sharding, in order.
BatchManifest batch_manifest(const std::vector<Scenario>& scenarios, const std::string& shard);
std::string batch_json(const BatchManifest& manifest);
Loaded<BatchManifest> load_batch_json(const std::string& path);

// Sorted indices as ranges, "0-2, 5, 7-9".
std::string index_ranges(const std::vector<std::size_t>& sorted_indices);

struct MergeInput {
  std::string csv_path;  // a shard's results.csv
  BatchManifest manifest;  // its batch.json
};

struct MergeResult {
  std::optional<std::string> csv;  // the merged results.csv, when it may be written
  // Bad input: unreadable or malformed CSV or batch.json, shards of different batches or with
  // different headers, a row of no file or variant of the batch; each at its FILE:LINE:COL.
  std::vector<InputError> errors;
  // Missing and duplicate variants, one per scenario file and kind, naming the indices as ranges.
  std::vector<InputError> gaps;
  std::vector<std::string> names;  // the merged rows' names, in their order
};

// The merged file is written when there are no errors, and no gaps unless `allow_partial` (then a
// duplicate's first row is kept).
MergeResult merge_results(const std::vector<MergeInput>& inputs, bool allow_partial);

// The shards' summaries.jsonl files (ltsim batch --summaries-jsonl) joined as their merged
// results.csv rows are, `names` in order: one line per name handed to `write` (the lines are read
// again from the files, never held together), or the error for a file that cannot be read or for
// the first name no file has, which stops the writing.
std::vector<InputError> merge_summary_lines(const std::vector<std::string>& jsonl_paths,
                                            const std::vector<std::string>& names,
                                            const std::function<void(std::string_view)>& write);

}  // namespace ltsim::tools
