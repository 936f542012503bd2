// Tests of the scene scenes/irb140.xml: kinematics against ABB's DH table, masses, limits, names the sim
// code relies on, sensor semantics, collision filtering, the elastic axes and the dynamics of the
// joint velocity servos. Axes 1-3 carry two joints each: jointN (motor side) and jointN_flex (the
// elastic deflection); the link angle is their sum. Arm vectors below are indexed by axis.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sim/mujoco_ptr.h"

namespace ltsim::sim {
namespace {

constexpr char kScenePath[] = LTSIM_SOURCE_DIR "/scenes/irb140.xml";
constexpr double kDeg = M_PI / 180.0;
constexpr int kJointCount = 6;
constexpr double kGravity_m_s2 = 9.81;

// Standard DH table of the IRB 140 (a, d in metres), theta_i = q_i + theta_offset_i.
struct DhRow {
  double a_m;
  double d_m;
  double alpha_rad;
  double theta_offset_rad;
};
constexpr std::array<DhRow, kJointCount> kIrb140Dh = {{
    {0.070, 0.352, -90 * kDeg, 0.0},
    {0.360, 0.0, 0.0, -90 * kDeg},
    {0.0, 0.0, -90 * kDeg, 0.0},
    {0.0, 0.380, 90 * kDeg, 0.0},
    {0.0, 0.0, -90 * kDeg, 0.0},
    {0.0, 0.065, 0.0, 0.0},
}};

// ABB Product specification IRB 140 (3HAC041346-001): axis ranges and maximum speeds in degrees.
constexpr std::array<double, kJointCount> kLowerLimit_deg = {-180, -90, -230, -200, -115, -400};
constexpr std::array<double, kJointCount> kUpperLimit_deg = {180, 110, 50, 200, 115, 400};
constexpr std::array<double, kJointCount> kMaxSpeed_deg_s = {200, 200, 260, 360, 360, 450};

constexpr double kManipulatorMass_kg = 98.0;  // product specification
constexpr double kHandleMass_kg = 0.5;        // documented in the scene
constexpr double kToolMass_kg = 1.0;
constexpr double kToolLength_m = 0.150;       // flange face to TCP
constexpr double kServoTimeConstant_s = 1e-3;  // kv = M_jj(home) / tau, documented in the scene
constexpr int kFlexAxisCount = 3;              // axes 1-3 are elastic, the wrist is rigid

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;
using Jacobian3x6 = Eigen::Matrix<double, 3, 6, Eigen::RowMajor>;
using RowMatrix3d = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Eigen::Isometry3d dh_link_transform(const DhRow& row, double q_rad) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.rotate(Eigen::AngleAxisd(q_rad + row.theta_offset_rad, Eigen::Vector3d::UnitZ()));
  X.translate(Eigen::Vector3d(row.a_m, 0.0, row.d_m));
  X.rotate(Eigen::AngleAxisd(row.alpha_rad, Eigen::Vector3d::UnitX()));
  return X;
}

Eigen::Isometry3d dh_X_base_flange(const Vector6d& q_rad) {
  Eigen::Isometry3d X_base_flange = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kJointCount; ++i) X_base_flange = X_base_flange * dh_link_transform(kIrb140Dh[i], q_rad[i]);
  return X_base_flange;
}

