#pragma once
// Range checks shared by the TOML readers (scenario_file.cc, vehicle_file.cc): what a number
// must be, the words the error message uses for it, and whether a key is required.
//
// Every check applies to the value AFTER its conversion to SI (a file value of 1e308 km is
// 1e311 m, which is inf in double): first the SI value must be finite, then it must lie in the
// check's range. The messages state the range in the file's unit.

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "tirewear/common/units.h"

namespace tirewear::io {

/// Largest |slip angle| [deg] (and toe) a scenario may ask for. The brush patch
/// (tire/contact_patch.h) uses small-angle slip kinematics (tan(alpha) ~ alpha in the bristle
/// deflection, a straight patch); 30 deg is well past the friction peak of every tire in the
/// docs (about 10 deg) and keeps the kinematics within a few percent (tan(30 deg) / (30 deg) =
/// 1.10). Issue 8: an 89 deg slip angle gave a 29,563 C tread.
inline constexpr double kMaxSlipAngleDeg = 30.0;
/// Largest |camber| [deg]: the camber spin (1 - epsilon_gamma) Omega sin(gamma) and the
/// unchanged patch shape of the brush model hold for moderate inclination; 15 deg covers road
/// and race cars (Pacejka, "Tire and Vehicle Dynamics", 3rd ed., section 3.4 treats up to
/// about 10-15 deg with this model).
inline constexpr double kMaxCamberDeg = 15.0;
/// Largest |slip ratio|: kappa = -1 is a locked wheel (the slip velocity equals the travel
/// speed); the brush model's kinematics are written for -1 < kappa, and above +1 the wheel
/// spins at more than twice the road speed, beyond any tire test in the references.
inline constexpr double kMaxSlipRatio = 1.0;

enum class Check {
  kAny,
  kPositive,
  kNonNegative,
  kFraction,
  kTemperature,  ///< absolute temperature [K] > 0 (file values in C: > -273.15)
  kSlipAngle,    ///< |alpha| <= kMaxSlipAngleDeg (SI: radians)
  kCamber,       ///< |gamma| <= kMaxCamberDeg (SI: radians)
  kSlipRatio,    ///< -1 < kappa <= kMaxSlipRatio
};
enum class Need { kOptional, kRequired };

/// "a positive number", ... for messages ("expected <CheckText>, got ...").
inline std::string CheckText(Check c) {
  switch (c) {
    case Check::kPositive:
      return "a positive number";
    case Check::kNonNegative:
      return "a number >= 0";
    case Check::kFraction:
      return "a number in [0, 1]";
    case Check::kTemperature:
      return "a temperature above -273.15 C (absolute zero)";
    case Check::kSlipAngle:
      return fmt::format(
          "an angle within +-{} deg (the brush patch uses small-angle slip kinematics)",
          kMaxSlipAngleDeg);
    case Check::kCamber:
      return fmt::format("a camber within +-{} deg (the range the brush model supports)",
                         kMaxCamberDeg);
    case Check::kSlipRatio:
      return fmt::format("a slip ratio above -1 (a locked wheel) and at most {}", kMaxSlipRatio);
    case Check::kAny:
      break;
  }
  return "a finite number";
}

/// v (SI) is finite and meets c.
inline bool Passes(Check c, double v) {
  if (!std::isfinite(v)) return false;
  // A small tolerance so that a bound given exactly in the file (30 deg) passes after the
  // conversion to radians.
  constexpr double kTol = 1e-12;
  switch (c) {
    case Check::kPositive:
      return v > 0;
    case Check::kNonNegative:
      return v >= 0;
    case Check::kFraction:
      return v >= 0 && v <= 1;
    case Check::kTemperature:
      return v > 0;
    case Check::kSlipAngle:
      return std::abs(v) <= kMaxSlipAngleDeg * common::kDegToRad * (1 + kTol);
    case Check::kCamber:
      return std::abs(v) <= kMaxCamberDeg * common::kDegToRad * (1 + kTol);
    case Check::kSlipRatio:
      return v > -1.0 && v <= kMaxSlipRatio;
    case Check::kAny:
      break;
  }
  return true;
}

/// The message for a file value `raw` whose SI value is `si`, or "" when it passes `c`:
/// "expected a finite positive number, got 1e+308 (not finite after conversion to SI)" when
/// the conversion overflows, else
/// "expected <CheckText>, got <raw>".
inline std::string CheckFailure(Check c, double raw, double si) {
  if (!std::isfinite(si)) {
    std::string what = CheckText(c);  // "a positive number" -> "a finite positive number"
    if (what.rfind("an ", 0) == 0) what = what.substr(3);
    if (what.rfind("a ", 0) == 0) what = what.substr(2);
    return fmt::format("expected a finite {}, got {}{}", what, raw,
                       std::isfinite(raw) ? " (not finite after conversion to SI)" : "");
  }
  if (Passes(c, si)) return {};
  return fmt::format("expected {}, got {}", CheckText(c), raw);
}

}  // namespace tirewear::io
