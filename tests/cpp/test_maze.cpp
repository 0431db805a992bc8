// Maze: built-ins, text and occupancy factories, validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "gtsom_nav/maze.hpp"

using namespace gtsom_nav;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Runs f, expects std::invalid_argument whose message contains every needle.
template <class F>
void expect_error(F f, std::initializer_list<std::string> needles) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const std::string& n : needles)
      EXPECT_NE(what.find(n), std::string::npos) << "'" << n << "' not in: " << what;
  }
}

// Does the segment p-q cross wall w (proper or touching intersection)?
bool crosses(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Segment& w) {
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
  };
  const Eigen::Vector2d r = q - p, s = w.b - w.a;
  const double den = cross(r, s);
  if (std::abs(den) < 1e-12) return false;  // parallel: never blocks a cell-to-cell step here
  const double t = cross(w.a - p, s) / den, u = cross(w.a - p, r) / den;
  return t >= 0 && t <= 1 && u >= 0 && u <= 1;
}

// Free 1 m cells reachable from the first start, with their degrees (open neighbours).
std::map<std::pair<int, int>, int> cell_graph(const Maze& m) {
  std::map<std::pair<int, int>, int> degree;
  std::vector<std::pair<int, int>> stack = {
      {int(std::floor(m.starts()[0].x)), int(std::floor(m.starts()[0].y))}};
  std::set<std::pair<int, int>> seen(stack.begin(), stack.end());
  while (!stack.empty()) {
    auto [i, j] = stack.back();
    stack.pop_back();
    const Eigen::Vector2d p(i + 0.5, j + 0.5);
    int deg = 0;
    for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const Eigen::Vector2d q(i + di + 0.5, j + dj + 0.5);
      bool open = true;
      for (const Segment& w : m.walls()) open = open && !crosses(p, q, w);
      if (!open) continue;
      ++deg;
      if (seen.insert({i + di, j + dj}).second) stack.push_back({i + di, j + dj});
    }
    degree[{i, j}] = deg;
  }
  return degree;
}

}  // namespace

TEST(Maze, CrossHasTheDesignGeometry) {
  const Maze m = Maze::builtin("cross");
  EXPECT_EQ(m.name(), "cross");
  EXPECT_EQ(m.walls().size(), 12u);
  EXPECT_DOUBLE_EQ(m.bounds().min_x, -4.0);
  EXPECT_DOUBLE_EQ(m.bounds().max_x, 4.0);
  EXPECT_DOUBLE_EQ(m.bounds().min_y, -4.0);
  EXPECT_DOUBLE_EQ(m.bounds().max_y, 4.0);
  // Goal at the end of the north arm, 3.5 m from the centre.
  EXPECT_DOUBLE_EQ(m.goal().x, 0.0);
  EXPECT_DOUBLE_EQ(m.goal().y, 3.5);
  EXPECT_DOUBLE_EQ(m.goal().radius, 0.3);
  // Three starts at the other arm ends, 3.5 m out, each facing the centre.
  ASSERT_EQ(m.starts().size(), 3u);
  for (const Pose2D& s : m.starts()) {
    EXPECT_NEAR(std::hypot(s.x, s.y), 3.5, 1e-12);
    EXPECT_NEAR(std::cos(s.theta), -s.x / 3.5, 1e-12);
    EXPECT_NEAR(std::sin(s.theta), -s.y / 3.5, 1e-12);
    // Half a corridor from the side walls and from the end wall.
    EXPECT_NEAR(m.clearance(s.x, s.y), 0.5, 1e-12);
  }
  // The centre is sqrt(0.5) m from the four inner corners.
  EXPECT_NEAR(m.clearance(0.0, 0.0), std::sqrt(0.5), 1e-12);
}

