#pragma once
// A scenario: one closed-loop run of the simulated lead-through cell, as written in a scenario
// YAML file (scenarios/README.md documents every key, unit, default and range). Plain data plus
// the pure functions that read its time profiles. Loading and validation: scenario_loader.h;
// sweeps and shards: sweep.h. Where the sim has the struct a section sets (timing, sensors) the
// scenario holds it; its own sections are named *Config.
//
// Frames: F1 (handle) and F2 (tool) forces are in the TCP frame and are forces ON the robot, so
// pushing the handle in +x gives F1x > 0 and a wall met while moving in +x gives F2x < 0.

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "controller/border_impedance.h"
#include "controller/contact_frame_fmod.h"
#include "controller/fmod.h"
#include "controller/impedance.h"
#include "controller/parameter_checks.h"
#include "controller/rotational_fmod.h"
#include "controller/safety_zone.h"
#include "sim/axis_servo.h"
#include "sim/force_sensors.h"
#include "sim/operator_hand.h"
#include "sim/robot_model.h"
#include "sim/sample_timing.h"
#include "sim/wall.h"

namespace ltsim::tools {

// The figures the runner reports for every run; `expect` may bound any of them. summary_figures()
// is the single source of truth for their names, for the runner (SummaryAccumulator fills the
// struct's members), results, the loader and scenarios/README.md.
struct SummaryFigureValues {
  double peak_F2_N = 0.0, t_peak_s = 0.0, final_F2_N = 0.0, max_penetration_mm = 0.0;
  double contact_losses = 0.0, first_contact_s = 0.0, hold_start_s = 0.0, hold_end_s = 0.0, hold_s = 0.0;
  double contact_losses_settling = 0.0, contact_losses_holding = 0.0;
  double min_F2_holding_N = 0.0, max_F2_holding_N = 0.0;
  double max_tcp_speed_mm_s = 0.0, max_zone_excess_mm = 0.0, final_beta = 0.0, max_beta = 0.0;
  double final_speed_mm_s = 0.0, sim_s = 0.0;
};
// With controller.rotational these figures follow the others (summary.json, results.csv, expect);
// a run without rotation has none of them, so its files are as they were before rotation existed.
struct RotationalFigureValues {
  double peak_T2_Nmm = 0.0, t_peak_T2_s = 0.0, max_betarot = 0.0, final_betarot = 0.0;
  double max_tcp_rate_rad_s = 0.0, final_tcp_rate_rad_s = 0.0;
};
template <class Values>
struct FigureOf {
  const char* name;  // the member's name
  double Values::*value;
  const char* meaning;
};
using SummaryFigure = FigureOf<SummaryFigureValues>;
using RotationalFigure = FigureOf<RotationalFigureValues>;
const std::vector<SummaryFigure>& summary_figures();
std::vector<std::string> summary_figure_names();
// Each figure's value by its name.
std::map<std::string, double> summary_figure_map(const SummaryFigureValues& values);
const std::vector<RotationalFigure>& rotational_summary_figures();
std::vector<std::string> rotational_summary_figure_names();
std::map<std::string, double> rotational_summary_figure_map(const RotationalFigureValues& values);
// The figures a run has, in the documented order: summary_figure_names(), then with rotation
// (controller.rotational) rotational_summary_figure_names().
std::vector<std::string> run_figure_names(bool rotational);

// A piecewise force profile. A point holds its force from its t_s until the next point; a point
// with `ramp` is instead reached linearly from the previous point's force (from zero at t = 0
// for the first point). Before the first point the force is zero. Times are non-decreasing.
// A point's torque (rotational lead-through, TCP frame, N·mm, on the robot) follows the same rules.
struct ForcePoint {
  double t_s = 0.0;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  bool ramp = false;
  Eigen::Vector3d torque_Nmm = Eigen::Vector3d::Zero();  // last: {t, force, ramp} still initialises a point
};
using ForceProfile = std::vector<ForcePoint>;

Eigen::Vector3d force_at(const ForceProfile& profile, double t_s);
Eigen::Vector3d torque_at(const ForceProfile& profile, double t_s);

// f_switch holds each point's state from its t_s until the next point; off before the first.
struct SwitchPoint {
  double t_s = 0.0;
  bool on = false;
};
using SwitchProfile = std::vector<SwitchPoint>;

bool f_switch_at(const SwitchProfile& profile, double t_s);

// A force profile and the factor it is multiplied by (operator.F1_scale, disturbance.F2_scale).
struct ScaledForceProfile {
  ForceProfile points;
  double scale = 1.0;

