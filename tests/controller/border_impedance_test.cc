#include "controller/border_impedance.h"

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/controller/random_inputs.h"
#include "tests/controller/validate_testing.h"

namespace ltsim::controller {
namespace {

// mode = [D_mode, Dconst, K_mode, Kconst] on the thesis's defaults: limit 100 mm,
// delta 50 mm (border region from 50 mm on), m 0.01, d 0.1, Ts 4 ms.
BorderImpedanceParams with_mode(double D_mode, double Dconst, double K_mode, double Kconst) {
  BorderImpedanceParams params;
  params.D_mode = D_mode;
  params.Dconst = Dconst;
  params.K_mode = K_mode;
  params.Kconst = Kconst;
  EXPECT_EQ(params.validate(), "");
  return params;
}

struct Sample {
  Eigen::Vector3d position_mm;  // at the start of the sample, as fed to the controller
  Eigen::Vector3d dv_mm_s;
  BorderTerms terms;
};

// Closes the loop as the thesis's simulation does (the chapter-3 zone lies along the TCP axes):
// the TCP follows the commanded velocity exactly, x += v·Ts.
class ClosedLoop {
 public:
  explicit ClosedLoop(const BorderImpedanceParams& params) : controller_(params) {}

  std::vector<Sample> run(const Eigen::Vector3d& F1_N, int samples) {
    std::vector<Sample> trace;
    for (int k = 0; k < samples; ++k) {
      ControllerInput input;
      input.f_switch = true;
      input.F1_N = F1_N;
      input.position_mm = position_mm_;
      ControllerOutput output;
      EXPECT_EQ(controller_.step(input, &output), StepResult::kOk);
      trace.push_back({position_mm_, output.dv_mm_s, controller_.terms()});
      position_mm_ += output.dv_mm_s * controller_.params().Ts;
    }
    return trace;
  }
  const Eigen::Vector3d& position_mm() const { return position_mm_; }

