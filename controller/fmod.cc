#include "controller/fmod.h"

#include <cmath>
#include <limits>

#include "controller/parameter_checks.h"

// Ported from the thesis's Appendix C.1 (discrete update and fct_fmod2.c). The text is an OCR
// copy; it is repaired as follows:
//  - calcdv returns 0 when m == 0: the chapter-4 copy returns 0 followed by dead code for the
//    mass-less impedance, and the prose says that case "has now been removed".
//  - limitdv returns dv unchanged when |F2| <= 0.1 (F2_active): the else branch is lost; the
//    prose says the limit applies "if there is a value on F2".
//  - breaklim is 200, the Appendix's final value (chapter 4 prints 100).
//  - The chapter-4 copy of calcdv's F2 > 0 case is garbled; the Appendix's copy is used, and it
//    is the exact mirror of the F2 < 0 case, which lets both share one implementation below.
//  - The discrete update tests |F2| >= Fmax for the exceptions (the prose says ">"): code wins.
//  - topdv*|F2|/|topF2| can divide by zero: filterF2 stores topF2 = F2old = 0 at the first sample
//    of every contact. From a zeroed state with Ts/Tfilter in (0, 1] and difflim >= 0 the rule is
//    only reached after topF2 has been overwritten with a non-zero F2old, but states restored
//    from elsewhere or other parameters can reach it: see top_scaled_dv.
// Everything else, including the order of operations and the exact comparisons (F2 == 0.0,
// beta == 1, sign tests), is the thesis's.

