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

// Sorted indices as ranges, "0-2, 5, 7-9"; after max_ranges of them the count and the span instead
// of the rest, "0-2, 5, ... (9 in all, from 0 to 12)": a lost shard of a big sweep (every Nth
// index) would otherwise be a message of megabytes.
constexpr std::size_t kMaxListedRanges = 20;
std::string index_ranges(const std::vector<std::size_t>& sorted_indices, std::size_t max_ranges = kMaxListedRanges);

struct MergeInput {
  std::string csv_path;  // a shard's results.csv
  BatchManifest manifest;  // its batch.json
};

struct MergeResult {
  // Bad input: unreadable or malformed CSV or batch.json, shards of different batches or with
  // different headers, a row of no file or variant of the batch; each at its FILE:LINE:COL.
  // Found before anything is written.
  std::vector<InputError> errors;
  // Missing and duplicate variants, one per scenario file and kind, naming the indices as ranges.
  std::vector<InputError> gaps;
  std::vector<std::string> names;  // the merged rows' names, in their order
  // What went through `write` is the merged file: no errors, and no gaps unless allow_partial.
  bool complete = false;
};

// Writes the merged results.csv piece by piece through `write` (the rows are never held as
// fields: only the shards' texts and a place per row), after every input was read and checked:
// with errors, nothing. The caller keeps what was written only when the result is complete
// (allow_partial: a duplicate's first row is kept, a missing variant has no row).
MergeResult merge_results(const std::vector<MergeInput>& inputs, bool allow_partial,
                          const std::function<void(std::string_view)>& write);

// The shards' summaries.jsonl files (ltsim batch --summaries-jsonl) joined as their merged
// results.csv rows are, `names` in order: one line per name handed to `write` (the lines are read
// again from the files, never held together), or the error for a file that cannot be read or for
// the first name no file has, which stops the writing.
std::vector<InputError> merge_summary_lines(const std::vector<std::string>& jsonl_paths,
                                            const std::vector<std::string>& names,
                                            const std::function<void(std::string_view)>& write);

}  // namespace ltsim::tools
