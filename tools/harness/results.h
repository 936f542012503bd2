#pragma once
// The result files of a run, written so that nothing is ever half-written: each file goes to a
// temporary name first and is renamed into place; a scenario's folder DIR/NAME appears whole.
//   DIR/NAME/log.csv       one row per control sample (run_log.h: log_columns())
//   DIR/NAME/summary.json  the summary figures, status and each expect bound with pass/fail
//   DIR/results.csv        one row per scenario of a batch: its origin (scenario_file,
//                          variant_index), one column per swept key, the figures (RFC 4180)

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/files/atomic_file.h"
#include "tools/harness/runner.h"

namespace ltsim::tools {

// "ok", "failed" (the run went wrong) or "expect_failed" (an expect bound does not hold).
std::string run_status(const RunResult& result);

// A JSON string literal of `text`.
std::string json_string(const std::string& text);

std::string summary_json(const RunResult& result);
// summary_json on one line (its line ends and indents left out; a line end inside a string is
// written \n anyway): one line of DIR/summaries.jsonl, which a batch with --no-log writes
// instead of a folder per run.
std::string summary_json_line(const RunResult& result);
// The name a summary_json_line starts with ({"name": "NAME", ...); names are folder-safe, so
// never escaped), or "" when the line does not start so.
std::string summary_line_name(std::string_view line);
// Each line of a summaries.jsonl text with its run's name, in order: on_line(name, offset,
// length), the line end included. A line without its line end (never finished) or without a name
// is left out.
void for_each_summary_line(std::string_view text,
                           const std::function<void(std::string name, std::size_t offset, std::size_t length)>& on_line);
// Those lines by their names (the first of a name).
std::map<std::string, std::string> summary_lines_by_name(const std::string& text);

// A summary.json read back: the result as results_csv and results_table need it (name, status,
// failure reason, figures, expect bounds and values, MuJoCo's warnings; no log and no
// configuration) and the configuration hash it records. Nothing when the text is not a complete
// summary (not JSON, a figure or the hash missing).
struct SummaryFile {
  RunResult result;
  std::string configuration_sha256;
};
std::optional<SummaryFile> parse_summary_json(const std::string& text);
std::string log_csv(const RunResult& result);
// `swept_keys`: the columns of swept values, those of the whole batch so that its shards' files
// have the same columns; a result that does not sweep a key has an empty cell.
std::string results_csv(const std::vector<RunResult>& results, const std::vector<std::string>& swept_keys);

// The key paths that scenarios or results (anything with a sweep_point) sweep, in order of first
// appearance.
template <class T>
std::vector<std::string> swept_keys(const std::vector<T>& items) {
  std::vector<std::string> keys;
  for (const T& item : items) {
    for (const auto& entry : item.sweep_point) {
      if (std::find(keys.begin(), keys.end(), entry.first) == keys.end()) keys.push_back(entry.first);
    }
  }
  return keys;
}
// A variant's value of a swept key as results.csv writes it: a number in ltsim's number format,
// a word as it is; "" when the variant does not sweep the key.
std::string swept_value(const SweepPoint& point, const std::string& key_path);

using sim::write_file_atomically;
// DIR/NAME with log.csv (when the run kept one) and summary.json, replacing an older DIR/NAME.
void write_run_folder(const std::filesystem::path& output_dir, const RunResult& result);

}  // namespace ltsim::tools
