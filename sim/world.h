#pragma once
// The simulated cell: the IRB, its two F/T sensors, the operator's hand force, a disturbance
// force on the tool and a wall, stepped by MuJoCo at physics_dt and sampled by the controller
// every Ts. What crosses this API is in the controller's units (mm, N, s) with the unit in the
// name; MuJoCo's SI stays inside.
//
// One control sample, as on the robot: read_sensors() at t_k, the caller computes a command and
// gives it with command_*(), step_to_next_sample() advances to t_k+1. A command reaches the joints
// delay_samples samples after the measurement it was computed from.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/arm_compliance.h"
#include "sim/axis_servo.h"
#include "sim/command_delay_line.h"
#include "sim/force_sensors.h"
#include "sim/mujoco_ptr.h"
#include "sim/operator_hand.h"
#include "sim/robot_cell.h"
#include "sim/robot_model.h"
#include "sim/sample_timing.h"
#include "sim/tcp_actuation.h"
#include "sim/wall.h"

namespace ltsim::sim {

struct WorldSettings {
  SampleTiming timing;
  ForceSensorSettings sensors;
  TcpActuationSettings actuation;
  AxisServoSettings servo;
  // The static stiffness of the arm's softest TCP axis at the start pose (sim/arm_compliance.h);
  // unset: the scene's flex-joint stiffnesses as they are.
  std::optional<double> arm_stiffness_N_per_mm;
  // Rotational lead-through: the sensors' torques are read (and both sensors' readings are less
  // their body's weight, sim/force_sensors.h), external torques act. Off, the cell is as it was
  // before rotation existed, to the bit. Needs the scene's <torque> sensors.
  bool rotational = false;
  // Returns an error text, empty when valid (physics_dt must divide Ts).
  std::string validate() const;
};

class World : public RobotCell {
 public:
  // The model is copied: each World owns its mutable wall parameters and state.
  World(const mjModel* model, const WorldSettings& settings, const std::string& label = "scene");

  // Motors and links at q0 (springs relaxed), at rest; sets the arm stiffness for this pose.
  void reset(const std::array<double, kArmJointCount>& q0_rad);

  // The wall surface `distance_mm` ahead of the TCP along `direction_tcp` (the TCP frame at the
  // current pose), its normal facing back along that direction.
  void place_wall_ahead_of_tcp(const WallParameters& wall, double distance_mm,
                               const Eigen::Vector3d& direction_tcp) override;
  void place_wall(const WallParameters& wall, const Eigen::Vector3d& surface_point_world_mm,
                  const Eigen::Vector3d& normal_world);

  // External forces, held until changed: the operator's hand on the handle (F1) and a
  // disturbance on the tool at the TCP (seen by F2). TCP frame, N.
  void set_handle_force_tcp_N(const Eigen::Vector3d& force_tcp_N) override { handle_force_tcp_N_ = force_tcp_N; }
  void set_tool_force_tcp_N(const Eigen::Vector3d& force_tcp_N) override { tool_force_tcp_N_ = force_tcp_N; }
  // Torques on the handle and on the tool, TCP frame, N·mm: only with settings.rotational
  // (std::logic_error otherwise, as the loader only gives them then).
  void set_handle_torque_tcp_Nmm(const Eigen::Vector3d& torque_tcp_Nmm) override;
  void set_tool_torque_tcp_Nmm(const Eigen::Vector3d& torque_tcp_Nmm) override;
  // The hand's force is updated every physics step, from the handle's position and velocity at
  // that step: the hand is part of the physics, and a force held over a 4 ms sample would lag the
  // handle's motion by half a sample. reset() lets go of the handle.
  void grip_handle(const OperatorHand& hand) override;

  // f_switch turning on: the current readings become the sensors' zero.
  void capture_sensor_offsets() override;
  SensorReadings read_sensors() override;
  // The readings before offsets, noise and deadband.
  SensorReadings raw_sensors() const;

  void command_tcp_velocity_mm_s(const Eigen::Vector3d& v_tcp_mm_s) override;
  void command_tcp_position_world_mm(const Eigen::Vector3d& p_world_mm) override;
  // Only with settings.rotational (std::logic_error otherwise).
  void command_tcp_twist(const Eigen::Vector3d& v_tcp_mm_s, const Eigen::Vector3d& w_tcp_rad_s) override;

  // Advances Ts. kFailed (with failure_reason()) on NaN or a solver blow-up; the run is invalid then.
  WorldStepResult step_to_next_sample() override;
  const std::string& failure_reason() const override { return failure_reason_; }
  // The warnings MuJoCo counted in this world's data since the last reset, each with its name,
  // count and last info (sim/mujoco_messages.h); empty when it raised none.
  std::vector<std::string> mujoco_warnings() const;

  WorldState state() const override;
  Eigen::Vector3d tcp_position_world_mm() const override;
  Eigen::Vector3d tcp_position_reference_after_delay_world_mm() const override;
  Eigen::Matrix3d R_world_tcp() const override;
  const WallModel& wall() const { return wall_; }
  const RobotModelIndex& index() const { return index_; }
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  const WorldSettings& settings() const { return settings_; }
  int physics_steps_per_sample() const { return physics_steps_per_sample_; }

 private:
  void compensate_bias_forces();
  void apply_external_forces();
  // The hand's force for the state's current position and velocity stages.
  void apply_hand_force();
  double tool_wall_penetration_m() const;
  // Why the state after a MuJoCo call is no longer to be trusted, or "": a blow-up, a non-finite
  // state, or contacts or constraint rows that did not fit the scene's <size nconmax/njmax> and
  // were dropped (MuJoCo only warns; its warnings count from the last reset).
  std::string physics_problem() const;
  // MuJoCo's `function` on this world; false (failure_reason_ set, at t_s) when it raised an
  // error or left a state with a physics_problem().
  bool call_mujoco(void (*function)(const mjModel*, mjData*), double t_s);

  ModelPtr model_;
  DataPtr data_;
  WorldSettings settings_;
  RobotModelIndex index_;
  ArmSprings scene_springs_;  // as loaded: what arm_stiffness_N_per_mm scales
  TcpVelocityActuation actuation_;
  AxisServo servo_;
  SensorPipeline sensors_;
  WallModel wall_;
  CommandDelayLine command_line_;  // m/s and rad/s (TCP frame) or m (world)
  Eigen::Vector3d handle_force_tcp_N_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tool_force_tcp_N_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d handle_torque_tcp_Nmm_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tool_torque_tcp_Nmm_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d handle_force_world_N_ = Eigen::Vector3d::Zero();  // the set force, this sample
  std::optional<HandSpring> hand_;
  int physics_steps_per_sample_ = 8;
  std::string failure_reason_;
};

}  // namespace ltsim::sim
