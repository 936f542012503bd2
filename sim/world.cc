#include "sim/world.h"

#include <cmath>
#include <iterator>
#include <stdexcept>

#include <Eigen/Geometry>

#include "sim/mujoco_messages.h"
#include "sim/sensorless_step.h"
#include "sim/units.h"

namespace ltsim::sim {
namespace {

using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

bool all_finite(const mjtNum* values, int count) {
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

}  // namespace

std::string WorldSettings::validate() const {
  const double Ts_s = timing.Ts_s;
  const double physics_dt_s = timing.physics_dt_s;
  if (!(Ts_s > 0.0) || !std::isfinite(Ts_s)) return "Ts must be > 0";
  if (!(physics_dt_s > 0.0) || physics_dt_s > Ts_s) return "physics_dt must be > 0 and <= Ts";
  const double ratio = Ts_s / physics_dt_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) return "physics_dt must divide Ts";
  if (timing.delay_samples < 0) return "delay_samples must be >= 0";
  if (const std::string error = sensors.validate(); !error.empty()) return error;
  if (const std::string error = servo.validate(); !error.empty()) return error;
  if (arm_stiffness_N_per_mm && !(*arm_stiffness_N_per_mm > 0.0 && std::isfinite(*arm_stiffness_N_per_mm))) {
    return "arm_stiffness_N_per_mm must be > 0 and finite";
  }
  return "";
}

World::World(const mjModel* model, const WorldSettings& settings, const std::string& label)
    : model_(copy_model(model)),
      data_(mj_makeData(model_.get())),
      settings_(settings),
      index_(index_robot_model(model_.get(), label)),
      scene_springs_(arm_springs(model_.get(), index_)),
      actuation_(settings.actuation, index_, model_.get()),
      servo_(settings.servo, index_),
      sensors_(settings.sensors, settings.rotational) {
  if (const std::string error = settings.validate(); !error.empty()) throw ModelError(label + ": " + error);
  if (settings.rotational && (index_.F1_torque_address < 0 || index_.F2_torque_address < 0)) {
    throw ModelError(label + ": rotational lead-through needs <torque> sensors 'F1_torque' at site 'ft_handle' and "
                             "'F2_torque' at site 'ft_tool'");
  }
  install_mujoco_message_handlers();
  model_->opt.timestep = settings.timing.physics_dt_s;
  physics_steps_per_sample_ = settings.timing.physics_steps_per_sample();
  // No wall until one is placed: the tool-wall pair is the only contact in an ltsim scene.
  model_->opt.disableflags |= mjDSBL_CONTACT;
  reset(std::array<double, kArmJointCount>{});
}

void World::reset(const std::array<double, kArmJointCount>& q0_rad) {
  mj_resetData(model_.get(), data_.get());
  for (int j = 0; j < kArmJointCount; ++j) data_->qpos[index_.qpos_addresses[j]] = q0_rad[j];
  // Held by the axis controllers from the start, so the sensors never see the arm falling.
  mj_forward(model_.get(), data_.get());
  if (settings_.arm_stiffness_N_per_mm) {
    set_arm_stiffness(scene_springs_, model_.get(), data_.get(), index_, *settings_.arm_stiffness_N_per_mm);
  }
  compensate_bias_forces();
  mj_forward(model_.get(), data_.get());
  actuation_.reset(model_.get(), data_.get());
  servo_.reset();
  sensors_ = SensorPipeline(settings_.sensors, settings_.rotational);
  command_line_ = CommandDelayLine(settings_.timing.delay_samples);
  handle_force_tcp_N_.setZero();
  tool_force_tcp_N_.setZero();
  handle_torque_tcp_Nmm_.setZero();
  tool_torque_tcp_Nmm_.setZero();
  hand_.reset();
  failure_reason_.clear();
  if (!(model_->opt.disableflags & mjDSBL_CONTACT)) {
    wall_.clear_dent();
    wall_.apply_to(model_.get(), data_.get(), index_.wall_mocap, index_.tool_wall_pair, index_.tool_body);
    mj_forward(model_.get(), data_.get());
  }
}

void World::place_wall_ahead_of_tcp(const WallParameters& wall, double distance_mm,
                                    const Eigen::Vector3d& direction_tcp) {
  const Eigen::Vector3d direction_world = (R_world_tcp() * direction_tcp).normalized();
  place_wall(wall, tcp_position_world_mm() + distance_mm * direction_world, -direction_world);
}

void World::place_wall(const WallParameters& wall, const Eigen::Vector3d& surface_point_world_mm,
                       const Eigen::Vector3d& normal_world) {
  wall_ = WallModel(wall, m_from_mm(surface_point_world_mm), normal_world);
  model_->opt.disableflags &= ~mjDSBL_CONTACT;
  wall_.apply_to(model_.get(), data_.get(), index_.wall_mocap, index_.tool_wall_pair, index_.tool_body);
  mj_forward(model_.get(), data_.get());
}

SensorReadings World::raw_sensors() const {
  SensorReadings raw;
  if (!settings_.rotational) {
    raw.F1_tcp_N = force_on_robot_tcp_N(data_.get(), index_.F1_force_address, index_.ft_handle_site, index_.tcp_site);
    raw.F2_tcp_N = force_on_robot_tcp_N(data_.get(), index_.F2_force_address, index_.ft_tool_site, index_.tcp_site);
    return raw;
  }
  // F1's torque about the handle's centre of mass, where the hand acts; F2's about the TCP.
  const SensorWrench handle = wrench_on_robot_less_weight(
      model_.get(), data_.get(), index_.F1_force_address, index_.F1_torque_address, index_.ft_handle_site,
      index_.handle_body, Eigen::Vector3d(data_->xipos + 3 * index_.handle_body), index_.tcp_site);
  const SensorWrench tool = wrench_on_robot_less_weight(
      model_.get(), data_.get(), index_.F2_force_address, index_.F2_torque_address, index_.ft_tool_site,
      index_.tool_body, Eigen::Vector3d(data_->site_xpos + 3 * index_.tcp_site), index_.tcp_site);
  raw.F1_tcp_N = handle.force_tcp_N;
  raw.T1_tcp_Nmm = handle.torque_tcp_Nmm;
  raw.F2_tcp_N = tool.force_tcp_N;
  raw.T2_tcp_Nmm = tool.torque_tcp_Nmm;
  return raw;
}

void World::set_handle_torque_tcp_Nmm(const Eigen::Vector3d& torque_tcp_Nmm) {
  if (!settings_.rotational) throw std::logic_error("a torque on the handle needs WorldSettings::rotational");
  handle_torque_tcp_Nmm_ = torque_tcp_Nmm;
}

void World::set_tool_torque_tcp_Nmm(const Eigen::Vector3d& torque_tcp_Nmm) {
  if (!settings_.rotational) throw std::logic_error("a torque on the tool needs WorldSettings::rotational");
  tool_torque_tcp_Nmm_ = torque_tcp_Nmm;
}

void World::grip_handle(const OperatorHand& hand) {
  hand_.emplace(hand, mm_from_m(Eigen::Vector3d(data_->xipos + 3 * index_.handle_body)), R_world_tcp());
}

void World::capture_sensor_offsets() { sensors_.capture_offsets(raw_sensors()); }

SensorReadings World::read_sensors() { return sensors_.read(raw_sensors()); }

void World::command_tcp_velocity_mm_s(const Eigen::Vector3d& v_tcp_mm_s) {
  command_line_.push(TcpCommand{false, m_from_mm(v_tcp_mm_s)});
}

void World::command_tcp_position_world_mm(const Eigen::Vector3d& p_world_mm) {
  command_line_.push(TcpCommand{true, m_from_mm(p_world_mm)});
}

void World::command_tcp_twist(const Eigen::Vector3d& v_tcp_mm_s, const Eigen::Vector3d& w_tcp_rad_s) {
  if (!settings_.rotational) throw std::logic_error("an angular velocity command needs WorldSettings::rotational");
  command_line_.push(TcpCommand{false, m_from_mm(v_tcp_mm_s), w_tcp_rad_s});
}

void World::compensate_bias_forces() {
  // The axis controllers compensate the arm's own gravity and Coriolis forces; qfrc_bias is from
  // the last forward pass (at most one physics step old). On the flex joints too: the static sag
  // a real arm has under its own weight is calibrated away (ABB's Absolute Accuracy compensates
  // deflection under load), so the springs deflect only under external and inertial forces.
  for (int j = 0; j < kArmJointCount; ++j) {
    for (const int dof : {index_.dof_addresses[j], index_.flex_dof_addresses[j]}) {
      if (dof >= 0) data_->qfrc_applied[dof] = data_->qfrc_bias[dof];
    }
  }
}

void World::apply_external_forces() {
  const Eigen::Matrix3d R = R_world_tcp();
  mju_zero(data_->xfrc_applied, 6 * model_->nbody);
  handle_force_world_N_ = R * handle_force_tcp_N_;
  for (int i = 0; i < 3; ++i) data_->xfrc_applied[6 * index_.handle_body + i] = handle_force_world_N_[i];
  // xfrc_applied acts at the body's centre of mass; the disturbance acts at the TCP.
  const Eigen::Vector3d tool_force_world = R * tool_force_tcp_N_;
  const Eigen::Vector3d lever = Eigen::Vector3d(data_->site_xpos + 3 * index_.tcp_site) -
                                Eigen::Vector3d(data_->xipos + 3 * index_.tool_body);
  Eigen::Vector3d tool_torque_world = lever.cross(tool_force_world);
  if (settings_.rotational) {
    const Eigen::Vector3d handle_torque_world_Nm = R * Nm_from_Nmm(handle_torque_tcp_Nmm_);
    for (int i = 0; i < 3; ++i) data_->xfrc_applied[6 * index_.handle_body + 3 + i] = handle_torque_world_Nm[i];
    tool_torque_world += R * Nm_from_Nmm(tool_torque_tcp_Nmm_);
  }
  for (int i = 0; i < 3; ++i) {
    data_->xfrc_applied[6 * index_.tool_body + i] = tool_force_world[i];
    data_->xfrc_applied[6 * index_.tool_body + 3 + i] = tool_torque_world[i];
  }
}

void World::apply_hand_force() {
  // mjOBJ_BODY: the velocity at the body's centre of mass, where xfrc_applied acts.
  mjtNum velocity[6];
  mj_objectVelocity(model_.get(), data_.get(), mjOBJ_BODY, index_.handle_body, velocity, 0);
  const Eigen::Vector3d force_world_N = handle_force_world_N_ + hand_->force_world_N(
      data_->time, mm_from_m(Eigen::Vector3d(data_->xipos + 3 * index_.handle_body)),
      mm_from_m(Eigen::Vector3d(velocity + 3)));
  for (int i = 0; i < 3; ++i) data_->xfrc_applied[6 * index_.handle_body + i] = force_world_N[i];
}

double World::tool_wall_penetration_m() const {
  double penetration = 0.0;
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& contact = data_->contact[c];
    if (contact.dist < 0.0) penetration = std::max(penetration, -contact.dist);
  }
  return penetration;
}

