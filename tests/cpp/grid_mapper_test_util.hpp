#pragma once
// Shared helpers of the GridMapper tests (test_grid_mapper*.cpp): parameters per mode, a flat
// scan, a seeded run through the simulated cross maze and its comparison.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "cross_maze_fixture.hpp"
#include "detail/binary_io.hpp"
#include "error_message.hpp"
#include "gtsom_nav/grid_mapper.hpp"
#include "gtsom_nav/gtsom.hpp"
#include "gtsom_nav/maze.hpp"
#include "gtsom_nav/world.hpp"

using gtsom_nav::GridMapper;
using gtsom_nav::GridMapperParams;
using gtsom_nav::LocalizationMode;
using gtsom_nav::MapperEpisodeRecord;
using gtsom_nav::MapperUpdate;
using gtsom_nav::OccupancyGrid;
using gtsom_nav::Odometry;
using gtsom_nav::Pose2D;
using gtsom_nav::RangeScan;
using gtsom_nav::Segment;
using gtsom_nav::testing::CrossMazeSim;
using gtsom_nav::testing::kPi;

namespace gtsom_nav::mapper_test {

inline GridMapperParams params_for(LocalizationMode mode) {
  GridMapperParams p;
  p.mode = mode;
  return p;
}

inline RangeScan flat_scan(double r = 1.0, int n = 16) {
  RangeScan s;
  s.angle_min = -kPi;
  s.angle_increment = 2.0 * kPi / n;
  s.range_max = 4.0;
  s.ranges.assign(static_cast<std::size_t>(n), r);
  return s;
}

struct RunResult {
  double ate = 0.0;  // over the whole run
  std::vector<Pose2D> poses;
  OccupancyGrid grid;
};

// Drives the simulated robot with a collision-free random walk, `episode_len` steps per
// episode from the four arm ends in turn, and feeds the mapper.
inline RunResult run(GridMapper& m, std::uint64_t sim_seed, int steps, int episode_len = 100,
                     CrossMazeSim::Config cfg = {}) {
  CrossMazeSim sim(cfg, sim_seed);
  const auto starts = gtsom_nav::testing::cross_maze_starts();
  RunResult out;
  double sq = 0.0;
  for (int k = 0; k < steps; ++k) {
    if (k % episode_len == 0) {
      const Pose2D s = starts[static_cast<std::size_t>(k / episode_len) % starts.size()];
      sim.place(s);
      const RangeScan first = sim.scan();
      m.reset_episode(s, &first);
    }
    const auto st = sim.step(sim.random_action());
    const MapperUpdate u = m.update(st.scan, st.odometry, &st.true_pose);
    sq += u.position_error * u.position_error;
    out.poses.push_back(u.pose);
  }
  out.ate = std::sqrt(sq / steps);
  out.grid = m.occupancy_grid();
  return out;
}

inline void expect_same(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    ASSERT_EQ(a.poses[i].x, b.poses[i].x) << "step " << i;
    ASSERT_EQ(a.poses[i].y, b.poses[i].y) << "step " << i;
    ASSERT_EQ(a.poses[i].theta, b.poses[i].theta) << "step " << i;
  }
  EXPECT_EQ(a.grid.width, b.grid.width);
  EXPECT_EQ(a.grid.height, b.grid.height);
  EXPECT_EQ(a.grid.origin_x, b.grid.origin_x);
  EXPECT_EQ(a.grid.origin_y, b.grid.origin_y);
  EXPECT_EQ(a.grid.probability, b.grid.probability);
}

using gtsom_nav::testing::invalid_argument_message;

}  // namespace gtsom_nav::mapper_test

using namespace gtsom_nav::mapper_test;