namespace ltsim::controller {

const std::vector<ParameterField<FmodParams>>& FmodParams::fields() {
  static const std::vector<ParameterField<FmodParams>> kFields{
      {"Ts", &FmodParams::Ts, "s"},
      {"Fmax", &FmodParams::Fmax, "N"},
      {"mass", &FmodParams::mass, "N*s^2/mm"},
      {"damping", &FmodParams::damping, "N*s/mm"},
      {"stiffness", &FmodParams::stiffness, "N/mm"},
      {"max_dv_change", &FmodParams::max_dv_change, "mm/s^2"},
      {"nbrsamples", &FmodParams::nbrsamples, "samples"},
      {"Tfilter", &FmodParams::Tfilter, "s"},
      {"dvmax", &FmodParams::dvmax, "mm/s"},
      {"F2lim", &FmodParams::F2lim, "N"},
      {"F2lim2", &FmodParams::F2lim2, "N"},
      {"stoprate", &FmodParams::stoprate, "1"},
      {"stoprate2", &FmodParams::stoprate2, "1"},
      {"difflim", &FmodParams::difflim, "N"},
      {"breaklim", &FmodParams::breaklim, "N"},
      {"nslim", &FmodParams::nslim, "samples"},
      {"beta_restrict", &FmodParams::beta_restrict, "1"},
      {"dfilt_slow", &FmodParams::dfilt_slow, "N"},
      {"dfilt_rise", &FmodParams::dfilt_rise, "N"},
      {"difflim_above_F2", &FmodParams::difflim_above_F2, "N"},
      {"difflim_divisor", &FmodParams::difflim_divisor, "1"},
      {"F1_small", &FmodParams::F1_small, "N"},
      {"F2_active", &FmodParams::F2_active, "N"},
  };
  return kFields;
}

std::string FmodParams::validate() const {
  for (const auto& field : fields()) {
    const double value = this->*(field.member);
    if (!std::isfinite(value)) return parameter_error(field.name, "must be a finite number", value);
  }
  // Divisors of the update must be > 0; mass == 0 is the thesis's "no impedance" case (dv = 0).
  // The ranges keep every command finite and every rule meaningful (README, "Controller
  // parameter bounds").
  const char* force = "a force threshold above 10 kN means nothing for this arm";
  const char* fraction = "a factor or fraction of one";
  return first_error({
      require_within("Ts", Ts, kMinTs_s, kMaxTs_s, "timing.Ts's range"),
      require_within("Tfilter", Tfilter, Ts, 1000.0,
                     "below Ts the filter's factor 1 - Ts/Tfilter turns negative and oscillates"),
      require_within("nbrsamples", nbrsamples, 1.0, kMaxSamples, "beta's 0 -> 1 in whole samples"),
      require_within("nslim", nslim, 1.0, kMaxSamples, "a braking horizon in samples"),
      require_positive("dfilt_slow", dfilt_slow),
      require_positive("difflim_divisor", difflim_divisor),
      require_non_negative("mass", mass),
      mass > 0.0 ? require_stable_impedance(Ts, damping, mass) : std::string(),
      require_non_negative("damping", damping),
      require_non_negative("stiffness", stiffness),
      require_non_negative("max_dv_change", max_dv_change),
      require_within("dvmax", dvmax, 0.0, kMaxDvmax_mm_s, "the IRB 140's maximum TCP speed"),
      // No upper bound: a large Fmax only shrinks F2's weight |F2|/Fmax (1e6 all but removes it).
      Fmax >= 0.01 ? std::string()
                   : parameter_error("Fmax", "must be >= 0.01: F2's weight |F2|/Fmax needs Fmax above a sensor's resolution",
                                     Fmax),
      require_within("F2lim", F2lim, 0.0, kMaxForce_N, force),
      require_within("F2lim2", F2lim2, 0.0, kMaxForce_N, force),
      require_within("difflim", difflim, 0.0, kMaxForce_N, force),
      require_within("breaklim", breaklim, 0.0, kMaxForce_N, force),
      require_within("difflim_above_F2", difflim_above_F2, 0.0, kMaxForce_N, force),
      require_within("F1_small", F1_small, 0.0, kMaxForce_N, force),
      require_within("F2_active", F2_active, 0.0, kMaxForce_N, force),
      require_within("stoprate", stoprate, 0.0, 1.0, fraction),
      require_within("stoprate2", stoprate2, 0.0, 1.0, fraction),
      require_within("beta_restrict", beta_restrict, 0.0, 1.0, "beta lies in [0, 1]"),
  });
}

namespace detail {

double absd(double d) { return d < 0 ? -d : d; }

double signd2(double d) {
  if (d < 0) return -1.0;
  if (d == 0.0) return 0.0;
  return 1.0;
}

bool forces_oppose(double F1, double F2) {
  return absd(F2) > 0.0 && absd(F1) > 0.0 && signd2(F1) != signd2(F2);
}

double calbeta(double F1, double F2, double nbrsamples, double beta) {
  double res = beta;
  if (forces_oppose(F1, F2)) {
    res = beta + absd(F2) / nbrsamples;
    if (res > 1.0) res = 1.0;
  } else {
    if (0.0 < beta) res = beta - 1.0 / nbrsamples;
    if (res < 0.0) res = 0.0;
  }
  return res;
}

double filterF2(double F2, double F2old, double filtF2, double dv, double Ts, double Tfilter,
                double* dfiltF2, double* topF2, double* topdv) {
  const double newfilt = filtF2 * (1 - Ts / Tfilter) + F2 * Ts / Tfilter;
  const double dfiltF2old = *dfiltF2;
  *dfiltF2 = newfilt - filtF2;
  if (signd2(*dfiltF2) != signd2(dfiltF2old)) {
    *topdv = dv;
    *topF2 = F2old;
  }
  return newfilt;
}

void apply_Fmax_exceptions(double F1, double F2, double Fmax, double* beta, double* dv) {
  if (absd(F2) >= Fmax) {
    if (signd2(F2) != signd2(F1)) *beta = 1.0;
    if (signd2(*dv) != signd2(F2)) *dv = 0;
  }
}

double betabooster(double boost, double beta, double nbrsamples) {
  if (beta == 1) return nbrsamples;
  const double res = boost - 1;
  return res < 0 ? 0 : res;
}

double boost_beta(double boost, double F1, double F2, double beta) {
  return boost > 0 && forces_oppose(F1, F2) ? 1.0 : beta;
}

double calcftot(double F1, double F2, double Fmax, double beta, double F1_small) {
  if (absd(F2) < Fmax) {
    // The thesis: "if possible not reduce importance of F2".
    if ((signd2(F2) == signd2(F1) || absd(F1) < F1_small) && absd(F2) > absd(F1)) return F2;
    return (absd(F2) / Fmax + beta * (1 - absd(F2) / Fmax)) * F2 +
           (1 - beta) * (1 - absd(F2) / Fmax) * F1;
  }
  return F2;
}

double impedance_dv(const FmodParams& params, double Ftot, double dv, double pos, double fct) {
  const double m = params.mass;
  const double d = params.damping;
  const double k = params.stiffness;
  // fct*Ts with fct == 1 is exactly Ts, so the plain thesis form is reproduced bit for bit.
  return dv + fct * params.Ts * ((Ftot / m) - (k / m * pos) - (d / m * dv));
}

double top_scaled_dv(double F2, double topdv, double topF2) {
  if (topF2 == 0.0) {
    // The thesis's quotient is then +-inf (topdv != 0), which its limitdv turns into
    // dvold +- mdvc while |F2| > F2_active, and its clamp into +-dvmax otherwise: a finite dv,
    // kept by returning the same infinity (written out, not left to a division by zero).
    // 0/0 (topdv == 0) is NaN in the thesis; a zero top velocity scaled by any ratio is zero,
    // so 0, which limitdv passes unchanged.
    return topdv == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), topdv);
  }
  return topdv * absd(F2) / absd(topF2);
}

