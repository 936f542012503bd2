#include "tools/harness/replay.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <system_error>
#include <type_traits>
#include <utility>

#include "controller/contact_frame_fmod.h"
#include "controller/fmod.h"
#include "controller/impedance.h"
#include "tools/scenario/csv_table.h"
#include "tools/scenario/input_file.h"
#include "tools/scenario/number_text.h"
#include "tools/harness/exit_codes.h"
#include "tools/harness/results.h"
#include "tools/scenario/yaml_reader.h"

namespace ltsim::tools {
namespace {

using controller::ControllerOutput;

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& key,
                       const std::string& message) {
  throw InputErrorException({file, line, column, key, message});
}

// Locale-independent, whole-field parse; a leading '+' is allowed. Out of range values come back
// as what strtod makes of them: +-inf (reported as not finite) or a tiny number.
bool parse_number(std::string_view text, double* value) {
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && text.front() == '-') return false;
  }
  const char* end_of_text = text.data() + text.size();
  const auto [end, error] = std::from_chars(text.data(), end_of_text, *value);
  if (end != end_of_text || text.empty()) return false;
  if (error == std::errc::result_out_of_range)
    *value = std::strtod(std::string(text).c_str(), nullptr);
  return error == std::errc() || error == std::errc::result_out_of_range;
}

// `params` (its Ts already set) with the file's values, validated.
template <class Params>
Params load_parameters(const std::string& params_yaml, const std::string& file, Params params = {}) {
  const YAML::Node mapping = parse_one_yaml_document(params_yaml, file);
  read_parameters(file, mapping, "", &params);
  const std::string problem = params.validate();
  if (!problem.empty()) throw InputErrorException(validation_error_at(file, mapping, "", problem));
  return params;
}

template <class Controller, class Params>
ReplayController make(const std::string& params_yaml, const std::string& params_file) {
  const Params params = load_parameters<Params>(params_yaml, params_file);
  return {std::make_unique<Controller>(params), params.Ts};
}

// The rotational controller's parameters at the controller's Ts: the defaults, or the flat mapping
// of controller.rotational's keys in rotational_params_file.
controller::RotationalFmodParams load_rotational_params(const std::string& rotational_params_file, double Ts) {
  controller::RotationalFmodParams params;
  params.Ts = Ts;
  if (rotational_params_file.empty()) return params;
  return load_parameters(read_input_file(rotational_params_file, kMaxYamlFileBytes), rotational_params_file, params);
}

// Before any file is read, so a misspelt name is the error reported.
void check_controller_name(const std::string& name) {
  if (name == "fmod" || name == "impedance" || name == "contact_frame_fmod") return;
  std::string message = "unknown controller '" + name + "'";
  const std::string suggestion = did_you_mean(name, {"fmod", "impedance", "contact_frame_fmod"});
  if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
  throw InputErrorException({"--controller", 0, 0, "", message + "; use fmod, impedance or contact_frame_fmod"});
}

}  // namespace

const std::vector<std::string>& replay_input_columns() {
  static const std::vector<std::string> kColumns{"t",   "f_switch", "F1x", "F1y",
                                                 "F1z", "F2x",      "F2y", "F2z"};
  return kColumns;
}

const std::vector<std::string>& replay_position_columns() {
  static const std::vector<std::string> kColumns{"px", "py", "pz"};
  return kColumns;
}

const std::vector<std::string>& replay_torque_columns() {
  static const std::vector<std::string> kColumns{"T1x", "T1y", "T1z", "T2x", "T2y", "T2z"};
  return kColumns;
}

const std::vector<std::string>& replay_columns() {
  static const std::vector<std::string> kColumns = [] {
    std::vector<std::string> columns{"t"};
    for (const char* state :
         {"dv", "beta", "Fmod", "filtF2", "dfiltF2", "topdv", "topF2", "boost"}) {
      for (const char* axis : {"x", "y", "z"}) columns.push_back(std::string(state) + axis);
    }
    return columns;
  }();
  return kColumns;
}

const std::vector<std::string>& loop_replay_columns() {
  static const std::vector<std::string> kColumns = [] {
    std::vector<std::string> columns = replay_columns();
    for (const char* state : {"vz", "ref"}) {
      for (const char* axis : {"x", "y", "z"}) columns.push_back(std::string(state) + axis);
    }
    columns.push_back("phase");
    return columns;
  }();
  return kColumns;
}