  Eigen::Vector3d at(double t_s) const { return scale * force_at(points, t_s); }
  Eigen::Vector3d torque_Nmm_at(double t_s) const { return scale * torque_at(points, t_s); }

  // The earliest time t >= from_s from which the force is no longer at(from_s): a step to another
  // force (that point's t), or the start of a ramp to another force (the previous point's t, or
  // from_s itself when the ramp is under way at from_s). None when the force holds from from_s on.
  std::optional<double> first_change_from(double from_s) const;
};

// operator.hand: the operator's hand as a spring-damper following a target (sim/operator_hand.h),
// instead of the force profile operator.F1. The target is a profile of positions relative to the
// handle's start, in the TCP frame at the start pose, with the force profile's semantics: a point
// holds its position from its t_s, a point with `ramp` is reached linearly from the previous one
// (from the start at t = 0 for the first); before the first point the target is the start.
struct HandTargetPoint {
  double t_s = 0.0;
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
  bool ramp = false;
};

struct HandConfig {
  std::optional<sim::HandPreset> preset;  // none: both values given
  sim::HandImpedance impedance;           // the preset's, overridden by the values given
  std::vector<HandTargetPoint> target;

  // The target and its velocity (the slope of a ramp under way, else 0) at t_s.
  sim::HandTargetState target_at(double t_s) const;
  // Where the operator's push changes, for the hold window (tools/summary.h): the target's motion
  // under way at from_s (a ramp) is the push itself, so the first change after that ramp's end;
  // none when the target holds from then on.
  std::optional<double> push_change_from(double from_s) const;
};

// Bounds of the timing keys and the run's length, checked at load (in floating point, before any
// conversion to a count), each with its reason:
// - Ts from 0.1 ms to 100 ms: the thesis's robot samples at 4 ms; outside this range the 4 ms
//   controller's parameters (filter constants, nbrsamples) lose their meaning.
// - physics_dt from 10 µs to Ts: below 10 µs a sample would need more than 10,000 MuJoCo steps.
// - delay_samples up to 250: one second of delay at 4 ms (the thesis's robot has one sample);
//   the delay line holds that many commands.
// - duration up to one hour: at the default timing that is 900,000 samples and a log of about
//   480 MB; longer runs are a mistake far more often than an intent.
constexpr double kMinTs_s = controller::kMinTs_s;
constexpr double kMaxTs_s = controller::kMaxTs_s;
constexpr double kMinPhysicsDt_s = 1e-5;
constexpr long long kMaxDelaySamples = 250;
constexpr double kMaxDuration_s = 3600.0;
// Seeds up to 2^53: every integer up to there is exact in the double the loader reads.
constexpr long long kMaxSeed = 9007199254740992LL;
// A sweep's variant count, checked as it is multiplied. A variant is made from its index when a
// shard runs it (tools/scenario/sweep.h, SweepGrid), so the grid is never held: the cap is what merging
// the shards' tables holds (scenarios/README.md, "Bounds"). One process runs at most
// kMaxHeldVariants of them.
constexpr std::size_t kMaxSweepVariants = 10000000;

// At 10,000 N/mm the IRB 140's fastest elastic mode (axis 3) is about 1,400 rad/s, 0.7 rad per
// 0.5 ms physics step; MuJoCo integrates joint springs explicitly, and stiffer arms were measured
// to chatter numerically (30,000 N/mm: 10 contact losses on ch4_sim5 where 10,000 has 2).
constexpr double kMaxArmStiffness_N_per_mm = 10000.0;
// The axis controllers' gains must stay well below the motor's own velocity loop, 1/tau = 1000/s
// (scenes/README.md), which the servo model takes as instantaneous (sim/axis_servo.h): a quarter.
constexpr double kMaxServoGain_per_s = 250.0;
// The shipped scene's arm as it is: its softest TCP axis at the default pose.
constexpr double kSceneArmStiffness_N_per_mm = 1000.0;

// How the robot is simulated: the IRB 140 in MuJoCo (sim::World), or the thesis's rigid arm with
// its spring wall (sim::RigidCell, thesis Fig 4.6), which takes only the start pose from the scene.
enum class RobotModel { kMujoco, kRigid };
// A robot.model's name in scenario files. robot_models() holds each model once; the loader reads
// a name through it (as wall.preset through sim::wall_presets()), never by the enum's order.
struct RobotModelSpec {
  RobotModel model;
  const char* name;
};
const std::vector<RobotModelSpec>& robot_models();
const char* robot_model_name(RobotModel model);
const std::vector<std::string>& robot_model_names();  // robot_models()' names, in its order

struct RobotConfig {
  std::array<double, 6> q0_deg{0.0, 20.0, 10.0, 0.0, 60.0, 0.0};
  std::string scene_path;  // the MJCF scene; relative paths are resolved by the loader
  // The static stiffness of the arm's softest TCP axis at q0 (sim/arm_compliance.h); unset: the
  // scene's flex joints as they are (1,000 N/mm along the tool axis at the default pose).
  std::optional<double> arm_stiffness_N_per_mm;
  // The axis controllers' gains (sim/axis_servo.h); the physics only, like the arm's stiffness.
  sim::AxisServoSettings servo;
  RobotModel model = RobotModel::kMujoco;
};
// robot.q0_deg in radians.
std::array<double, sim::kArmJointCount> q0_rad(const RobotConfig& robot);

// A plane the tool meets, placed relative to the TCP's start: the surface is distance_mm along
// direction_tcp (the direction of travel towards it) and its normal points back along
// -direction_tcp. Unset optionals take the preset's value (sim/wall.h); an explicit wall (no
// preset) always has stiffness_N_per_mm and damping_N_s_per_mm set.
struct WallConfig {
  std::optional<sim::WallPreset> preset;
  std::optional<double> stiffness_N_per_mm;
  std::optional<double> damping_N_s_per_mm;
  std::optional<double> crush_force_N;               // styrofoam only
  std::optional<double> elastic_stiffness_N_per_mm;  // styrofoam only
  double distance_mm = 0.0;
  Eigen::Vector3d direction_tcp = Eigen::Vector3d::UnitX();  // unit length
};
// The wall the cell is given: the preset's values, overridden by explicit ones.
sim::WallParameters wall_parameters(const WallConfig& wall);

enum class ControllerType { kFmod, kImpedance, kBorderImpedance, kContactFrameFmod };
// A controller.type's name in scenario files, each type once, read as robot_models() is.
struct ControllerTypeSpec {
  ControllerType type;
  const char* name;
};
const std::vector<ControllerTypeSpec>& controller_types();
const char* controller_type_name(ControllerType type);
const std::vector<std::string>& controller_type_names();  // controller_types()' names, in its order

using ControllerParams = std::variant<controller::FmodParams, controller::ImpedanceParams,
                                      controller::BorderImpedanceParams, controller::ContactFrameFmodParams>;

struct ControllerConfig {
  ControllerParams params;  // the chosen controller's parameters, defaults overridden by the file
  // controller.rotational: rotational lead-through (controller/rotational_fmod.h); none: off, the
  // orientation held.
  std::optional<controller::RotationalFmodParams> rotational;

