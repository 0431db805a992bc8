// Helpers of the GTSOM tests that compute values by hand (test_gtsom.cpp, test_gtsom_edges.cpp).
#pragma once

#include <initializer_list>

#include "gtsom_nav/gtsom.hpp"

namespace gtsom_test {

inline Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

// The paper's reading without temporal memory: the by-hand values follow its equations.
inline gtsom_nav::GtsomParams no_memory() {
  gtsom_nav::GtsomParams p = gtsom_nav::GtsomParams::paper();
  p.temporal_memory = false;
  return p;
}

}  // namespace gtsom_test