const std::vector<std::string>& rotational_replay_columns() {
  static const std::vector<std::string> kColumns{"wx_rad_s", "wy_rad_s", "wz_rad_s",  "betarotx",  "betaroty",
                                                 "betarotz", "Tmodx_Nmm", "Tmody_Nmm", "Tmodz_Nmm"};
  return kColumns;
}

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ",") + name;
  return text;
}

// The header's optional columns: the field index of each, all of `group` or none.
std::vector<std::size_t> optional_columns(const std::vector<std::string>& names, const std::vector<std::string>& group,
                                          const char* what, const std::string& file) {
  std::vector<std::size_t> index;
  for (const std::string& column : group) {
    const auto found = std::find(names.begin(), names.end(), column);
    if (found != names.end()) index.push_back(static_cast<std::size_t>(found - names.begin()));
  }
  if (index.empty() || index.size() == group.size()) return index;
  for (const std::string& column : group) {
    if (std::find(names.begin(), names.end(), column) == names.end()) {
      fail(file, 1, 1, "", "missing column '" + column + "'; " + what + " needs all of " + joined(group));
    }
  }
  return index;
}

struct ReplayHeader {
  // replay_input_columns(), then replay_position_columns() and replay_torque_columns() when present.
  std::vector<std::size_t> index_of;
  bool has_positions = false;
  bool has_torques = false;
};

// Field index of each of replay_input_columns() in the header, then of the optional groups it has.
ReplayHeader parse_header(const std::vector<CsvField>& fields, const std::string& file) {
  const std::vector<std::string>& required = replay_input_columns();
  std::vector<std::string> names;
  for (const CsvField& field : fields) {
    const std::string name(field.text);
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      fail(file, 1, field.column, name, "repeated column");
    }
    names.push_back(name);
  }
  std::vector<std::size_t> index_of;
  for (const std::string& column : required) {
    const auto found = std::find(names.begin(), names.end(), column);
    if (found != names.end()) {
      index_of.push_back(static_cast<std::size_t>(found - names.begin()));
      continue;
    }
    const std::string message =
        "missing column '" + column + "'; the header needs " + joined(required);
    // A typo is among the header's other names, not among the columns it already has right.
    std::vector<std::string> others;
    for (const std::string& name : names) {
      if (std::find(required.begin(), required.end(), name) == required.end())
        others.push_back(name);
    }
    const std::string suggestion = did_you_mean(column, others);
    if (suggestion.empty()) fail(file, 1, 1, "", message);
    // Point at the likely typo.
    const std::size_t typo =
        static_cast<std::size_t>(std::find(names.begin(), names.end(), suggestion) - names.begin());
    fail(file, 1, fields[typo].column, suggestion,
         message + " (is '" + suggestion + "' meant to be '" + column + "'?)");
  }
  ReplayHeader header;
  header.index_of = index_of;
  const std::vector<std::size_t> positions = optional_columns(names, replay_position_columns(), "the TCP position", file);
  const std::vector<std::size_t> torques = optional_columns(names, replay_torque_columns(), "rotation", file);
  header.has_positions = !positions.empty();
  header.has_torques = !torques.empty();
  header.index_of.insert(header.index_of.end(), positions.begin(), positions.end());
  header.index_of.insert(header.index_of.end(), torques.begin(), torques.end());
  return header;
}

