#pragma once
// The checks every params struct's validate() is made of. Each returns an error text that starts
// with the key (the name users write in YAML, so the caller can point at it), or empty when the
// value is usable.

#include <initializer_list>
#include <string>

namespace ltsim::controller {

std::string require_positive(const char* key, double value);      // finite and > 0
std::string require_non_negative(const char* key, double value);  // finite and >= 0
// Modes and flags are doubles so that ParameterField can set them; their values are exact.
std::string require_one_of(const char* key, double value, std::initializer_list<double> allowed);
// Finite and in [min, max]; `why` (where the bound comes from) is part of the text.
std::string require_within(const char* key, double value, double min, double max, const char* why);
// The discrete impedance V(k) = V(k-1) + Ts/m·(F - d·V(k-1)) is stable only for Ts·d/m < 2 (its
// factor 1 - Ts·d/m on V must lie in (-1, 1)), and a mass below kMinMass makes Ts/m·F overflow.
// The text names "mass". mass > 0.
std::string require_stable_impedance(double Ts, double damping, double mass);

// Bounds shared by the controllers' validate(), each with its reason (README, "Controller
// parameter bounds").
constexpr double kMinTs_s = 1e-4;  // timing.Ts's bounds: the loader sets the controllers' Ts
constexpr double kMaxTs_s = 0.1;
constexpr double kMinMass = 1e-6;       // N*s^2/mm: 1 g, far below any arm's virtual mass
constexpr double kMaxDvmax_mm_s = 2500;  // the IRB 140's maximum TCP speed, 2.5 m/s
constexpr double kMaxForce_N = 1e4;      // force thresholds: 10 kN is beyond any crash of the arm
constexpr double kMaxSamples = 1e7;      // sample counts: 11 hours at 4 ms

// The first non-empty text, or empty.
std::string first_error(std::initializer_list<std::string> errors);
// "<key>: <message> (got <value>)", the format of every text above.
std::string parameter_error(const char* key, const char* message, double value);

}  // namespace ltsim::controller
