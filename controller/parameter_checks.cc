#include "controller/parameter_checks.h"

#include <cmath>
#include <cstdio>

namespace ltsim::controller {

std::string parameter_error(const char* key, const char* message, double value) {
  char text[256];
  std::snprintf(text, sizeof text, "%s: %s (got %.10g)", key, message, value);
  return text;
}

std::string require_positive(const char* key, double value) {
  if (std::isfinite(value) && value > 0.0) return {};
  return parameter_error(key, "must be a finite number > 0", value);
}

std::string require_non_negative(const char* key, double value) {
  if (std::isfinite(value) && value >= 0.0) return {};
  return parameter_error(key, "must be a finite number >= 0", value);
}

std::string require_one_of(const char* key, double value, std::initializer_list<double> allowed) {
  std::string message = "must be one of";
  for (double option : allowed) {
    if (value == option) return {};
    char text[32];
    std::snprintf(text, sizeof text, " %g", option);
    message += text;
  }
  return parameter_error(key, message.c_str(), value);
}

std::string require_within(const char* key, double value, double min, double max, const char* why) {
  if (std::isfinite(value) && value >= min && value <= max) return {};
  char message[200];
  std::snprintf(message, sizeof message, "must be in [%g, %g]: %s", min, max, why);
  return parameter_error(key, message, value);
}

std::string require_stable_impedance(double Ts, double damping, double mass) {
  if (mass < kMinMass) {
    return parameter_error("mass", "must be >= 1e-06 (1 g; below it Ts/mass·F overflows)", mass);
  }
  if (Ts * damping / mass < 2.0) return {};
  char message[200];
  std::snprintf(message, sizeof message,
                "must be > Ts·damping/2 = %g: the discrete impedance diverges for Ts·damping/mass >= 2",
                Ts * damping / 2.0);
  return parameter_error("mass", message, mass);
}

std::string first_error(std::initializer_list<std::string> errors) {
  for (const std::string& error : errors) {
    if (!error.empty()) return error;
  }
  return {};
}

}  // namespace ltsim::controller