std::string World::physics_problem() const {
  if (data_->warning[mjWARN_BADQACC].number > 0) return "solver blew up (bad qacc: MuJoCo reset the state)";
  if (data_->warning[mjWARN_BADQPOS].number > 0 || data_->warning[mjWARN_BADQVEL].number > 0 ||
      !all_finite(data_->qpos, model_->nq) || !all_finite(data_->qvel, model_->nv)) {
    return "NaN or Inf in the state";
  }
  if (data_->warning[mjWARN_CONTACTFULL].number > 0) {
    return "MuJoCo's contact list is full: more than the scene's nconmax = " + std::to_string(model_->nconmax) +
           " contacts (<size nconmax> in the scene), so some were dropped";
  }
  if (data_->warning[mjWARN_CNSTRFULL].number > 0) {
    return "MuJoCo's constraint rows are full: more than the scene's njmax = " + std::to_string(model_->njmax) +
           " (<size njmax> in the scene), so some constraints were dropped";
  }
  return "";
}

WorldStepResult World::step_to_next_sample() {
  if (!failure_reason_.empty()) return WorldStepResult::kFailed;
  const TcpCommand command = command_line_.pop();
  if (command.is_position) {
    actuation_.begin_sample_position(model_.get(), command.value, settings_.timing.Ts_s);
  } else {
    actuation_.begin_sample_velocity(model_.get(), command.value, command.angular_velocity_tcp_rad_s);
  }
  apply_external_forces();
  const double dt_s = model_->opt.timestep;
  for (int step = 0; step < physics_steps_per_sample_; ++step) {
    compensate_bias_forces();
    // The axis controllers run at the servo rate, one update per physics step.
    servo_.step(model_.get(), data_.get(), actuation_.servo_step(model_.get(), dt_s), dt_s);
    // MuJoCo resets the state (and its time) when it detects a blow-up, so keep the time here.
    const double t_before_s = data_->time;
    // The last forward pass (end of the previous sample, reset or place_wall) already did this
    // state's position and velocity stages and only the controls changed since: step 2 does the
    // rest, an eighth less work per sample. With a hand, step 1 does those stages first on later
    // steps, so that its force sees this state. No sensors until the closing mj_forward.
    if (hand_) {
      if (step > 0 && !call_mujoco(step1_without_sensors, t_before_s)) return WorldStepResult::kFailed;
      apply_hand_force();
    }
    if (!call_mujoco(step == 0 || hand_ ? step2_without_sensors : step_without_sensors, t_before_s)) {
      return WorldStepResult::kFailed;
    }
    wall_.update_after_step(data_.get(), index_.wall_mocap, tool_wall_penetration_m());
  }
  // Sensors and kinematics at t_k+1 as the next sample will read them; its collisions too.
  if (!call_mujoco(mj_forward, data_->time)) return WorldStepResult::kFailed;
  return WorldStepResult::kOk;
}

