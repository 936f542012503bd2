#include "controller/parameter_checks.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace ltsim::controller {
namespace {

TEST(ParameterChecks, TextsStartWithTheKeyAndShowTheValue) {
  EXPECT_EQ(require_positive("mass", 0.0), "mass: must be a finite number > 0 (got 0)");
  EXPECT_EQ(require_non_negative("damping", -0.5),
            "damping: must be a finite number >= 0 (got -0.5)");
  EXPECT_EQ(require_one_of("D_mode", 1.5, {0, 1, 2}), "D_mode: must be one of 0 1 2 (got 1.5)");
}

TEST(ParameterChecks, AcceptedValuesGiveNoText) {
  EXPECT_EQ(require_positive("Ts", 0.004), "");
  EXPECT_EQ(require_non_negative("stiffness", 0.0), "");
  EXPECT_EQ(require_one_of("K_mode", 1.0, {0, 1}), "");
}

TEST(ParameterChecks, NonFiniteValuesAreRejected) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(require_positive("Ts", inf), "");
  EXPECT_NE(require_non_negative("damping", std::nan("")), "");
  EXPECT_NE(require_one_of("D_mode", std::nan(""), {0, 1, 2}), "");
}

TEST(ParameterChecks, FirstErrorIsTheFirstNonEmpty) {
  EXPECT_EQ(first_error({"", "b: bad", "c: bad"}), "b: bad");
  EXPECT_EQ(first_error({"", ""}), "");
}

TEST(ParameterChecks, WithinNamesTheBoundsAndTheirReason) {
  EXPECT_EQ(require_within("dvmax", 100.0, 0.0, 2500.0, "why"), "");
  EXPECT_EQ(require_within("dvmax", 2500.0, 0.0, 2500.0, "why"), "");
  EXPECT_EQ(require_within("dvmax", 1e300, 0.0, 2500.0, "the arm's top speed"),
            "dvmax: must be in [0, 2500]: the arm's top speed (got 1e+300)");
  EXPECT_NE(require_within("dvmax", std::nan(""), 0.0, 2500.0, "why"), "");
}

TEST(ParameterChecks, StableImpedanceNeedsTsDampingOverMassBelowTwo) {
  EXPECT_EQ(require_stable_impedance(0.004, 0.1, 0.01), "");  // the thesis's 0.04
  EXPECT_EQ(require_stable_impedance(0.004, 0.0, kMinMass), "");
  EXPECT_EQ(require_stable_impedance(0.004, 1.0, 0.002).rfind("mass: must be > Ts·damping/2 = 0.002", 0), 0u);
  EXPECT_EQ(require_stable_impedance(0.004, 0.0, 1e-300).rfind("mass: must be >= 1e-06", 0), 0u);
}

}  // namespace
}  // namespace ltsim::controller
