#include "sim/force_sensors.h"

#include <cmath>

#include <Eigen/Geometry>

#include "sim/units.h"

namespace ltsim::sim {

std::string ForceSensorSettings::validate() const {
  if (!(noise_N >= 0.0)) return "noise_N must be >= 0";
  if (!(deadband_N >= 0.0)) return "deadband_N must be >= 0";
  if (!(torque_noise_Nmm >= 0.0)) return "torque_noise_Nmm must be >= 0";
  if (!(torque_deadband_Nmm >= 0.0)) return "torque_deadband_Nmm must be >= 0";
  return "";
}

std::uint64_t GaussianNoise::next_bits() {
  // splitmix64
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double GaussianNoise::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Box-Muller on two uniforms in (0, 1].
  const double u1 = (static_cast<double>(next_bits() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(next_bits() >> 11) * 0x1.0p-53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * kPi * u2);
  has_spare_ = true;
  return r * std::cos(2.0 * kPi * u2);
}

Eigen::Vector3d force_on_robot_tcp_N(const mjData* data, int sensor_address, int sensor_site,
                                     int tcp_site) {
  const Eigen::Vector3d parent_on_body_site(data->sensordata + sensor_address);
  using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  const Eigen::Map<const RowMajor3> R_world_site(data->site_xmat + 9 * sensor_site);
  const Eigen::Map<const RowMajor3> R_world_tcp(data->site_xmat + 9 * tcp_site);
  // In static balance the parent holds the body against what acts on it from outside.
  return -(R_world_tcp.transpose() * (R_world_site * parent_on_body_site));
}

SensorWrench wrench_on_robot_less_weight(const mjModel* model, const mjData* data, int force_address,
                                         int torque_address, int sensor_site, int sensor_body,
                                         const Eigen::Vector3d& reference_world_m, int tcp_site) {
  using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  const Eigen::Map<const RowMajor3> R_world_site(data->site_xmat + 9 * sensor_site);
  const Eigen::Map<const RowMajor3> R_world_tcp(data->site_xmat + 9 * tcp_site);
  // The sensors read what the parent exerts on the body, about the site: on the robot it is the
  // opposite (see force_on_robot_tcp_N).
  const Eigen::Vector3d force_world_N = -(R_world_site * Eigen::Vector3d(data->sensordata + force_address));
  const Eigen::Vector3d torque_site_world_Nm = -(R_world_site * Eigen::Vector3d(data->sensordata + torque_address));
  const Eigen::Vector3d site_world_m(data->site_xpos + 3 * sensor_site);
  const Eigen::Vector3d weight_world_N = model->body_subtreemass[sensor_body] * Eigen::Vector3d(model->opt.gravity);
  const Eigen::Vector3d weight_lever_m = Eigen::Vector3d(data->subtree_com + 3 * sensor_body) - reference_world_m;
  // The same forces' torque about the reference point: M_ref = M_site + (p_site - p_ref) x F.
  const Eigen::Vector3d torque_reference_world_Nm =
      torque_site_world_Nm + (site_world_m - reference_world_m).cross(force_world_N) - weight_lever_m.cross(weight_world_N);
  SensorWrench wrench;
  wrench.force_tcp_N = R_world_tcp.transpose() * (force_world_N - weight_world_N);
  wrench.torque_tcp_Nmm = Nmm_from_Nm(Eigen::Vector3d(R_world_tcp.transpose() * torque_reference_world_Nm));
  return wrench;
}

SensorChannel::SensorChannel(double noise, double deadband, std::uint64_t seed, std::uint64_t stream)
    : noise_(noise), deadband_(deadband), noise_stream_(seed * 0x100000001B3ULL + stream) {}

SensorChannel::SensorChannel(const ForceSensorSettings& settings, std::uint64_t stream)
    : SensorChannel(settings.noise_N, settings.deadband_N, settings.seed, stream) {}

SensorChannel SensorChannel::torque_channel(const ForceSensorSettings& settings, std::uint64_t stream) {
  return SensorChannel(settings.torque_noise_Nmm, settings.torque_deadband_Nmm, settings.seed, stream);
}

Eigen::Vector3d SensorChannel::read(const Eigen::Vector3d& raw_tcp) {
  Eigen::Vector3d reading = raw_tcp - offset_tcp_;
  for (int i = 0; i < 3; ++i) {
    if (noise_ > 0.0) reading[i] += noise_ * noise_stream_.next();
    if (std::abs(reading[i]) < deadband_) reading[i] = 0.0;
  }
  return reading;
}

SensorPipeline::SensorPipeline(const ForceSensorSettings& settings, bool torques)
    : torques_(torques),
      F1_(settings, kF1NoiseStream),
      F2_(settings, kF2NoiseStream),
      T1_(SensorChannel::torque_channel(settings, kT1NoiseStream)),
      T2_(SensorChannel::torque_channel(settings, kT2NoiseStream)) {}

void SensorPipeline::capture_offsets(const SensorReadings& raw) {
  F1_.capture_offset(raw.F1_tcp_N);
  F2_.capture_offset(raw.F2_tcp_N);
  if (!torques_) return;
  T1_.capture_offset(raw.T1_tcp_Nmm);
  T2_.capture_offset(raw.T2_tcp_Nmm);
}

SensorReadings SensorPipeline::read(const SensorReadings& raw) {
  SensorReadings readings;
  readings.F1_tcp_N = F1_.read(raw.F1_tcp_N);
  readings.F2_tcp_N = F2_.read(raw.F2_tcp_N);
  if (!torques_) return readings;
  readings.T1_tcp_Nmm = T1_.read(raw.T1_tcp_Nmm);
  readings.T2_tcp_Nmm = T2_.read(raw.T2_tcp_Nmm);
  return readings;
}

}  // namespace ltsim::sim
