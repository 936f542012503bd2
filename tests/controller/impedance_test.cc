#include "controller/impedance.h"

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/controller/random_inputs.h"
#include "tests/controller/validate_testing.h"

namespace ltsim::controller {
namespace {

ControllerInput pushed(const Eigen::Vector3d& F1_N) {
  ControllerInput input;
  input.f_switch = true;
  input.F1_N = F1_N;
  return input;
}

TEST(ImpedanceVelocity, IsTheChapterTwoUpdate) {
  ImpedanceParams params;  // Ts 0.004, m 0.01: Ts/m = 0.4
  params.stiffness = 0.2;
  // V = 4 + 0.4·(3 − 0.5·4 − 0.2·2) = 4 + 0.4·0.6 = 4.24
  EXPECT_NEAR(impedance_velocity(params, 0.5, 3.0, {4.0, 2.0}), 4.24, 1e-12);
  // The damping argument, not params.damping, is used: with d = 0.1, 4 + 0.4·(3 − 0.4 − 0.4) = 4.88
  EXPECT_NEAR(impedance_velocity(params, 0.1, 3.0, {4.0, 2.0}), 4.88, 1e-12);
}

TEST(ImpedanceVelocity, ClampsToDvmax) {
  ImpedanceParams params;
  // 0 + 0.4·1000 = 400 > dvmax = 100
  EXPECT_EQ(impedance_velocity(params, params.damping, 1000.0, {}), 100.0);
  EXPECT_EQ(impedance_velocity(params, params.damping, -1000.0, {}), -100.0);
}

TEST(Impedance, FirstSampleIsTsOverMassTimesForce) {
  Impedance impedance{ImpedanceParams{}};
  ControllerOutput output;
  ASSERT_EQ(impedance.step(pushed({5.0, 0.0, -5.0}), &output), StepResult::kOk);
  // V(1) = Ts/m·F = 0.4·5 = 2 mm/s; X(1) = Ts·V(1) = 0.008 mm
  EXPECT_NEAR(output.dv_mm_s.x(), 2.0, 1e-12);
  EXPECT_EQ(output.dv_mm_s.y(), 0.0);
  EXPECT_NEAR(output.dv_mm_s.z(), -2.0, 1e-12);
  EXPECT_NEAR(impedance.state()[0].position_mm, 0.008, 1e-15);
  EXPECT_EQ(output.branch[0], Branch::kNormalImpedance);
}

TEST(Impedance, FiveNewtonsWithThesisDampingSettleAtFiftyMillimetresPerSecond) {
  // Thesis 3.6: 5 N in +x and −z, none in y, d = 0.1 N·s/mm. The fixed point of
  // V = V + Ts/m·(F − d·V) is V = F/d = 50 mm/s; the error shrinks by (1 − Ts·d/m) = 0.96 per
  // sample, so after 1000 samples it is 50·0.96^1000 ≈ 1e-16.
  Impedance impedance{ImpedanceParams{}};
  ControllerOutput output;
  for (int k = 0; k < 1000; ++k) impedance.step(pushed({5.0, 0.0, -5.0}), &output);
  EXPECT_NEAR(output.dv_mm_s.x(), 50.0, 1e-9);
  EXPECT_EQ(output.dv_mm_s.y(), 0.0);
  EXPECT_NEAR(output.dv_mm_s.z(), -50.0, 1e-9);
}

TEST(Impedance, StiffnessSettlesAtForceOverStiffness) {
  // With k = 0.5 N/mm the integrated X rests where k·X = F: X = 5/0.5 = 10 mm, V = 0.
  // ω = √(k/m) ≈ 7.1 rad/s, ζ = d/(2√(km)) ≈ 0.71: the error decays as e^(−ζωt) = e^(−5t),
  // below 1e-9 of 10 mm well within 8 s (2000 samples).
  ImpedanceParams params;
  params.stiffness = 0.5;
  Impedance impedance{params};
  ControllerOutput output;
  for (int k = 0; k < 2000; ++k) impedance.step(pushed({5.0, 0.0, 0.0}), &output);
  EXPECT_NEAR(impedance.state()[0].position_mm, 10.0, 1e-6);
  EXPECT_NEAR(output.dv_mm_s.x(), 0.0, 1e-6);
}

TEST(Impedance, LargeForceIsClampedToDvmax) {
  // F/d = 100/0.1 = 1000 mm/s would be the fixed point; the clamp holds it at dvmax.
  Impedance impedance{ImpedanceParams{}};
  ControllerOutput output;
  for (int k = 0; k < 200; ++k) impedance.step(pushed({100.0, -100.0, 0.0}), &output);
  EXPECT_EQ(output.dv_mm_s.x(), 100.0);
  EXPECT_EQ(output.dv_mm_s.y(), -100.0);
}

TEST(Impedance, FSwitchOffZeroesStatesAndOutput) {
  Impedance impedance{ImpedanceParams{}};
  ControllerOutput output;
  for (int k = 0; k < 100; ++k) impedance.step(pushed({5.0, 1.0, -5.0}), &output);
  ASSERT_GT(output.dv_mm_s.norm(), 10.0);

  ControllerInput off = pushed({5.0, 1.0, -5.0});
  off.f_switch = false;
  ASSERT_EQ(impedance.step(off, &output), StepResult::kOk);
  EXPECT_EQ(output.dv_mm_s, Eigen::Vector3d::Zero());
  EXPECT_EQ(output.branch[0], Branch::kOff);
  for (const ImpedanceAxis& axis : impedance.state()) {
    EXPECT_EQ(axis.velocity_mm_s, 0.0);
    EXPECT_EQ(axis.position_mm, 0.0);
  }
  // Back on, it starts from rest again: V(1) = 0.4·5 = 2 mm/s.
  impedance.step(pushed({5.0, 1.0, -5.0}), &output);
  EXPECT_NEAR(output.dv_mm_s.x(), 2.0, 1e-12);
}

TEST(Impedance, ReadsOnlyTheHandleSensor) {
  Impedance handle_only{ImpedanceParams{}};
  Impedance with_others{ImpedanceParams{}};
  ControllerOutput expected, output;
  for (int k = 0; k < 50; ++k) {
    ControllerInput input = pushed({3.0, -2.0, 1.0});
    handle_only.step(input, &expected);
    input.F2_N = {400.0, -300.0, 20.0};
    input.position_mm = {1e3, 1e3, 1e3};
    with_others.step(input, &output);
    ASSERT_EQ(output.dv_mm_s, expected.dv_mm_s);
  }
}

TEST(Impedance, NonFiniteInputGivesZeroOutputAndKeepsStates) {
  Impedance impedance{ImpedanceParams{}};
  Impedance reference{ImpedanceParams{}};
  ControllerOutput output, expected;
  for (int k = 0; k < 10; ++k) {
    impedance.step(pushed({5.0, 0.0, 0.0}), &output);
    reference.step(pushed({5.0, 0.0, 0.0}), &expected);
  }
  for (double bad : {std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(impedance.step(pushed({5.0, bad, 0.0}), &output), StepResult::kNonFiniteInput);
    EXPECT_EQ(output.dv_mm_s, Eigen::Vector3d::Zero());
  }
  // The bad samples left the states as they were: the next step equals the reference's.
  impedance.step(pushed({5.0, 0.0, 0.0}), &output);
  reference.step(pushed({5.0, 0.0, 0.0}), &expected);
  EXPECT_EQ(output.dv_mm_s, expected.dv_mm_s);
}

TEST(Impedance, NonFiniteUpdateIsReportedAndNotCommitted) {
  // A denormal mass, which validate() rejects, makes Ts/m = Inf and Inf·0 = NaN.
  ImpedanceParams params;
  params.mass = 1e-320;
  ASSERT_FALSE(params.validate().empty());
  Impedance impedance{params};
  ControllerOutput output;
  EXPECT_EQ(impedance.step(pushed({0.0, 0.0, 0.0}), &output), StepResult::kNonFiniteOutput);
  EXPECT_EQ(output.dv_mm_s, Eigen::Vector3d::Zero());
  EXPECT_EQ(impedance.state()[0].velocity_mm_s, 0.0);
}

TEST(ImpedanceParams, KeysAreTheSharedNames) {
  EXPECT_EQ(parameter_names<ImpedanceParams>(),
            (std::vector<std::string>{"Ts", "mass", "damping", "stiffness", "dvmax"}));
  ImpedanceParams params;
  EXPECT_TRUE(set_parameter(params, "damping", 0.5));
  EXPECT_EQ(params.damping, 0.5);
  EXPECT_FALSE(set_parameter(params, "Damping", 0.5));
}

TEST(ImpedanceParams, ValidateNamesTheKey) {
  EXPECT_EQ(ImpedanceParams{}.validate(), "");
  EXPECT_EQ(rejected_key<ImpedanceParams>("mass", 0.0), "mass");
  EXPECT_EQ(rejected_key<ImpedanceParams>("mass", 1e-320), "mass");  // Ts/mass overflows
  EXPECT_EQ(rejected_key<ImpedanceParams>("Ts", -0.004), "Ts");
  EXPECT_EQ(rejected_key<ImpedanceParams>("damping", -0.1), "damping");
  EXPECT_EQ(rejected_key<ImpedanceParams>("stiffness", std::nan("")), "stiffness");
  EXPECT_EQ(rejected_key<ImpedanceParams>("dvmax", 0.0), "dvmax");
  EXPECT_EQ(rejected_key<ImpedanceParams>("damping", 0.0), "");  // a pure mass is usable
  // V(k) = V(k-1)·(1 - Ts·d/m) + ...: Ts·d/m = 0.004 · 5 / 0.01 = 2 puts the factor at -1.
  EXPECT_EQ(rejected_key<ImpedanceParams>("damping", 5.0), "mass");
  EXPECT_EQ(rejected_key<ImpedanceParams>("damping", 4.99), "");
  EXPECT_EQ(rejected_key<ImpedanceParams>("dvmax", 1e300), "dvmax");
  EXPECT_EQ(rejected_key<ImpedanceParams>("Ts", 1e-5), "Ts");
}

TEST(ImpedanceRandomized, BoundedAndZeroWhileOffWithRandomParameters) {
  // 10^5 samples of random F1 and f_switch on randomly scaled thesis parameters.
  std::mt19937_64 random{42};
  for (int sequence = 0; sequence < kRandomSequences; ++sequence) {
    const ImpedanceParams params = randomly_scaled(&random, ImpedanceParams{});
    ASSERT_EQ(params.validate(), "");
    Impedance impedance{params};
    expect_controller_invariants(&impedance, params.dvmax, random_controller_inputs(&random, kRandomSequenceLength),
                                 sequence, [](const ControllerInput&, const ControllerOutput&, const ControllerOutput&) {});
  }
}

}  // namespace
}  // namespace ltsim::controller