ReplayRow parse_row(const std::vector<CsvField>& fields, std::size_t header_size, const ReplayHeader& header,
                    std::size_t line_length, int line_number, const std::string& file) {
  const std::vector<std::size_t>& index_of = header.index_of;
  const std::string count = "the row has " + std::to_string(fields.size()) +
                            " fields, the header " + std::to_string(header_size);
  if (fields.size() < header_size) {
    fail(file, line_number, static_cast<int>(line_length) + 1, "", count);
  }
  if (fields.size() > header_size) fail(file, line_number, fields[header_size].column, "", count);

  std::vector<std::string> columns = replay_input_columns();
  if (header.has_positions) {
    columns.insert(columns.end(), replay_position_columns().begin(), replay_position_columns().end());
  }
  if (header.has_torques) {
    columns.insert(columns.end(), replay_torque_columns().begin(), replay_torque_columns().end());
  }
  std::vector<double> values(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const CsvField& field = fields[index_of[c]];
    const std::string text(field.text);
    if (text.empty()) fail(file, line_number, field.column, columns[c], "empty field");
    if (!parse_number(field.text, &values[c])) {
      fail(file, line_number, field.column, columns[c], "expected a number, got '" + text + "'");
    }
    if (!std::isfinite(values[c])) {
      fail(file, line_number, field.column, columns[c],
           "expected a finite number, got '" + text + "'");
    }
  }
  if (values[1] != 0.0 && values[1] != 1.0) {
    fail(file, line_number, fields[index_of[1]].column, columns[1],
         "expected 0 or 1, got '" + std::string(fields[index_of[1]].text) + "'");
  }
  ReplayRow row;
  row.line = line_number;
  row.t_s = values[0];
  row.f_switch = values[1] == 1.0;
  row.F1_N = {values[2], values[3], values[4]};
  row.F2_N = {values[5], values[6], values[7]};
  std::size_t next = 8;
  if (header.has_positions) {
    row.p_base_tcp_mm = Eigen::Vector3d(values[next], values[next + 1], values[next + 2]);
    next += 3;
  }
  if (header.has_torques) {
    row.T1_tcp_Nmm = Eigen::Vector3d(values[next], values[next + 1], values[next + 2]);
    row.T2_tcp_Nmm = Eigen::Vector3d(values[next + 3], values[next + 4], values[next + 5]);
  }
  return row;
}

}  // namespace

std::vector<ReplayRow> parse_replay_csv(std::string_view text, const std::string& file, double Ts) {
  ReplayHeader header;
  std::size_t header_size = 0;
  std::vector<ReplayRow> rows;
  const std::vector<CsvLine> lines = csv_lines(text);
  for (const CsvLine& csv_line : lines) {
    const std::string_view line = csv_line.text;
    const int line_number = csv_line.number;
    const bool blank = csv_line.blank();
    if (line_number == 1) {
      if (blank)
        fail(file, 1, 1, "", "the first line must be the header " + joined(replay_input_columns()));
      const std::vector<CsvField> fields = split_csv_line(line, file, 1);
      header_size = fields.size();
      header = parse_header(fields, file);
      continue;
    }
    if (blank) continue;
    const std::vector<CsvField> fields = split_csv_line(line, file, line_number);
    const ReplayRow row = parse_row(fields, header_size, header, line.size(), line_number, file);
    if (!rows.empty()) {
      const double previous = rows.back().t_s;
      if (!(std::abs((row.t_s - previous) - Ts) <= kReplayTimeTolerance_s)) {
        fail(file, line_number, fields[header.index_of[0]].column, "t",
             "expected the previous t + Ts = " + format_g(previous + Ts, 12) +
                 " s (Ts = " + format_g(Ts, 12) + " s), got " + format_g(row.t_s, 17));
      }
    }
    rows.push_back(row);
  }
  if (lines.empty())
    fail(file, 1, 1, "", "empty file; expected the header " + joined(replay_input_columns()));
  if (rows.empty()) fail(file, lines.back().number + 1, 1, "", "no rows after the header");
  return rows;
}

ReplayController make_replay_controller(const std::string& name, const std::string& params_file) {
  check_controller_name(name);
  return make_replay_controller_text(name, params_file.empty() ? "" : read_input_file(params_file, kMaxYamlFileBytes),
                                     params_file);
}

ReplayController make_replay_controller_text(const std::string& name,
                                             const std::string& params_yaml,
                                             const std::string& params_file) {
  check_controller_name(name);
  if (name == "fmod") return make<controller::Fmod, controller::FmodParams>(params_yaml, params_file);
  if (name == "contact_frame_fmod") {
    return make<controller::ContactFrameFmod, controller::ContactFrameFmodParams>(params_yaml, params_file);
  }
  return make<controller::Impedance, controller::ImpedanceParams>(params_yaml, params_file);
}