double limitdv(double dv, double dvold, double F2, double mdvc, double F2_active) {
  if (F2_active < absd(F2)) {
    if (dv < 0.0) {
      if ((dv < dvold) && (dv < (dvold - mdvc))) return dvold - mdvc;
      return dv;
    }
    if (dv == 0.0) return dv;
    if ((dvold < dv) && ((dvold + mdvc) < dv)) return dvold + mdvc;
    return dv;
  }
  return dv;  // Repaired: the thesis's else branch is lost in the OCR text.
}

double calcdv(const FmodParams& params, double Ftot, double F2, double F2old, double dv, double pos,
              double beta, double dfiltF2, double* topdv, double* topF2, double* filtF2,
              Branch* branch) {
  if (params.mass == 0.0) {
    *branch = Branch::kStopping;
    return 0;
  }
  const double mdvc = params.Ts * params.max_dv_change;
  const bool restrictive = beta > params.beta_restrict;
  double difflim = params.difflim;
  if (absd(F2) > params.difflim_above_F2) difflim = absd(F2) / params.difflim_divisor;

  double res = 0;
  if (F2 == 0.0) {
    // No contact: after a contact (beta high) stop the "ghost" motion F2 left in dv.
    if (restrictive) {
      res = params.stoprate * dv;
      *branch = Branch::kStopping;
    } else {
      res = impedance_dv(params, Ftot, dv, pos, 1.0);
      *branch = Branch::kNormalImpedance;
    }
  } else {
    // The thesis writes F2 < 0 and F2 > 0 as two mirrored copies; their dfiltF2 tests flip sign
    // with F2. dfiltF2_along_F2 > 0 means |filtF2| grows; the negation is exact, so the
    // comparisons are the thesis's. Its fct uses |dfiltF2| in both copies.
    const double dfiltF2_along_F2 = signd2(F2) * dfiltF2;
    const double drop = absd(F2old) - absd(F2);
    if (drop > difflim && restrictive) {
      if (absd(F2) < params.F2lim2) {
        res = params.stoprate2 * dv;
        *branch = Branch::kStopping;
      } else {
        *topF2 = F2old;
        *topdv = dv;
        *filtF2 = F2;
        // Samples until F2 would reach zero at this rate of decrease.
        const double ns = absd(F2) / drop;
        const double breakrate = ns > params.nslim ? 1 : ns / params.nslim;
        res = absd(F2) < params.breaklim ? breakrate * dv : dv;
        *branch = Branch::kBraking;
      }
    } else if (dfiltF2_along_F2 < 0 && restrictive) {
      if (absd(F2) < params.F2lim) {
        res = params.stoprate * dv;
        *branch = Branch::kStopping;
      } else if (dfiltF2_along_F2 < -params.dfilt_slow) {
        res = top_scaled_dv(F2, *topdv, *topF2);
        *branch = Branch::kRestrictive;
      } else {
        const double fct = 1 - absd(dfiltF2) / params.dfilt_slow;
        res = impedance_dv(params, Ftot, dv, pos, fct);
        *topdv = dv;
        *topF2 = F2old;
        *branch = Branch::kRestrictive;
      }
    } else if (dfiltF2_along_F2 > params.dfilt_rise) {
      res = impedance_dv(params, Ftot, dv, pos, 1.0);
      *branch = Branch::kNormalImpedance;
    } else if (absd(F2) < params.F2lim && restrictive) {
      res = params.stoprate * dv;
      *branch = Branch::kStopping;
    } else {
      res = impedance_dv(params, Ftot, dv, pos, 1.0);
      *branch = Branch::kNormalImpedance;
    }
  }
  return limitdv(res, dv, F2, mdvc, params.F2_active);
}