 private:
  BorderImpedance controller_;
  Eigen::Vector3d position_mm_ = Eigen::Vector3d::Zero();
};

// The first sample at which the TCP is at least `depth_mm` along x.
const Sample& first_at(const std::vector<Sample>& trace, double depth_mm) {
  for (const Sample& sample : trace) {
    if (sample.position_mm.x() >= depth_mm) return sample;
  }
  ADD_FAILURE() << "never reached x = " << depth_mm;
  return trace.back();
}

const Eigen::Vector3d kThesisForce{5.0, 0.0, -5.0};  // 3.6.1: +x and −z, none in y

TEST(BorderTerms, DepthIntoTheRegionPerAxis) {
  // limit 100, delta 50: the region starts at |p| = 50.
  // p = (60, −80, 10): dX = (10, −30, 0), max depth 30 mm.
  const Eigen::Vector3d p{60.0, -80.0, 10.0};
  EXPECT_EQ(border_terms(with_mode(0, 0, 0, 0), p).dX_mm, Eigen::Vector3d(10.0, -30.0, 0.0));
  // D_mode 1: D += Dconst anywhere in the region.
  EXPECT_EQ(border_terms(with_mode(1, 0.4, 0, 0), p).dD, 0.4);
  // D_mode 2: D += max depth·Dconst/delta = 30·1.0/50 = 0.6.
  EXPECT_NEAR(border_terms(with_mode(2, 1.0, 0, 0), p).dD, 0.6, 1e-15);
  // K_mode 1: F = −Kconst·dX = (−5, 15, 0), pointing back inside.
  EXPECT_EQ(border_terms(with_mode(0, 0, 1, 0.5), p).dF_N, Eigen::Vector3d(-5.0, 15.0, 0.0));
  // Modes 0 change nothing.
  const BorderTerms none = border_terms(with_mode(0, 0.4, 0, 0.5), p);
  EXPECT_EQ(none.dD, 0.0);
  EXPECT_EQ(none.dF_N, Eigen::Vector3d::Zero());
}

TEST(BorderTerms, NothingOutsideTheRegion) {
  // |p_i| <= limit − delta = 50 on every axis, including exactly on the region's edge.
  const Eigen::Vector3d p{49.9, 0.0, -50.0};
  const BorderTerms terms = border_terms(with_mode(1, 0.4, 1, 0.5), p);
  EXPECT_EQ(terms.dX_mm, Eigen::Vector3d::Zero());
  EXPECT_EQ(terms.dD, 0.0);
  EXPECT_EQ(terms.dF_N, Eigen::Vector3d::Zero());
}

TEST(BorderImpedance, ModeZeroSettlesAtFiftyAndStopsAtTheLimit) {
  // Thesis simulation 1, mode [0 0 0 0]: the plain impedance, F/d = 5/0.1 = 50 mm/s
  // (error 50·0.96^k), roughly set to zero once RelPos = 100 is reached.
  ClosedLoop loop{with_mode(0, 0, 0, 0)};
  const std::vector<Sample> trace = loop.run(kThesisForce, 1500);
  // At k = 500 (t = 2 s) the TCP is near 95 mm, short of the limit; error 50·0.96^500 < 1e-7.
  ASSERT_LT(trace[500].position_mm.x(), 100.0);
  EXPECT_NEAR(trace[500].dv_mm_s.x(), 50.0, 1e-6);
  EXPECT_NEAR(trace[500].dv_mm_s.z(), -50.0, 1e-6);
  // It passes the limit by at most one sample's travel, 50 mm/s·4 ms = 0.2 mm, then rests.
  for (const Sample& sample : trace) {
    EXPECT_LE(sample.position_mm.x(), 100.0 + 0.2);
    EXPECT_GE(sample.position_mm.z(), -100.0 - 0.2);
    EXPECT_EQ(sample.position_mm.y(), 0.0);
  }
  EXPECT_GE(loop.position_mm().x(), 100.0);
  EXPECT_EQ(trace.back().dv_mm_s, Eigen::Vector3d::Zero());
}

TEST(BorderImpedance, ExtraDampingSlowsTheBorderRegionToTenMillimetresPerSecond) {
  // Thesis simulation 2, mode [1 0.4 0 0]: in the region D = 0.1 + 0.4 = 0.5, so
  // V → F/D = 5/0.5 = 10 mm/s. The error shrinks by 1 − Ts·D/m = 0.8 per sample; entering at
  // most 50 mm/s, the TCP needs over 45/50 s = 225 samples to reach 95 mm, by when the error
  // is below 40·0.8^225 ≈ 1e-20.
  ClosedLoop loop{with_mode(1, 0.4, 0, 0)};
  const std::vector<Sample> trace = loop.run(kThesisForce, 3000);
  // Before the region (45 mm, about 1 s in) it runs at 50 mm/s (error 50·0.96^250 ≈ 2e-3).
  EXPECT_NEAR(first_at(trace, 45.0).dv_mm_s.x(), 50.0, 1e-2);
  EXPECT_EQ(first_at(trace, 45.0).terms.dD, 0.0);
  const Sample& deep = first_at(trace, 95.0);
  EXPECT_EQ(deep.terms.dD, 0.4);
  EXPECT_NEAR(deep.dv_mm_s.x(), 10.0, 1e-9);
  EXPECT_NEAR(deep.dv_mm_s.z(), -10.0, 1e-9);
  // At the limit it stops, having passed it by at most 10 mm/s·4 ms = 0.04 mm.
  for (const Sample& sample : trace) EXPECT_LE(sample.position_mm.x(), 100.0 + 0.04);
  EXPECT_EQ(trace.back().dv_mm_s, Eigen::Vector3d::Zero());
}

TEST(BorderImpedance, LinearDampingFollowsTheDepth) {
  // Thesis simulation 3, mode [2 1.0 0 0]: D = 0.1 + dX·1.0/50 grows with the depth. The
  // velocity lags the quasi-static F/D(x) by about (m/D)·|dV/dt|: at dX = 40, D = 0.9 and
  // dV/dt = V·dV/dx = (5/0.9)·(−5·0.02/0.81) ≈ −0.69 mm/s², a lag of 0.011·0.69 ≈ 0.008 mm/s.
  ClosedLoop loop{with_mode(2, 1.0, 0, 0)};
  const std::vector<Sample> trace = loop.run(kThesisForce, 4000);
  const Sample& at_90 = first_at(trace, 90.0);
  const double depth_mm = at_90.position_mm.x() - 50.0;
  EXPECT_NEAR(at_90.terms.dD, depth_mm / 50.0, 1e-12);
  EXPECT_NEAR(at_90.dv_mm_s.x(), 5.0 / (0.1 + depth_mm / 50.0), 0.05);
  // Smoother than mode 1: the velocity decreases monotonically through the region.
  for (size_t k = 1; k < trace.size(); ++k) {
    if (trace[k - 1].position_mm.x() > 50.0) {
      EXPECT_LE(trace[k].dv_mm_s.x(), trace[k - 1].dv_mm_s.x());
    }
  }
}

TEST(BorderImpedance, SpringHoldsTheTcpForceOverKconstIntoTheRegion) {
  // Thesis simulation 4, mode [0 0 1 0.5]: at rest V = 0, so F − Kconst·dX = 0 and the TCP
  // settles dX = F/Kconst = 5/0.5 = 10 mm into the region (at 60 mm), not at the limit.
  // With m = 0.01, d = 0.1, K = 0.5: ζ = d/(2√(Km)) ≈ 0.71, the error decays as e^(−5t).
  // Energy bound on the overshoot: E = ½mV² + ½K·dX² − F·dX only decreases (dE/dt = −dV²);
  // entering at V ≤ 50 mm/s, E ≤ ½·0.01·50² = 12.5 N·mm, so the peak depth solves
  // ½·0.5·dX² − 5·dX = 12.5: dX ≤ (5 + √(25 + 12.5))/0.5 ≈ 22.25 mm < delta.
  ClosedLoop loop{with_mode(0, 0, 1, 0.5)};
  const std::vector<Sample> pushed = loop.run(kThesisForce, 2500);
  double max_depth_mm = 0.0;
  for (const Sample& sample : pushed) {
    max_depth_mm = std::max(max_depth_mm, sample.terms.dX_mm.cwiseAbs().maxCoeff());
  }
  EXPECT_LE(max_depth_mm, 22.25 + 0.1);  // + discretisation of the semi-implicit Euler step
  EXPECT_GT(max_depth_mm, 10.0);         // it overshoots: ζ < 1
  EXPECT_NEAR(loop.position_mm().x(), 60.0, 1e-6);
  EXPECT_NEAR(loop.position_mm().z(), -60.0, 1e-6);
  EXPECT_NEAR(pushed.back().dv_mm_s.x(), 0.0, 1e-6);

  // Force released: the spring −Kconst·dX pushes the TCP back out of the region. ζ < 1 at the
  // region's edge, so it crosses the edge in finite time, then coasts and is damped to rest.
  const std::vector<Sample> released = loop.run(Eigen::Vector3d::Zero(), 2500);
  EXPECT_LT(loop.position_mm().x(), 50.0);
  EXPECT_GT(loop.position_mm().z(), -50.0);
  EXPECT_EQ(released.back().terms.dF_N, Eigen::Vector3d::Zero());
  EXPECT_NEAR(released.back().dv_mm_s.norm(), 0.0, 1e-6);
}

TEST(BorderImpedance, ForcePulseWithBothModesIsPushedOutAndDampingReturnsToZero) {
  // Thesis simulation 6, mode [2 1.0 1 0.5], F1 a pulse. The rest point is the same as with
  // the spring alone (damping vanishes at rest): dX = F/Kconst = 10 mm. After the release the
  // spring pushes the TCP out; at the region's edge dD = 0 and D = 0.1 is underdamped
  // (ζ ≈ 0.71), so it leaves the region, where dD returns to zero.
  // At the rest point D = 0.1 + 10/50 = 0.3 is overdamped (ζ ≈ 2.1), its slow pole
  // ω(−ζ + √(ζ² − 1)) ≈ −1.8 /s: 20 s bring a 10 mm error below 1e-6 mm.
  ClosedLoop loop{with_mode(2, 1.0, 1, 0.5)};
  const std::vector<Sample> pushed = loop.run(kThesisForce, 5000);
  EXPECT_NEAR(loop.position_mm().x(), 60.0, 1e-6);
  EXPECT_NEAR(pushed.back().terms.dD, 10.0 / 50.0, 1e-6);  // dX·Dconst/delta
  const std::vector<Sample> released = loop.run(Eigen::Vector3d::Zero(), 5000);
  EXPECT_LT(loop.position_mm().x(), 50.0);
  EXPECT_EQ(released.back().terms.dD, 0.0);
  EXPECT_NEAR(released.back().dv_mm_s.norm(), 0.0, 1e-6);
}

TEST(BorderImpedance, AtTheLimitOnlyTheOutwardComponentIsStopped) {
  BorderImpedance controller{with_mode(0, 0, 0, 0)};
  ControllerInput input;
  input.f_switch = true;
  input.position_mm = {100.0, 0.0, -100.0};  // on the +x and −z faces
  input.F1_N = {5.0, 5.0, -5.0};             // out through both, along the y face
  ControllerOutput output;
  controller.step(input, &output);
  // x and z point out: zero. y is free: V(1) = Ts/m·F = 0.4·5 = 2 mm/s.
  EXPECT_EQ(output.dv_mm_s, Eigen::Vector3d(0.0, 2.0, 0.0));
  EXPECT_EQ(controller.state()[0].velocity_mm_s, 0.0);  // the state, not only the output
  // Pulled back inside: V = 0 + 0.4·(−5) = −2 mm/s in x goes through.
  input.F1_N = {-5.0, 0.0, 5.0};
  controller.step(input, &output);
  EXPECT_NEAR(output.dv_mm_s.x(), -2.0, 1e-12);
  EXPECT_NEAR(output.dv_mm_s.z(), 2.0, 1e-12);
}

TEST(BorderImpedance, FSwitchOffZeroesStatesOutputAndTerms) {
  BorderImpedance controller{with_mode(1, 0.4, 1, 0.5)};
  ControllerInput input;
  input.f_switch = true;
  input.position_mm = {80.0, 0.0, 0.0};
  input.F1_N = {5.0, 0.0, 0.0};
  ControllerOutput output;
  for (int k = 0; k < 20; ++k) controller.step(input, &output);
  ASSERT_NE(output.dv_mm_s.x(), 0.0);
  ASSERT_EQ(controller.terms().dD, 0.4);
  input.f_switch = false;
  EXPECT_EQ(controller.step(input, &output), StepResult::kOk);
  EXPECT_EQ(output.dv_mm_s, Eigen::Vector3d::Zero());
  EXPECT_EQ(controller.state()[0].velocity_mm_s, 0.0);
  EXPECT_EQ(controller.terms().dD, 0.0);
  EXPECT_EQ(controller.terms().dF_N, Eigen::Vector3d::Zero());
}

TEST(BorderImpedance, NonFinitePositionIsRejected) {
  BorderImpedance controller{with_mode(1, 0.4, 1, 0.5)};
  ControllerInput input;
  input.f_switch = true;
  input.F1_N = {5.0, 0.0, 0.0};
  input.position_mm = {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
  ControllerOutput output;
  output.dv_mm_s.setConstant(7.0);
  EXPECT_EQ(controller.step(input, &output), StepResult::kNonFiniteInput);
  EXPECT_EQ(output.dv_mm_s, Eigen::Vector3d::Zero());
  EXPECT_EQ(controller.state()[0].velocity_mm_s, 0.0);
}

TEST(BorderImpedanceParams, KeysAreTheImpedancesPlusTheModes) {
  std::vector<std::string> expected = parameter_names<ImpedanceParams>();
  expected.insert(expected.end(), {"limit", "delta", "D_mode", "Dconst", "K_mode", "Kconst"});
  EXPECT_EQ(parameter_names<BorderImpedanceParams>(), expected);
  BorderImpedanceParams params;
  EXPECT_TRUE(set_parameter(params, "damping", 0.3));  // a base member, set through the derived
  EXPECT_TRUE(set_parameter(params, "Kconst", 0.75));
  EXPECT_EQ(params.damping, 0.3);
  EXPECT_EQ(params.Kconst, 0.75);
}

TEST(BorderImpedanceParams, ValidateRequiresIntegerModesAndAFittingRegion) {
  using Params = BorderImpedanceParams;
  EXPECT_EQ(Params{}.validate(), "");
  EXPECT_EQ(rejected_key<Params>("D_mode", 1.5), "D_mode");
  EXPECT_EQ(rejected_key<Params>("D_mode", 3.0), "D_mode");
  EXPECT_EQ(rejected_key<Params>("K_mode", 2.0), "K_mode");
  EXPECT_EQ(rejected_key<Params>("Dconst", -0.4), "Dconst");
  EXPECT_EQ(rejected_key<Params>("Kconst", std::nan("")), "Kconst");
  EXPECT_EQ(rejected_key<Params>("limit", 0.0), "limit");
  EXPECT_EQ(rejected_key<Params>("delta", 0.0), "delta");
  EXPECT_EQ(rejected_key<Params>("delta", 150.0), "delta");  // wider than the zone
  EXPECT_EQ(rejected_key<Params>("mass", -1.0), "mass");     // the impedance's checks too
  EXPECT_EQ(rejected_key<Params>("D_mode", 2.0), "");
}

TEST(BorderImpedanceRandomized, NoVelocityOutThroughTheLimitWithRandomModes) {
  // 10^5 samples of random F1, positions (±150 mm, so beyond the 5-200 mm limits too) and
  // f_switch, with random modes and randomly scaled parameters: at or beyond the limit an
  // axis's velocity never points further out.
  std::mt19937_64 random{3};
  for (int sequence = 0; sequence < kRandomSequences; ++sequence) {
    BorderImpedanceParams params;
    static_cast<ImpedanceParams&>(params) = randomly_scaled(&random, ImpedanceParams{});
    params.limit = std::uniform_real_distribution<double>(5.0, 200.0)(random);
    params.delta = params.limit * std::uniform_real_distribution<double>(0.0, 1.0)(random);
    params.D_mode = sequence % 3;
    params.K_mode = (sequence / 3) % 2;
    params.Dconst = std::uniform_real_distribution<double>(0.0, 1.0)(random);
    params.Kconst = std::uniform_real_distribution<double>(0.0, 1.0)(random);
    ASSERT_EQ(params.validate(), "");
    BorderImpedance impedance{params};
    expect_controller_invariants(
        &impedance, params.dvmax, random_controller_inputs(&random, kRandomSequenceLength), sequence,
        [&](const ControllerInput& input, const ControllerOutput& output, const ControllerOutput&) {
          for (int i = 0; i < 3; ++i) {
            if (std::abs(input.position_mm[i]) >= params.limit) {
              ASSERT_LE(output.dv_mm_s[i] * input.position_mm[i], 0.0) << "axis " << i;
            }
          }
        });
  }
}

}  // namespace
}  // namespace ltsim::controller