namespace {

// Where and why a replay stopped: `who` rejected the row's input, or its output became non-finite.
InputError replay_failure(const std::string& file, const ReplayRow& row, const std::string& who, bool rejected_input) {
  const std::string what = rejected_input ? who + " rejected a non-finite input"
                                          : who + "'s output became non-finite (check the parameters)";
  return InputError{file, row.line, 0, "", what + " at t = " + format_g(row.t_s, 17) + " s"};
}

bool rejected_input(controller::StepResult result) { return result == controller::StepResult::kNonFiniteInput; }
bool rejected_input(controller::LeadThroughResult result) {
  return result == controller::LeadThroughResult::kNonFiniteInput;
}

// Steps `step(row, &output)` once per row into *outputs; the error names the row where the result
// was not kOk (the outputs up to then are kept).
template <class Output, class Step>
std::optional<InputError> replay_rows(const std::vector<ReplayRow>& rows, const std::string& file, const std::string& who,
                                      std::vector<Output>* outputs, Step step) {
  outputs->clear();
  outputs->reserve(rows.size());
  for (const ReplayRow& row : rows) {
    Output output;
    const auto result = step(row, &output);
    if (result != std::decay_t<decltype(result)>::kOk) return replay_failure(file, row, who, rejected_input(result));
    outputs->push_back(output);
  }
  return std::nullopt;
}

}  // namespace

std::optional<InputError> run_replay(controller::ForceController& controller,
                                     const std::vector<ReplayRow>& rows, const std::string& file,
                                     std::vector<ControllerOutput>* outputs) {
  controller.reset();
  return replay_rows(rows, file, "the controller", outputs, [&controller](const ReplayRow& row, ControllerOutput* output) {
    controller::ControllerInput input;
    input.f_switch = row.f_switch;
    input.F1_N = row.F1_N;
    input.F2_N = row.F2_N;
    return controller.step(input, output);
  });
}

std::optional<InputError> run_rotational_replay(controller::RotationalFmod& rotational, const std::vector<ReplayRow>& rows,
                                                const std::string& file,
                                                std::vector<controller::RotationalOutput>* outputs) {
  rotational.reset();
  return replay_rows(rows, file, "the rotational controller", outputs,
                     [&rotational](const ReplayRow& row, controller::RotationalOutput* output) {
                       return rotational.step({row.f_switch, *row.T1_tcp_Nmm, *row.T2_tcp_Nmm}, output);
                     });
}

namespace {

std::string header_line(const std::vector<std::string>& columns) {
  std::string text;
  for (const std::string& column : columns) text += (text.empty() ? "" : ",") + column;
  return text + '\n';
}

void append_number(std::string* text, double value, bool first = false) {
  char number[32];
  std::snprintf(number, sizeof number, first ? "%.17g" : ",%.17g", value);
  *text += number;
}

// t and the controller's columns of replay_columns(), without the line end.
void append_controller_row(std::string* text, double t_s, const ControllerOutput& out) {
  append_number(text, t_s, true);
  for (const Eigen::Vector3d* state :
       {&out.dv_mm_s, &out.beta, &out.Fmod_N, &out.filtF2_N, &out.dfiltF2_N, &out.topdv_mm_s,
        &out.topF2_N, &out.boost}) {
    for (int axis = 0; axis < 3; ++axis) append_number(text, (*state)[axis]);
  }
}

// The rotational_replay_columns() of one row.
void append_rotational_row(std::string* text, const controller::RotationalOutput& out) {
  for (const Eigen::Vector3d* state : {&out.w_tcp_rad_s, &out.beta, &out.Tmod_Nmm}) {
    for (int axis = 0; axis < 3; ++axis) append_number(text, (*state)[axis]);
  }
}

std::vector<std::string> with_rotational_columns(std::vector<std::string> columns, bool rotational) {
  if (rotational) columns.insert(columns.end(), rotational_replay_columns().begin(), rotational_replay_columns().end());
  return columns;
}

}  // namespace