TEST(Maze, BuiltinsAreNamedSortedAndNavigable) {
  const auto names = Maze::builtin_names();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const char* n : {"cross", "t_maze", "corridor", "labyrinth"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  for (const auto& n : names) {
    const Maze m = Maze::builtin(n);
    EXPECT_EQ(m.name(), n);
    EXPECT_NO_THROW(m.check_navigable(kDefaultRobotRadius, m.goal().radius)) << n;
  }
  expect_error([] { Maze::builtin("nope"); }, {"'nope'", "cross", "labyrinth"});
}

TEST(Maze, LabyrinthHasJunctionsAndDeadEnds) {
  const Maze m = Maze::builtin("labyrinth");
  EXPECT_GE(m.starts().size(), 2u);
  const auto graph = cell_graph(m);
  int junctions = 0, dead_ends = 0;
  for (const auto& [cell, deg] : graph) {
    junctions += deg >= 3;
    dead_ends += deg == 1;
  }
  EXPECT_GE(junctions, 3);
  EXPECT_GE(dead_ends, 3);
  EXPECT_GE(graph.size(), 40u);
  // Every start and the goal lie in the same connected set of cells.
  for (const Pose2D& s : m.starts())
    EXPECT_TRUE(graph.count({int(std::floor(s.x)), int(std::floor(s.y))}));
  EXPECT_TRUE(graph.count({int(std::floor(m.goal().x)), int(std::floor(m.goal().y))}));
}

TEST(Maze, AsciiFrameAndMergedWalls) {
  // A 5 x 3 ring of walls around a 3 x 1 room: the outline is 4 outer + 4 inner segments.
  const Maze m = Maze::from_ascii("#####\n#S.G#\n#####\n", 2.0);
  EXPECT_EQ(m.walls().size(), 8u);
  EXPECT_DOUBLE_EQ(m.bounds().min_x, 0.0);
  EXPECT_DOUBLE_EQ(m.bounds().min_y, 0.0);
  EXPECT_DOUBLE_EQ(m.bounds().max_x, 10.0);
  EXPECT_DOUBLE_EQ(m.bounds().max_y, 6.0);
  // Line 2, column 2 has its centre at ((1 + 0.5) * 2, (3 - 1 - 1 + 0.5) * 2).
  ASSERT_EQ(m.starts().size(), 1u);
  EXPECT_DOUBLE_EQ(m.starts()[0].x, 3.0);
  EXPECT_DOUBLE_EQ(m.starts()[0].y, 3.0);
  EXPECT_DOUBLE_EQ(m.starts()[0].theta, 0.0);  // the open corridor runs east
  EXPECT_DOUBLE_EQ(m.goal().x, 7.0);
  EXPECT_DOUBLE_EQ(m.goal().y, 3.0);
  // Total wall length: outer 2 * (10 + 6), inner 2 * (6 + 2).
  double length = 0.0;
  for (const Segment& s : m.walls()) length += (s.b - s.a).norm();
  EXPECT_DOUBLE_EQ(length, 48.0);
}

TEST(Maze, AsciiStartHeadings) {
  // S in a dead end faces the open side; S with a tie takes the first of E, N, W, S;
  // arrows set the heading.
  const Maze m = Maze::from_ascii(
      "#######\n"
      "#S...S#\n"
      "#.###.#\n"
      "#..G..#\n"
      "#.###^#\n"
      "#v...<#\n"
      "#######\n");
  ASSERT_EQ(m.starts().size(), 5u);
  // Line 2, col 2: runs E 4, S 4 -> tie, east first.
  EXPECT_DOUBLE_EQ(m.starts()[0].theta, 0.0);
  // Line 2, col 6: runs W 4, S 4 -> west before south.
  EXPECT_DOUBLE_EQ(m.starts()[1].theta, kPi);
  EXPECT_DOUBLE_EQ(m.starts()[2].theta, kPi / 2);   // '^'
  EXPECT_DOUBLE_EQ(m.starts()[3].theta, -kPi / 2);  // 'v'
  EXPECT_DOUBLE_EQ(m.starts()[4].theta, kPi);       // '<'
  // A dead end facing north.
  const Maze d = Maze::from_ascii("###\n#G#\n#.#\n#S#\n###");
  EXPECT_DOUBLE_EQ(d.starts()[0].theta, kPi / 2);
}

TEST(Maze, AsciiPaddingBlankLinesAndCarriageReturns) {
  const Maze a = Maze::from_ascii("\n\n#####\r\n#S G#\r\n#####\r\n\n");
  const Maze b = Maze::from_ascii("#####\n#S.G#\n#####");
  ASSERT_EQ(a.walls().size(), b.walls().size());
  for (std::size_t i = 0; i < a.walls().size(); ++i) {
    EXPECT_EQ(a.walls()[i].a, b.walls()[i].a);
    EXPECT_EQ(a.walls()[i].b, b.walls()[i].b);
  }
  EXPECT_DOUBLE_EQ(a.starts()[0].y, b.starts()[0].y);
}

// A UTF-8 byte-order mark and lone-CR line ends (both once refused) read as the plain file
// does, and a line number in an error counts CR-only lines.
TEST(Maze, AsciiByteOrderMarkAndCrOnlyLineEnds) {
  const Maze plain = Maze::from_ascii("#####\n#S.G#\n#####\n");
  for (const char* text : {"\xEF\xBB\xBF#####\n#S.G#\n#####\n", "#####\r#S.G#\r#####\r",
                           "\xEF\xBB\xBF#####\r\n#S.G#\r#####"}) {
    const Maze m = Maze::from_ascii(text);
    ASSERT_EQ(m.walls().size(), plain.walls().size()) << text;
    for (std::size_t i = 0; i < m.walls().size(); ++i) {
      EXPECT_EQ(m.walls()[i].a, plain.walls()[i].a);
      EXPECT_EQ(m.walls()[i].b, plain.walls()[i].b);
    }
    EXPECT_EQ(m.goal().x, plain.goal().x);
    EXPECT_EQ(m.goal().y, plain.goal().y);
  }
  expect_error([] { Maze::from_ascii("#####\r#S.G#\r##x##\r", 1.0, "m.txt"); }, {"m.txt:3:3"});
  // A BOM anywhere else is still an unknown character.
  expect_error([] { Maze::from_ascii("#####\n#S\xEF\xBB\xBFG#\n#####\n", 1.0, "m.txt"); },
               {"m.txt:2:3", "unknown character"});
}

TEST(Maze, AsciiErrorsNameTheLineAndColumn) {
  expect_error([] { Maze::from_ascii("#####\n#S.G#\n##x##\n", 1.0, "m.txt"); },
               {"m.txt:3:3", "unknown character 'x'"});
  expect_error([] { Maze::from_ascii("#####\n#S\t.G#\n#####\n", 1.0, "m.txt"); },
               {"m.txt:2:3", "byte 0x9"});
  expect_error([] { Maze::from_ascii("#####\n#..G#\n#####\n", 1.0, "m.txt"); },
               {"m.txt", "no start"});
  expect_error([] { Maze::from_ascii("#####\n#S..#\n#####\n", 1.0, "m.txt"); },
               {"m.txt", "no goal"});
  expect_error([] { Maze::from_ascii("#####\n#SG.#\n#.G.#\n#####\n", 1.0, "m.txt"); },
               {"m.txt:3:3", "second goal", "first is at line 2, column 3"});
  expect_error([] { Maze::from_ascii("   \n\n", 1.0, "m.txt"); }, {"m.txt", "empty"});
  expect_error([] { Maze::from_ascii("S..G", 1.0, "m.txt"); }, {"m.txt", "no wall"});
  // The goal is walled off from the start.
  expect_error([] { Maze::from_ascii("#######\n#S.#.G#\n#######\n", 1.0, "m.txt"); },
               {"m.txt:2:6", "unreachable", "line 2, column 2", "radius 0.15"});
  // Cells too small for the robot.
  expect_error([] { Maze::from_ascii("#####\n#S.G#\n#####\n", 0.25, "m.txt"); },
               {"m.txt:2:2", "does not fit"});
  // Cells that touch only at a corner leave no passage.
  expect_error([] { Maze::from_ascii("####\n#S##\n##G#\n####", 1.0, "m.txt"); },
               {"m.txt:3:3", "unreachable"});
  // The robot radius is a parameter: 0.45 m fits a 1 m corridor, 0.5 m does not.
  EXPECT_NO_THROW(Maze::from_ascii("#####\n#S.G#\n#####\n", 1.0, "m.txt", 0.3, 0.45));
  expect_error([] { Maze::from_ascii("#####\n#S.G#\n#####\n", 1.0, "m.txt", 0.3, 0.5); },
               {"m.txt:2:2", "does not fit", "radius 0.5"});
  expect_error([] { Maze::from_ascii("#####\n#S.G#\n#####\n", 0.0); }, {"cell_size"});
  expect_error([] { Maze::from_ascii("#####\n#S.G#\n#####\n", 1.0, "m", -1.0); }, {"goal_radius"});
}

TEST(Maze, AsciiFile) {
  const std::string path = ::testing::TempDir() + "/gtsom_nav_maze.txt";
  {
    std::ofstream out(path);
    out << "#####\n#S.G#\n#####\n";
  }
  const Maze m = Maze::from_ascii_file(path);
  EXPECT_EQ(m.name(), "gtsom_nav_maze");
  EXPECT_EQ(m.walls().size(), 8u);
  {
    std::ofstream out(path);
    out << "#####\n#S.G#\n#?###\n";
  }
  expect_error([&] { Maze::from_ascii_file(path); }, {path + ":3:2", "'?'"});
  expect_error([] { Maze::from_ascii_file("/nonexistent/m.txt"); },
               {"/nonexistent/m.txt", "cannot open"});
}

TEST(Maze, ConstructorValidates) {
  const Maze c = Maze::builtin("cross");
  const auto w = c.walls();
  expect_error([&] { Maze({}, c.starts(), c.goal()); }, {"no wall"});
  expect_error([&] { Maze(w, {}, c.goal()); }, {"no start"});
  auto zero = w;
  zero.push_back({{1.0, 1.0}, {1.0, 1.0}});
  expect_error([&] { Maze(zero, c.starts(), c.goal()); }, {"wall 12", "zero length"});
  auto nan = w;
  nan[3].a.x() = std::nan("");
  expect_error([&] { Maze(nan, c.starts(), c.goal()); }, {"wall 3", "non-finite"});
  expect_error([&] { Maze(w, {{9.0, 0.0, 0.0}}, c.goal()); }, {"start 0", "outside"});
  expect_error([&] { Maze(w, c.starts(), Goal{0.0, 9.0, 0.3}); }, {"goal", "outside"});
  expect_error([&] { Maze(w, c.starts(), Goal{0.0, 3.5, 0.0}); }, {"goal radius"});
  // Outside the corridors (between two arms), and too close to a side wall.
  expect_error([&] { Maze(w, {{2.0, 2.0, 0.0}}, c.goal()); }, {"start 0", "unreachable"});
  expect_error([&] { Maze(w, {{2.0, 0.4, 0.0}}, c.goal()); }, {"start 0", "0.1 m away"});
  // Only geometry with robot_radius = 0: the same start is accepted.
  EXPECT_NO_THROW(Maze(w, {{2.0, 0.4, 0.0}}, c.goal(), "x", 0.0));
  // A wall across the north arm cuts the goal off.
  auto cut = w;
  cut.push_back({{-0.5, 2.0}, {0.5, 2.0}});
  expect_error([&] { Maze(cut, c.starts(), c.goal()); }, {"unreachable from start 0"});
  // A robot too wide for the corridors.
  expect_error([&] { c.check_navigable(0.6, 0.3); }, {"start 0", "radius 0.6"});
}

// Regression: from_ascii(..., goal_radius=10) in an 8 m maze was accepted, every start inside
// the goal.
TEST(Maze, AStartInsideTheGoalRadiusIsRefused) {
  const Maze c = Maze::builtin("cross");
  const Goal g = c.goal();
  expect_error([&] { Maze(c.walls(), c.starts(), Goal{g.x, g.y, 10.0}); },
               {"start 0", "within the goal radius (10 m)"});
  expect_error([&] { Maze::from_ascii("#####\n#S G#\n#####\n", 1.0, "t", 2.5); },
               {"within the goal radius"});
  EXPECT_NO_THROW(Maze::from_ascii("#####\n#S G#\n#####\n", 1.0, "t", 1.5));
}

TEST(Maze, ContentHashSeesWallsStartsAndGoalButNotTheName) {
  const Maze c = Maze::builtin("cross");
  const Maze renamed(c.walls(), c.starts(), c.goal(), "another name");
  EXPECT_EQ(renamed.content_hash(), c.content_hash());
  EXPECT_EQ(Maze::builtin("cross").content_hash(), c.content_hash());
  Goal moved = c.goal();
  moved.y -= 0.25;
  EXPECT_NE(Maze(c.walls(), c.starts(), moved, c.name()).content_hash(), c.content_hash());
  Goal wider = c.goal();
  wider.radius += 1e-12;
  EXPECT_NE(Maze(c.walls(), c.starts(), wider, c.name()).content_hash(), c.content_hash());
  auto starts = c.starts();
  starts[0].theta += 0.5;
  EXPECT_NE(Maze(c.walls(), starts, c.goal(), c.name()).content_hash(), c.content_hash());
  auto walls = c.walls();
  std::swap(walls[0], walls[1]);
  EXPECT_NE(Maze(walls, c.starts(), c.goal(), c.name()).content_hash(), c.content_hash());
  EXPECT_NE(Maze::builtin("t_maze").content_hash(), c.content_hash());
}

TEST(Maze, OccupancyOutlineAndOrigin) {
  // 6 x 4 image, 0.5 m cells, a ring of occupied cells; origin at (10, 20).
  const int W = 6, H = 4;
  std::vector<std::uint8_t> occ(W * H, 0);
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) occ[r * W + c] = (r == 0 || r == H - 1 || c == 0 || c == W - 1);
  const Maze m = Maze::from_occupancy(occ, W, H, 0.5, {10.0, 20.0, 0.0}, {{10.75, 21.0, 0.0}},
                                      Goal{12.25, 21.0, 0.3}, "map.yaml");
  EXPECT_EQ(m.walls().size(), 8u);
  EXPECT_DOUBLE_EQ(m.bounds().min_x, 10.0);
  EXPECT_DOUBLE_EQ(m.bounds().max_x, 13.0);
  EXPECT_DOUBLE_EQ(m.bounds().min_y, 20.0);
  EXPECT_DOUBLE_EQ(m.bounds().max_y, 22.0);
  // Inner room is x in [10.5, 12.5], y in [20.5, 21.5].
  EXPECT_NEAR(m.clearance(11.5, 21.0), 0.5, 1e-12);
  // A quarter turn of the origin rotates the walls about it.
  const Maze r = Maze::from_occupancy(occ, W, H, 0.5, {0.0, 0.0, kPi / 2}, {{-1.0, 0.75, 0.0}},
                                      Goal{-1.0, 2.25, 0.3}, "map.yaml");
  EXPECT_NEAR(r.bounds().min_x, -2.0, 1e-12);
  EXPECT_NEAR(r.bounds().max_x, 0.0, 1e-12);
  EXPECT_NEAR(r.bounds().max_y, 3.0, 1e-12);

  expect_error(
      [&] {
        Maze::from_occupancy(occ, W, H, 0.5, {10.0, 20.0, 0.0}, {{10.25, 21.0, 0.0}},
                             Goal{12.25, 21.0, 0.3}, "map.yaml");
      },
      {"map.yaml", "start 0", "inside a wall", "pixel row 1, column 0"});
  expect_error(
      [&] {
        Maze::from_occupancy(occ, W, H, 0.5, {10.0, 20.0, 0.0}, {{10.75, 21.0, 0.0}},
                             Goal{14.0, 21.0, 0.3}, "map.yaml");
      },
      {"map.yaml", "goal", "outside the map"});
  expect_error(
      [&] {
        Maze::from_occupancy(occ, W, H, 0.0, {10.0, 20.0, 0.0}, {{10.75, 21.0, 0.0}},
                             Goal{12.25, 21.0, 0.3}, "map.yaml");
      },
      {"map.yaml", "resolution"});
  expect_error(
      [&] {
        Maze::from_occupancy(occ, W, H + 1, 0.5, {10.0, 20.0, 0.0}, {{10.75, 21.0, 0.0}},
                             Goal{12.25, 21.0, 0.3}, "map.yaml");
      },
      {"map.yaml", "cells"});
  // Split the room with an occupied column: the goal is cut off.
  auto split = occ;
  for (int rr = 0; rr < H; ++rr) split[rr * W + 3] = 1;
  expect_error(
      [&] {
        Maze::from_occupancy(split, W, H, 0.5, {10.0, 20.0, 0.0}, {{10.75, 21.0, 0.0}},
                             Goal{12.25, 21.0, 0.3}, "map.yaml");
      },
      {"map.yaml", "unreachable"});
}

TEST(Maze, CrossFactoryValidates) {
  expect_error([] { Maze::cross(0.0); }, {"corridor_width"});
  expect_error([] { Maze::cross(1.0, 4.0, 4.5); }, {"end_offset"});
  const Maze big = Maze::cross(2.0, 6.0, 5.0);
  EXPECT_DOUBLE_EQ(big.goal().y, 5.0);
  EXPECT_DOUBLE_EQ(big.bounds().max_x, 6.0);
}