bool World::call_mujoco(void (*function)(const mjModel*, mjData*), double t_s) {
  const mjModel* const m = model_.get();
  mjData* const d = data_.get();
  std::string problem;
  try {
    call_catching_mujoco_errors([function, m, d] { function(m, d); });
    problem = physics_problem();
  } catch (const MujocoError& e) {
    // MuJoCo left its data mid-call: this world runs no further.
    problem = e.what();
  }
  if (problem.empty()) return true;
  failure_reason_ = problem + " at t = " + std::to_string(t_s) + " s";
  return false;
}

std::vector<std::string> World::mujoco_warnings() const {
  // mjtWarning's names and meanings (mjdata.h); mju_warningText is not used as it writes a static
  // buffer that parallel runs would share.
  static constexpr const char* kWarnings[] = {
      "INERTIA: (near) singular inertia matrix", "CONTACTFULL: too many contacts in contact list",
      "CNSTRFULL: too many constraints",         "VGEOMFULL: too many visual geoms",
      "BADQPOS: bad number in qpos",             "BADQVEL: bad number in qvel",
      "BADQACC: bad number in qacc",             "BADCTRL: bad number in ctrl"};
  static_assert(std::size(kWarnings) == mjNWARNING, "a MuJoCo warning without a name here");
  std::vector<std::string> warnings;
  for (int w = 0; w < mjNWARNING; ++w) {
    const mjWarningStat& stat = data_->warning[w];
    if (stat.number <= 0) continue;
    warnings.push_back(std::string(kWarnings[w]) + " (" + std::to_string(stat.number) +
                       (stat.number == 1 ? " time" : " times") + ", last info " + std::to_string(stat.lastinfo) + ")");
  }
  return warnings;
}