// Rotation angle of R_a^T R_b from its skew part: accurate for tiny angles, unlike acos of the trace.
double rotation_angle_between(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  const Eigen::Matrix3d R = R_a.transpose() * R_b;
  const Eigen::Vector3d skew(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::asin(std::min(1.0, 0.5 * skew.norm()));
}

Eigen::Vector3d vec3(const mjtNum* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
Eigen::Matrix3d mat3(const mjtNum* m) { return RowMatrix3d(Eigen::Map<const RowMatrix3d>(m)); }

class Irb140SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char error[1000] = "";
    model_.reset(mj_loadXML(kScenePath, nullptr, error, sizeof(error)));
    ASSERT_NE(model_, nullptr) << kScenePath << ": " << error;
    data_.reset(mj_makeData(model_.get()));
    home_key_ = mj_name2id(model_.get(), mjOBJ_KEY, "home");
    ASSERT_GE(home_key_, 0) << "keyframe home";
    for (int i = 0; i < kJointCount; ++i) {
      const int motor = id(mjOBJ_JOINT, "joint" + std::to_string(i + 1));
      motor_qpos_[i] = model_->jnt_qposadr[motor];
      motor_dof_[i] = model_->jnt_dofadr[motor];
      const int flex = mj_name2id(model_.get(), mjOBJ_JOINT, ("joint" + std::to_string(i + 1) + "_flex").c_str());
      flex_qpos_[i] = flex < 0 ? -1 : model_->jnt_qposadr[flex];
      flex_dof_[i] = flex < 0 ? -1 : model_->jnt_dofadr[flex];
    }
  }

  // Motor angles q, flex joints undeflected.
  void set_arm_qpos(const Vector6d& q) {
    mju_zero(data_->qpos, model_->nq);
    for (int i = 0; i < kJointCount; ++i) data_->qpos[motor_qpos_[i]] = q[i];
  }

  int id(mjtObj type, const std::string& name) const {
    const int object = mj_name2id(model_.get(), type, name.c_str());
    EXPECT_GE(object, 0) << "no " << mju_type2Str(type) << " named " << name;
    return object;
  }

  void reset_to_home() {
    mj_resetDataKeyframe(model_.get(), data_.get(), home_key_);
    mj_forward(model_.get(), data_.get());
  }

  // One step with qfrc_applied = qfrc_bias at the current state: gravity (and Coriolis) cancelled exactly.
  void step_gravity_compensated() {
    mj_forward(model_.get(), data_.get());
    mju_copy(data_->qfrc_applied, data_->qfrc_bias, model_->nv);
    mj_step(model_.get(), data_.get());
  }

  Eigen::MatrixXd full_mass_matrix() const {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(model_->nv, model_->nv);
    mj_fullM(model_.get(), M.data(), data_->qM);
    return M;
  }
  // Over the motor dofs: what each servo sees with the springs locked.
  Matrix6d mass_matrix() const {
    const Eigen::MatrixXd M = full_mass_matrix();
    Matrix6d M_motor;
    for (int i = 0; i < kJointCount; ++i) {
      for (int j = 0; j < kJointCount; ++j) M_motor(i, j) = M(motor_dof_[i], motor_dof_[j]);
    }
    return M_motor;
  }
  // The motor's inertia with its link free on the spring: M_mm - M_mf^2 / M_ff.
  double motor_inertia_link_free(int i) const {
    const Eigen::MatrixXd M = full_mass_matrix();
    const int m = motor_dof_[i];
    const int f = flex_dof_[i];
    return f < 0 ? M(m, m) : M(m, m) - M(m, f) * M(m, f) / M(f, f);
  }

  double kv_N_m_s(int actuator) const { return model_->actuator_gainprm[actuator * mjNGAIN]; }

  // Link angles: motor angle plus deflection.
  Vector6d qpos() const {
    Vector6d q;
    for (int i = 0; i < kJointCount; ++i) {
      q[i] = data_->qpos[motor_qpos_[i]] + (flex_qpos_[i] < 0 ? 0.0 : data_->qpos[flex_qpos_[i]]);
    }
    return q;
  }
  Vector6d motor_qvel() const {
    Vector6d qd;
    for (int i = 0; i < kJointCount; ++i) qd[i] = data_->qvel[motor_dof_[i]];
    return qd;
  }
  Vector6d motor_bias() const {
    Vector6d bias;
    for (int i = 0; i < kJointCount; ++i) bias[i] = data_->qfrc_bias[motor_dof_[i]];
    return bias;
  }
  Jacobian3x6 motor_jacobian_site(int site) const {
    std::vector<mjtNum> jacp(3 * model_->nv);
    mj_jacSite(model_.get(), data_.get(), jacp.data(), nullptr, site);
    Jacobian3x6 J;
    for (int r = 0; r < 3; ++r) {
      for (int i = 0; i < kJointCount; ++i) J(r, i) = jacp[r * model_->nv + motor_dof_[i]];
    }
    return J;
  }

  Eigen::Vector3d sensor(const std::string& name) const {
    return vec3(data_->sensordata + model_->sensor_adr[id(mjOBJ_SENSOR, name)]);
  }

  ModelPtr model_;
  DataPtr data_;
  int home_key_ = -1;
  std::array<int, kJointCount> motor_qpos_{}, motor_dof_{}, flex_qpos_{}, flex_dof_{};
};

