#pragma once
// MuJoCo's mj_step, mj_step1 and mj_step2 without the sensor stages. The world reads its sensors
// once per control sample, after a closing mj_forward; the physics steps in between need no
// sensor values, and mj_sensorAcc (the force and torque sensors' mj_rnePostConstraint) is about a
// tenth of a step. The state they leave is the one mj_step leaves, bit for bit: sensors feed
// nothing back into the dynamics. sensordata is stale after them until the next mj_forward.

#include <mujoco/mujoco.h>

namespace ltsim::sim {

// mj_step without sensors: checks, forward dynamics, integration with the model's integrator.
void step_without_sensors(const mjModel* m, mjData* d);
// mj_step1 without sensors: the checks and the position and velocity stages, so that forces set
// before step2_without_sensors can depend on this state.
void step1_without_sensors(const mjModel* m, mjData* d);
// mj_step2 without sensors, but with the model's integrator (mj_step2 integrates RK4 with Euler):
// actuation, acceleration, constraints and integration on the position and velocity stages
// already computed (by step1_without_sensors or mj_forward).
void step2_without_sensors(const mjModel* m, mjData* d);

}  // namespace ltsim::sim
