// Inputs that once crashed the process or grew without bound, refused before anything large is
// allocated: a mapper's first scan beyond max_map_size, a maze of more walls than the
// simulator can hold, a simplemap whose poses lie far out.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "gtsom_nav/grid_mapper.hpp"
#include "gtsom_nav/maze.hpp"
#include "gtsom_nav/rawlog.hpp"

namespace gtsom_nav {
namespace {

RangeScan ring(double range, double range_max, int rays = 16) {
  RangeScan s;
  s.ranges.assign(static_cast<std::size_t>(rays), range);
  s.angle_min = -M_PI;
  s.angle_increment = 2.0 * M_PI / rays;
  s.range_max = range_max;
  return s;
}

TEST(Bounds, FirstScanBeyondMaxMapSizeIsRefused) {
  // Was a segfault: the first scan's 3 km rays grew the grid past any bound.
  GridMapper m(GridMapperParams{}, 0);
  const RangeScan far = ring(3000.0, 1e4);
  EXPECT_THROW(m.reset_episode(Pose2D{0, 0, 0}, &far), std::invalid_argument);
  const RangeScan near = ring(3.0, 5.0);
  EXPECT_NO_THROW(m.reset_episode(Pose2D{0, 0, 0}, &near));  // nothing changed: still fresh
}

TEST(Bounds, NoiseMapOfTooManyWallsIsRefused) {
  // A 1024 x 1024 noise image outlines ~524,000 walls (~0.5 GB of simulator).
  const int side = 1024;
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(side) * side);
  std::mt19937 rng(0);
  for (auto& c : occ) c = rng() & 1u;
  for (int r = 500; r < 524; ++r)
    for (int c = 500; c < 540; ++c) occ[static_cast<std::size_t>(r) * side + c] = 0;
  const double y = (side - 512) * 0.05, x = 512 * 0.05;
  try {
    Maze::from_occupancy(occ, side, side, 0.05, Pose2D{0, 0, 0}, {Pose2D{x, y, 0}},
                         Goal{x + 1.0, y, 0.1}, "noise.pgm", 0.0);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("noise.pgm: the maze has more than 262144 walls"),
              std::string::npos)
        << e.what();
  }
}

TEST(Bounds, SimplemapWithAFarPoseIsRefusedNamingThePose) {
  // Was a segfault (+1e7 m) or a 2,001,480 x 620 image (+1e5 m).
  const std::string path =
      (std::filesystem::temp_directory_path() / "gtsom_nav_far.simplemap").string();
  write_simplemap(path, {ring(2.0, 4.0), ring(2.0, 4.0)}, {Pose2D{0, 0, 0}, Pose2D{1e7, 0, 0}});
  try {
    simplemap_to_occupancy_grid(path, 0.05);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": pose 1 at (1e+07, 0)"), std::string::npos)
        << e.what();
  }
  write_simplemap(path, {ring(2.0, 4.0), ring(2.0, 4.0)}, {Pose2D{0, 0, 0}, Pose2D{3, 0, 0}});
  const OccupancyGrid g = simplemap_to_occupancy_grid(path, 0.05);
  EXPECT_LE(static_cast<std::int64_t>(g.width) * g.height, kMaxGridCells);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace gtsom_nav
