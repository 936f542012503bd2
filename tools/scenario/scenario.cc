#include "tools/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include <Eigen/Geometry>

#include "sim/name_table.h"
#include "sim/units.h"

namespace ltsim::tools {

// The figure's name is its member's: one spelling for both.
#define LTSIM_FIGURE(member, meaning) SummaryFigure{#member, &SummaryFigureValues::member, meaning}
#define LTSIM_ROTATIONAL_FIGURE(member, meaning) RotationalFigure{#member, &RotationalFigureValues::member, meaning}

const std::vector<SummaryFigure>& summary_figures() {
  static const std::vector<SummaryFigure> kFigures{
      LTSIM_FIGURE(peak_F2_N, "largest magnitude of the F2 reading over the run"),
      LTSIM_FIGURE(t_peak_s, "time of peak_F2_N"),
      LTSIM_FIGURE(final_F2_N, "magnitude of the F2 reading at the end of the run"),
      LTSIM_FIGURE(max_penetration_mm, "deepest penetration of the tool into the wall (0 without contact)"),
      LTSIM_FIGURE(contact_losses, "number of times the tool left the wall after touching it"),
      LTSIM_FIGURE(first_contact_s, "time of the first sample in contact with the wall (null without contact)"),
      LTSIM_FIGURE(hold_start_s, "start of the hold window: first_contact_s + the settle time, 1 s (null without contact)"),
      LTSIM_FIGURE(hold_end_s,
       "end of the hold window: when operator.F1 first changes after first_contact_s, or the end of the run "
       "(null without contact)"),
      LTSIM_FIGURE(hold_s, "length of the hold window, max(0, hold_end_s - hold_start_s); 0 without contact"),
      LTSIM_FIGURE(contact_losses_settling, "contact losses after first_contact_s, before the hold window and hold_end_s"),
      LTSIM_FIGURE(contact_losses_holding, "contact losses in the hold window (0 when it is empty)"),
      LTSIM_FIGURE(min_F2_holding_N, "smallest magnitude of the F2 reading in the hold window (null when it is empty)"),
      LTSIM_FIGURE(max_F2_holding_N, "largest magnitude of the F2 reading in the hold window (null when it is empty)"),
      LTSIM_FIGURE(max_tcp_speed_mm_s, "largest TCP speed"),
      LTSIM_FIGURE(max_zone_excess_mm, "largest distance of the TCP outside the safety zone (0 inside)"),
      LTSIM_FIGURE(final_beta, "largest of the three beta components at the end of the run"),
      LTSIM_FIGURE(max_beta, "largest beta component over the run"),
      LTSIM_FIGURE(final_speed_mm_s, "TCP speed at the end of the run"),
      LTSIM_FIGURE(sim_s, "simulated time"),
  };
  return kFigures;
}

const std::vector<RotationalFigure>& rotational_summary_figures() {
  static const std::vector<RotationalFigure> kFigures{
      LTSIM_ROTATIONAL_FIGURE(peak_T2_Nmm, "largest magnitude of the T2 reading (F2's torque about the TCP) over the run"),
      LTSIM_ROTATIONAL_FIGURE(t_peak_T2_s, "time of peak_T2_Nmm"),
      LTSIM_ROTATIONAL_FIGURE(max_betarot, "largest rotational beta component over the run"),
      LTSIM_ROTATIONAL_FIGURE(final_betarot, "largest of the three rotational beta components at the end of the run"),
      LTSIM_ROTATIONAL_FIGURE(max_tcp_rate_rad_s, "largest measured TCP angular speed"),
      LTSIM_ROTATIONAL_FIGURE(final_tcp_rate_rad_s, "measured TCP angular speed at the end of the run"),
  };
  return kFigures;
}

#undef LTSIM_FIGURE
#undef LTSIM_ROTATIONAL_FIGURE

namespace {

template <class Values>
std::vector<std::string> figure_names(const std::vector<FigureOf<Values>>& list) {
  std::vector<std::string> names;
  for (const FigureOf<Values>& figure : list) names.emplace_back(figure.name);
  return names;
}

template <class Values>
std::map<std::string, double> figure_map(const std::vector<FigureOf<Values>>& list, const Values& values) {
  std::map<std::string, double> figures;
  for (const FigureOf<Values>& figure : list) figures.emplace(figure.name, values.*figure.value);
  return figures;
}

}  // namespace

std::vector<std::string> summary_figure_names() { return figure_names(summary_figures()); }

std::map<std::string, double> summary_figure_map(const SummaryFigureValues& values) {
  return figure_map(summary_figures(), values);
}

std::vector<std::string> rotational_summary_figure_names() { return figure_names(rotational_summary_figures()); }

std::map<std::string, double> rotational_summary_figure_map(const RotationalFigureValues& values) {
  return figure_map(rotational_summary_figures(), values);
}

std::vector<std::string> run_figure_names(bool rotational) {
  std::vector<std::string> names = summary_figure_names();
  if (rotational) {
    const std::vector<std::string> rotation = rotational_summary_figure_names();
    names.insert(names.end(), rotation.begin(), rotation.end());
  }
  return names;
}

namespace {

// A profile's value at t_s and its slope (non-zero only on a ramp), for force and target points:
// a point holds its value, a ramp point is reached linearly from the previous one; zero before
// the first point.
template <class Point>
std::pair<Eigen::Vector3d, Eigen::Vector3d> profile_at(const std::vector<Point>& profile, double t_s,
                                                       Eigen::Vector3d Point::*value) {
  const auto next = std::upper_bound(
      profile.begin(), profile.end(), t_s,
      [](double t, const Point& point) { return t < point.t_s; });
  const bool started = next != profile.begin();
  const Eigen::Vector3d held = started ? (*std::prev(next)).*value : Eigen::Vector3d::Zero();
  const double held_since_s = started ? std::prev(next)->t_s : 0.0;
  if (next != profile.end() && next->ramp && t_s >= held_since_s) {
    // t_s < next->t_s here, so the span is positive.
    const double span_s = next->t_s - held_since_s;
    const Eigen::Vector3d slope = ((*next).*value - held) / span_s;
    return {held + (t_s - held_since_s) / span_s * ((*next).*value - held), slope};
  }
  return {held, Eigen::Vector3d::Zero()};
}

// The earliest time t >= from_s from which at(t) is no longer at(from_s), over a profile's point
// times (see ScaledForceProfile::first_change_from).
template <class Point, class At>
std::optional<double> first_change(const std::vector<Point>& points, double from_s, At at) {
  const Eigen::Vector3d held = at(from_s);
  // Between two point times the value is linear, so on [a, b) it is constant exactly when it
  // has the same value at a and half way.
  double a = from_s;
  for (const Point& point : points) {
    const double b = point.t_s;
    if (b <= a) continue;
    if (at(a + 0.5 * (b - a)) != held) return a;  // a ramp from a
    if (at(b) != held) return b;                  // a step at b
    a = b;
  }
  return std::nullopt;  // the last point's value holds to the end
}

}  // namespace

Eigen::Vector3d force_at(const ForceProfile& profile, double t_s) {
  return profile_at(profile, t_s, &ForcePoint::force_N).first;
}

Eigen::Vector3d torque_at(const ForceProfile& profile, double t_s) {
  return profile_at(profile, t_s, &ForcePoint::torque_Nmm).first;
}

sim::HandTargetState HandConfig::target_at(double t_s) const {
  const auto [offset_mm, velocity_mm_s] = profile_at(target, t_s, &HandTargetPoint::position_mm);
  return {offset_mm, velocity_mm_s};
}

std::optional<double> HandConfig::push_change_from(double from_s) const {
  const auto next = std::upper_bound(target.begin(), target.end(), from_s,
                                     [](double t, const HandTargetPoint& point) { return t < point.t_s; });
  const double settled_s = next != target.end() && next->ramp ? next->t_s : from_s;
  return first_change(target, settled_s, [this](double t_s) { return target_at(t_s).offset_mm; });
}

std::array<double, 2> resolved_window_s(const TimeWindow& window, std::optional<double> t_peak_s, double end_s) {
  if (!window.impact) return window.span_s;
  if (!t_peak_s || !std::isfinite(*t_peak_s)) {
    throw std::invalid_argument("window impact: the run has no peak F2 time (t_peak_s)");
  }
  return {std::max(0.0, *t_peak_s - kImpactHalfWindow_s), std::min(end_s, *t_peak_s + kImpactHalfWindow_s)};
}

std::optional<double> ScaledForceProfile::first_change_from(double from_s) const {
  return first_change(points, from_s, [this](double t_s) { return at(t_s); });
}

bool f_switch_at(const SwitchProfile& profile, double t_s) {
  const auto next = std::upper_bound(
      profile.begin(), profile.end(), t_s,
      [](double t, const SwitchPoint& point) { return t < point.t_s; });
  return next != profile.begin() && std::prev(next)->on;
}


const std::vector<RobotModelSpec>& robot_models() {
  static const std::vector<RobotModelSpec> kModels{{RobotModel::kMujoco, "mujoco"}, {RobotModel::kRigid, "rigid"}};
  return kModels;
}

const char* robot_model_name(RobotModel model) { return sim::spec_in(robot_models(), &RobotModelSpec::model, model).name; }

const std::vector<std::string>& robot_model_names() {
  static const std::vector<std::string> kNames = sim::names_of(robot_models());
  return kNames;
}

const std::vector<ControllerTypeSpec>& controller_types() {
  static const std::vector<ControllerTypeSpec> kTypes{{ControllerType::kFmod, "fmod"},
                                                      {ControllerType::kImpedance, "impedance"},
                                                      {ControllerType::kBorderImpedance, "border_impedance"},
                                                      {ControllerType::kContactFrameFmod, "contact_frame_fmod"}};
  return kTypes;
}

const char* controller_type_name(ControllerType type) {
  return sim::spec_in(controller_types(), &ControllerTypeSpec::type, type).name;
}

const std::vector<std::string>& controller_type_names() {
  static const std::vector<std::string> kNames = sim::names_of(controller_types());
  return kNames;
}

ControllerType ControllerConfig::type() const {
  // By the alternative's type, not its position in the variant.
  struct TypeOf {
    ControllerType operator()(const controller::FmodParams&) const { return ControllerType::kFmod; }
    ControllerType operator()(const controller::ImpedanceParams&) const { return ControllerType::kImpedance; }
    ControllerType operator()(const controller::BorderImpedanceParams&) const {
      return ControllerType::kBorderImpedance;
    }
    // An exact match, so it wins over the FmodParams it derives from.
    ControllerType operator()(const controller::ContactFrameFmodParams&) const {
      return ControllerType::kContactFrameFmod;
    }
  };
  return std::visit(TypeOf{}, params);
}

Eigen::Matrix3d SafetyZoneConfig::R_base_zone() const {
  const Eigen::Vector3d rotation_rad = rotation_deg * sim::rad_from_deg(1.0);
  return (Eigen::AngleAxisd(rotation_rad.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rotation_rad.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rotation_rad.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

sim::WallParameters wall_parameters(const WallConfig& wall) {
  sim::WallParameters parameters;
  if (wall.preset) parameters = sim::wall_preset(*wall.preset);
  if (wall.stiffness_N_per_mm) parameters.stiffness_N_per_mm = *wall.stiffness_N_per_mm;
  if (wall.elastic_stiffness_N_per_mm) parameters.stiffness_N_per_mm = *wall.elastic_stiffness_N_per_mm;
  if (wall.damping_N_s_per_mm) parameters.damping_N_s_per_mm = *wall.damping_N_s_per_mm;
  if (wall.crush_force_N) parameters.crush_force_N = *wall.crush_force_N;
  return parameters;
}

std::array<double, sim::kArmJointCount> q0_rad(const RobotConfig& robot) {
  std::array<double, sim::kArmJointCount> q_rad{};
  for (int j = 0; j < sim::kArmJointCount; ++j) q_rad[j] = sim::rad_from_deg(robot.q0_deg[j]);
  return q_rad;
}

bool ExpectBound::holds(double value) const {
  if (std::isnan(value)) return false;
  return (!min || value >= *min) && (!max || value <= *max);
}

}  // namespace ltsim::tools
