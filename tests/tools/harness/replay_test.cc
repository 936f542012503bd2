#include "tools/harness/replay.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "controller/contact_frame_fmod.h"
#include "controller/fmod.h"
#include "controller/impedance.h"
#include "tests/support/ltsim_process.h"
#include "tools/harness/exit_codes.h"

namespace ltsim::tools {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::run_ltsim;
using testing::TemporaryFolder;
using testing::write_text;

const char kHeader[] = "t,f_switch,F1x,F1y,F1z,F2x,F2y,F2z\n";
constexpr double kTs = 0.004;

std::string g17(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// A varied recording: F1 on every axis, F2 contacts above and below Fmax on x and z, a noisy
// small F2 on y, and f_switch off for the last 100 samples.
std::vector<ReplayRow> realistic_rows() {
  std::vector<ReplayRow> rows;
  for (int k = 0; k < 1000; ++k) {
    ReplayRow row;
    row.line = k + 2;  // as if read from a file after its header
    row.t_s = k * kTs;
    row.f_switch = k < 900;
    row.F1_N = {5.0, 3.0 * std::sin(k / 50.0), -2.0};
    row.F2_N = {k >= 200 && k < 400 ? -25.0 + 10.0 * std::sin(k / 7.0) : 0.0,
                k > 500 ? 0.5 * std::cos(k / 3.0) : 0.0, k >= 600 && k < 700 ? 30.0 : 0.0};
    rows.push_back(row);
  }
  return rows;
}

std::string csv_of(const std::vector<ReplayRow>& rows) {
  std::string text = kHeader;
  for (const ReplayRow& row : rows) {
    text += g17(row.t_s) + "," + (row.f_switch ? "1" : "0");
    for (const Eigen::Vector3d* force : {&row.F1_N, &row.F2_N}) {
      for (int axis = 0; axis < 3; ++axis) text += "," + g17((*force)[axis]);
    }
    text += "\n";
  }
  return text;
}

// OUT.csv as numbers (every field is %.17g, so strtod gives back the exact doubles).
std::vector<std::vector<double>> read_numbers(const std::string& text, std::string* header) {
  std::istringstream in(text);
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> values;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) values.push_back(std::strtod(field.c_str(), nullptr));
    rows.push_back(values);
  }
  return rows;
}

// The controller stepped directly over the rows, independently of run_replay.
std::vector<controller::ControllerOutput> step_directly(controller::ForceController& controller,
                                                        const std::vector<ReplayRow>& rows) {
  std::vector<controller::ControllerOutput> outputs(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    controller::ControllerInput input;
    input.f_switch = rows[i].f_switch;
    input.F1_N = rows[i].F1_N;
    input.F2_N = rows[i].F2_N;
    EXPECT_EQ(controller.step(input, &outputs[i]), controller::StepResult::kOk) << "row " << i;
  }
  return outputs;
}

