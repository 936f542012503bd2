#pragma once
// Seeded random sequences for the controllers' randomized tests: per axis, segments of
// random length that are zero, constant, ramping, noisy or a one-sample spike, with f_switch
// toggling now and then, so that every branch of the controllers is visited many times. The
// seed is fixed: a failure names its sequence and sample and is reproduced by the same run.

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "controller/force_controller.h"

namespace ltsim::controller {

// In the caller's unit: magnitude bounds the segments' levels (spikes reach 10x).
class RandomSignal {
 public:
  RandomSignal(std::mt19937_64* random, double magnitude, double zero_probability)
      : random_(random), magnitude_(magnitude), zero_probability_(zero_probability) {}

  double next() {
    if (left_ == 0) start_segment();
    --left_;
    value_ += slope_;
    const double noise = noise_ > 0.0 ? std::normal_distribution<double>(0.0, noise_)(*random_) : 0.0;
    return kind_ == Kind::kZero ? 0.0 : value_ + noise;
  }

 private:
  enum class Kind { kZero, kConstant, kRamp, kNoisy, kSpike };

  double uniform(double low, double high) { return std::uniform_real_distribution<double>(low, high)(*random_); }

  void start_segment() {
    left_ = std::uniform_int_distribution<int>(1, 150)(*random_);
    slope_ = 0.0;
    noise_ = 0.0;
    if (uniform(0.0, 1.0) < zero_probability_) {
      kind_ = Kind::kZero;
      return;
    }
    kind_ = static_cast<Kind>(std::uniform_int_distribution<int>(1, 4)(*random_));
    value_ = uniform(-magnitude_, magnitude_);
    if (kind_ == Kind::kRamp) slope_ = uniform(-magnitude_, magnitude_) / left_;
    if (kind_ == Kind::kNoisy) noise_ = uniform(0.0, 2.0);
    if (kind_ == Kind::kSpike) {
      left_ = 1;
      value_ *= 10.0;
    }
  }

  std::mt19937_64* random_;
  double magnitude_;
  double zero_probability_;
  Kind kind_ = Kind::kZero;
  int left_ = 0;
  double value_ = 0.0;
  double slope_ = 0.0;
  double noise_ = 0.0;
};

// `count` samples of F1 and F2 (|F| up to 60 N, spikes up to 600 N; F2 absent a third of the
// time, as in free motion) with f_switch on at the start and toggled with probability 0.002 per
// sample.
inline std::vector<ControllerInput> random_controller_inputs(std::mt19937_64* random, int count) {
  std::vector<RandomSignal> F1, F2;
  for (int i = 0; i < 3; ++i) {
    F1.emplace_back(random, 60.0, 0.2);
    F2.emplace_back(random, 60.0, 0.35);
  }
  std::vector<ControllerInput> inputs(count);
  bool f_switch = true;
  for (ControllerInput& input : inputs) {
    if (std::uniform_real_distribution<double>(0.0, 1.0)(*random) < 0.002) f_switch = !f_switch;
    input.f_switch = f_switch;
    for (int i = 0; i < 3; ++i) {
      input.F1_N[i] = F1[i].next();
      input.F2_N[i] = F2[i].next();
      input.position_mm[i] = std::uniform_real_distribution<double>(-150.0, 150.0)(*random);
    }
  }
  return inputs;
}

// Each named parameter of `params` scaled by a random factor in [0.5, 2], drawn again until
// validate() accepts the set (fractions such as beta_restrict must stay within [0, 1]).
template <class Params>
Params randomly_scaled(std::mt19937_64* random, const Params& params) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    Params scaled = params;
    for (const auto& field : Params::fields()) {
      scaled.*(field.member) *= std::uniform_real_distribution<double>(0.5, 2.0)(*random);
    }
    if (scaled.validate().empty()) return scaled;
  }
  ADD_FAILURE() << "no valid scaling of the parameters in 1000 draws";
  return params;
}

// 200 sequences of 500 samples: 10^5 samples per controller.
constexpr int kRandomSequences = 200;
constexpr int kRandomSequenceLength = 500;

// Steps `controller` through `inputs` and asserts what every controller guarantees: kOk for
// finite inputs, a finite |dv| <= dvmax, and zero with f_switch off. `check(input, output,
// previous_output)` adds the controller's own invariants; a failure names sequence, sample, axis.
template <class Check>
void expect_controller_invariants(ForceController* controller, double dvmax,
                                  const std::vector<ControllerInput>& inputs, int sequence, Check check) {
  ControllerOutput previous;
  for (size_t k = 0; k < inputs.size(); ++k) {
    SCOPED_TRACE(::testing::Message() << "sequence " << sequence << " sample " << k);
    ControllerOutput output;
    ASSERT_EQ(controller->step(inputs[k], &output), StepResult::kOk);
    ASSERT_TRUE(output.dv_mm_s.allFinite());
    ASSERT_LE(output.dv_mm_s.cwiseAbs().maxCoeff(), dvmax);
    if (!inputs[k].f_switch) {
      ASSERT_EQ(output.dv_mm_s, Eigen::Vector3d::Zero());
    }
    check(inputs[k], output, previous);
    if (::testing::Test::HasFatalFailure()) return;
    previous = output;
  }
}

}  // namespace ltsim::controller
