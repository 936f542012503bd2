#pragma once
// `ltsim replay`: runs a controller sample by sample over recorded sensor forces, without the
// simulator, and writes every state. The pure steps (parse, run, format) are functions so tests
// can call them; add_replay_command (tools/cli/commands.h) only wires them to the command line.
//
//   IN.csv   header t,f_switch,F1x,F1y,F1z,F2x,F2y,F2z (any order; other columns are ignored),
//            one row per control sample: t in s stepping by the controller's Ts, f_switch 0 or 1,
//            forces in N in the TCP frame. Blank lines are skipped. With the optional columns
//            px,py,pz (the measured TCP position in mm, base frame; all three or none) the whole
//            robot-side loop is replayed (controller::LeadThrough: anchor, controller, safety
//            zone at its defaults, backtracking), with the TCP frame taken as the base frame and
//            the backtracking starting from the recorded position. With the optional columns
//            T1x,T1y,T1z,T2x,T2y,T2z (the sensors' torques in N·mm, TCP frame, F1's about the grip
//            and F2's about the TCP; all six or none) rotational lead-through is on: the
//            rotational controller (controller/rotational_fmod.h, at its defaults) runs too.
//   OUT.csv  replay_columns() (controller alone) or loop_replay_columns() (the loop), then
//            rotational_replay_columns() when IN.csv has torques, numbers as %.17g; columns a
//            controller does not have are 0.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "controller/force_controller.h"
#include "controller/lead_through.h"
#include "controller/rotational_fmod.h"
#include "tools/scenario/yaml_errors.h"

namespace ltsim::tools {

struct ReplayRow {
  int line = 0;  // in IN.csv, for errors
  double t_s = 0.0;
  bool f_switch = false;
  Eigen::Vector3d F1_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d F2_N = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> p_base_tcp_mm;  // px,py,pz, when the input has them
  // T1x..T2z in N·mm, when the input has them: rotational lead-through.
  std::optional<Eigen::Vector3d> T1_tcp_Nmm;
  std::optional<Eigen::Vector3d> T2_tcp_Nmm;
};

// Consecutive t must differ by Ts within this absolute tolerance, |dt - Ts| <= 1 us: 1 % of the
// smallest Ts (0.1 ms), yet 4 times the rounding of epoch time stamps (a double's step at
// t = 1.7e9 s is 2.4e-7 s), so no skipped, repeated or reversed sample passes at any t.
constexpr double kReplayTimeTolerance_s = 1e-6;

// The columns IN.csv must have, and the position columns it may have (all three or none).
const std::vector<std::string>& replay_input_columns();
const std::vector<std::string>& replay_position_columns();
const std::vector<std::string>& replay_torque_columns();  // all six or none
// The columns of OUT.csv: t, dv, beta, Fmod, then filtF2, dfiltF2, topdv, topF2, boost (x,y,z).
const std::vector<std::string>& replay_columns();
// The loop's OUT.csv: replay_columns(), then the velocity command after the safety zone (vzx..z,
// mm/s, TCP frame), the backtracking position reference (refx..z, mm, base frame, 0 while
// leading) and the phase (controller::LeadThroughPhase: 0 waiting, 1 leading, 2 backtracking,
// 3 at the start).
const std::vector<std::string>& loop_replay_columns();
// With torques, after either: the angular velocity command (wx_rad_s..wz_rad_s, TCP frame), the
// rotational betas (betarotx..z) and the merged torque (Tmodx_Nmm..z).
const std::vector<std::string>& rotational_replay_columns();

// Parses IN.csv's text. Throws InputErrorException at the file, line and column of the first
// problem: missing or repeated column, too few or too many fields, a field that is not a finite
// number, f_switch not 0 or 1, t not stepping by Ts, no rows.
std::vector<ReplayRow> parse_replay_csv(std::string_view text, const std::string& file, double Ts);

// A controller by name ("fmod", "impedance") with its parameters: defaults, overridden by the flat
// YAML mapping in params_file (none when empty). Throws InputErrorException for an unknown name,
// unknown or repeated keys, non-numbers and values the controller's validate() rejects.
struct ReplayController {
  std::unique_ptr<controller::ForceController> controller;
  double Ts = 0.0;  // s, the controller's sample time
};
ReplayController make_replay_controller(const std::string& name, const std::string& params_file);
// The same on the params file's text (empty: the defaults); `params_file` names it in errors.
ReplayController make_replay_controller_text(const std::string& name,
                                             const std::string& params_yaml,
                                             const std::string& params_file);

// Steps the controller once per row into *outputs. Returns the error at the row where the
// controller reported a non-finite result (the outputs up to then are kept).
std::optional<InputError> run_replay(controller::ForceController& controller,
                                     const std::vector<ReplayRow>& rows, const std::string& file,
                                     std::vector<controller::ControllerOutput>* outputs);

// The rotational controller over rows with torques, as run_replay.
std::optional<InputError> run_rotational_replay(controller::RotationalFmod& rotational, const std::vector<ReplayRow>& rows,
                                                const std::string& file,
                                                std::vector<controller::RotationalOutput>* outputs);

// OUT.csv's text for rows and their outputs (same length); rotational_outputs empty, or as long
// (rows with torques).
std::string format_replay_csv(const std::vector<ReplayRow>& rows,
                              const std::vector<controller::ControllerOutput>& outputs,
                              const std::vector<controller::RotationalOutput>& rotational_outputs = {});

// The loop a replay of rows with positions runs: the controller inside a LeadThrough with the
// controller's Ts and the other parameters at their defaults; with `rotational`, the rotational
// controller with those parameters (their Ts the controller's).
controller::LeadThrough make_replay_loop(ReplayController made,
                                         const std::optional<controller::RotationalFmodParams>& rotational = {});
// Steps the loop once per row (rows with positions) into *outputs; the error names the row where
// the loop gave anything but kOk (the outputs up to then are kept).
std::optional<InputError> run_loop_replay(controller::LeadThrough& loop, const std::vector<ReplayRow>& rows,
                                          const std::string& file,
                                          std::vector<controller::LeadThroughOutput>* outputs);
// With torques in the rows, the rotational columns follow.
std::string format_loop_replay_csv(const std::vector<ReplayRow>& rows,
                                   const std::vector<controller::LeadThroughOutput>& outputs);

struct ReplayOptions {
  std::string controller = "fmod";
  std::string params_file;  // empty: the controller's defaults
  // With the input's torque columns: controller.rotational's keys as a flat mapping (empty: the
  // rotational controller's defaults); without them, an error.
  std::string rotational_params_file;
  std::string input_file;
  std::string output_file;
};

// The whole command, the loop when IN.csv has positions: errors go to `errors` as
// "FILE:LINE:COL: error: ..."; returns kExitOk,
// kExitBadInput (bad parameters, input or output path) or kExitFailed (the controller's output
// became non-finite). OUT.csv is written only on success, through a temporary file and rename,
// so a failed replay leaves no new OUT.csv (an older one is left as it was).
int replay(const ReplayOptions& options, std::ostream& errors);

}  // namespace ltsim::tools
