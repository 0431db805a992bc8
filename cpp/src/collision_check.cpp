// forward_blocked (collision_check.hpp): the returns within the disc swept by a forward step.
#include "gtsom_nav/collision_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gtsom_nav {

bool forward_blocked(const RangeScan& scan, double radius, double distance) {
  if (!(std::isfinite(radius) && radius >= 0.0)) {
    throw std::invalid_argument("forward_blocked: radius must be finite and >= 0, got " +
                                std::to_string(radius));
  }
  if (!(std::isfinite(distance) && distance >= 0.0)) {
    throw std::invalid_argument("forward_blocked: distance must be finite and >= 0, got " +
                                std::to_string(distance));
  }
  const Pose2D& s = scan.sensor_pose;
  const double c = std::cos(s.theta);
  const double n = std::sin(s.theta);
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.valid.empty() && scan.valid[i] == 0) continue;
    const double range = scan.ranges[i];
    if (!std::isfinite(range)) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double sx = range * std::cos(a);
    const double sy = range * std::sin(a);
    // The ray's end in the robot's frame (x forward, y left).
    const double x = s.x + c * sx - n * sy;
    const double y = s.y + n * sx + c * sy;
    const double dx = x - std::clamp(x, 0.0, distance);  // to the nearest point of the segment
    if (dx * dx + y * y < r2) return true;
  }
  return false;
}

}  // namespace gtsom_nav