InputError parse_error(const std::string& text) {
  try {
    parse_replay_csv(text, "in.csv", kTs);
  } catch (const InputErrorException& e) {
    return e.error();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

// ---------------------------------------------------------------------------------------------
// In process

TEST(ReplayColumns, OutputColumnsInOrder) {
  const std::vector<std::string>& columns = replay_columns();
  ASSERT_EQ(columns.size(), 25u);  // t + 8 states x 3 axes
  EXPECT_EQ(columns[0], "t");
  EXPECT_EQ(columns[1], "dvx");
  EXPECT_EQ(columns[4], "betax");
  EXPECT_EQ(columns[9], "Fmodz");
  EXPECT_EQ(columns[10], "filtF2x");
  EXPECT_EQ(columns[24], "boostz");
}

TEST(ParseReplayCsv, ReadsRowsInAnyColumnOrder) {
  // Columns shuffled, an extra column, CRLF line ends, a blank line, a spreadsheet's BOM.
  const std::string text =
      "\xEF\xBB\xBF"
      "F2z,F2y,F2x,F1z,F1y,F1x,f_switch,t,note\r\n"
      "6,5,4,3,2,1,1,0.0,a\r\n"
      "\r\n"
      " -6 , 5e-1,+4,3,2,1,0,0.004,b\r\n";
  const std::vector<ReplayRow> rows = parse_replay_csv(text, "in.csv", kTs);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].line, 2);
  EXPECT_EQ(rows[0].t_s, 0.0);
  EXPECT_TRUE(rows[0].f_switch);
  EXPECT_EQ(rows[0].F1_N, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(rows[0].F2_N, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(rows[1].line, 4);
  EXPECT_FALSE(rows[1].f_switch);
  EXPECT_EQ(rows[1].F2_N, Eigen::Vector3d(4, 0.5, -6));
}

TEST(ParseReplayCsv, TimeToleranceIsAbsolute) {
  const auto rows = [](const std::string& t0, const std::string& t1) {
    return std::string(kHeader) + t0 + ",1,0,0,0,0,0,0\n" + t1 + ",1,0,0,0,0,0,0\n";
  };
  // Rounding below 1 us passes at any t, also at epoch time stamps.
  EXPECT_EQ(parse_replay_csv(rows("1", "1.0040009"), "in.csv", kTs).size(), 2u);
  EXPECT_EQ(parse_replay_csv(rows("1700000000", "1700000000.004"), "in.csv", kTs).size(), 2u);
  // 1.1 us off is refused at t = 1 s as at t = 0.
  EXPECT_EQ(parse_error(rows("1", "1.0040011")).line, 3);
  // Issue 13: with epoch time stamps, jumps of +1 s, -0.5 s and 0 s passed a relative check.
  for (const char* next : {"1700000001", "1699999999.5", "1700000000"}) {
    const InputError error = parse_error(rows("1700000000", next));
    EXPECT_EQ(error.line, 3) << next;
    EXPECT_EQ(error.column, 1) << next;
    EXPECT_EQ(error.key_path, "t") << next;
  }
}

TEST(ParseReplayCsv, ErrorsNameLineAndColumn) {
  const std::string row = "0,1,0,0,0,0,0,0\n";
  struct Case {
    std::string text;
    int line, column;
    std::string key, message_part;
  };
  const std::vector<Case> cases{
      {"", 1, 1, "", "empty file"},
      {kHeader, 2, 1, "", "no rows"},
      // F1X for F1x: points at the likely typo in column 7.
      {"t,f_switch,F1X,F1y,F1z,F2x,F2y,F2z\n" + row, 1, 12, "F1X", "missing column 'F1x'"},
      {"t,f_switch,F1x,F1y,F1z,F2x,F2y\n0,1,0,0,0,0,0\n", 1, 1, "", "missing column 'F2z'"},
      {"t,f_switch,F1x,F1y,F1z,F2x,F2y,F2z,F1x\n", 1, 36, "F1x", "repeated column"},
      {std::string(kHeader) + "0,1,0,0,0\n", 2, 10, "", "the row has 5 fields, the header 8"},
      {std::string(kHeader) + "0,1,0,0,0,0,0,0,9\n", 2, 17, "", "the row has 9 fields"},
      {std::string(kHeader) + "0,1,0,0,abc,0,0,0\n", 2, 9, "F1z", "expected a number, got 'abc'"},
      {std::string(kHeader) + "0,1,0,0,0,nan,0,0\n", 2, 11, "F2x", "expected a finite number"},
      {std::string(kHeader) + "0,1,0,0,0,0,-inf,0\n", 2, 13, "F2y", "expected a finite number"},
      {std::string(kHeader) + "0,1,0,0,0,0,0,1e999\n", 2, 15, "F2z", "expected a finite number"},
      {std::string(kHeader) + "0,1,, 0,0,0,0,0\n", 2, 5, "F1x", "empty field"},
      {std::string(kHeader) + "0,2,0,0,0,0,0,0\n", 2, 3, "f_switch", "expected 0 or 1"},
      // A skipped sample and a repeated one.
      {std::string(kHeader) + row + "0.008,1,0,0,0,0,0,0\n", 3, 1, "t", "previous t + Ts = 0.004"},
      {std::string(kHeader) + row + row, 3, 1, "t", "previous t + Ts"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const InputError error = parse_error(c.text);
    EXPECT_EQ(error.file, "in.csv");
    EXPECT_EQ(error.line, c.line);
    EXPECT_EQ(error.column, c.column);
    EXPECT_EQ(error.key_path, c.key);
    EXPECT_NE(error.message.find(c.message_part), std::string::npos) << error.message;
  }
}

TEST(MakeReplayController, DefaultsAndParamsFile) {
  EXPECT_EQ(make_replay_controller("fmod", "").Ts, controller::FmodParams{}.Ts);
  EXPECT_EQ(make_replay_controller("impedance", "").Ts, controller::ImpedanceParams{}.Ts);
  TemporaryFolder folder("replay_params");
  const fs::path params = folder.path() / "p.yaml";
  write_text(params, "Ts: 0.002\nFmax: 30\n");
  EXPECT_EQ(make_replay_controller("fmod", params.string()).Ts, 0.002);
  // Fmax is Fmod's, not the impedance's.
  try {
    make_replay_controller("impedance", params.string());
    ADD_FAILURE() << "no error";
  } catch (const InputErrorException& e) {
    EXPECT_EQ(e.error().line, 2);
    EXPECT_EQ(e.error().key_path, "Fmax");
  }
  try {
    make_replay_controller("fmd", "");
    ADD_FAILURE() << "no error";
  } catch (const InputErrorException& e) {
    EXPECT_NE(e.error().message.find("did you mean 'fmod'"), std::string::npos);
  }
}

TEST(MakeReplayController, MissingParamsFile) {
  try {
    make_replay_controller("fmod", "/nonexistent/ltsim/p.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputErrorException& e) {
    EXPECT_EQ(e.error().format(), "/nonexistent/ltsim/p.yaml: error: cannot open file: " + std::string(std::strerror(ENOENT)));
  }
}

TEST(MakeReplayController, FromText) {
  EXPECT_EQ(make_replay_controller_text("impedance", "", "p.yaml").Ts,
            controller::ImpedanceParams{}.Ts);
  EXPECT_EQ(make_replay_controller_text("fmod", "Ts: 0.002\n", "p.yaml").Ts, 0.002);
  // Errors point into the text under the name given for it.
  try {
    make_replay_controller_text("fmod", "Ts: 0.002\nFmx: 30\n", "p.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputErrorException& e) {
    EXPECT_EQ(e.error().file, "p.yaml");
    EXPECT_EQ(e.error().line, 2);
    EXPECT_NE(e.error().message.find("did you mean 'Fmax'"), std::string::npos);
  }
  try {
    make_replay_controller_text("fmod", "Ts: [0.002\n", "p.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputErrorException& e) {
    EXPECT_EQ(e.error().file, "p.yaml");
    EXPECT_GT(e.error().line, 0);
  }
}

TEST(RunReplay, MatchesTheControllerStepByStep) {
  const std::vector<ReplayRow> rows = realistic_rows();
  controller::Fmod replayed{controller::FmodParams{}};
  std::vector<controller::ControllerOutput> outputs;
  ASSERT_FALSE(run_replay(replayed, rows, "in.csv", &outputs).has_value());
  ASSERT_EQ(outputs.size(), rows.size());
  controller::Fmod direct{controller::FmodParams{}};
  const std::vector<controller::ControllerOutput> expected = step_directly(direct, rows);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(outputs[i].dv_mm_s, expected[i].dv_mm_s) << i;
    ASSERT_EQ(outputs[i].boost, expected[i].boost) << i;
  }
}

TEST(RunReplay, NonFiniteOutputNamesTheRow) {
  // d/m = 1e300/1e-10 overflows to inf; inf*dv(0) is NaN on the first row.
  controller::FmodParams params;
  params.damping = 1e300;
  params.mass = 1e-10;
  controller::Fmod fmod(params);
  std::vector<controller::ControllerOutput> outputs;
  const auto error = run_replay(fmod, realistic_rows(), "in.csv", &outputs);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->line, 2);  // the first row
  EXPECT_NE(error->message.find("non-finite"), std::string::npos);
  EXPECT_TRUE(outputs.empty());
}

TEST(FormatReplayCsv, FullPrecision) {
  std::vector<ReplayRow> rows(1);
  rows[0].t_s = 0.1;
  std::vector<controller::ControllerOutput> outputs(1);
  outputs[0].dv_mm_s.x() = 1.0 / 3.0;
  outputs[0].boost.z() = 500.0;
  std::string header;
  const auto numbers = read_numbers(format_replay_csv(rows, outputs), &header);
  ASSERT_EQ(numbers.size(), 1u);
  ASSERT_EQ(numbers[0].size(), 25u);
  EXPECT_EQ(numbers[0][0], 0.1);
  EXPECT_EQ(numbers[0][1], 1.0 / 3.0);  // %.17g round-trips every double
  EXPECT_EQ(numbers[0][24], 500.0);
}

// A loop recording: one sample off at (10, 20, 30) mm, 99 leading with F1 = 5 N in +x while the
// TCP is 150 mm out (beyond the zone's +x face, at 100 mm), then 5 off at 160 mm out.
std::vector<ReplayRow> loop_rows() {
  std::vector<ReplayRow> rows;
  for (int k = 0; k < 105; ++k) {
    ReplayRow row;
    row.line = k + 2;
    row.t_s = k * kTs;
    row.f_switch = k >= 1 && k < 100;
    row.F1_N = {5.0, 0.0, 0.0};
    row.p_base_tcp_mm = Eigen::Vector3d(k == 0 ? 10.0 : k < 100 ? 160.0 : 170.0, 20.0, 30.0);
    rows.push_back(row);
  }
  return rows;
}

std::string loop_csv_of(const std::vector<ReplayRow>& rows) {
  std::string text = "t,f_switch,F1x,F1y,F1z,F2x,F2y,F2z,px,py,pz\n";
  for (const ReplayRow& row : rows) {
    text += g17(row.t_s) + "," + (row.f_switch ? "1" : "0");
    for (const Eigen::Vector3d* value : {&row.F1_N, &row.F2_N, &*row.p_base_tcp_mm}) {
      for (int axis = 0; axis < 3; ++axis) text += "," + g17((*value)[axis]);
    }
    text += "\n";
  }
  return text;
}

TEST(ParseReplayCsv, PositionColumnsComeAllThreeOrNone) {
  const std::vector<ReplayRow> rows =
      parse_replay_csv("pz,t,f_switch,F1x,F1y,F1z,F2x,F2y,F2z,py,px\n3,0,1,0,0,0,0,0,0,2,1\n", "in.csv", kTs);
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_TRUE(rows[0].p_base_tcp_mm.has_value());
  EXPECT_EQ(*rows[0].p_base_tcp_mm, Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(parse_replay_csv(std::string(kHeader) + "0,1,0,0,0,0,0,0\n", "in.csv", kTs)[0].p_base_tcp_mm);
  const InputError partial = parse_error("t,f_switch,F1x,F1y,F1z,F2x,F2y,F2z,px,pz\n0,1,0,0,0,0,0,0,1,3\n");
  EXPECT_EQ(partial.line, 1);
  EXPECT_NE(partial.message.find("missing column 'py'"), std::string::npos) << partial.message;
  const InputError bad = parse_error("t,f_switch,F1x,F1y,F1z,F2x,F2y,F2z,px,py,pz\n0,1,0,0,0,0,0,0,1,nan,3\n");
  EXPECT_EQ(bad.column, 19);
  EXPECT_EQ(bad.key_path, "py");
}

TEST(RunLoopReplay, TheZoneHoldsTheFaceAndBacktrackingReturnsAtItsSpeed) {
  // The zone is centred where f_switch turned on (the off sample's 10, 20, 30 mm): at 150 mm out
  // along +x the outward command is removed though the controller pushes; once f_switch is off
  // the reference runs from the recorded 170 mm back towards x = 10 at 50 mm/s, 0.2 mm a sample.
  const std::vector<ReplayRow> rows = loop_rows();
  controller::LeadThrough loop = make_replay_loop(make_replay_controller_text("impedance", "", "p.yaml"));
  std::vector<controller::LeadThroughOutput> outputs;
  ASSERT_FALSE(run_loop_replay(loop, rows, "in.csv", &outputs).has_value());
  ASSERT_EQ(outputs.size(), rows.size());
  EXPECT_EQ(outputs[0].phase, controller::LeadThroughPhase::kWaiting);
  for (std::size_t k = 1; k < 100; ++k) {
    ASSERT_EQ(outputs[k].phase, controller::LeadThroughPhase::kLeading) << k;
    ASSERT_GT(outputs[k].controller.dv_mm_s.x(), 0.0) << k;
    ASSERT_EQ(outputs[k].dv_tcp_mm_s, Eigen::Vector3d::Zero()) << k;
    ASSERT_EQ(outputs[k].zone_excess_mm, 50.0) << k;
  }
  for (std::size_t j = 0; j < 5; ++j) {
    const controller::LeadThroughOutput& out = outputs[100 + j];
    EXPECT_EQ(out.phase, controller::LeadThroughPhase::kBacktracking);
    EXPECT_NEAR(out.p_base_reference_mm.x(), 170.0 - 0.2 * (j + 1), 1e-12);
    EXPECT_EQ(out.p_base_reference_mm.y(), 20.0);
    EXPECT_EQ(out.p_base_reference_mm.z(), 30.0);
  }
}

TEST(RunLoopReplay, NonFiniteOutputNamesTheRow) {
  controller::LeadThrough loop =
      make_replay_loop(make_replay_controller_text("fmod", "", "p.yaml"));
  std::vector<ReplayRow> rows = loop_rows();
  // Finite, but the difference to the start overflows on the first row off.
  rows[0].p_base_tcp_mm->x() = -std::numeric_limits<double>::max();
  rows[100].p_base_tcp_mm->x() = std::numeric_limits<double>::max();
  std::vector<controller::LeadThroughOutput> outputs;
  const auto error = run_loop_replay(loop, rows, "in.csv", &outputs);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->line, rows[100].line);
  EXPECT_NE(error->message.find("non-finite"), std::string::npos) << error->message;
  EXPECT_EQ(outputs.size(), 100u);
}

// ---------------------------------------------------------------------------------------------
// The real command

struct CommandResult {
  testing::ProcessResult process;
  bool output_exists;
};

CommandResult run_replay_command(const TemporaryFolder& folder, const std::string& controller,
                                 const std::string& input_text, const std::string& params_text,
                                 const std::string& rotational_params_text = "") {
  const fs::path input = folder.path() / "in.csv";
  const fs::path output = folder.path() / "out.csv";
  fs::remove(output);
  write_text(input, input_text);
  std::string arguments = "replay --controller " + controller + " --input " + input.string() +
                          " --output " + output.string();
  if (!params_text.empty()) {
    write_text(folder.path() / "p.yaml", params_text);
    arguments += " --params " + (folder.path() / "p.yaml").string();
  }
  if (!rotational_params_text.empty()) {
    write_text(folder.path() / "r.yaml", rotational_params_text);
    arguments += " --rotational-params " + (folder.path() / "r.yaml").string();
  }
  return {run_ltsim(arguments), fs::exists(output)};
}

// Only out.csv may be left: no temporary file either.
std::vector<std::string> files_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(ReplayCommand, BadInputExitsTwoNamingFileLineColumnAndWritesNothing) {
  TemporaryFolder folder("replay_bad_input");
  const std::string in = (folder.path() / "in.csv").string();
  const std::string row = "0,1,5,0,0,0,0,0\n";
  struct Case {
    std::string name, text, location;
  };
  const std::vector<Case> cases{
      {"missing column", "t,f_switch,F1x,F1y,F1z,F2x,F2y\n" + row, ":1:1: error: "},
      {"text in a number", std::string(kHeader) + row + "0.004,1,5,x,0,0,0,0\n",
       ":3:11: error: F1y"},
      {"NaN", std::string(kHeader) + "0,1,5,0,0,NaN,0,0\n", ":2:11: error: F2x"},
      {"too few fields", std::string(kHeader) + "0,1,5,0\n", ":2:8: error: "},
      {"t not stepping by Ts", std::string(kHeader) + row + "0.005,1,5,0,0,0,0,0\n",
       ":3:1: error: t"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const CommandResult result = run_replay_command(folder, "fmod", c.text, "");
    EXPECT_EQ(result.process.exit_code, kExitBadInput);
    EXPECT_NE(result.process.output.find(in + c.location), std::string::npos)
        << result.process.output;
    EXPECT_FALSE(result.output_exists);
    EXPECT_EQ(files_in(folder.path()), (std::vector<std::string>{"in.csv"}));
  }
}

TEST(ReplayCommand, BadParamsExitTwo) {
  TemporaryFolder folder("replay_bad_params");
  const std::string params = (folder.path() / "p.yaml").string();
  const std::string text = csv_of(realistic_rows());
  struct Case {
    std::string name, yaml, expected;
  };
  const std::vector<Case> cases{
      {"unknown key", "Fmax: 25\nF2lin: 5\n",
       params + ":2:1: error: F2lin: unknown key 'F2lin' (did you mean 'F2lim'?)"},
      {"wrong type", "Fmax: lots\n", params + ":1:7: error: Fmax: expected a number, got 'lots'"},
      {"invalid value", "Tfilter: -1\n", params + ":1:10: error: Tfilter: must be"},
      {"second document", "Fmax: 25\n---\nFmax: 30\n",
       params + ":3:1: error: a second YAML document; the file must hold one"},
      {"mass that overflows the update", "mass: 1e-300\n", params + ":1:7: error: mass: must be >= 1e-06"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const CommandResult result = run_replay_command(folder, "fmod", text, c.yaml);
    EXPECT_EQ(result.process.exit_code, kExitBadInput);
    EXPECT_NE(result.process.output.find(c.expected), std::string::npos) << result.process.output;
    EXPECT_FALSE(result.output_exists);
  }
}

// Parameters whose update would overflow (d/m = 1e300/1e-10) are refused before any row runs;
// RunReplay.NonFiniteOutputNamesTheRow covers the run-time check behind them.
TEST(ReplayCommand, ParametersThatOverflowTheOutputAreRefusedWritingNothing) {
  TemporaryFolder folder("replay_non_finite");
  const CommandResult result =
      run_replay_command(folder, "fmod", csv_of(realistic_rows()), "damping: 1e300\nmass: 1e-10\n");
  EXPECT_EQ(result.process.exit_code, kExitBadInput);
  const std::string params = (folder.path() / "p.yaml").string();
  EXPECT_NE(result.process.output.find(params + ":2:7: error: mass: must be >= 1e-06"), std::string::npos)
      << result.process.output;
  EXPECT_FALSE(result.output_exists);
}

TEST(ReplayCommand, FmodOutputMatchesInProcessRunExactly) {
  TemporaryFolder folder("replay_fmod");
  const std::vector<ReplayRow> rows = realistic_rows();
  const CommandResult result = run_replay_command(folder, "fmod", csv_of(rows), "");
  ASSERT_EQ(result.process.exit_code, kExitOk) << result.process.output;
  EXPECT_EQ(files_in(folder.path()), (std::vector<std::string>{"in.csv", "out.csv"}));

  std::string header;
  const auto table = read_numbers(read_text(folder.path() / "out.csv"), &header);
  EXPECT_EQ(header,
            "t,dvx,dvy,dvz,betax,betay,betaz,Fmodx,Fmody,Fmodz,filtF2x,filtF2y,filtF2z,"
            "dfiltF2x,dfiltF2y,dfiltF2z,topdvx,topdvy,topdvz,topF2x,topF2y,topF2z,"
            "boostx,boosty,boostz");
  ASSERT_EQ(table.size(), rows.size());
  controller::Fmod fmod{controller::FmodParams{}};
  const std::vector<controller::ControllerOutput> expected = step_directly(fmod, rows);
  bool saw_beta_one = false;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(table[i].size(), 25u);
    ASSERT_EQ(table[i][0], rows[i].t_s);
    for (int axis = 0; axis < 3; ++axis) {
      ASSERT_EQ(table[i][1 + axis], expected[i].dv_mm_s[axis]) << "row " << i;
      ASSERT_EQ(table[i][4 + axis], expected[i].beta[axis]) << "row " << i;
      ASSERT_EQ(table[i][22 + axis], expected[i].boost[axis]) << "row " << i;
    }
    saw_beta_one = saw_beta_one || expected[i].beta.x() == 1.0;
  }
  EXPECT_TRUE(saw_beta_one);  // the recording does reach the restrictive mode
}

TEST(ReplayCommand, ImpedanceLeavesFmodColumnsZero) {
  TemporaryFolder folder("replay_impedance");
  const std::vector<ReplayRow> rows = realistic_rows();
  const CommandResult result =
      run_replay_command(folder, "impedance", csv_of(rows), "damping: 0.2\n");
  ASSERT_EQ(result.process.exit_code, kExitOk) << result.process.output;
  std::string header;
  const auto table = read_numbers(read_text(folder.path() / "out.csv"), &header);
  ASSERT_EQ(table.size(), rows.size());
  controller::ImpedanceParams params;
  params.damping = 0.2;
  controller::Impedance impedance(params);
  const std::vector<controller::ControllerOutput> expected = step_directly(impedance, rows);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) ASSERT_EQ(table[i][1 + axis], expected[i].dv_mm_s[axis]);
    for (std::size_t column = 4; column < 25; ++column) ASSERT_EQ(table[i][column], 0.0);
  }
}

TEST(ReplayCommand, ContactFrameFmodReplaysWithItsOwnParameters) {
  TemporaryFolder folder("replay_contact_frame");
  const std::vector<ReplayRow> rows = realistic_rows();
  const CommandResult result =
      run_replay_command(folder, "contact_frame_fmod", csv_of(rows), "normal_threshold_N: 0.4\nF2lim: 3\n");
  ASSERT_EQ(result.process.exit_code, kExitOk) << result.process.output;
  std::string header;
  const auto table = read_numbers(read_text(folder.path() / "out.csv"), &header);
  ASSERT_EQ(table.size(), rows.size());
  controller::ContactFrameFmodParams params;
  params.normal_threshold_N = 0.4;
  params.F2lim = 3.0;
  controller::ContactFrameFmod contact(params);
  const std::vector<controller::ControllerOutput> expected = step_directly(contact, rows);
  bool saw_beta_one = false;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      ASSERT_EQ(table[i][1 + axis], expected[i].dv_mm_s[axis]) << "row " << i;
      ASSERT_EQ(table[i][4 + axis], expected[i].beta[axis]) << "row " << i;
    }
    saw_beta_one = saw_beta_one || expected[i].beta.x() == 1.0;
  }
  EXPECT_TRUE(saw_beta_one);  // the normal axis reaches the restrictive mode
}

TEST(ReplayCommand, PositionsReplayTheWholeLoop) {
  // The same forces without positions replay the controller alone; with them, its columns are
  // the same and the loop's follow.
  TemporaryFolder folder("replay_loop");
  const std::vector<ReplayRow> rows = loop_rows();
  const CommandResult result = run_replay_command(folder, "impedance", loop_csv_of(rows), "");
  ASSERT_EQ(result.process.exit_code, kExitOk) << result.process.output;
  std::string header;
  const auto table = read_numbers(read_text(folder.path() / "out.csv"), &header);
  EXPECT_EQ(header, "t,dvx,dvy,dvz,betax,betay,betaz,Fmodx,Fmody,Fmodz,filtF2x,filtF2y,filtF2z,"
                    "dfiltF2x,dfiltF2y,dfiltF2z,topdvx,topdvy,topdvz,topF2x,topF2y,topF2z,"
                    "boostx,boosty,boostz,vzx,vzy,vzz,refx,refy,refz,phase");
  ASSERT_EQ(table.size(), rows.size());
  controller::Impedance impedance{controller::ImpedanceParams{}};
  const std::vector<controller::ControllerOutput> alone = step_directly(impedance, rows);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(table[i].size(), 32u);
    ASSERT_EQ(table[i][1], alone[i].dv_mm_s.x()) << "row " << i;
    ASSERT_EQ(table[i][25], 0.0) << "row " << i;  // held at the zone's face
  }
  EXPECT_EQ(table[0][31], 0.0);      // waiting
  EXPECT_EQ(table[50][31], 1.0);     // leading
  EXPECT_EQ(table[104][31], 2.0);    // backtracking
  EXPECT_NEAR(table[104][28], 170.0 - 5 * 0.2, 1e-12);
}

