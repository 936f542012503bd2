#include "tools/results.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "tools/csv_table.h"
#include "tools/version.h"

namespace ltsim::tools {
namespace {

// Ten significant digits, the text of printf's %.10g: std::to_chars is specified to give it and
// is about three times faster, which matters for log.csv. NaN and infinities are "null".
void append_number(std::string* out, double value) {
  if (!std::isfinite(value)) {
    *out += "null";
    return;
  }
  char buffer[32];
  const std::to_chars_result end =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::general, 10);
  out->append(buffer, end.ptr);
}

std::string number(double value) {
  std::string out;
  append_number(&out, value);
  return out;
}

}  // namespace

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string run_status(const RunResult& result) {
  if (result.failed) return "failed";
  return result.expectations_pass() ? "ok" : "expect_failed";
}

std::string summary_json(const RunResult& result) {
  std::string out = "{\n  \"name\": " + json_string(result.name) + ",\n";
  out += "  \"status\": " + json_string(run_status(result)) + ",\n";
  if (result.failed) out += "  \"failure_reason\": " + json_string(result.failure_reason) + ",\n";
  // What made this result: enough to find the scenario and build it again.
  const BuildInfo& build = build_info();
  out += "  \"provenance\": {\n";
  out += "    \"ltsim_version\": " + json_string(build.ltsim_version) + ",\n";
  out += "    \"git_commit\": " + json_string(build.git_commit) + ",\n";
  out += "    \"mujoco_version\": " + json_string(build.mujoco_version) + ",\n";
  out += "    \"scenario_file\": " + json_string(result.scenario_file) + ",\n";
  // "scenario_sha256" goes here: the file's SHA-256 from issue 13's branch (h_io), at its merge.
  out += "    \"variant_index\": " + std::to_string(result.variant_index) + "\n  },\n";
  // Figures in the documented order.
  for (const std::string& figure : summary_figure_names()) {
    out += "  " + json_string(figure) + ": " + number(result.figures.at(figure)) + ",\n";
  }
  out += "  \"expect\": [";
  for (std::size_t i = 0; i < result.expectations.size(); ++i) {
    const ExpectResult& e = result.expectations[i];
    out += i ? ",\n    {" : "\n    {";
    out += "\"figure\": " + json_string(e.bound.figure);
    if (e.bound.min) out += ", \"min\": " + number(*e.bound.min);
    if (e.bound.max) out += ", \"max\": " + number(*e.bound.max);
    out += ", \"value\": " + number(e.value) + ", \"pass\": " + (e.pass ? "true" : "false") + "}";
  }
  out += result.expectations.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

std::string log_csv(const RunResult& result) {
  std::string out;
  const std::vector<std::string>& columns = log_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) out += (i ? "," : "") + columns[i];
  out += '\n';
  for (const std::vector<double>& row : result.log) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) out += ',';
      append_number(&out, row[i]);
    }
    out += '\n';
  }
  return out;
}

std::string swept_value(const SweepPoint& point, const std::string& key_path) {
  for (const auto& [key, value] : point) {
    if (key != key_path) continue;
    double parsed = 0.0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), parsed);
    const bool is_number = error == std::errc() && end == value.data() + value.size() && !value.empty();
    return is_number ? number(parsed) : csv_field(value);
  }
  return "";
}

std::string results_csv(const std::vector<RunResult>& results, const std::vector<std::string>& keys) {
  std::string out = "name,status,scenario_file,variant_index";
  for (const std::string& key : keys) out += "," + csv_field(key);
  for (const std::string& figure : summary_figure_names()) out += "," + figure;
  out += ",failure_reason\n";
  for (const RunResult& result : results) {
    out += csv_field(result.name) + "," + run_status(result) + "," + csv_field(result.scenario_file) + "," +
           std::to_string(result.variant_index);
    for (const std::string& key : keys) out += "," + swept_value(result.sweep_point, key);
    for (const std::string& figure : summary_figure_names()) {
      const auto it = result.figures.find(figure);
      out += "," + (it == result.figures.end() ? std::string() : number(it->second));
    }
    out += "," + csv_field(result.failure_reason) + "\n";
  }
  return out;
}

void write_run_folder(const std::filesystem::path& output_dir, const RunResult& result) {
  namespace fs = std::filesystem;
  fs::create_directories(output_dir);
  const fs::path final_dir = output_dir / result.name;
  const fs::path staging = sim::temporary_path_beside(output_dir / ("." + result.name));
  fs::remove_all(staging);
  fs::create_directory(staging);
  if (!result.log.empty()) write_file_atomically(staging / "log.csv", log_csv(result));
  write_file_atomically(staging / "summary.json", summary_json(result));
  fs::remove_all(final_dir);
  fs::rename(staging, final_dir);
}

}  // namespace ltsim::tools
