#include "tools/harness/results.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include "tools/scenario/csv_table.h"
#include "tools/scenario/json_text.h"
#include "tools/scenario/number_text.h"
#include "tools/harness/version.h"

namespace ltsim::tools {
namespace {

// Ten significant digits, the text of printf's %.10g (write_general gives std::to_chars's text
// of it, faster); NaN and infinities are "null". `out` needs kGeneralTextBytes.
char* write_number(char* out, double value) {
  if (!std::isfinite(value)) {
    std::memcpy(out, "null", 4);
    return out + 4;
  }
  return write_general(out, out + kGeneralTextBytes, value, kLogSignificantDigits);
}

void append_number(std::string* out, double value) {
  char buffer[kGeneralTextBytes];
  out->append(buffer, write_number(buffer, value));
}

std::string number(double value) {
  std::string out;
  append_number(&out, value);
  return out;
}

}  // namespace

std::string run_status(const RunResult& result) {
  if (result.failed) return "failed";
  return result.expectations_pass() ? "ok" : "expect_failed";
}

// A JSON object of (key, JSON value) members, one per line, its members indented by `indent`.
std::string json_object(const std::vector<std::pair<std::string, std::string>>& members, const std::string& indent) {
  std::string out = "{";
  for (std::size_t i = 0; i < members.size(); ++i) {
    out += (i ? ",\n" : "\n") + indent + json_string(members[i].first) + ": " + members[i].second;
  }
  return out + "\n" + indent.substr(2) + "}";
}

std::string summary_json(const RunResult& result) {
  // Members in this order; a new one is one more entry.
  std::vector<std::pair<std::string, std::string>> members;
  members.emplace_back("name", json_string(result.name));
  members.emplace_back("status", json_string(run_status(result)));
  if (result.failed) members.emplace_back("failure_reason", json_string(result.failure_reason));
  // What made this result: enough to find the scenario and build it again.
  const BuildInfo& build = build_info();
  members.emplace_back("provenance", json_object({{"ltsim_version", json_string(build.ltsim_version)},
                                                  {"git_commit", json_string(build.git_commit)},
                                                  {"mujoco_version", json_string(build.mujoco_version)},
                                                  {"scenario_file", json_string(result.scenario_file)},
                                                  {"scenario_sha256", json_string(result.scenario_sha256)},
                                                  {"variant_index", std::to_string(result.variant_index)}},
                                                 "    "));
  // Figures in the documented order.
  for (const std::string& figure : run_figure_names(result.rotational)) {
    members.emplace_back(figure, number(result.figures.at(figure)));
  }
  std::string expect = "[";
  for (std::size_t i = 0; i < result.expectations.size(); ++i) {
    const ExpectResult& e = result.expectations[i];
    expect += i ? ",\n    {" : "\n    {";
    expect += "\"figure\": " + json_string(e.bound.figure);
    if (e.bound.min) expect += ", \"min\": " + number(*e.bound.min);
    if (e.bound.max) expect += ", \"max\": " + number(*e.bound.max);
    expect += ", \"value\": " + number(e.value) + ", \"pass\": " + (e.pass ? "true" : "false") + "}";
  }
  members.emplace_back("expect", expect + (result.expectations.empty() ? "]" : "\n  ]"));
  std::string warnings = "[";
  for (const std::string& warning : result.mujoco_warnings) {
    warnings += (warnings.size() > 1 ? ", " : "") + json_string(warning);
  }
  members.emplace_back("mujoco_warnings", warnings + "]");
  members.emplace_back("configuration_sha256", json_string(configuration_sha256(result.configuration)));
  members.emplace_back("configuration", json_object(result.configuration, "    "));
  return json_object(members, "  ") + "\n";
}

std::string summary_json_line(const RunResult& result) {
  const std::string text = summary_json(result);
  std::string line;
  line.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\n') {
      line += text[i];
      continue;
    }
    while (i + 1 < text.size() && text[i + 1] == ' ') ++i;
  }
  return line + "\n";
}

std::string summary_line_name(std::string_view line) {
  static constexpr std::string_view kStart = "{\"name\": \"";
  if (line.substr(0, kStart.size()) != kStart) return "";
  const std::size_t end = line.find('"', kStart.size());
  return end == std::string_view::npos ? "" : std::string(line.substr(kStart.size(), end - kStart.size()));
}

