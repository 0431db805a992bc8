#pragma once
// detail/angles.hpp: the one pi and the one angle wrapping of the library (private).
#include <cmath>

namespace gtsom_nav::detail {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

/// The angle in (-pi, pi]. Exact for angles already in range (returned unchanged).
inline double wrap_angle(double a) {
  if (a > kPi || a <= -kPi) {
    a = std::remainder(a, kTwoPi);  // in [-pi, pi]
    if (a <= -kPi) a += kTwoPi;
  }
  return a;
}

}  // namespace gtsom_nav::detail