std::string format_replay_csv(const std::vector<ReplayRow>& rows,
                              const std::vector<ControllerOutput>& outputs,
                              const std::vector<controller::RotationalOutput>& rotational_outputs) {
  std::string text = header_line(with_rotational_columns(replay_columns(), !rotational_outputs.empty()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    append_controller_row(&text, rows[i].t_s, outputs[i]);
    if (!rotational_outputs.empty()) append_rotational_row(&text, rotational_outputs[i]);
    text += '\n';
  }
  return text;
}

controller::LeadThrough make_replay_loop(ReplayController made,
                                         const std::optional<controller::RotationalFmodParams>& rotational) {
  controller::LeadThroughParams params;
  params.Ts = made.Ts;
  params.rotational = rotational;
  return controller::LeadThrough(std::move(made.controller), params);
}

std::optional<InputError> run_loop_replay(controller::LeadThrough& loop, const std::vector<ReplayRow>& rows,
                                          const std::string& file,
                                          std::vector<controller::LeadThroughOutput>* outputs) {
  loop.reset();
  return replay_rows(rows, file, "the loop", outputs, [&loop](const ReplayRow& row, controller::LeadThroughOutput* output) {
    controller::LeadThroughInput input;
    input.f_switch = row.f_switch;
    input.F1_tcp_N = row.F1_N;
    input.F2_tcp_N = row.F2_N;
    input.T1_tcp_Nmm = row.T1_tcp_Nmm.value_or(Eigen::Vector3d::Zero());
    input.T2_tcp_Nmm = row.T2_tcp_Nmm.value_or(Eigen::Vector3d::Zero());
    input.p_base_tcp_mm = row.p_base_tcp_mm.value_or(Eigen::Vector3d::Zero());
    // A recording has no delay line: the return starts from where the TCP was.
    input.p_base_reference_after_delay_mm = input.p_base_tcp_mm;
    return loop.step(input, output);
  });
}

std::string format_loop_replay_csv(const std::vector<ReplayRow>& rows,
                                   const std::vector<controller::LeadThroughOutput>& outputs) {
  const bool rotational = !rows.empty() && rows.front().T1_tcp_Nmm.has_value();
  std::string text = header_line(with_rotational_columns(loop_replay_columns(), rotational));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const controller::LeadThroughOutput& out = outputs[i];
    append_controller_row(&text, rows[i].t_s, out.controller);
    for (const Eigen::Vector3d* value : {&out.dv_tcp_mm_s, &out.p_base_reference_mm}) {
      for (int axis = 0; axis < 3; ++axis) append_number(&text, (*value)[axis]);
    }
    text += "," + std::to_string(static_cast<int>(out.phase));
    if (rotational) {
      // The command after the loop (zero while backtracking), as the cell gets it.
      controller::RotationalOutput commanded = out.rotational;
      commanded.w_tcp_rad_s = out.w_tcp_rad_s;
      append_rotational_row(&text, commanded);
    }
    text += '\n';
  }
  return text;
}

int replay(const ReplayOptions& options, std::ostream& errors) {
  try {
    ReplayController made = make_replay_controller(options.controller, options.params_file);
    const std::vector<ReplayRow> rows =
        parse_replay_csv(read_input_file(options.input_file, kMaxCsvFileBytes), options.input_file, made.Ts);
    std::string text;
    std::optional<InputError> failure;
    std::optional<controller::RotationalFmodParams> rotational;
    if (rows.front().T1_tcp_Nmm) {
      rotational = load_rotational_params(options.rotational_params_file, made.Ts);
    } else if (!options.rotational_params_file.empty()) {
      throw InputErrorException({options.input_file, 1, 1, "",
                                 "--rotational-params needs the torque columns " + joined(replay_torque_columns()) +
                                     " (rotational lead-through); the header has none"});
    }
    if (rows.front().p_base_tcp_mm) {
      controller::LeadThrough loop = make_replay_loop(std::move(made), rotational);
      std::vector<controller::LeadThroughOutput> outputs;
      failure = run_loop_replay(loop, rows, options.input_file, &outputs);
      if (!failure) text = format_loop_replay_csv(rows, outputs);
    } else {
      std::vector<ControllerOutput> outputs;
      std::vector<controller::RotationalOutput> rotational_outputs;
      failure = run_replay(*made.controller, rows, options.input_file, &outputs);
      if (!failure && rotational) {
        controller::RotationalFmod rotational_controller(*rotational);
        failure = run_rotational_replay(rotational_controller, rows, options.input_file, &rotational_outputs);
      }
      if (!failure) text = format_replay_csv(rows, outputs, rotational_outputs);
    }
    if (failure) {
      errors << failure->format() << '\n';
      return kExitFailed;
    }
    try {
      write_file_atomically(options.output_file, text);
    } catch (const std::exception& e) {
      // write_file_atomically's texts start with the path; keep the FILE: error: shape.
      std::string message = e.what();
      const std::string prefix = options.output_file + ": ";
      if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
      errors << InputError{options.output_file, 0, 0, "", message}.format() << '\n';
      return kExitFailed;
    }
  } catch (const InputErrorException& e) {
    errors << e.what() << '\n';
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace ltsim::tools
