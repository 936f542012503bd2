#include "sim/sensorless_step.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/mujoco_ptr.h"
#include "sim/robot_model.h"

namespace ltsim::sim {
namespace {

// A two-link arm with a velocity servo and damping, whose tip presses on a plane (a contact and
// a constraint solve every step) and carries the world's kinds of sensors: force and torque
// (mj_sensorAcc), joint velocity (mj_sensorVel) and position (mj_sensorPos).
std::string arm_xml(const std::string& integrator) {
  return R"(<mujoco><option timestep="0.001" integrator=")" + integrator + R"("/>
  <worldbody><geom name="floor" type="plane" size="1 1 0.1"/>
    <body name="upper" pos="0 0 0.5"><joint name="shoulder" axis="0 1 0" damping="0.2"/>
      <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02" mass="1" contype="0" conaffinity="0"/>
      <body name="fore" pos="0.3 0 0"><joint name="elbow" axis="0 1 0" damping="0.1"/>
        <geom type="capsule" fromto="0 0 0 0.3 0 -0.45" size="0.02" mass="0.5" contype="0" conaffinity="0"/>
        <body name="tip" pos="0.3 0 -0.45"><site name="ft"/>
          <geom name="ball" type="sphere" size="0.03" mass="0.2"/></body></body></body></worldbody>
  <contact><pair geom1="ball" geom2="floor"/></contact>
  <actuator><velocity joint="shoulder" kv="5"/><velocity joint="elbow" kv="2"/></actuator>
  <sensor><force site="ft"/><torque site="ft"/><jointvel joint="elbow"/><jointpos joint="shoulder"/></sensor>
</mujoco>)";
}

std::vector<mjtNum> state_of(const mjModel* m, const mjData* d) {
  std::vector<mjtNum> state{d->time};
  state.insert(state.end(), d->qpos, d->qpos + m->nq);
  state.insert(state.end(), d->qvel, d->qvel + m->nv);
  state.insert(state.end(), d->qacc_warmstart, d->qacc_warmstart + m->nv);
  return state;
}

// The servo's command changes every step, as the world's axis controllers change it.
void set_controls(mjData* d, int step) {
  d->ctrl[0] = 0.8 * (step % 7 - 3);
  d->ctrl[1] = -0.5 * (step % 5 - 2);
}

class SensorlessStep : public ::testing::TestWithParam<const char*> {};

// Runs 400 steps of `reference` and `candidate` (each: the step's index, the model, its own data)
// side by side and compares the states bit for bit after every step; returns the steps in contact.
template <typename Reference, typename Candidate>
int expect_same_states(Reference reference, Candidate candidate) {
  const ModelPtr model = load_model_xml(arm_xml(::testing::TestWithParam<const char*>::GetParam()));
  const mjModel* m = model.get();
  const DataPtr reference_data(mj_makeData(m));
  const DataPtr candidate_data(mj_makeData(m));
  int contact_steps = 0;
  for (int step = 0; step < 400; ++step) {
    reference(step, m, reference_data.get());
    candidate(step, m, candidate_data.get());
    EXPECT_EQ(state_of(m, reference_data.get()), state_of(m, candidate_data.get())) << "step " << step;
    if (state_of(m, reference_data.get()) != state_of(m, candidate_data.get())) break;
    contact_steps += reference_data->ncon > 0;
  }
  return contact_steps;
}

void controls_then_mj_step(int step, const mjModel* m, mjData* d) {
  set_controls(d, step);
  mj_step(m, d);
}

TEST_P(SensorlessStep, LeavesTheStateMjStepLeavesBitForBit) {
  const int contact_steps = expect_same_states(controls_then_mj_step, [](int step, const mjModel* m, mjData* d) {
    set_controls(d, step);
    step_without_sensors(m, d);
  });
  EXPECT_GT(contact_steps, 100);  // the contact was in play, not only free motion
}

TEST_P(SensorlessStep, Step1AndStep2LeaveTheStateMjStepLeaves) {
  // The position and velocity stages first, the controls after them (as a hand's force is).
  expect_same_states(controls_then_mj_step, [](int step, const mjModel* m, mjData* d) {
    step1_without_sensors(m, d);
    set_controls(d, step);
    step2_without_sensors(m, d);
  });
}

TEST_P(SensorlessStep, Step2ContinuesFromMjForwardAsMjStepWould) {
  // The world's first step of a sample: the closing mj_forward of the last one did the position
  // and velocity stages (and a constraint solve that warm-starts the next), the controls change,
  // step 2 finishes the step as mj_step would (mj_step2 would too, but integrates RK4 by Euler).
  expect_same_states(
      [](int step, const mjModel* m, mjData* d) {
        mj_forward(m, d);
        controls_then_mj_step(step, m, d);
      },
      [](int step, const mjModel* m, mjData* d) {
        mj_forward(m, d);
        set_controls(d, step);
        step2_without_sensors(m, d);
      });
}

TEST_P(SensorlessStep, ComputesNoSensorsAndMjForwardComputesThemAgain) {
  const ModelPtr model = load_model_xml(arm_xml(GetParam()));
  const mjModel* m = model.get();
  const DataPtr d(mj_makeData(m));
  for (int step = 0; step < 200; ++step) step_without_sensors(m, d.get());
  // Never computed: still mj_makeData's zeros, although the tip rests on the floor under gravity.
  for (int i = 0; i < m->nsensordata; ++i) EXPECT_EQ(d->sensordata[i], 0.0) << i;
  mj_forward(m, d.get());
  // The arm rests on the floor through the tip: the site carries at least the ball's weight.
  EXPECT_GT(std::abs(d->sensordata[2]), 0.2 * 9.81);
}

INSTANTIATE_TEST_SUITE_P(Integrators, SensorlessStep, ::testing::Values("implicit", "Euler", "RK4"));

}  // namespace
}  // namespace ltsim::sim
