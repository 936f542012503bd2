#include "sim/sensorless_step.h"

// Exported by libmujoco 2.2.2 (MJAPI in its engine_forward.h) but not declared in mujoco.h: the
// implicit integrator that mj_step and mj_step2 call.
extern "C" void mj_implicit(const mjModel* m, mjData* d);

namespace ltsim::sim {
namespace {

// What follows mj_forward in mj_step (MuJoCo 2.2.2, engine_forward.c).
void check_acceleration_and_integrate(const mjModel* m, mjData* d) {
  mj_checkAcc(m, d);
  if (m->opt.enableflags & mjENBL_FWDINV) mj_compareFwdInv(m, d);
  switch (m->opt.integrator) {
    case mjINT_RK4:
      mj_RungeKutta(m, d, 4);
      break;
    case mjINT_IMPLICIT:
      mj_implicit(m, d);
      break;
    default:
      mj_Euler(m, d);
  }
}

}  // namespace

void step_without_sensors(const mjModel* m, mjData* d) {
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  mj_forwardSkip(m, d, mjSTAGE_NONE, /*skipsensor=*/1);
  check_acceleration_and_integrate(m, d);
}

void step1_without_sensors(const mjModel* m, mjData* d) {
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  mj_fwdPosition(m, d);
  mj_fwdVelocity(m, d);
}

void step2_without_sensors(const mjModel* m, mjData* d) {
  mj_forwardSkip(m, d, mjSTAGE_VEL, /*skipsensor=*/1);
  check_acceleration_and_integrate(m, d);
}

}  // namespace ltsim::sim
