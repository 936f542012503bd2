#include "sim/rigid_cell.h"

#include <cmath>
#include <stdexcept>

#include "sim/units.h"

namespace ltsim::sim {

std::string RigidCellSettings::validate() const {
  if (!(timing.Ts_s > 0.0) || !std::isfinite(timing.Ts_s)) return "Ts must be > 0";
  if (timing.delay_samples < 0) return "delay_samples must be >= 0";
  if (const std::string error = sensors.validate(); !error.empty()) return error;
  return "";
}

RigidCell::RigidCell(const RigidCellSettings& settings, const ArmPose& start)
    : settings_(settings),
      start_(start),
      sensors_(settings.sensors, /*torques=*/false),
      command_line_(settings.timing.delay_samples),
      tcp_position_world_mm_(start.tcp_position_world_mm) {
  if (const std::string error = settings.validate(); !error.empty()) {
    throw std::invalid_argument("rigid cell: " + error);
  }
}

void RigidCell::place_wall_ahead_of_tcp(const WallParameters& wall, double distance_mm,
                                        const Eigen::Vector3d& direction_tcp) {
  const Eigen::Vector3d direction_world = (R_world_tcp() * direction_tcp).normalized();
  wall_ = WallModel(wall, m_from_mm(tcp_position_world_mm_ + distance_mm * direction_world), -direction_world);
  // The orientation is fixed, so the normal in the TCP frame is exactly -direction.
  wall_normal_tcp_ = -direction_tcp.normalized();
  penetration_mm_ = 0.0;
  update_contact();
}

void RigidCell::update_contact() {
  if (!wall_) return;
  const Eigen::Vector3d tcp_m = m_from_mm(tcp_position_world_mm_);
  wall_->give_way(wall_->penetration_m(tcp_m));
  const double previous_mm = penetration_mm_;
  penetration_mm_ = mm_from_m(wall_->penetration_m(tcp_m));
  // Relative to the surface: 0 while a Styrofoam wall gives way at the TCP's pace.
  const double rate_mm_s = (penetration_mm_ - previous_mm) / settings_.timing.Ts_s;
  wall_force_N_ = wall_->spring_force_N(penetration_mm_, rate_mm_s);
}

void RigidCell::grip_handle(const OperatorHand& hand) {
  hand_.emplace(hand, tcp_position_world_mm_, start_.R_world_tcp);
}

SensorReadings RigidCell::raw_sensors() const {
  SensorReadings raw;
  raw.F1_tcp_N = handle_force_tcp_N_;
  if (hand_) {
    const double t_s = samples_stepped_ * settings_.timing.Ts_s;
    raw.F1_tcp_N += start_.R_world_tcp.transpose() *
                    hand_->force_world_N(t_s, tcp_position_world_mm_, tcp_velocity_world_mm_s_);
  }
  raw.F2_tcp_N = wall_force_N_ * wall_normal_tcp_ + tool_force_tcp_N_;
  return raw;
}

void RigidCell::set_handle_torque_tcp_Nmm(const Eigen::Vector3d&) {
  throw std::logic_error("the rigid cell holds the start orientation: no torque on the handle");
}

void RigidCell::set_tool_torque_tcp_Nmm(const Eigen::Vector3d&) {
  throw std::logic_error("the rigid cell holds the start orientation: no torque on the tool");
}

void RigidCell::command_tcp_twist(const Eigen::Vector3d&, const Eigen::Vector3d&) {
  throw std::logic_error("the rigid cell holds the start orientation: no angular velocity command");
}

void RigidCell::capture_sensor_offsets() { sensors_.capture_offsets(raw_sensors()); }

SensorReadings RigidCell::read_sensors() { return sensors_.read(raw_sensors()); }

void RigidCell::command_tcp_velocity_mm_s(const Eigen::Vector3d& v_tcp_mm_s) {
  command_line_.push(TcpCommand{false, v_tcp_mm_s});
}

void RigidCell::command_tcp_position_world_mm(const Eigen::Vector3d& p_world_mm) {
  command_line_.push(TcpCommand{true, p_world_mm});
}

WorldStepResult RigidCell::step_to_next_sample() {
  if (!failure_reason_.empty()) return WorldStepResult::kFailed;
  const double t_before_s = samples_stepped_ * settings_.timing.Ts_s;
  const TcpCommand command = command_line_.pop();
  if (command.is_position) {
    tcp_velocity_world_mm_s_ = (command.value - tcp_position_world_mm_) / settings_.timing.Ts_s;
    tcp_position_world_mm_ = command.value;
  } else {
    tcp_velocity_world_mm_s_ = start_.R_world_tcp * command.value;
    tcp_position_world_mm_ += settings_.timing.Ts_s * tcp_velocity_world_mm_s_;
  }
  ++samples_stepped_;
  update_contact();
  if (!tcp_position_world_mm_.allFinite() || !tcp_velocity_world_mm_s_.allFinite() || !std::isfinite(wall_force_N_)) {
    failure_reason_ = "NaN or Inf in the state at t = " + std::to_string(t_before_s) + " s";
    return WorldStepResult::kFailed;
  }
  return WorldStepResult::kOk;
}

Eigen::Vector3d RigidCell::tcp_position_reference_after_delay_world_mm() const {
  return command_line_.reference_after(tcp_position_world_mm_, start_.R_world_tcp, settings_.timing.Ts_s);
}

WorldState RigidCell::state() const {
  WorldState s;
  s.t_s = samples_stepped_ * settings_.timing.Ts_s;
  s.tcp_position_world_mm = tcp_position_world_mm_;
  s.tcp_velocity_world_mm_s = tcp_velocity_world_mm_s_;
  s.R_world_tcp = start_.R_world_tcp;
  s.q_rad = start_.q_rad;
  s.q_reference_rad = start_.q_rad;
  s.qd_rad_s.fill(0.0);
  s.contact_force_N = wall_force_N_;
  s.penetration_mm = penetration_mm_;
  s.wall_dent_mm = wall_ ? wall_->dent_mm() : 0.0;
  return s;
}

}  // namespace ltsim::sim