Eigen::Vector3d World::tcp_position_world_mm() const {
  return mm_from_m(Eigen::Vector3d(data_->site_xpos + 3 * index_.tcp_site));
}

Eigen::Vector3d World::tcp_position_reference_after_delay_world_mm() const {
  return mm_from_m(command_line_.reference_after(actuation_.position_reference_world_m(),
                                                 actuation_.R_ref_world_tcp(), settings_.timing.Ts_s));
}

Eigen::Matrix3d World::R_world_tcp() const {
  return Eigen::Map<const RowMajor3>(data_->site_xmat + 9 * index_.tcp_site);
}

WorldState World::state() const {
  WorldState s;
  s.t_s = data_->time;
  s.tcp_position_world_mm = tcp_position_world_mm();
  mjtNum velocity[6];
  mj_objectVelocity(model_.get(), data_.get(), mjOBJ_SITE, index_.tcp_site, velocity, 0);
  s.tcp_velocity_world_mm_s = mm_from_m(Eigen::Vector3d(velocity + 3));
  s.tcp_angular_velocity_world_rad_s = Eigen::Vector3d(velocity);
  s.R_world_tcp = R_world_tcp();
  for (int j = 0; j < kArmJointCount; ++j) {
    s.q_rad[j] = data_->qpos[index_.qpos_addresses[j]];
    s.qd_rad_s[j] = data_->qvel[index_.dof_addresses[j]];
    if (index_.flex_dof_addresses[j] >= 0) {
      s.q_rad[j] += data_->qpos[index_.flex_qpos_addresses[j]];
      s.qd_rad_s[j] += data_->qvel[index_.flex_dof_addresses[j]];
    }
    s.q_reference_rad[j] = actuation_.joint_reference_rad()[j];
  }
  for (int c = 0; c < data_->ncon; ++c) {
    mjtNum force[6];
    mj_contactForce(model_.get(), data_.get(), c, force);
    s.contact_force_N += force[0];
  }
  s.penetration_mm = mm_from_m(tool_wall_penetration_m());
  s.wall_dent_mm = wall_.dent_mm();
  s.speed_limited = actuation_.speed_limited();
  return s;
}

}  // namespace ltsim::sim