void for_each_summary_line(std::string_view text,
                           const std::function<void(std::string name, std::size_t offset, std::size_t length)>& on_line) {
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) break;
    std::string name = summary_line_name(text.substr(start, end + 1 - start));
    if (!name.empty()) on_line(std::move(name), start, end + 1 - start);
    start = end + 1;
  }
}

std::map<std::string, std::string> summary_lines_by_name(const std::string& text) {
  std::map<std::string, std::string> lines;
  for_each_summary_line(text, [&](std::string name, std::size_t offset, std::size_t length) {
    lines.emplace(std::move(name), text.substr(offset, length));
  });
  return lines;
}

std::optional<SummaryFile> parse_summary_json(const std::string& text) {
  try {
    // JSON is YAML; null figures read as NaN, which results_csv writes null again.
    const YAML::Node root = YAML::Load(text);
    const auto number_at = [](const YAML::Node& node) {
      return node.IsNull() ? std::numeric_limits<double>::quiet_NaN() : node.as<double>();
    };
    SummaryFile file;
    RunResult& r = file.result;
    r.name = root["name"].as<std::string>();
    const std::string status = root["status"].as<std::string>();
    r.failed = status == "failed";
    if (r.failed) r.failure_reason = root["failure_reason"].as<std::string>();
    // A rotational run's figures: all of them or none.
    r.rotational = root[rotational_summary_figure_names().front()].IsDefined();
    for (const std::string& figure : run_figure_names(r.rotational)) {
      if (!root[figure].IsDefined()) return std::nullopt;
      r.figures[figure] = number_at(root[figure]);
    }
    for (const YAML::Node& e : root["expect"]) {
      ExpectResult expect;
      expect.bound.figure = e["figure"].as<std::string>();
      if (e["min"]) expect.bound.min = number_at(e["min"]);
      if (e["max"]) expect.bound.max = number_at(e["max"]);
      expect.value = number_at(e["value"]);
      expect.pass = e["pass"].as<bool>();
      r.expectations.push_back(expect);
    }
    for (const YAML::Node& warning : root["mujoco_warnings"]) r.mujoco_warnings.push_back(warning.as<std::string>());
    if (run_status(r) != status) return std::nullopt;
    file.configuration_sha256 = root["configuration_sha256"].as<std::string>();
    return file;
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

std::string log_csv(const RunResult& result) {
  std::string out;
  const std::vector<LogColumn>& columns = log_columns(result.rotational);
  // Room for the longest rows (at most kGeneralTextBytes a number, and a comma or the newline
  // after each), reserved once: the text is never moved while it grows, and only the pages it
  // reaches are touched.
  const std::size_t row_bytes = columns.size() * (kGeneralTextBytes + 1);
  out.reserve(row_bytes * (result.log.size() + 1));
  for (std::size_t i = 0; i < columns.size(); ++i) out += (i ? "," : "") + columns[i].name;
  out += '\n';
  std::vector<char> row(row_bytes);
  for (const LogSample& sample : result.log) {
    char* end = row.data();
    for (const LogColumn& column : columns) {
      end = write_number(end, column.of(sample));
      *end++ = ',';
    }
    end[-1] = '\n';
    out.append(row.data(), end);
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
  // The rotational figures only when a run has them: a table without rotation is as it was.
  const std::vector<std::string> figures = run_figure_names(
      std::any_of(results.begin(), results.end(), [](const RunResult& r) { return r.rotational; }));
  for (const std::string& figure : figures) out += "," + figure;
  out += ",failure_reason\n";
  for (const RunResult& result : results) {
    out += csv_field(result.name) + "," + run_status(result) + "," + csv_field(result.scenario_file) + "," +
           std::to_string(result.variant_index);
    for (const std::string& key : keys) out += "," + swept_value(result.sweep_point, key);
    for (const std::string& figure : figures) {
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
  try {
    fs::remove_all(staging);
    fs::create_directory(staging);
    if (!result.log.empty()) write_file_atomically(staging / "log.csv", log_csv(result));
    write_file_atomically(staging / "summary.json", summary_json(result));
    fs::remove_all(final_dir);
    fs::rename(staging, final_dir);
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
    // Named as the user knows the folder, not by its staging name.
    std::string message = e.what();
    for (std::size_t at = message.find(staging.string()); at != std::string::npos;
         at = message.find(staging.string(), at)) {
      message.replace(at, staging.string().size(), final_dir.string());
    }
    throw std::runtime_error(message);
  }
}

}  // namespace ltsim::tools