TEST_F(Irb140SceneTest, FlangeFrameMatchesStandardDhTableAtRandomConfigurations) {
  const int flange = id(mjOBJ_BODY, "flange");
  std::mt19937 random(140);
  for (int sample = 0; sample < 20; ++sample) {
    Vector6d q;
    for (int i = 0; i < kJointCount; ++i) {
      q[i] = std::uniform_real_distribution<double>(kLowerLimit_deg[i], kUpperLimit_deg[i])(random) * kDeg;
    }
    set_arm_qpos(q);
    mj_kinematics(model_.get(), data_.get());
    const Eigen::Isometry3d X_base_flange = dh_X_base_flange(q);
    EXPECT_LT((vec3(data_->xpos + 3 * flange) - X_base_flange.translation()).norm(), 1e-9) << "q = " << q.transpose();
    EXPECT_LT(rotation_angle_between(mat3(data_->xmat + 9 * flange), X_base_flange.rotation()), 1e-9)
        << "q = " << q.transpose();
  }
}

TEST_F(Irb140SceneTest, CalibrationPoseHasFlange515mmForwardAnd712mmUpPointingForward) {
  // At q = 0 (ABB calibration pose) the dimension drawing gives x = 70 + 380 + 65 mm, z = 352 + 360 mm.
  mj_kinematics(model_.get(), data_.get());
  const int flange = id(mjOBJ_BODY, "flange");
  EXPECT_LT((vec3(data_->xpos + 3 * flange) - Eigen::Vector3d(0.515, 0.0, 0.712)).norm(), 1e-12);
  EXPECT_LT((mat3(data_->xmat + 9 * flange).col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
}

TEST_F(Irb140SceneTest, TcpIsTheToolTipOutermostPoint150mmAlongFlangeZ) {
  reset_to_home();
  const int flange = id(mjOBJ_BODY, "flange");
  const int tcp = id(mjOBJ_SITE, "tcp");
  const int tip = id(mjOBJ_GEOM, "tool_tip");
  const Eigen::Matrix3d R_world_flange = mat3(data_->xmat + 9 * flange);
  const Eigen::Vector3d p_tcp_expected = vec3(data_->xpos + 3 * flange) + kToolLength_m * R_world_flange.col(2);
  EXPECT_LT((vec3(data_->site_xpos + 3 * tcp) - p_tcp_expected).norm(), 1e-12);
  EXPECT_LT(rotation_angle_between(mat3(data_->site_xmat + 9 * tcp), R_world_flange), 1e-12);
  EXPECT_EQ(model_->geom_type[tip], mjGEOM_SPHERE);
  const double radius_m = model_->geom_size[3 * tip];
  EXPECT_DOUBLE_EQ(radius_m, 0.01);
  EXPECT_LT((vec3(data_->geom_xpos + 3 * tip) + radius_m * R_world_flange.col(2) - p_tcp_expected).norm(), 1e-12);
}

TEST_F(Irb140SceneTest, ArmMassIsThePublished98kgPlusHandleAndTool) {
  const int world = 0;
  const int wall = id(mjOBJ_BODY, "wall");
  const int handle = id(mjOBJ_BODY, "handle");
  const int tool = id(mjOBJ_BODY, "tool");
  double arm_kg = 0.0;
  double manipulator_kg = 0.0;
  for (int body = 0; body < model_->nbody; ++body) {
    if (body == world || body == wall) continue;
    arm_kg += model_->body_mass[body];
    if (body != handle && body != tool) manipulator_kg += model_->body_mass[body];
  }
  EXPECT_NEAR(manipulator_kg, kManipulatorMass_kg, 1e-9);
  EXPECT_NEAR(model_->body_mass[handle], kHandleMass_kg, 1e-9);
  EXPECT_NEAR(model_->body_mass[tool], kToolMass_kg, 1e-9);
  EXPECT_NEAR(arm_kg, kManipulatorMass_kg + kHandleMass_kg + kToolMass_kg, 1e-9);
}

TEST_F(Irb140SceneTest, JointRangesAndSpeedLimitsAreTheProductSpecification) {
  ASSERT_EQ(model_->njnt, kJointCount + kFlexAxisCount);
  ASSERT_EQ(model_->nu, kJointCount);
  for (int i = 0; i < kJointCount; ++i) {
    const std::string n = std::to_string(i + 1);
    const int joint = id(mjOBJ_JOINT, "joint" + n);
    const int actuator = id(mjOBJ_ACTUATOR, "act_joint" + n);
    EXPECT_EQ(model_->jnt_type[joint], mjJNT_HINGE);
    EXPECT_EQ(model_->jnt_bodyid[joint], id(mjOBJ_BODY, "link" + n));
    EXPECT_TRUE(model_->jnt_limited[joint]);
    EXPECT_NEAR(model_->jnt_range[2 * joint], kLowerLimit_deg[i] * kDeg, 1e-12) << "joint" << n;
    EXPECT_NEAR(model_->jnt_range[2 * joint + 1], kUpperLimit_deg[i] * kDeg, 1e-12) << "joint" << n;
    // The velocity command is clamped to the axis's maximum speed.
    EXPECT_TRUE(model_->actuator_ctrllimited[actuator]);
    EXPECT_NEAR(model_->actuator_ctrlrange[2 * actuator], -kMaxSpeed_deg_s[i] * kDeg, 1e-12) << "act_joint" << n;
    EXPECT_NEAR(model_->actuator_ctrlrange[2 * actuator + 1], kMaxSpeed_deg_s[i] * kDeg, 1e-12) << "act_joint" << n;
  }
}

// Axes 1-3 are elastic: a hinge on the motor joint's axis with a spring and a damper, stiffness as
// documented (1,000 N/mm along the tool axis at the default crash pose, sim/arm_compliance.h) and
// damping for a damping ratio of 0.1 against the link inertia the spring carries at home.
TEST_F(Irb140SceneTest, AxesOneToThreeAreElasticWithTenPercentDamping) {
  constexpr double kJointStiffness_N_m_per_rad = 3.13e5;
  constexpr double kDampingRatio = 0.1;
  reset_to_home();
  const Eigen::MatrixXd M = full_mass_matrix();
  for (int i = 0; i < kJointCount; ++i) {
    const std::string name = "joint" + std::to_string(i + 1) + "_flex";
    if (i >= kFlexAxisCount) {
      EXPECT_LT(flex_dof_[i], 0) << name << ": the wrist is rigid";
      continue;
    }
    const int flex = id(mjOBJ_JOINT, name);
    const int motor = id(mjOBJ_JOINT, "joint" + std::to_string(i + 1));
    EXPECT_EQ(model_->jnt_type[flex], mjJNT_HINGE);
    EXPECT_EQ(model_->jnt_bodyid[flex], model_->jnt_bodyid[motor]);
    EXPECT_FALSE(model_->jnt_limited[flex]);
    EXPECT_DOUBLE_EQ(model_->dof_armature[flex_dof_[i]], 0.0) << "the rotor is on the motor side";
    EXPECT_DOUBLE_EQ(model_->jnt_stiffness[flex], kJointStiffness_N_m_per_rad) << name;
    const double critical = 2.0 * std::sqrt(kJointStiffness_N_m_per_rad * M(flex_dof_[i], flex_dof_[i]));
    EXPECT_NEAR(model_->dof_damping[flex_dof_[i]] / critical, kDampingRatio, 0.005) << name;
  }
}

TEST_F(Irb140SceneTest, ActuatorsAreVelocityServosWithKvFromHomeInertiaOverOneMillisecond) {
  reset_to_home();
  const Matrix6d M = mass_matrix();
  for (int i = 0; i < kJointCount; ++i) {
    const std::string n = std::to_string(i + 1);
    const int actuator = id(mjOBJ_ACTUATOR, "act_joint" + n);
    EXPECT_EQ(actuator, i) << "actuator order = joint order";
    EXPECT_EQ(model_->actuator_trntype[actuator], mjTRN_JOINT);
    EXPECT_EQ(model_->actuator_trnid[2 * actuator], id(mjOBJ_JOINT, "joint" + n));
    EXPECT_EQ(model_->jnt_dofadr[model_->actuator_trnid[2 * actuator]], motor_dof_[i]);
    // <velocity>: force = kv * ctrl - kv * qvel.
    const double kv = kv_N_m_s(actuator);
    EXPECT_DOUBLE_EQ(model_->actuator_biasprm[actuator * mjNBIAS + 2], -kv);
    EXPECT_NEAR(kv, M(i, i) / kServoTimeConstant_s, 0.01 * kv) << "act_joint" << n;
    EXPECT_TRUE(model_->actuator_forcelimited[actuator]);
    EXPECT_LT(model_->actuator_forcerange[2 * actuator], 0.0);
    EXPECT_GT(model_->actuator_forcerange[2 * actuator + 1], 0.0);
    EXPECT_TRUE(std::isfinite(model_->actuator_forcerange[2 * actuator + 1]));
  }
}

TEST_F(Irb140SceneTest, SensorsMeasureBetweenFlangeAndTheirOwnFixedBodies) {
  const int flange = id(mjOBJ_BODY, "flange");
  EXPECT_EQ(model_->body_parentid[flange], id(mjOBJ_BODY, "link6"));
  struct Expected {
    const char* sensor;
    mjtSensor type;
    const char* site;
    const char* body;
  };
  for (const Expected& e : {Expected{"F1_force", mjSENS_FORCE, "ft_handle", "handle"},
                            Expected{"F1_torque", mjSENS_TORQUE, "ft_handle", "handle"},
                            Expected{"F2_force", mjSENS_FORCE, "ft_tool", "tool"},
                            Expected{"F2_torque", mjSENS_TORQUE, "ft_tool", "tool"}}) {
    const int sensor = id(mjOBJ_SENSOR, e.sensor);
    const int site = id(mjOBJ_SITE, e.site);
    const int body = id(mjOBJ_BODY, e.body);
    EXPECT_EQ(model_->sensor_type[sensor], e.type) << e.sensor;
    EXPECT_EQ(model_->sensor_objtype[sensor], mjOBJ_SITE) << e.sensor;
    EXPECT_EQ(model_->sensor_objid[sensor], site) << e.sensor;
    EXPECT_EQ(model_->site_bodyid[site], body) << e.site;
    EXPECT_EQ(model_->body_parentid[body], flange) << e.body;
    EXPECT_EQ(model_->body_jntnum[body], 0) << e.body << " is welded to the flange";
  }
  EXPECT_GE(id(mjOBJ_SITE, "tcp"), 0);
}

TEST_F(Irb140SceneTest, StaticSensorsReadTheFlangeHoldingHandleAndToolAgainstGravity) {
  // At rest the flange exerts F = m g (up) on each body and, about the sensor site, the torque
  // (c - p) x F that cancels the weight's moment; the sensors report both in the site frame.
  reset_to_home();
  mju_copy(data_->qfrc_applied, data_->qfrc_bias, model_->nv);
  mj_forward(model_.get(), data_.get());
  ASSERT_LT(Eigen::Map<const Eigen::VectorXd>(data_->qacc, model_->nv).norm(), 1e-9);
  struct Case {
    const char* body;
    const char* site;
    const char* force;
    const char* torque;
  };
  for (const Case& c : {Case{"handle", "ft_handle", "F1_force", "F1_torque"},
                        Case{"tool", "ft_tool", "F2_force", "F2_torque"}}) {
    const int body = id(mjOBJ_BODY, c.body);
    const int site = id(mjOBJ_SITE, c.site);
    const Eigen::Matrix3d R_world_site = mat3(data_->site_xmat + 9 * site);
    const Eigen::Vector3d F_world = model_->body_mass[body] * kGravity_m_s2 * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d c_minus_p = vec3(data_->xipos + 3 * body) - vec3(data_->site_xpos + 3 * site);
    EXPECT_LT((sensor(c.force) - R_world_site.transpose() * F_world).norm(), 1e-9) << c.force;
    EXPECT_LT((sensor(c.torque) - R_world_site.transpose() * c_minus_p.cross(F_world)).norm(), 1e-9) << c.torque;
  }
  // Non-vacuous: the handle hangs beside the flange, so its torque is not zero.
  EXPECT_GT(sensor("F1_torque").norm(), 0.1);
}

TEST_F(Irb140SceneTest, OnlyContactIsTheExplicitToolWallPair) {
  const int tip = id(mjOBJ_GEOM, "tool_tip");
  const int wall = id(mjOBJ_GEOM, "wall");
  EXPECT_EQ(model_->geom_type[wall], mjGEOM_PLANE);
  EXPECT_EQ(model_->geom_bodyid[wall], id(mjOBJ_BODY, "wall"));
  EXPECT_GE(model_->body_mocapid[id(mjOBJ_BODY, "wall")], 0);
  for (int a = 0; a < model_->ngeom; ++a) {
    for (int b = a + 1; b < model_->ngeom; ++b) {
      EXPECT_FALSE((model_->geom_contype[a] & model_->geom_conaffinity[b]) ||
                   (model_->geom_contype[b] & model_->geom_conaffinity[a]))
          << "dynamic contact " << mj_id2name(model_.get(), mjOBJ_GEOM, a) << " / "
          << mj_id2name(model_.get(), mjOBJ_GEOM, b);
    }
  }
  ASSERT_EQ(model_->npair, 1);
  const int pair = id(mjOBJ_PAIR, "tool_wall");
  EXPECT_EQ(model_->pair_geom1[pair], tip);
  EXPECT_EQ(model_->pair_geom2[pair], wall);
}

TEST_F(Irb140SceneTest, ToolPushingOnMovedWallMakesOneContactThatF2Reads) {
  // Wall moved by mocap so its surface touches the TCP, normal up. The servos are commanded the joint
  // velocity whose servo torque J^T f pushes the TCP down with f = 20 N once the tip is stopped.
  const double push_N = 20.0;
  const int wall_geom = id(mjOBJ_GEOM, "wall");
  const int pair = id(mjOBJ_PAIR, "tool_wall");
  model_->pair_solref[2 * pair] = -5e5;  // stiff wall, so the contact settles within a few ms
  model_->pair_solref[2 * pair + 1] = -2e3;
  reset_to_home();
  const int tcp = id(mjOBJ_SITE, "tcp");
  mju_copy3(data_->mocap_pos, data_->site_xpos + 3 * tcp);
  const mjtNum identity[4] = {1, 0, 0, 0};
  mju_copy4(data_->mocap_quat, identity);
  const Jacobian3x6 J_tcp = motor_jacobian_site(tcp);
  const Vector6d tau = J_tcp.transpose() * Eigen::Vector3d(0.0, 0.0, -push_N);
  for (int i = 0; i < kJointCount; ++i) data_->ctrl[i] = tau[i] / kv_N_m_s(i);

  // 1 s: the elastic axes' ringing (damping ratio 0.1 at about 40 Hz, e^-(0.1 * 250/s * 1 s)) has died out.
  for (int step = 0; step < 2000; ++step) step_gravity_compensated();
  mj_forward(model_.get(), data_.get());

  ASSERT_EQ(data_->ncon, 1);
  const mjContact& contact = data_->contact[0];
  EXPECT_TRUE((contact.geom1 == wall_geom && contact.geom2 == id(mjOBJ_GEOM, "tool_tip")) ||
              (contact.geom2 == wall_geom && contact.geom1 == id(mjOBJ_GEOM, "tool_tip")));
  mjtNum contact_force[6];
  mj_contactForce(model_.get(), data_.get(), 0, contact_force);
  EXPECT_NEAR(contact_force[0], push_N, 1e-3);
  // Tool at rest: flange force = -(contact + weight). With tool z pointing down that is
  // (push - m g) along +z: compression reads positive.
  const Eigen::Vector3d F2_expected(0.0, 0.0, push_N - kToolMass_kg * kGravity_m_s2);
  EXPECT_LT((sensor("F2_force") - F2_expected).norm(), 1e-3);
  // The elastic axes deflect under the push and tilt the tool by micro-radians, so the contact
  // force has a lever about the sensor: at most 20 N · 0.15 m · 30 µrad.
  EXPECT_LT(sensor("F2_torque").norm(), push_N * kToolLength_m * 30e-6);
}

TEST_F(Irb140SceneTest, GravityCompensationHoldsHomePoseForOneSecond) {
  reset_to_home();
  const Vector6d q_home = qpos();
  for (int step = 0; step * model_->opt.timestep < 1.0; ++step) step_gravity_compensated();
  EXPECT_LT((qpos() - q_home).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_EQ(data_->ncon, 0);
}

TEST_F(Irb140SceneTest, WithoutCompensationJointsSagAtGravityTorqueOverKv) {
  // Zero command: the servos are pure dampers, so once the springs have taken the load (the
  // elastic transient, about 0.1 s) the motors creep at kv * qvel = -qfrc_bias of their dof.
  reset_to_home();
  const Vector6d bias = motor_bias();
  ASSERT_GT(bias.cwiseAbs().maxCoeff(), 10.0) << "gravity loads axes 2 and 3 at home";
  for (int step = 0; step * model_->opt.timestep < 0.3; ++step) mj_step(model_.get(), data_.get());
  const Vector6d bias_now = motor_bias();  // the pose has crept a little
  const Vector6d qvel = motor_qvel();
  for (int i = 0; i < kJointCount; ++i) {
    const double qvel_expected = -bias_now[i] / kv_N_m_s(i);
    EXPECT_NEAR(qvel[i], qvel_expected, 0.02 * std::abs(qvel_expected) + 1e-5) << "joint" << i + 1;
  }
}

TEST_F(Irb140SceneTest, VelocityStepIsTrackedWithTheDesignedTimeConstant) {
  // The linear servo is measured, so the torque limits are lifted (a 0.5 rad/s step saturates axes 1-3).
  // MuJoCo's implicit integrator steps the servo damping by backward Euler: the error shrinks by
  // 1 / (1 + dt / tau) per step, i.e. a time constant of dt / ln(1 + dt / tau). On an elastic axis
  // the spring carries no torque at first, so the motor starts against its inertia with the link
  // free, tau = (M_mm - M_mf^2 / M_ff) / kv, not the M_mm / kv = 1 ms the gain was designed with.
  const double step_rad_s = 0.5;
  const double dt = model_->opt.timestep;
  for (int i = 0; i < model_->nu; ++i) model_->actuator_forcelimited[i] = 0;
  for (int joint = 0; joint < kJointCount; ++joint) {
    reset_to_home();
    const double tau_servo_s = motor_inertia_link_free(joint) / kv_N_m_s(joint);
    if (flex_dof_[joint] < 0) {
      EXPECT_NEAR(tau_servo_s, kServoTimeConstant_s, 0.01 * kServoTimeConstant_s);
    }
    const double tau_expected_s = dt / std::log(1.0 + dt / tau_servo_s);
    data_->ctrl[joint] = step_rad_s;
    double error_previous = 1.0;
    double tau_measured_s = -1.0;
    for (int step = 1; step <= 50 && tau_measured_s < 0; ++step) {
      step_gravity_compensated();
      const double error = (step_rad_s - data_->qvel[motor_dof_[joint]]) / step_rad_s;
      if (error <= std::exp(-1.0)) {  // e^-1 crossing, interpolated in log(error)
        const double fraction = (std::log(error_previous) + 1.0) / (std::log(error_previous) - std::log(error));
        tau_measured_s = (step - 1 + fraction) * dt;
      }
      error_previous = error;
    }
    EXPECT_NEAR(tau_measured_s, tau_expected_s, 0.2 * tau_expected_s) << "joint" << joint + 1;
    // Once the link's ringing on its spring has died out (1 s), motor and link run at the command.
    for (int step = 0; step < 2000; ++step) step_gravity_compensated();
    EXPECT_NEAR(data_->qvel[motor_dof_[joint]], step_rad_s, 1e-3 * step_rad_s) << "joint" << joint + 1;
    if (flex_dof_[joint] >= 0) {
      EXPECT_NEAR(data_->qvel[flex_dof_[joint]], 0.0, 1e-3 * step_rad_s) << "joint" << joint + 1;
    }
  }
}

TEST_F(Irb140SceneTest, HomeTcpMovesPlusMinus100mmWithinLimitsAndAwayFromSingularities) {
  reset_to_home();
  const int tcp = id(mjOBJ_SITE, "tcp");
  const int wrist = id(mjOBJ_BODY, "link5");  // origin = wrist centre
  const Eigen::Vector3d p_home = vec3(data_->site_xpos + 3 * tcp);
  const Eigen::Matrix3d R_home = mat3(data_->site_xmat + 9 * tcp);
  // Home is about 0.5 m in front of axis 1 with the tool pointing down.
  EXPECT_NEAR(p_home.x(), 0.5, 0.05);
  EXPECT_NEAR(p_home.y(), 0.0, 1e-12);
  EXPECT_GT(R_home.col(2).dot(-Eigen::Vector3d::UnitZ()), std::cos(30 * kDeg));
  const Vector6d q_home = qpos();
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      set_arm_qpos(q_home);
      // Straight line in 10 mm increments, solved by Newton steps on the TCP pose at each increment.
      for (int increment = 1; increment <= 10; ++increment) {
        const Eigen::Vector3d p_target = p_home + sign * 0.01 * increment * Eigen::Vector3d::Unit(axis);
        Vector6d pose_error = Vector6d::Constant(1.0);
        for (int iteration = 0; iteration < 20 && pose_error.norm() > 1e-12; ++iteration) {
          mj_kinematics(model_.get(), data_.get());
          mj_comPos(model_.get(), data_.get());
          const Eigen::Matrix3d R = mat3(data_->site_xmat + 9 * tcp);
          const Eigen::Matrix3d R_error = R_home * R.transpose();
          pose_error << p_target - vec3(data_->site_xpos + 3 * tcp),
              0.5 * Eigen::Vector3d(R_error(2, 1) - R_error(1, 2), R_error(0, 2) - R_error(2, 0),
                                    R_error(1, 0) - R_error(0, 1));
          std::vector<mjtNum> jacp(3 * model_->nv), jacr(3 * model_->nv);
          mj_jacSite(model_.get(), data_.get(), jacp.data(), jacr.data(), tcp);
          Matrix6d J;
          for (int r = 0; r < 3; ++r) {
            for (int i = 0; i < kJointCount; ++i) {
              J(r, i) = jacp[r * model_->nv + motor_dof_[i]];
              J(r + 3, i) = jacr[r * model_->nv + motor_dof_[i]];
            }
          }
          const Vector6d dq = J.partialPivLu().solve(pose_error);
          for (int i = 0; i < kJointCount; ++i) data_->qpos[motor_qpos_[i]] += dq[i];
        }
        ASSERT_LT(pose_error.norm(), 1e-9) << "axis " << axis << " sign " << sign << " at " << increment << " cm";
        const Vector6d q = qpos();
        for (int i = 0; i < kJointCount; ++i) {
          EXPECT_GT(q[i], (kLowerLimit_deg[i] + 10) * kDeg) << "joint" << i + 1;
          EXPECT_LT(q[i], (kUpperLimit_deg[i] - 10) * kDeg) << "joint" << i + 1;
        }
        // IRB 140 singularities: wrist q5 = 0; elbow where forearm and upper arm align, q3 = -90 deg;
        // shoulder with the wrist centre on axis 1.
        EXPECT_GT(std::abs(std::sin(q[4])), std::sin(30 * kDeg));
        EXPECT_GT(std::abs(std::cos(q[2])), std::cos(60 * kDeg));
        EXPECT_GT(vec3(data_->xpos + 3 * wrist).head<2>().norm(), 0.3);
      }
    }
  }
}

TEST_F(Irb140SceneTest, ReviewCamerasAndOffscreenBufferExist) {
  EXPECT_EQ(model_->cam_bodyid[id(mjOBJ_CAMERA, "overview")], 0);
  EXPECT_EQ(model_->cam_bodyid[id(mjOBJ_CAMERA, "wall_side")], id(mjOBJ_BODY, "wall"));
  EXPECT_EQ(model_->cam_bodyid[id(mjOBJ_CAMERA, "tool_closeup")], id(mjOBJ_BODY, "tool"));
  EXPECT_GE(model_->vis.global.offwidth, 1280);
  EXPECT_GE(model_->vis.global.offheight, 720);
}

}  // namespace
}  // namespace ltsim::sim
