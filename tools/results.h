#pragma once
// The result files of a run, written so that nothing is ever half-written: each file goes to a
// temporary name first and is renamed into place; a scenario's folder DIR/NAME appears whole.
//   DIR/NAME/log.csv       one row per control sample (runner.h: log_columns())
//   DIR/NAME/summary.json  the summary figures, status and each expect bound with pass/fail
//   DIR/results.csv        one row per scenario of a batch

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/atomic_file.h"
#include "tools/runner.h"

namespace ltsim::tools {

// "ok", "failed" (the run went wrong) or "expect_failed" (an expect bound does not hold).
std::string run_status(const RunResult& result);

std::string summary_json(const RunResult& result);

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
std::string results_csv(const std::vector<RunResult>& results);

using sim::write_file_atomically;
// DIR/NAME with log.csv (when the run kept one) and summary.json, replacing an older DIR/NAME.
void write_run_folder(const std::filesystem::path& output_dir, const RunResult& result);

}  // namespace ltsim::tools
