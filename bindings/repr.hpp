#pragma once
// Text forms shared by the bindings' __repr__ methods.
#include <sstream>
#include <string>

#include "gtsom_nav/types.hpp"

namespace gtsom_nav::bindings {

inline std::string repr_pose(const Pose2D& p) {
  std::ostringstream s;
  s.precision(6);
  s << "Pose2D(x=" << p.x << ", y=" << p.y << ", theta=" << p.theta << ")";
  return s.str();
}

}  // namespace gtsom_nav::bindings