// Torque columns turn rotational lead-through on: T1z = 500 N·mm held for 1 s (10 time constants
// J/D = 0.1 s) turns at T1 / D = 0.5 rad/s, in the controller-only replay and in the loop's, whose
// command is zero once f_switch is off (the orientation is held while backtracking).
// The twist replays: T1z = 500 N·mm for 1 s, f_switch off after it; without and with positions.
std::array<std::string, 2> twist_inputs() {
  std::string text = "t,f_switch,F1x,F1y,F1z,F2x,F2y,F2z,T1x,T1y,T1z,T2x,T2y,T2z\n";
  std::string with_positions = "t,f_switch,F1x,F1y,F1z,F2x,F2y,F2z,px,py,pz,T1x,T1y,T1z,T2x,T2y,T2z\n";
  for (int k = 0; k <= 260; ++k) {
    const std::string t = g17(k * kTs) + (k < 251 ? ",1" : ",0") + ",0,0,0,0,0,0";
    text += t + ",0,0,500,0,0,0\n";
    with_positions += t + ",10,20,30,0,0,500,0,0,0\n";
  }
  return {text, with_positions};
}

TEST(ReplayCommand, TorqueColumnsReplayTheRotationalController) {
  TemporaryFolder folder("replay_rotational");
  const std::array<std::string, 2> inputs = twist_inputs();
  const std::string& text = inputs[0];
  for (const std::string& input : inputs) {
    const CommandResult result = run_replay_command(folder, "fmod", input, "");
    ASSERT_EQ(result.process.exit_code, kExitOk) << result.process.output;
    std::string header;
    const auto table = read_numbers(read_text(folder.path() / "out.csv"), &header);
    const std::vector<std::string>& rotational = rotational_replay_columns();
    const std::size_t columns = (input == text ? replay_columns() : loop_replay_columns()).size() + rotational.size();
    ASSERT_EQ(table.size(), 261u);
    ASSERT_EQ(table[250].size(), columns);
    const std::size_t wz = columns - rotational.size() + 2;
    EXPECT_NEAR(table[250][wz], 500.0 / controller::RotationalFmodParams{}.damping_Nmm_s_per_rad, 1e-4);
    EXPECT_EQ(table[260][wz], 0.0);
    EXPECT_NE(header.find(",wx_rad_s,wy_rad_s,wz_rad_s,betarotx"), std::string::npos) << header;
  }
}

