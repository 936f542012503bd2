#pragma once
// The F/T sensor pipeline, per control sample: MuJoCo's <force> sensor (the force the parent body
// exerts on the sensor's body, in the site frame) becomes the force the operator or the
// environment applies ON the robot, in the TCP frame, in N: pushing the handle in +x gives
// F1x > 0; a wall met while moving +x gives F2x < 0. Offsets are captured when f_switch turns on
// (the thesis zeroes gravity this way); then seeded Gaussian noise and a deadband below which a
// component reads exactly 0 (the controller tests F2 == 0 for "no contact").
//
// Torques (rotational lead-through, WorldSettings::rotational): MuJoCo's <torque> sensor at the
// same sites, the same pipeline on noise streams of their own, in N·mm, TCP frame, ON the robot.
// Each sensor's torque is taken about the point its interaction acts at: F1's about the handle's
// centre of mass (where the hand's force acts, so a push alone does not twist), F2's about the TCP
// (the point the TCP rotates about, so a contact at the tip, which a rotation cannot relieve and
// the forces already answer, does not twist either). Orientation changes then, so with torques
// both sensors' readings are less the weight of their body in the current orientation (from the
// model's mass and centre of mass, as a cell identifies its tool's load): the offset at f_switch
// on is only the rest.

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "sim/mujoco_ptr.h"

namespace ltsim::sim {

struct ForceSensorSettings {
  double noise_N = 0.0;     // standard deviation per component
  double deadband_N = 0.0;  // |component| < deadband reads 0
  double torque_noise_Nmm = 0.0;     // the torques' standard deviation per component
  double torque_deadband_Nmm = 0.0;  // |torque component| < deadband reads 0
  std::uint64_t seed = 1;
  // Returns an error text, empty when valid.
  std::string validate() const;
};

// Deterministic on every platform (std::normal_distribution is not specified bit for bit).
class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : state_(seed) {}
  double next();  // standard normal

 private:
  std::uint64_t next_bits();
  std::uint64_t state_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// The raw force on the robot's sensor body in the TCP frame, N, gravity and inertia included.
Eigen::Vector3d force_on_robot_tcp_N(const mjData* data, int sensor_address, int sensor_site,
                                     int tcp_site);

// The force on the robot (TCP frame, N) and its torque about reference_world_m (TCP frame, N·mm)
// at one F/T sensor, less the weight of the sensor's body (its subtree) in the current pose.
struct SensorWrench {
  Eigen::Vector3d force_tcp_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_tcp_Nmm = Eigen::Vector3d::Zero();
};
SensorWrench wrench_on_robot_less_weight(const mjModel* model, const mjData* data, int force_address,
                                         int torque_address, int sensor_site, int sensor_body,
                                         const Eigen::Vector3d& reference_world_m, int tcp_site);

// The noise streams of the two sensors: every cell seeds F1's and F2's noise with these, so one
// scenario seed gives the same noise on either robot model. The torques have streams of their
// own: sensing them never draws from the forces' noise.
constexpr std::uint64_t kF1NoiseStream = 1;
constexpr std::uint64_t kF2NoiseStream = 2;
constexpr std::uint64_t kT1NoiseStream = 3;
constexpr std::uint64_t kT2NoiseStream = 4;

// Both sensors at once, TCP frame: F1 on the handle, F2 before the tool; their torques stay zero
// when the cell does not sense them.
struct SensorReadings {
  Eigen::Vector3d F1_tcp_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d F2_tcp_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d T1_tcp_Nmm = Eigen::Vector3d::Zero();
  Eigen::Vector3d T2_tcp_Nmm = Eigen::Vector3d::Zero();
};

// One channel of three components in its own unit (N for a force, N·mm for a torque): offset,
// noise, deadband.
class SensorChannel {
 public:
  // A force channel: noise_N and deadband_N.
  SensorChannel(const ForceSensorSettings& settings, std::uint64_t stream);
  // A torque channel: torque_noise_Nmm and torque_deadband_Nmm.
  static SensorChannel torque_channel(const ForceSensorSettings& settings, std::uint64_t stream);
  void capture_offset(const Eigen::Vector3d& raw_tcp) { offset_tcp_ = raw_tcp; }
  void clear_offset() { offset_tcp_.setZero(); }
  Eigen::Vector3d read(const Eigen::Vector3d& raw_tcp);
  const Eigen::Vector3d& offset_tcp() const { return offset_tcp_; }

 private:
  SensorChannel(double noise, double deadband, std::uint64_t seed, std::uint64_t stream);
  double noise_;
  double deadband_;
  GaussianNoise noise_stream_;
  Eigen::Vector3d offset_tcp_ = Eigen::Vector3d::Zero();
};

// The pipeline of both sensors, as every cell runs it on its raw readings: F1's and F2's force
// channels and, with `torques`, T1's and T2's, each on its own noise stream. f_switch turning on
// makes `raw` the zero of each channel; a read is each channel's read (torques zero without them).
class SensorPipeline {
 public:
  SensorPipeline(const ForceSensorSettings& settings, bool torques);
  void capture_offsets(const SensorReadings& raw);
  SensorReadings read(const SensorReadings& raw);

 private:
  bool torques_;
  SensorChannel F1_, F2_, T1_, T2_;
};

}  // namespace ltsim::sim