  ControllerType type() const;  // of the alternative params holds
};

// The thesis's safety zone: a cube of half side limit_mm centred where the TCP is when f_switch
// turns on, rotated by rotation_deg relative to the base frame; or, with planes, the convex zone
// they bound (base frame, relative to the same centre, unit outward normals).
struct SafetyZoneConfig {
  double limit_mm = 100.0;
  double hyst_mm = 1.0;
  std::array<bool, 3> ctrldir{true, true, true};  // controlled TCP directions x, y, z
  // Fixed-axis rotations about base x, then y, then z: R_base_zone = Rz * Ry * Rx.
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();
  std::vector<controller::ZonePlane> planes;  // empty: the cube

  Eigen::Matrix3d R_base_zone() const;
};

// A bound on one summary figure; at least one side is set.
struct ExpectBound {
  std::string figure;  // one of summary_figure_names(), or rotational_summary_figure_names() with rotation
  std::optional<double> min;
  std::optional<double> max;

  // NaN never holds.
  bool holds(double value) const;
};

// One review video of `video:`, rendered by `ltsim batch --video` into DIR/NAME/<name>.mp4.
// Bounds checked at load; the camera and the scene's offscreen buffer when a batch starts.
constexpr int kMinVideoWidth = 160;  // below it MuJoCo's text covers most of the picture
constexpr int kMinVideoHeight = 120;
constexpr int kMaxVideoSide = 4096;
constexpr double kMaxVideoFps = 240.0;
constexpr double kMaxSlowmo = 1000.0;
// window: impact spans this much either side of the peak |F2| (t_peak_s): a crash's approach,
// impact and first rebound at the thesis's speeds (at most 100 mm/s: 10 mm of travel).
constexpr double kImpactHalfWindow_s = 0.1;

// A span of a run's time: [t0_s, t1_s], or `impact`: kImpactHalfWindow_s either side of t_peak_s.
struct TimeWindow {
  bool impact = false;
  std::array<double, 2> span_s{0.0, 0.0};  // when not impact
};

// The span of `window`; an impact window is clipped to [0, end_s]. std::invalid_argument for an
// impact window without a t_peak_s (a run without a peak, e.g. a failed one).
std::array<double, 2> resolved_window_s(const TimeWindow& window, std::optional<double> t_peak_s, double end_s);

struct VideoSpec {
  std::string name = "video";  // folder-safe; unique in the scenario
  std::string camera = "overview";
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  double slowmo = 1.0;
  std::optional<TimeWindow> window;  // none: the whole run
  bool first_variant_only = false;  // variants: first, for a sweep
  int line = 0;  // the entry's position in source_file, for batch-level errors
  int column = 0;
};

// One `sweep:` entry: a dotted key path and its values as written in the file.
struct SweepAxis {
  std::string key_path;
  std::vector<std::string> values;
};

// One variant's choice from each sweep axis: (key path, value), in sweep order.
using SweepPoint = std::vector<std::pair<std::string, std::string>>;

struct Scenario {
  std::string name;  // folder-safe: [A-Za-z0-9_.=-]
  std::string description;
  double duration_s = 0.0;
  sim::SampleTiming timing;
  RobotConfig robot;
  std::optional<WallConfig> wall;  // none: free space
  ControllerConfig controller;
  SafetyZoneConfig safety_zone;
  // Applied to both force sensors; seed is the file's top-level `seed`.
  sim::ForceSensorSettings sensors;
  ScaledForceProfile operator_F1;     // operator.F1: the operator's force on the handle
  std::optional<HandConfig> operator_hand;  // operator.hand, instead of operator.F1
  ScaledForceProfile disturbance_F2;  // disturbance.F2: an external force on the tool
  SwitchProfile f_switch{{0.0, true}};
  std::vector<ExpectBound> expect;  // in file order
  std::vector<VideoSpec> videos;    // `video:`; empty: none
  std::vector<SweepAxis> sweep;     // in file order; empty for a sweep variant

  // Where it came from. source_yaml is the text the scenario was loaded from; for a sweep variant
  // it is the variant alone (its values applied, its own name, no sweep), loadable on its own
  // from source_file's folder.
  std::string source_file;
  std::string source_yaml;
  std::string source_sha256;  // of source_file's text as read; a variant keeps its file's
  int name_line = 0;  // the position of `name:`'s value in source_file, for batch-level errors
  int name_column = 0;

  // For a sweep variant: the file's own name and the values applied. Empty otherwise.
  std::string base_name;
  SweepPoint sweep_point;
  // The variant's position in its file's grid (sweep.h), and the grid's size; 0 of 1 without a
  // sweep. `ltsim merge` checks a batch's shards by them.
  std::size_t variant_index = 0;
  std::size_t variant_count = 1;
};

}  // namespace ltsim::tools