// --rotational-params sets controller.rotational's keys: twice the damping halves the steady turn
// (T1 / D) in both replays; a bad key is the file's error, and without torque columns the option
// is refused. Each failure exits 2 and writes nothing.
TEST(ReplayCommand, RotationalParamsSetTheRotationalController) {
  TemporaryFolder folder("replay_rotational_params");
  const std::array<std::string, 2> inputs = twist_inputs();
  for (const std::string& input : inputs) {
    const CommandResult result = run_replay_command(folder, "fmod", input, "", "damping_Nmm_s_per_rad: 2000\n");
    ASSERT_EQ(result.process.exit_code, kExitOk) << result.process.output;
    std::string header;
    const auto table = read_numbers(read_text(folder.path() / "out.csv"), &header);
    const std::size_t columns = (input == inputs[0] ? replay_columns() : loop_replay_columns()).size();
    EXPECT_NEAR(table[250][columns + 2], 500.0 / 2000.0, 1e-4);
  }
  const CommandResult misspelt = run_replay_command(folder, "fmod", inputs[0], "", "damping_Nmm_s: 2000\n");
  EXPECT_EQ(misspelt.process.exit_code, kExitBadInput);
  EXPECT_FALSE(misspelt.output_exists);
  EXPECT_NE(misspelt.process.output.find("r.yaml:1:1: error: damping_Nmm_s"), std::string::npos)
      << misspelt.process.output;
  const CommandResult invalid = run_replay_command(folder, "fmod", inputs[0], "", "lever_mm: -1\n");
  EXPECT_EQ(invalid.process.exit_code, kExitBadInput);
  EXPECT_NE(invalid.process.output.find("r.yaml:1:"), std::string::npos) << invalid.process.output;
  EXPECT_NE(invalid.process.output.find("lever_mm"), std::string::npos) << invalid.process.output;
  std::string forces_only = "t,f_switch,F1x,F1y,F1z,F2x,F2y,F2z\n";
  for (int k = 0; k < 10; ++k) forces_only += g17(k * kTs) + ",1,0,0,1,0,0,0\n";
  const CommandResult without_torques = run_replay_command(folder, "fmod", forces_only, "", "lever_mm: 50\n");
  EXPECT_EQ(without_torques.process.exit_code, kExitBadInput);
  EXPECT_FALSE(without_torques.output_exists);
  EXPECT_NE(without_torques.process.output.find("in.csv:1:1: error: --rotational-params needs the torque columns"),
            std::string::npos)
      << without_torques.process.output;
}

}  // namespace
}  // namespace ltsim::tools