double clamp_dv(double dv, double dvmax) {
  if (dv > dvmax) return dvmax;
  if (dv < -dvmax) return -dvmax;
  return dv;
}

FmodAxisState update_axis(const FmodParams& params, double F1, double F2,
                          const FmodAxisState& state, Branch* branch) {
  FmodAxisState next = state;
  // A new contact must not be judged by the filter of an old one.
  if (F2 == 0.0) next.filtF2 = 0.0;
  next.beta = calbeta(F1, F2, params.nbrsamples, next.beta);
  next.filtF2 = filterF2(F2, next.F2old, next.filtF2, next.dv, params.Ts, params.Tfilter,
                         &next.dfiltF2, &next.topF2, &next.topdv);
  apply_Fmax_exceptions(F1, F2, params.Fmax, &next.beta, &next.dv);
  next.boost = betabooster(next.boost, next.beta, params.nbrsamples);
  next.beta = boost_beta(next.boost, F1, F2, next.beta);
  next.Fmod = calcftot(F1, F2, params.Fmax, next.beta, params.F1_small);
  // The thesis: "k-part of impedance makes no sense to use, therefor pos = 0".
  constexpr double kPos = 0.0;
  next.dv = calcdv(params, next.Fmod, F2, next.F2old, next.dv, kPos, next.beta, next.dfiltF2,
                   &next.topdv, &next.topF2, &next.filtF2, branch);
  next.dv = clamp_dv(next.dv, params.dvmax);
  next.F2old = F2;
  return next;
}

}  // namespace detail

namespace {

bool is_finite(const FmodAxisState& s) {
  return std::isfinite(s.dv) && std::isfinite(s.beta) && std::isfinite(s.F2old) &&
         std::isfinite(s.Fmod) && std::isfinite(s.filtF2) && std::isfinite(s.dfiltF2) &&
         std::isfinite(s.topdv) && std::isfinite(s.topF2) && std::isfinite(s.boost);
}

}  // namespace

Fmod::Fmod(const FmodParams& params) : params_(params) {}

void Fmod::reset() { state_ = {}; }

StepResult Fmod::step(const ControllerInput& input, ControllerOutput* output) {
  *output = ControllerOutput{};
  if (!input.F1_N.allFinite() || !input.F2_N.allFinite() || !input.position_mm.allFinite()) {
    return StepResult::kNonFiniteInput;
  }
  if (!input.f_switch) {
    // The thesis zeroes every state (F2old included) while f_switch is off.
    reset();
    return StepResult::kOk;
  }
  std::array<FmodAxisState, 3> next;
  std::array<Branch, 3> branch{};
  for (int i = 0; i < 3; ++i) {
    next[i] = detail::update_axis(params_, input.F1_N[i], input.F2_N[i], state_[i], &branch[i]);
    if (!is_finite(next[i])) return StepResult::kNonFiniteOutput;
  }
  state_ = next;
  for (int i = 0; i < 3; ++i) {
    const FmodAxisState& s = state_[i];
    output->dv_mm_s[i] = s.dv;
    output->beta[i] = s.beta;
    output->Fmod_N[i] = s.Fmod;
    output->filtF2_N[i] = s.filtF2;
    output->dfiltF2_N[i] = s.dfiltF2;
    output->topdv_mm_s[i] = s.topdv;
    output->topF2_N[i] = s.topF2;
    output->boost[i] = s.boost;
    output->branch[i] = branch[i];
  }
  return StepResult::kOk;
}

}  // namespace ltsim::controller
