#include "controller/impedance.h"

#include <algorithm>
#include <cmath>

#include "controller/parameter_checks.h"

namespace ltsim::controller {

const std::vector<ParameterField<ImpedanceParams>>& ImpedanceParams::fields() {
  static const std::vector<ParameterField<ImpedanceParams>> kFields = {
      {"Ts", &ImpedanceParams::Ts, "s"},
      {"mass", &ImpedanceParams::mass, "N*s^2/mm"},
      {"damping", &ImpedanceParams::damping, "N*s/mm"},
      {"stiffness", &ImpedanceParams::stiffness, "N/mm"},
      {"dvmax", &ImpedanceParams::dvmax, "mm/s"},
  };
  return kFields;
}

std::string ImpedanceParams::validate() const {
  std::string error = first_error(
      {require_within("Ts", Ts, kMinTs_s, kMaxTs_s, "timing.Ts's range"),
       require_positive("mass", mass), require_non_negative("damping", damping),
       require_non_negative("stiffness", stiffness), require_positive("dvmax", dvmax),
       require_within("dvmax", dvmax, 0.0, kMaxDvmax_mm_s, "the IRB 140's maximum TCP speed")});
  if (error.empty()) error = require_stable_impedance(Ts, damping, mass);
  return error;
}

double impedance_velocity(const ImpedanceParams& params, double damping, double force_N,
                          const ImpedanceAxis& previous) {
  const double velocity =
      previous.velocity_mm_s +
      params.Ts / params.mass *
          (force_N - damping * previous.velocity_mm_s - params.stiffness * previous.position_mm);
  return std::clamp(velocity, -params.dvmax, params.dvmax);
}

StepResult commit_impedance_step(const std::array<ImpedanceAxis, 3>& next,
                                 std::array<ImpedanceAxis, 3>* state, ControllerOutput* output) {
  *output = ControllerOutput{};
  for (const ImpedanceAxis& axis : next) {
    if (!std::isfinite(axis.velocity_mm_s) || !std::isfinite(axis.position_mm)) {
      return StepResult::kNonFiniteOutput;
    }
  }
  *state = next;
  for (int i = 0; i < 3; ++i) {
    output->dv_mm_s[i] = next[i].velocity_mm_s;
    output->branch[i] = Branch::kNormalImpedance;
  }
  return StepResult::kOk;
}

Impedance::Impedance(const ImpedanceParams& params) : params_(params) {}

void Impedance::reset() { state_ = {}; }

StepResult Impedance::step(const ControllerInput& input, ControllerOutput* output) {
  if (!input.F1_N.allFinite()) {
    *output = ControllerOutput{};
    return StepResult::kNonFiniteInput;
  }
  if (!input.f_switch) {
    reset();
    *output = ControllerOutput{};
    return StepResult::kOk;
  }
  std::array<ImpedanceAxis, 3> next;
  for (int i = 0; i < 3; ++i) {
    next[i].velocity_mm_s = impedance_velocity(params_, params_.damping, input.F1_N[i], state_[i]);
    next[i].position_mm = state_[i].position_mm + params_.Ts * next[i].velocity_mm_s;
  }
  return commit_impedance_step(next, &state_, output);
}

}  // namespace ltsim::controller
