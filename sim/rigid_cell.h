#pragma once
// The thesis's own simulation model (4.3.1, Fig 4.6) as a cell beside the physics: a rigid arm
// whose TCP moves exactly as commanded, and a wall that is a spring. No MuJoCo at run time.
//
// Kinematics: x(k+1) = x(k) + Ts · R_world_tcp · v(k − delay_samples), v the velocity command in
// the TCP frame; the orientation stays the start pose's. A position command (backtracking) goes
// through the same delay line and sets x. Forces: F1 is the operator's force as given (no handle
// inertia), plus the hand's spring-damper force when a hand grips the handle; F2 is the wall's force plus the disturbance, both in the TCP frame and on the robot,
// through the same sensor pipeline as sim::World (offsets, noise streams, deadband). The wall
// (sim::WallModel) pushes back along its normal with k · penetration (+ damping · penetration
// rate, when it has damping); a Styrofoam wall gives way beyond its crush force and keeps the
// dent, as it does in the physics.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "sim/arm_pose.h"
#include "sim/command_delay_line.h"
#include "sim/force_sensors.h"
#include "sim/operator_hand.h"
#include "sim/robot_cell.h"
#include "sim/sample_timing.h"
#include "sim/wall.h"

namespace ltsim::sim {

struct RigidCellSettings {
  SampleTiming timing;  // one move a sample: physics_dt_s is not used
  ForceSensorSettings sensors;
  // Returns an error text, empty when valid.
  std::string validate() const;
};

class RigidCell : public RobotCell {
 public:
  // At the start pose (sim::arm_pose_at), no wall. Throws std::invalid_argument for invalid
  // settings.
  RigidCell(const RigidCellSettings& settings, const ArmPose& start);

  void place_wall_ahead_of_tcp(const WallParameters& wall, double distance_mm,
                               const Eigen::Vector3d& direction_tcp) override;

  void set_handle_force_tcp_N(const Eigen::Vector3d& force_tcp_N) override { handle_force_tcp_N_ = force_tcp_N; }
  void set_tool_force_tcp_N(const Eigen::Vector3d& force_tcp_N) override { tool_force_tcp_N_ = force_tcp_N; }
  // The rigid arm's orientation is its start pose's: std::logic_error (the loader refuses
  // controller.rotational with robot.model: rigid).
  void set_handle_torque_tcp_Nmm(const Eigen::Vector3d& torque_tcp_Nmm) override;
  void set_tool_torque_tcp_Nmm(const Eigen::Vector3d& torque_tcp_Nmm) override;
  // The rigid arm's handle moves with the TCP, so the hand measures the TCP's position and its
  // velocity over the last sample; its force is updated once a sample, the model's only step.
  void grip_handle(const OperatorHand& hand) override;

  void capture_sensor_offsets() override;
  SensorReadings read_sensors() override;
  // The readings before offsets, noise and deadband.
  SensorReadings raw_sensors() const;

  void command_tcp_velocity_mm_s(const Eigen::Vector3d& v_tcp_mm_s) override;
  void command_tcp_position_world_mm(const Eigen::Vector3d& p_world_mm) override;
  // std::logic_error: the orientation is the start pose's.
  void command_tcp_twist(const Eigen::Vector3d& v_tcp_mm_s, const Eigen::Vector3d& w_tcp_rad_s) override;

  // kFailed (with failure_reason()) when the position, velocity or wall force is not finite.
  WorldStepResult step_to_next_sample() override;
  const std::string& failure_reason() const override { return failure_reason_; }

  // The joints hold the start pose (q = q0, qd = 0); the TCP velocity is the command applied over
  // the last sample, in the world frame (for a position command: its displacement / Ts).
  WorldState state() const override;
  Eigen::Vector3d tcp_position_world_mm() const override { return tcp_position_world_mm_; }
  // The TCP is where it was told to be: its position plus the commands still in the delay line.
  Eigen::Vector3d tcp_position_reference_after_delay_world_mm() const override;
  Eigen::Matrix3d R_world_tcp() const override { return start_.R_world_tcp; }

  const std::optional<WallModel>& wall() const { return wall_; }
  // The wall's force on the robot along its normal, N (0 without contact or without a wall).
  double wall_force_N() const { return wall_force_N_; }

 private:
  // The wall's penetration and force at the current position, after it gave way.
  void update_contact();

  RigidCellSettings settings_;
  ArmPose start_;
  SensorPipeline sensors_;
  std::optional<WallModel> wall_;
  Eigen::Vector3d wall_normal_tcp_ = Eigen::Vector3d::Zero();  // unit, from the wall towards the robot
  CommandDelayLine command_line_;  // mm/s (TCP frame) or mm (world)
  long samples_stepped_ = 0;
  Eigen::Vector3d tcp_position_world_mm_;
  Eigen::Vector3d tcp_velocity_world_mm_s_ = Eigen::Vector3d::Zero();
  double penetration_mm_ = 0.0;
  double wall_force_N_ = 0.0;
  Eigen::Vector3d handle_force_tcp_N_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tool_force_tcp_N_ = Eigen::Vector3d::Zero();
  std::optional<HandSpring> hand_;
  std::string failure_reason_;
};

}  // namespace ltsim::sim
