#include "controller/fmod.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tests/controller/random_inputs.h"
#include "tests/controller/validate_testing.h"

namespace ltsim::controller {
namespace {

using detail::absd;
using detail::apply_Fmax_exceptions;
using detail::betabooster;
using detail::boost_beta;
using detail::calbeta;
using detail::calcdv;
using detail::calcftot;
using detail::clamp_dv;
using detail::filterF2;
using detail::forces_oppose;
using detail::impedance_dv;
using detail::limitdv;
using detail::signd2;
using detail::top_scaled_dv;
using detail::update_axis;

constexpr double kTol = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Default thesis parameters: Ts = 0.004, m = 0.01, d = 0.1, so Ts/m = 0.4, d/m = 10,
// Ts/Tfilter = 0.02, mdvc = Ts*max_dv_change = 4 mm/s per sample.
const FmodParams kThesis{};

ControllerInput x_input(double F1x, double F2x, bool f_switch = true) {
  ControllerInput input;
  input.f_switch = f_switch;
  input.F1_N = {F1x, 0.0, 0.0};
  input.F2_N = {F2x, 0.0, 0.0};
  return input;
}

// The inputs of calcdv that a test varies; the rest are the defaults of a quiet axis.
struct CalcdvCase {
  double Ftot = 0.0;
  double F2 = 0.0;
  double F2old = 0.0;
  double dv = 0.0;
  double beta = 0.0;
  double dfiltF2 = 0.0;
  double topdv = 0.0;
  double topF2 = 0.0;
  double filtF2 = 0.0;
};

struct CalcdvResult {
  double dv;
  Branch branch;
  double topdv, topF2, filtF2;
};

CalcdvResult run_calcdv(CalcdvCase c, const FmodParams& params = kThesis) {
  CalcdvResult r{};
  r.topdv = c.topdv;
  r.topF2 = c.topF2;
  r.filtF2 = c.filtF2;
  r.dv = calcdv(params, c.Ftot, c.F2, c.F2old, c.dv, 0.0, c.beta, c.dfiltF2, &r.topdv, &r.topF2,
                &r.filtF2, &r.branch);
  return r;
}

// ---------------------------------------------------------------------------------------------
// Parameters

TEST(FmodParams, NamesAndThesisDefaults) {
  const std::vector<std::string> expected{"Ts",
                                          "Fmax",
                                          "mass",
                                          "damping",
                                          "stiffness",
                                          "max_dv_change",
                                          "nbrsamples",
                                          "Tfilter",
                                          "dvmax",
                                          "F2lim",
                                          "F2lim2",
                                          "stoprate",
                                          "stoprate2",
                                          "difflim",
                                          "breaklim",
                                          "nslim",
                                          "beta_restrict",
                                          "dfilt_slow",
                                          "dfilt_rise",
                                          "difflim_above_F2",
                                          "difflim_divisor",
                                          "F1_small",
                                          "F2_active"};
  EXPECT_EQ(parameter_names<FmodParams>(), expected);
  for (const auto& field : FmodParams::fields()) EXPECT_STRNE(field.unit, "") << field.name;
  // The thesis values (Appendix C.1; breaklim 200 is the Appendix's final code).
  EXPECT_EQ(kThesis.Ts, 0.004);
  EXPECT_EQ(kThesis.Fmax, 20.0);
  EXPECT_EQ(kThesis.mass, 0.01);
  EXPECT_EQ(kThesis.damping, 0.1);
  EXPECT_EQ(kThesis.stiffness, 0.0);
  EXPECT_EQ(kThesis.max_dv_change, 1000.0);
  EXPECT_EQ(kThesis.nbrsamples, 500.0);
  EXPECT_EQ(kThesis.Tfilter, 50 * kThesis.Ts);
  EXPECT_EQ(kThesis.dvmax, 100.0);
  EXPECT_EQ(kThesis.F2lim, 4.0);
  EXPECT_EQ(kThesis.F2lim2, 8.0);
  EXPECT_EQ(kThesis.stoprate, 0.25);
  EXPECT_EQ(kThesis.stoprate2, 0.5);
  EXPECT_EQ(kThesis.difflim, 2.0);
  EXPECT_EQ(kThesis.breaklim, 200.0);
  EXPECT_EQ(kThesis.nslim, 50.0);
  EXPECT_EQ(kThesis.beta_restrict, 0.9);
  EXPECT_EQ(kThesis.dfilt_slow, 0.05);
  EXPECT_EQ(kThesis.dfilt_rise, 0.1);
  EXPECT_EQ(kThesis.difflim_above_F2, 50.0);
  EXPECT_EQ(kThesis.difflim_divisor, 20.0);
  EXPECT_EQ(kThesis.F1_small, 0.5);
  EXPECT_EQ(kThesis.F2_active, 0.1);

  FmodParams params;
  EXPECT_TRUE(set_parameter(params, "F2lim2", 9.0));
  EXPECT_EQ(params.F2lim2, 9.0);
  EXPECT_FALSE(set_parameter(params, "F2lim3", 9.0));
}

TEST(FmodParams, ValidateRejectsUnusableValues) {
  EXPECT_EQ(kThesis.validate(), "");
  FmodParams zero_mass;
  zero_mass.mass = 0.0;  // the thesis's "no impedance" case is allowed
  EXPECT_EQ(zero_mass.validate(), "");

  FmodParams params;
  params.Tfilter = 0.0;  // Ts/Tfilter would be inf
  EXPECT_EQ(params.validate().rfind("Tfilter: ", 0), 0u) << params.validate();
  params = FmodParams{};
  params.damping = -0.1;
  EXPECT_EQ(params.validate().rfind("damping: ", 0), 0u) << params.validate();
  params = FmodParams{};
  params.F2lim = std::nan("");
  EXPECT_EQ(params.validate().rfind("F2lim: must be a finite number", 0), 0u) << params.validate();
}

// Issue 13: mass 1e-300 and dvmax 1e300 gave +-1e300 mm/s commands. Each range keeps the
// commands finite and the rules meaningful (controller/parameter_checks.h).
TEST(FmodParams, ValidateKeepsEveryCommandFinite) {
  EXPECT_EQ(rejected_key<FmodParams>("mass", 1e-300), "mass");
  FmodParams no_damping;
  no_damping.damping = 0.0;
  no_damping.mass = 1e-6;  // the smallest mass; without damping the update is stable
  EXPECT_EQ(no_damping.validate(), "");
  // Ts·damping/mass = 0.004 · 0.1 / 0.0002 = 2: the impedance's factor on dv reaches -1.
  EXPECT_EQ(rejected_key<FmodParams>("mass", 0.0002), "mass");
  EXPECT_EQ(rejected_key<FmodParams>("mass", 0.000201), "");
  EXPECT_EQ(rejected_key<FmodParams>("dvmax", 1e300), "dvmax");
  EXPECT_EQ(rejected_key<FmodParams>("dvmax", 2500.0), "");
  EXPECT_EQ(rejected_key<FmodParams>("Fmax", 1e-300), "Fmax");
  EXPECT_EQ(rejected_key<FmodParams>("Fmax", 1e6), "");  // only shrinks F2's weight
  EXPECT_EQ(rejected_key<FmodParams>("breaklim", 1e300), "breaklim");
  EXPECT_EQ(rejected_key<FmodParams>("Tfilter", 0.5 * kThesis.Ts), "Tfilter");  // factor 1 - Ts/Tfilter < 0
  EXPECT_EQ(rejected_key<FmodParams>("Tfilter", kThesis.Ts), "");
  EXPECT_EQ(rejected_key<FmodParams>("nbrsamples", 0.5), "nbrsamples");
  EXPECT_EQ(rejected_key<FmodParams>("stoprate", 1.5), "stoprate");
  EXPECT_EQ(rejected_key<FmodParams>("stoprate2", -0.1), "stoprate2");
  EXPECT_EQ(rejected_key<FmodParams>("beta_restrict", 2.0), "beta_restrict");
  EXPECT_EQ(rejected_key<FmodParams>("Ts", 1.0), "Ts");
}

// ---------------------------------------------------------------------------------------------
// Helpers, each against the thesis formula worked out by hand

TEST(FmodHelpers, SignAndAbsLikeTheThesis) {
  EXPECT_EQ(signd2(-3.0), -1.0);
  EXPECT_EQ(signd2(0.0), 0.0);
  EXPECT_EQ(signd2(-0.0), 0.0);
  EXPECT_EQ(signd2(2.0), 1.0);
  EXPECT_EQ(absd(-2.5), 2.5);
  EXPECT_TRUE(std::signbit(absd(-0.0)));  // absd tests d < 0, so -0.0 passes through
  // Zero is a sign of its own, but forces_oppose also needs both sensors to read something.
  EXPECT_TRUE(forces_oppose(5.0, -1.0));
  EXPECT_FALSE(forces_oppose(5.0, 1.0));
  EXPECT_FALSE(forces_oppose(0.0, -1.0));
  EXPECT_FALSE(forces_oppose(5.0, 0.0));
}

TEST(FmodHelpers, Calbeta) {
  // Opposing: beta + |F2|/nbrsamples = 0.5 + 10/500 = 0.52.
  EXPECT_NEAR(calbeta(5.0, -10.0, 500.0, 0.5), 0.52, kTol);
  // 0.99 + 0.02 = 1.01 > 1 -> exactly 1.0.
  EXPECT_EQ(calbeta(5.0, -10.0, 500.0, 0.99), 1.0);
  // Same sign: beta - 1/nbrsamples = 0.5 - 0.002 = 0.498, independent of |F2|.
  EXPECT_NEAR(calbeta(5.0, 10.0, 500.0, 0.5), 0.498, kTol);
  // F1 == 0 is not "opposing" for calbeta (it needs |F1| > 0).
  EXPECT_NEAR(calbeta(0.0, -10.0, 500.0, 0.5), 0.498, kTol);
  // 0.001 - 0.002 < 0 -> 0; beta == 0 stays 0.
  EXPECT_EQ(calbeta(5.0, 10.0, 500.0, 0.001), 0.0);
  EXPECT_EQ(calbeta(0.0, 0.0, 500.0, 0.0), 0.0);
}

TEST(FmodHelpers, FilterF2AndTopValues) {
  // newfilt = 1*(1 - 0.02) + 6*0.004/0.2 = 0.98 + 0.12 = 1.1; dfiltF2 = 1.1 - 1 = 0.1.
  double dfiltF2 = -0.3;  // was falling: the sign changes, so topdv = dv, topF2 = F2old
  double topF2 = 0.0, topdv = 0.0;
  const double filt = filterF2(6.0, 5.0, 1.0, 7.0, 0.004, 0.2, &dfiltF2, &topF2, &topdv);
  EXPECT_NEAR(filt, 1.1, kTol);
  EXPECT_NEAR(dfiltF2, 0.1, kTol);
  EXPECT_EQ(topdv, 7.0);
  EXPECT_EQ(topF2, 5.0);

  // Same sign as before (rising again): the top values stay.
  topF2 = 3.0;
  topdv = 2.0;
  filterF2(6.0, 5.0, 1.0, 7.0, 0.004, 0.2, &dfiltF2, &topF2, &topdv);
  EXPECT_EQ(topdv, 2.0);
  EXPECT_EQ(topF2, 3.0);

  // F2 == 0 after a reset filter: 0*0.98 + 0 = 0, dfiltF2 = 0, a change of sign from 0.1.
  const double zero = filterF2(0.0, 4.0, 0.0, 9.0, 0.004, 0.2, &dfiltF2, &topF2, &topdv);
  EXPECT_EQ(zero, 0.0);
  EXPECT_EQ(dfiltF2, 0.0);
  EXPECT_EQ(topdv, 9.0);
  EXPECT_EQ(topF2, 4.0);
}

TEST(FmodHelpers, FmaxExceptions) {
  // |F2| = 25 >= 20, F1 same sign: beta stays; dv = -10 goes against F2: dv = 0.
  double beta = 0.3, dv = -10.0;
  apply_Fmax_exceptions(5.0, 25.0, 20.0, &beta, &dv);
  EXPECT_EQ(beta, 0.3);
  EXPECT_EQ(dv, 0.0);
  // F1 == 0 counts as a different sign (thesis 4.4.2): beta = 1; dv along F2 stays.
  beta = 0.3;
  dv = 10.0;
  apply_Fmax_exceptions(0.0, 25.0, 20.0, &beta, &dv);
  EXPECT_EQ(beta, 1.0);
  EXPECT_EQ(dv, 10.0);
  // The test is >=: |F2| == Fmax triggers, F1 opposing.
  beta = 0.3;
  dv = 5.0;
  apply_Fmax_exceptions(3.0, -20.0, 20.0, &beta, &dv);
  EXPECT_EQ(beta, 1.0);
  EXPECT_EQ(dv, 0.0);
  // Below Fmax nothing happens.
  beta = 0.3;
  dv = 5.0;
  apply_Fmax_exceptions(3.0, -19.9, 20.0, &beta, &dv);
  EXPECT_EQ(beta, 0.3);
  EXPECT_EQ(dv, 5.0);
}

TEST(FmodHelpers, BetaboosterAndBoostRule) {
  EXPECT_EQ(betabooster(7.0, 1.0, 500.0), 500.0);  // beta == 1: boost = nbrsamples
  EXPECT_EQ(betabooster(10.0, 0.99, 500.0), 9.0);  // counts down by one
  EXPECT_EQ(betabooster(0.5, 0.99, 500.0), 0.0);   // 0.5 - 1 < 0 -> 0
  EXPECT_EQ(betabooster(0.0, 0.0, 500.0), 0.0);
  // While boost > 0, opposing forces set beta to 1 at once.
  EXPECT_EQ(boost_beta(3.0, 5.0, -1.0, 0.2), 1.0);
  EXPECT_EQ(boost_beta(0.0, 5.0, -1.0, 0.2), 0.2);  // boost run out
  EXPECT_EQ(boost_beta(3.0, 5.0, 1.0, 0.2), 0.2);   // not opposing
  EXPECT_EQ(boost_beta(3.0, 0.0, -1.0, 0.2), 0.2);  // F1 silent
}

TEST(FmodHelpers, Calcftot) {
  // |F2| >= Fmax: F2 alone.
  EXPECT_EQ(calcftot(5.0, -30.0, 20.0, 0.0, 0.5), -30.0);
  // F2 larger and agreeing with F1, or F1 below F1_small: F2 alone.
  EXPECT_EQ(calcftot(2.0, 3.0, 20.0, 0.0, 0.5), 3.0);
  EXPECT_EQ(calcftot(-0.3, 3.0, 20.0, 0.0, 0.5), 3.0);
  // Merged: |F2|/Fmax = 10/20 = 0.5; F2 weight 0.5 + 0.5*(1 - 0.5) = 0.75,
  // F1 weight (1 - 0.5)*(1 - 0.5) = 0.25: 0.75*(-10) + 0.25*5 = -6.25 (exact in binary).
  EXPECT_EQ(calcftot(5.0, -10.0, 20.0, 0.5, 0.5), -6.25);
  // beta = 1: F2 weight 0.5 + 1*0.5 = 1, F1 weight 0: -10.
  EXPECT_EQ(calcftot(5.0, -10.0, 20.0, 1.0, 0.5), -10.0);
  // No F2, beta 0: F1 weight 1*1 = 1.
  EXPECT_EQ(calcftot(5.0, 0.0, 20.0, 0.0, 0.5), 5.0);
}

TEST(FmodHelpers, ImpedanceAndTopScaling) {
  // dv + fct*Ts*(Ftot/m - k/m*pos - d/m*dv) = 10 + 0.004*(500 - 0 - 10*10) = 11.6.
  EXPECT_NEAR(impedance_dv(kThesis, 5.0, 10.0, 0.0, 1.0), 11.6, kTol);
  // fct = 0.5 halves the increment: 10 + 0.5*1.6 = 10.8.
  EXPECT_NEAR(impedance_dv(kThesis, 5.0, 10.0, 0.0, 0.5), 10.8, kTol);
  // With k = 2 N/mm at pos = 3 mm: 10 + 0.004*(500 - 600 - 100) = 9.2.
  FmodParams spring;
  spring.stiffness = 2.0;
  EXPECT_NEAR(impedance_dv(spring, 5.0, 10.0, 3.0, 1.0), 9.2, kTol);

  // topdv*|F2|/|topF2| = 30*6/12 = 15.
  EXPECT_EQ(top_scaled_dv(-6.0, 30.0, 12.0), 15.0);
  // topF2 == 0: the thesis's IEEE quotient is +-inf; 0/0 becomes 0.
  EXPECT_EQ(top_scaled_dv(6.0, 30.0, 0.0), kInf);
  EXPECT_EQ(top_scaled_dv(6.0, -30.0, 0.0), -kInf);
  EXPECT_EQ(top_scaled_dv(6.0, 0.0, 0.0), 0.0);
}

TEST(FmodHelpers, Limitdv) {
  const double mdvc = 4.0;
  EXPECT_EQ(limitdv(20.0, 10.0, 5.0, mdvc, 0.1), 14.0);     // 10 + 4 < 20: limited
  EXPECT_EQ(limitdv(12.0, 10.0, 5.0, mdvc, 0.1), 12.0);     // within 4
  EXPECT_EQ(limitdv(-20.0, -10.0, 5.0, mdvc, 0.1), -14.0);  // -10 - 4 > -20: limited
  EXPECT_EQ(limitdv(-20.0, 10.0, 5.0, mdvc, 0.1), 6.0);     // reversal: 10 - 4
  EXPECT_EQ(limitdv(5.0, 50.0, 5.0, mdvc, 0.1), 5.0);       // towards zero is not limited
  EXPECT_EQ(limitdv(0.0, 50.0, 5.0, mdvc, 0.1), 0.0);       // dv == 0 is returned
  EXPECT_EQ(limitdv(kInf, 30.0, 5.0, mdvc, 0.1), 34.0);     // an infinite step: 30 + 4
  EXPECT_EQ(limitdv(-kInf, 30.0, 5.0, mdvc, 0.1), 26.0);    // 30 - 4
  EXPECT_EQ(limitdv(20.0, 10.0, -0.2, mdvc, 0.1), 14.0);    // |F2| = 0.2 > 0.1: active
  // Repaired else branch: |F2| <= 0.1 returns dv unchanged.
  EXPECT_EQ(limitdv(20.0, 10.0, 0.1, mdvc, 0.1), 20.0);
  EXPECT_EQ(limitdv(-20.0, 10.0, 0.0, mdvc, 0.1), -20.0);
}

TEST(FmodHelpers, ClampDv) {
  EXPECT_EQ(clamp_dv(150.0, 100.0), 100.0);
  EXPECT_EQ(clamp_dv(-150.0, 100.0), -100.0);
  EXPECT_EQ(clamp_dv(50.0, 100.0), 50.0);
  EXPECT_EQ(clamp_dv(kInf, 100.0), 100.0);
  EXPECT_EQ(clamp_dv(-kInf, 100.0), -100.0);
}

// ---------------------------------------------------------------------------------------------
// Every path of calcdv, named by its branch

TEST(Calcdv, MassZeroReturnsZero) {
  FmodParams params;
  params.mass = 0.0;
  const CalcdvResult r = run_calcdv({/*Ftot=*/5.0, /*F2=*/0.0, /*F2old=*/0.0, /*dv=*/10.0}, params);
  EXPECT_EQ(r.dv, 0.0);
  EXPECT_EQ(r.branch, Branch::kStopping);
}

TEST(Calcdv, NoContactNormalImpedance) {
  // F2 == 0, beta <= 0.9: 10 + 0.004*(500 - 100) = 11.6; limitdv is off without F2.
  const CalcdvResult r =
      run_calcdv({/*Ftot=*/5.0, /*F2=*/0.0, /*F2old=*/0.0, /*dv=*/10.0, /*beta=*/0.9});
  EXPECT_NEAR(r.dv, 11.6, kTol);
  EXPECT_EQ(r.branch, Branch::kNormalImpedance);
}

TEST(Calcdv, NoContactAfterContactStopping) {
  // F2 == 0, beta > 0.9: stoprate*dv = 0.25*10 = 2.5 (no "ghost" motion).
  const CalcdvResult r =
      run_calcdv({/*Ftot=*/5.0, /*F2=*/0.0, /*F2old=*/0.0, /*dv=*/10.0, /*beta=*/0.95});
  EXPECT_EQ(r.dv, 2.5);
  EXPECT_EQ(r.branch, Branch::kStopping);
}

TEST(Calcdv, FastDropBelowF2lim2Stopping) {
  // |F2old| - |F2| = 10 - 5 = 5 > difflim 2, beta > 0.9, |F2| < F2lim2 8: stoprate2*dv.
  // dv = -8 -> -4; limitdv: -4 is not below -8, unchanged.
  CalcdvResult r =
      run_calcdv({/*Ftot=*/5.0, /*F2=*/5.0, /*F2old=*/10.0, /*dv=*/-8.0, /*beta=*/0.95});
  EXPECT_EQ(r.dv, -4.0);
  EXPECT_EQ(r.branch, Branch::kStopping);
  // The F2 < 0 mirror: 0.5*8 = 4.
  r = run_calcdv({/*Ftot=*/-5.0, /*F2=*/-5.0, /*F2old=*/-10.0, /*dv=*/8.0, /*beta=*/0.95});
  EXPECT_EQ(r.dv, 4.0);
  EXPECT_EQ(r.branch, Branch::kStopping);
}

TEST(Calcdv, FastDropBraking) {
  // drop 40 - 30 = 10 > 2: ns = 30/10 = 3 samples to zero <= nslim 50: breakrate = 3/50 = 0.06;
  // |F2| < breaklim 200: dv = 0.06*(-50) = -3. Tops := (dv, F2old), filtF2 := F2.
  const CalcdvResult r =
      run_calcdv({/*Ftot=*/30.0, /*F2=*/30.0, /*F2old=*/40.0, /*dv=*/-50.0, /*beta=*/0.95,
                  /*dfiltF2=*/0.0, /*topdv=*/0.0, /*topF2=*/0.0, /*filtF2=*/12.0});
  EXPECT_NEAR(r.dv, -3.0, kTol);
  EXPECT_EQ(r.branch, Branch::kBraking);
  EXPECT_EQ(r.topdv, -50.0);
  EXPECT_EQ(r.topF2, 40.0);
  EXPECT_EQ(r.filtF2, 30.0);
  // |F2| == F2lim2 is not below it: braking, ns = 8/(12 - 8) = 2, breakrate 0.04: -2.
  const CalcdvResult at_F2lim2 =
      run_calcdv({/*Ftot=*/8.0, /*F2=*/8.0, /*F2old=*/12.0, /*dv=*/-50.0, /*beta=*/0.95});
  EXPECT_EQ(at_F2lim2.branch, Branch::kBraking);
  EXPECT_NEAR(at_F2lim2.dv, -2.0, kTol);
}

TEST(Calcdv, BrakingSlowDropAndAboveBreaklim) {
  // nslim = 2: ns = 3 > 2 -> breakrate 1: dv unchanged (-50).
  FmodParams params;
  params.nslim = 2.0;
  CalcdvResult r =
      run_calcdv({/*Ftot=*/30.0, /*F2=*/30.0, /*F2old=*/40.0, /*dv=*/-50.0, /*beta=*/0.95}, params);
  EXPECT_EQ(r.dv, -50.0);
  EXPECT_EQ(r.branch, Branch::kBraking);
  // |F2| = 250 > 50: difflim = 250/20 = 12.5 < drop 50; |F2| >= breaklim 200: dv unchanged.
  r = run_calcdv({/*Ftot=*/250.0, /*F2=*/250.0, /*F2old=*/300.0, /*dv=*/-40.0, /*beta=*/0.95});
  EXPECT_EQ(r.dv, -40.0);
  EXPECT_EQ(r.branch, Branch::kBraking);
}

TEST(Calcdv, DifflimGrowsWithLargeF2) {
  // |F2| = 60 > 50: difflim = 60/20 = 3; drop 63 - 60 = 3 is not > 3: not braking (default
  // case, |F2| >= F2lim: impedance 0 + 0.004*6000 = 24 -> limitdv 0 + 4).
  CalcdvResult r =
      run_calcdv({/*Ftot=*/60.0, /*F2=*/60.0, /*F2old=*/63.0, /*dv=*/0.0, /*beta=*/0.95});
  EXPECT_EQ(r.branch, Branch::kNormalImpedance);
  EXPECT_EQ(r.dv, 4.0);
  // drop 64 - 60 = 4 > 3: braking, ns = 60/4 = 15, breakrate 0.3: 0.3*(-10) = -3.
  r = run_calcdv({/*Ftot=*/60.0, /*F2=*/60.0, /*F2old=*/64.0, /*dv=*/-10.0, /*beta=*/0.95});
  EXPECT_EQ(r.branch, Branch::kBraking);
  EXPECT_NEAR(r.dv, -3.0, kTol);
}

TEST(Calcdv, FallingBelowF2limStopping) {
  // F2 > 0 with dfiltF2 < 0 (|filtF2| falling), beta > 0.9, |F2| = 3 < F2lim 4: 0.25*(-8) = -2.
  const CalcdvResult r = run_calcdv(
      {/*Ftot=*/3.0, /*F2=*/3.0, /*F2old=*/3.0, /*dv=*/-8.0, /*beta=*/0.95, /*dfiltF2=*/-0.01});
  EXPECT_EQ(r.dv, -2.0);
  EXPECT_EQ(r.branch, Branch::kStopping);
}

TEST(Calcdv, FallingFastRestrictiveTopScaling) {
  // dfiltF2 = -0.06 < -0.05: dv = topdv*|F2|/|topF2| = -30*10/15 = -20; limitdv from dv = -18:
  // -20 is not below -18 - 4 = -22, unchanged.
  CalcdvResult r = run_calcdv({/*Ftot=*/10.0, /*F2=*/10.0, /*F2old=*/10.5, /*dv=*/-18.0,
                               /*beta=*/0.95, /*dfiltF2=*/-0.06, /*topdv=*/-30.0, /*topF2=*/15.0});
  EXPECT_NEAR(r.dv, -20.0, kTol);
  EXPECT_EQ(r.branch, Branch::kRestrictive);
  // Mirror for F2 < 0: |filtF2| falls when dfiltF2 > 0.05: 30*10/15 = 20 (18 + 4 = 22 > 20).
  r = run_calcdv({/*Ftot=*/-10.0, /*F2=*/-10.0, /*F2old=*/-10.5, /*dv=*/18.0, /*beta=*/0.95,
                  /*dfiltF2=*/0.06, /*topdv=*/30.0, /*topF2=*/-15.0});
  EXPECT_NEAR(r.dv, 20.0, kTol);
  EXPECT_EQ(r.branch, Branch::kRestrictive);
}

TEST(Calcdv, FallingSlowlyRestrictiveScaledImpedance) {
  // |dfiltF2| = 0.02 <= 0.05: fct = 1 - 0.02/0.05 = 0.6;
  // dv = -5 + 0.6*0.004*(10/0.01 - 10*(-5)) = -5 + 0.0024*1050 = -2.48. Tops := (dv, F2old).
  CalcdvResult r = run_calcdv(
      {/*Ftot=*/10.0, /*F2=*/10.0, /*F2old=*/10.0, /*dv=*/-5.0, /*beta=*/0.95, /*dfiltF2=*/-0.02});
  EXPECT_NEAR(r.dv, -2.48, kTol);
  EXPECT_EQ(r.branch, Branch::kRestrictive);
  EXPECT_EQ(r.topdv, -5.0);
  EXPECT_EQ(r.topF2, 10.0);
  // Mirror: F2 < 0 with dfiltF2 = +0.02 uses the same fct 0.6:
  // 5 + 0.0024*(-1000 - 50) = 2.48.
  r = run_calcdv(
      {/*Ftot=*/-10.0, /*F2=*/-10.0, /*F2old=*/-10.0, /*dv=*/5.0, /*beta=*/0.95, /*dfiltF2=*/0.02});
  EXPECT_NEAR(r.dv, 2.48, kTol);
  EXPECT_EQ(r.branch, Branch::kRestrictive);
  // dfiltF2 == -dfilt_slow is still "slow" (the test is "< -0.05"): fct = 1 - 0.05/0.05 = 0,
  // so dv stays -5.
  r = run_calcdv({/*Ftot=*/10.0, /*F2=*/10.0, /*F2old=*/10.0, /*dv=*/-5.0, /*beta=*/0.95,
                  /*dfiltF2=*/-0.05});
  EXPECT_EQ(r.dv, -5.0);
  EXPECT_EQ(r.branch, Branch::kRestrictive);
}

TEST(Calcdv, RisingFastNormalImpedanceEvenWhenRestrictive) {
  // dfiltF2 = 0.15 > 0.1 with F2 > 0: impedance although beta > 0.9 and |F2| < F2lim:
  // 2 + 0.004*(300 - 20) = 3.12 (2 + 4 > 3.12: not limited).
  CalcdvResult r = run_calcdv(
      {/*Ftot=*/3.0, /*F2=*/3.0, /*F2old=*/2.0, /*dv=*/2.0, /*beta=*/0.95, /*dfiltF2=*/0.15});
  EXPECT_NEAR(r.dv, 3.12, kTol);
  EXPECT_EQ(r.branch, Branch::kNormalImpedance);
  // Mirror: F2 < 0 rising in magnitude means dfiltF2 < -0.1: -2 + 0.004*(-300 + 20) = -3.12.
  r = run_calcdv(
      {/*Ftot=*/-3.0, /*F2=*/-3.0, /*F2old=*/-2.0, /*dv=*/-2.0, /*beta=*/0.95, /*dfiltF2=*/-0.15});
  EXPECT_NEAR(r.dv, -3.12, kTol);
  EXPECT_EQ(r.branch, Branch::kNormalImpedance);
}

TEST(Calcdv, DefaultCaseStoppingBelowF2lim) {
  // dfiltF2 = 0.05: neither falling nor rising fast; beta > 0.9, |F2| < 4: 0.25*2 = 0.5.
  const CalcdvResult r = run_calcdv(
      {/*Ftot=*/3.0, /*F2=*/3.0, /*F2old=*/3.0, /*dv=*/2.0, /*beta=*/0.95, /*dfiltF2=*/0.05});
  EXPECT_EQ(r.dv, 0.5);
  EXPECT_EQ(r.branch, Branch::kStopping);
}

TEST(Calcdv, ExactlyDfiltRiseIsNotRisingFast) {
  // dfiltF2 == dfilt_rise: the test is "> 0.1", so the default case stops: 0.25*2 = 0.5.
  CalcdvResult r = run_calcdv(
      {/*Ftot=*/3.0, /*F2=*/3.0, /*F2old=*/3.0, /*dv=*/2.0, /*beta=*/0.95, /*dfiltF2=*/0.1});
  EXPECT_EQ(r.branch, Branch::kStopping);
  EXPECT_EQ(r.dv, 0.5);
  // Mirror: F2 < 0 with dfiltF2 == -0.1.
  r = run_calcdv(
      {/*Ftot=*/-3.0, /*F2=*/-3.0, /*F2old=*/-3.0, /*dv=*/-2.0, /*beta=*/0.95, /*dfiltF2=*/-0.1});
  EXPECT_EQ(r.branch, Branch::kStopping);
  EXPECT_EQ(r.dv, -0.5);
}

TEST(Calcdv, DefaultCaseNormalImpedance) {
  // Same with beta 0.5: 2 + 0.004*(300 - 20) = 3.12.
  const CalcdvResult r = run_calcdv(
      {/*Ftot=*/3.0, /*F2=*/3.0, /*F2old=*/3.0, /*dv=*/2.0, /*beta=*/0.5, /*dfiltF2=*/0.05});
  EXPECT_NEAR(r.dv, 3.12, kTol);
  EXPECT_EQ(r.branch, Branch::kNormalImpedance);
}

TEST(Calcdv, LimitdvAppliesWithContact) {
  // 0 + 0.004*(15/0.01) = 6 > mdvc 4: limited to 0 + 4 while |F2| = 15 > 0.1.
  const CalcdvResult r = run_calcdv(
      {/*Ftot=*/15.0, /*F2=*/15.0, /*F2old=*/15.0, /*dv=*/0.0, /*beta=*/0.0, /*dfiltF2=*/0.01});
  EXPECT_EQ(r.dv, 4.0);
  EXPECT_EQ(r.branch, Branch::kNormalImpedance);
}

// ---------------------------------------------------------------------------------------------
// The whole update, sample by sample

TEST(Fmod, F1OnlyIsTheThesisImpedance) {
  // F2 = 0: beta stays 0, Ftot = F1 and calcdv is V(k) = V(k-1) + Ts/m*(F - d*V(k-1)):
  // V(k) = (1 - 0.004*10)*V(k-1) + 0.004*5/0.01 = 0.96*V(k-1) + 2, whose fixed point is
  // 2/0.04 = 50 mm/s = F/d, so V(k) = 50*(1 - 0.96^k).
  Fmod fmod(kThesis);
  ControllerOutput output;
  for (int k = 1; k <= 1000; ++k) {
    ASSERT_EQ(fmod.step(x_input(5.0, 0.0), &output), StepResult::kOk);
    ASSERT_NEAR(output.dv_mm_s.x(), 50.0 * (1.0 - std::pow(0.96, k)), 1e-9) << "k=" << k;
    ASSERT_EQ(output.beta.x(), 0.0);
    ASSERT_EQ(output.Fmod_N.x(), 5.0);
    ASSERT_EQ(output.branch[0], Branch::kNormalImpedance);
    ASSERT_EQ(output.dv_mm_s.y(), 0.0);
  }
  EXPECT_NEAR(output.dv_mm_s.x(), 50.0, 1e-9);  // 50*0.96^1000 ~ 1e-16
}

TEST(Fmod, DvClampedAtDvmax) {
  // F1 = 50 N would settle at 50/0.1 = 500 mm/s; the clamp holds dv at dvmax = 100 exactly.
  Fmod fmod(kThesis);
  ControllerOutput output;
  for (int k = 0; k < 500; ++k) {
    fmod.step(x_input(50.0, 0.0), &output);
    ASSERT_LE(output.dv_mm_s.x(), 100.0);
  }
  EXPECT_EQ(output.dv_mm_s.x(), 100.0);
}

TEST(Fmod, F2OnlyMirrorsF1Only) {
  // Thesis simulations 7 and 8: the same 1/0/-1 N sequence on F1 alone and on F2 alone.
  // With F1 = 0, calbeta never sees opposing forces (beta stays 0), calcftot returns F2
  // (|F1| < F1_small) and calcdv takes an impedance path. limitdv is active with F2 but never
  // binds: a step is Ts*|F/m - d/m*dv| <= 0.004*(100 + 10*10) = 0.8 < 4 mm/s.
  Fmod by_F1(kThesis), by_F2(kThesis);
  ControllerOutput out1, out2;
  const double levels[] = {1.0, 0.0, -1.0, 0.0, -1.0, 1.0};
  for (const double force : levels) {
    for (int k = 0; k < 250; ++k) {
      by_F1.step(x_input(force, 0.0), &out1);
      by_F2.step(x_input(0.0, force), &out2);
      ASSERT_EQ(out1.dv_mm_s.x(), out2.dv_mm_s.x());
      ASSERT_EQ(out2.beta.x(), 0.0);
      ASSERT_EQ(out2.branch[0], Branch::kNormalImpedance);
    }
  }
  EXPECT_NE(out2.dv_mm_s.x(), 0.0);
}

TEST(Fmod, LargeF2AloneTakesOverAtOnce) {
  // Thesis 4.4.2: |F2| >= Fmax with F1 == 0 counts as opposing signs: beta = 1, boost = 500.
  // Ftot = F2 = 25; first step 0.004*2500 = 10 mm/s is limited to mdvc = 4.
  Fmod fmod(kThesis);
  ControllerOutput output;
  fmod.step(x_input(0.0, 25.0), &output);
  EXPECT_EQ(output.beta.x(), 1.0);
  EXPECT_EQ(output.boost.x(), 500.0);
  EXPECT_EQ(output.Fmod_N.x(), 25.0);
  EXPECT_EQ(output.dv_mm_s.x(), 4.0);
}

TEST(Fmod, BetaRisesToOneWhenForcesOppose) {
  // F1 = 5, F2 = -10 (< Fmax): beta grows by 10/500 = 0.02 per sample, reaching 1 after 50
  // samples (51 if rounding leaves it just below); then boost = nbrsamples. Ftot follows the
  // merge formula with |F2|/Fmax = 0.5.
  Fmod fmod(kThesis);
  ControllerOutput output;
  int samples_to_one = 0;
  for (int k = 1; k <= 60; ++k) {
    fmod.step(x_input(5.0, -10.0), &output);
    const double beta = output.beta.x();
    if (beta < 1.0) {
      ASSERT_NEAR(beta, 0.02 * k, 1e-12);
      ASSERT_EQ(output.boost.x(), 0.0);
    } else if (samples_to_one == 0) {
      samples_to_one = k;
    }
    ASSERT_NEAR(output.Fmod_N.x(), (0.5 + beta * 0.5) * -10.0 + (1 - beta) * 0.5 * 5.0, 1e-12);
  }
  EXPECT_GE(samples_to_one, 50);
  EXPECT_LE(samples_to_one, 51);
  EXPECT_EQ(output.beta.x(), 1.0);
  EXPECT_EQ(output.boost.x(), 500.0);
  EXPECT_EQ(output.Fmod_N.x(), -10.0);  // beta = 1: F2 alone
}

TEST(Fmod, BoostRestoresBetaWhenF2Returns) {
  // Thesis 4.4.2: F2 removed and soon active again "instantly took over the control".
  Fmod fmod(kThesis);
  ControllerOutput output;
  for (int k = 0; k < 60; ++k) fmod.step(x_input(5.0, -10.0), &output);
  ASSERT_EQ(output.beta.x(), 1.0);
  ASSERT_EQ(output.boost.x(), 500.0);
  // 100 samples without F2: boost counts 500 -> 400, beta falls by 1/500 each: ~0.8.
  for (int k = 0; k < 100; ++k) fmod.step(x_input(5.0, 0.0), &output);
  EXPECT_EQ(output.boost.x(), 400.0);
  EXPECT_NEAR(output.beta.x(), 0.8, 1e-9);
  // A small opposing F2 again: calbeta alone would give 0.8 + 1/500; the boost rule gives 1.
  fmod.step(x_input(5.0, -1.0), &output);
  EXPECT_EQ(output.beta.x(), 1.0);
  EXPECT_EQ(output.boost.x(), 399.0);  // the booster ran before the rule set beta
  fmod.step(x_input(5.0, -1.0), &output);
  EXPECT_EQ(output.boost.x(), 500.0);

  // After the boost has run out (500 samples) beta is back to 0 and rises slowly: 1/500.
  for (int k = 0; k < 600; ++k) fmod.step(x_input(5.0, 0.0), &output);
  ASSERT_EQ(output.boost.x(), 0.0);
  ASSERT_EQ(output.beta.x(), 0.0);
  fmod.step(x_input(5.0, -1.0), &output);
  EXPECT_NEAR(output.beta.x(), 0.002, 1e-15);
}

TEST(Fmod, ContactZeroesDvThenRateLimitsThenBrakesOnFastDrop) {
  // 10 samples of F1 = 5 N: dv = 50*(1 - 0.96^10) > 0.
  Fmod fmod(kThesis);
  ControllerOutput output;
  for (int k = 0; k < 10; ++k) fmod.step(x_input(5.0, 0.0), &output);
  ASSERT_GT(output.dv_mm_s.x(), 0.0);
  // F2 = -30 (|F2| >= Fmax, against F1): beta = 1 and dv, moving into F2, is zeroed; then
  // Ftot = F2 and the impedance asks 0 + 0.004*(-3000) = -12, limited to 0 - 4.
  fmod.step(x_input(5.0, -30.0), &output);
  EXPECT_EQ(output.beta.x(), 1.0);
  EXPECT_EQ(output.dv_mm_s.x(), -4.0);
  EXPECT_EQ(fmod.state()[0].F2old, -30.0);
  // |filtF2| keeps rising (dfiltF2 < -0.1): impedance -4 + 0.004*(-3000 + 40) = -15.84 -> -8,
  // then -8 + 0.004*(-3000 + 80) = -19.68 -> -12.
  fmod.step(x_input(5.0, -30.0), &output);
  EXPECT_EQ(output.dv_mm_s.x(), -8.0);
  fmod.step(x_input(5.0, -30.0), &output);
  EXPECT_EQ(output.dv_mm_s.x(), -12.0);
  EXPECT_EQ(output.branch[0], Branch::kNormalImpedance);
  // F2 drops to -15: |F2old| - |F2| = 15 > difflim with beta 1 and |F2| >= F2lim2: braking.
  // ns = 15/15 = 1 sample to zero, breakrate 1/50 = 0.02: dv = 0.02*(-12) = -0.24;
  // topF2 = F2old = -30, topdv = -12, filtF2 = F2 = -15.
  fmod.step(x_input(5.0, -15.0), &output);
  EXPECT_EQ(output.branch[0], Branch::kBraking);
  EXPECT_NEAR(output.dv_mm_s.x(), -0.24, kTol);
  EXPECT_EQ(output.topF2_N.x(), -30.0);
  EXPECT_EQ(output.topdv_mm_s.x(), -12.0);
  EXPECT_EQ(output.filtF2_N.x(), -15.0);
}

TEST(Fmod, FilterRestartsAtEveryContact) {
  // F2 == 0 resets filtF2 before filterF2: filtF2 = 0*0.98 + 0 = 0 and dfiltF2 = 0 - 0 = 0
  // (without the reset dfiltF2 would be -0.02*filtF2). The next contact starts from zero:
  // filtF2 = 3*0.004/0.2 = 0.06.
  Fmod fmod(kThesis);
  ControllerOutput output;
  for (int k = 0; k < 30; ++k) fmod.step(x_input(1.0, 5.0), &output);
  ASSERT_GT(output.filtF2_N.x(), 1.0);
  fmod.step(x_input(1.0, 0.0), &output);
  EXPECT_EQ(output.filtF2_N.x(), 0.0);
  EXPECT_EQ(output.dfiltF2_N.x(), 0.0);
  fmod.step(x_input(1.0, 3.0), &output);
  EXPECT_NEAR(output.filtF2_N.x(), 0.06, kTol);
  EXPECT_NEAR(output.dfiltF2_N.x(), 0.06, kTol);
  EXPECT_EQ(output.topF2_N.x(), 0.0);  // dfiltF2 changed sign from 0: topF2 = F2old = 0
}

TEST(Fmod, WallCrashStopsInLightContact) {
  // Thesis simulations 1-6: a spring wall (10 and 500 N/mm) 20 mm ahead, pushed into by
  // F1 = 1, 15, 50 N; the TCP follows dv exactly. The thesis: beta becomes one, dv changes
  // direction, and the robot stops in contact while F1 still pushes. It stops with
  // |F2| < F2lim: below it (beta > 0.9) dv is multiplied by stoprate each sample.
  for (const double stiffness_N_mm : {10.0, 500.0}) {
    for (const double F1 : {1.0, 15.0, 50.0}) {
      SCOPED_TRACE("wall " + std::to_string(stiffness_N_mm) + " N/mm, F1 " + std::to_string(F1));
      Fmod fmod(kThesis);
      ControllerOutput output;
      const double wall_mm = 20.0;
      double x_mm = 0.0, F2 = 0.0;
      bool reversed = false;
      for (int k = 0; k < 2500; ++k) {
        F2 = x_mm > wall_mm ? -stiffness_N_mm * (x_mm - wall_mm) : 0.0;
        ASSERT_EQ(fmod.step(x_input(F1, F2), &output), StepResult::kOk);
        reversed = reversed || output.dv_mm_s.x() < 0.0;
        x_mm += output.dv_mm_s.x() * kThesis.Ts;
      }
      EXPECT_TRUE(reversed);
      EXPECT_EQ(output.beta.x(), 1.0);
      EXPECT_LT(F2, 0.0);  // still in contact
      EXPECT_LT(std::abs(F2), kThesis.F2lim);
      EXPECT_LT(std::abs(output.dv_mm_s.x()), 1e-6);
      EXPECT_EQ(output.branch[0], Branch::kStopping);
    }
  }
}

TEST(Fmod, TopF2ZeroStaysFinite) {
  // From a zeroed state this cannot happen with Ts/Tfilter in (0, 1] and difflim >= 0 (the
  // first contact sample stores topF2 = F2old = 0 with dfiltF2 along F2, and every later way
  // into the rule stores a non-zero F2old), so the state is set directly (e.g. restored).
  // F2 = 9.9, F2old = 10: no fast drop; filtF2 = 13 -> 13*0.98 + 9.9*0.02 = 12.938,
  // dfiltF2 = -0.062 (same sign as before: tops kept), < -0.05 with beta 1 and |F2| >= F2lim:
  // top scaling with topF2 == 0.
  FmodAxisState state;
  state.dv = 30.0;
  state.beta = 1.0;
  state.F2old = 10.0;
  state.filtF2 = 13.0;
  state.dfiltF2 = -0.1;
  state.topdv = 20.0;
  state.topF2 = 0.0;
  state.boost = 500.0;
  Branch branch = Branch::kOff;
  // Thesis: 20*9.9/0 = inf, limitdv -> dvold + mdvc = 30 + 4 = 34.
  FmodAxisState next = update_axis(kThesis, -5.0, 9.9, state, &branch);
  EXPECT_EQ(branch, Branch::kRestrictive);
  EXPECT_NEAR(next.dfiltF2, -0.062, 1e-12);
  EXPECT_EQ(next.topF2, 0.0);
  EXPECT_EQ(next.dv, 34.0);
  // topdv == 0 too: the thesis's 0/0 is NaN; here 0, which limitdv passes.
  state.topdv = 0.0;
  next = update_axis(kThesis, -5.0, 9.9, state, &branch);
  EXPECT_EQ(next.dv, 0.0);
  // With |F2| = 0.05 <= F2_active limitdv passes the infinity and the clamp makes it dvmax
  // (F2lim = 0 so that so small an F2 reaches the rule).
  FmodParams loose;
  loose.F2lim = 0.0;
  state.topdv = 20.0;
  state.F2old = 0.1;   // drop 0.1 - 0.05 < difflim
  state.filtF2 = 5.0;  // 5*0.98 + 0.05*0.02 = 4.901: dfiltF2 = -0.099 < -0.05
  next = update_axis(loose, -5.0, 0.05, state, &branch);
  EXPECT_EQ(branch, Branch::kRestrictive);
  EXPECT_EQ(next.dv, kThesis.dvmax);
}

TEST(Fmod, FSwitchOffZeroesEveryState) {
  Fmod fmod(kThesis);
  ControllerOutput output;
  for (int k = 0; k < 80; ++k) fmod.step(x_input(5.0, -10.0 - 0.1 * k), &output);
  ASSERT_NE(output.beta.x(), 0.0);
  ASSERT_NE(output.dv_mm_s.x(), 0.0);

  ASSERT_EQ(fmod.step(x_input(5.0, -10.0, /*f_switch=*/false), &output), StepResult::kOk);
  const ControllerOutput zero;
  EXPECT_EQ(output.dv_mm_s, zero.dv_mm_s);
  EXPECT_EQ(output.beta, zero.beta);
  EXPECT_EQ(output.Fmod_N, zero.Fmod_N);
  EXPECT_EQ(output.filtF2_N, zero.filtF2_N);
  EXPECT_EQ(output.dfiltF2_N, zero.dfiltF2_N);
  EXPECT_EQ(output.topdv_mm_s, zero.topdv_mm_s);
  EXPECT_EQ(output.topF2_N, zero.topF2_N);
  EXPECT_EQ(output.boost, zero.boost);
  for (const Branch b : output.branch) EXPECT_EQ(b, Branch::kOff);
  for (const FmodAxisState& s : fmod.state()) {
    EXPECT_EQ(s.dv, 0.0);
    EXPECT_EQ(s.F2old, 0.0);  // the thesis stores F2 = 0 as F2old
    EXPECT_EQ(s.boost, 0.0);
  }
  // Switched on again it behaves exactly like a new controller.
  Fmod fresh(kThesis);
  ControllerOutput fresh_output;
  for (int k = 0; k < 50; ++k) {
    fmod.step(x_input(5.0, -3.0), &output);
    fresh.step(x_input(5.0, -3.0), &fresh_output);
    ASSERT_EQ(output.dv_mm_s, fresh_output.dv_mm_s);
    ASSERT_EQ(output.beta, fresh_output.beta);
  }
}

TEST(Fmod, AxesAreIndependent) {
  // The thesis's for-loop: each axis sees only its own forces.
  Fmod three(kThesis), x_only(kThesis);
  ControllerOutput out3, out1;
  for (int k = 0; k < 300; ++k) {
    ControllerInput input = x_input(5.0, k > 100 ? -12.0 : 0.0);
    input.F1_N.y() = -3.0;
    input.F2_N.y() = k > 50 ? 25.0 : 0.0;
    input.F1_N.z() = 1.0;
    three.step(input, &out3);
    x_only.step(x_input(5.0, k > 100 ? -12.0 : 0.0), &out1);
    ASSERT_EQ(out3.dv_mm_s.x(), out1.dv_mm_s.x());
    ASSERT_EQ(out3.beta.x(), out1.beta.x());
    ASSERT_EQ(out3.branch[0], out1.branch[0]);
  }
  EXPECT_NE(out3.dv_mm_s.y(), 0.0);
  EXPECT_NE(out3.dv_mm_s.z(), 0.0);
}

TEST(Fmod, NonFiniteInputLeavesStatesUntouched) {
  Fmod fmod(kThesis), twin(kThesis);
  ControllerOutput output, twin_output;
  for (int k = 0; k < 20; ++k) {
    fmod.step(x_input(5.0, -2.0), &output);
    twin.step(x_input(5.0, -2.0), &twin_output);
  }
  EXPECT_EQ(fmod.step(x_input(std::nan(""), -2.0), &output), StepResult::kNonFiniteInput);
  EXPECT_EQ(output.dv_mm_s, Eigen::Vector3d::Zero());
  ControllerInput inf_input = x_input(5.0, 0.0);
  inf_input.F2_N.z() = kInf;
  EXPECT_EQ(fmod.step(inf_input, &output), StepResult::kNonFiniteInput);
  // The rejected samples changed nothing.
  fmod.step(x_input(5.0, -2.0), &output);
  twin.step(x_input(5.0, -2.0), &twin_output);
  EXPECT_EQ(output.dv_mm_s, twin_output.dv_mm_s);
  EXPECT_EQ(output.filtF2_N, twin_output.filtF2_N);
}

TEST(Fmod, NonFiniteOutputIsReported) {
  // Tfilter = 0 (rejected by validate()): Ts/Tfilter = inf, so 0*(1 - inf) is NaN.
  FmodParams params;
  params.Tfilter = 0.0;
  Fmod fmod(params);
  ControllerOutput output;
  EXPECT_EQ(fmod.step(x_input(5.0, 3.0), &output), StepResult::kNonFiniteOutput);
  EXPECT_EQ(output.dv_mm_s, Eigen::Vector3d::Zero());
  EXPECT_EQ(fmod.state()[0].dv, 0.0);
}

TEST(BranchName, EveryBranchHasAName) {
  EXPECT_STREQ(branch_name(Branch::kOff), "off");
  EXPECT_STREQ(branch_name(Branch::kNormalImpedance), "normal_impedance");
  EXPECT_STREQ(branch_name(Branch::kRestrictive), "restrictive");
  EXPECT_STREQ(branch_name(Branch::kBraking), "braking");
  EXPECT_STREQ(branch_name(Branch::kStopping), "stopping");
}

// ---- Randomized: 10^5 samples of random F1/F2/f_switch, thesis and randomly scaled parameters ----

// Fmod's own guarantees whatever the forces: finite states, beta in [0, 1], and (limitdv, then
// the clamp) while |F2| > F2_active the speed of an axis grows by at most Ts*max_dv_change per
// sample; it may fall faster (braking, stops).
void expect_fmod_invariants(const FmodParams& params, const std::vector<ControllerInput>& inputs,
                            int sequence) {
  ASSERT_EQ(params.validate(), "");
  Fmod fmod{params};
  const double max_growth = params.Ts * params.max_dv_change;
  expect_controller_invariants(
      &fmod, params.dvmax, inputs, sequence,
      [&](const ControllerInput& input, const ControllerOutput& output, const ControllerOutput& previous) {
        for (int i = 0; i < 3; ++i) {
          SCOPED_TRACE(::testing::Message() << "axis " << i);
          const FmodAxisState& state = fmod.state()[i];
          ASSERT_TRUE(std::isfinite(state.filtF2) && std::isfinite(state.topdv) && std::isfinite(state.topF2));
          ASSERT_GE(output.beta[i], 0.0);
          ASSERT_LE(output.beta[i], 1.0);
          if (!input.f_switch) {
            ASSERT_EQ(output.branch[i], Branch::kOff);
          }
          if (input.f_switch && std::abs(input.F2_N[i]) > params.F2_active) {
            ASSERT_LE(std::abs(output.dv_mm_s[i]), std::abs(previous.dv_mm_s[i]) + max_growth + 1e-12);
          }
        }
      });
}

TEST(FmodRandomized, InvariantsHoldWithTheThesisParameters) {
  std::mt19937_64 random{20261218};
  for (int sequence = 0; sequence < kRandomSequences; ++sequence) {
    expect_fmod_invariants(kThesis, random_controller_inputs(&random, kRandomSequenceLength), sequence);
  }
}

TEST(FmodRandomized, InvariantsHoldWithRandomlyScaledParameters) {
  std::mt19937_64 random{7};
  for (int sequence = 0; sequence < kRandomSequences; ++sequence) {
    const FmodParams params = randomly_scaled(&random, kThesis);
    expect_fmod_invariants(params, random_controller_inputs(&random, kRandomSequenceLength), sequence);
  }
}

}  // namespace
}  // namespace ltsim::controller
