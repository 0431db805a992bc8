// World::save / load_state: a world loaded from a checkpoint continues bit for bit.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "checkpoint_util.hpp"
#include "gtsom_nav/world.hpp"

using namespace gtsom_nav;

namespace {

// Runs whole episodes of seeded random actions; returns every observation's ranges and pose.
std::vector<double> run_episodes(World& w, int episodes, std::uint64_t action_seed) {
  std::mt19937_64 rng(action_seed);
  std::vector<double> out;
  for (int e = 0; e < episodes; ++e) {
    const WorldStep* s = &w.reset();
    while (s->outcome == Outcome::running) {
      s = &w.step(static_cast<Action>(rng() % 3));
      out.insert(out.end(), s->scan.ranges.begin(), s->scan.ranges.end());
      out.push_back(s->true_pose.x);
      out.push_back(s->true_pose.y);
      out.push_back(s->odometry.dx);
      out.push_back(s->reward);
    }
  }
  return out;
}

}  // namespace

TEST(WorldCheckpoint, LoadedWorldContinuesBitForBit) {
  World a(Maze::builtin("cross"), WorldParams{}, 11);
  run_episodes(a, 7, 1);
  std::stringstream buf;
  a.save(buf);
  World b(Maze::builtin("cross"), WorldParams{}, 999);  // another seed: the load overrides it
  b.load_state(buf);
  EXPECT_EQ(b.episodes(), a.episodes());
  EXPECT_EQ(b.last_step().scan.ranges, a.last_step().scan.ranges);
  EXPECT_EQ(run_episodes(a, 10, 2), run_episodes(b, 10, 2));
  std::stringstream sa, sb;
  a.save(sa);
  b.save(sb);
  EXPECT_EQ(sa.str(), sb.str());
}

TEST(WorldCheckpoint, SavingMidEpisodeIsRefused) {
  World w(Maze::builtin("cross"), WorldParams{}, 1);
  w.reset();
  std::stringstream ok;
  w.save(ok);  // at the episode's start: allowed
  w.step(Action::turn_left);
  std::stringstream buf;
  EXPECT_THROW(w.save(buf), std::logic_error);
}

TEST(WorldCheckpoint, CorruptOrForeignStreamsAreRefusedAndChangeNothing) {
  World a(Maze::builtin("cross"), WorldParams{}, 3);
  std::stringstream buf;
  a.save(buf);
  const std::string bytes = buf.str();
  World b(Maze::builtin("cross"), WorldParams{}, 4);
  const auto before = b.last_step().scan.ranges;
  std::istringstream truncated(bytes.substr(0, bytes.size() - 9));
  EXPECT_THROW(b.load_state(truncated), std::runtime_error);
  std::istringstream foreign("not a world at all, definitely");
  EXPECT_THROW(b.load_state(foreign), std::runtime_error);
  EXPECT_EQ(b.last_step().scan.ranges, before);
  WorldParams more_rays;
  more_rays.n_rays = 32;
  World c(Maze::builtin("cross"), more_rays, 4);
  std::istringstream other(bytes);
  EXPECT_THROW(c.load_state(other), std::runtime_error);
}

// The start each episode began at: the drawn one is where the robot stands, reset_at's is the
// one asked for, reading it draws nothing, and a checkpoint keeps it.
TEST(WorldCheckpoint, StartIndexIsWhereTheEpisodeBeganAndSurvivesALoad) {
  const Maze maze = Maze::builtin("cross");  // three starts
  World w(maze, WorldParams{}, 5), twin(maze, WorldParams{}, 5);
  std::vector<int> seen(maze.starts().size(), 0);
  for (int e = 0; e < 30; ++e) {
    const Pose2D at = w.reset().true_pose;
    twin.reset();
    const int k = w.start_index();
    ASSERT_GE(k, 0);
    ASSERT_LT(k, static_cast<int>(maze.starts().size()));
    ++seen[static_cast<std::size_t>(k)];
    EXPECT_NEAR(at.x, maze.starts()[static_cast<std::size_t>(k)].x, 1e-6);
    EXPECT_NEAR(at.y, maze.starts()[static_cast<std::size_t>(k)].y, 1e-6);
    EXPECT_EQ(twin.start_index(), k);  // w read it 30 times, twin never: the same draws
  }
  for (int n : seen) EXPECT_GT(n, 0) << "30 draws of 3 starts missed one";
  EXPECT_EQ(w.last_step().scan.ranges, twin.last_step().scan.ranges);
  w.reset_at(2);
  EXPECT_EQ(w.start_index(), 2);
  std::stringstream buf;
  w.save(buf);  // at the episode's start
  World b(maze, WorldParams{}, 999);
  b.reset_at(0);
  b.load_state(buf);
  EXPECT_EQ(b.start_index(), 2);
}

TEST(WorldCheckpoint, ANegativeStartIndexIsRefused) {
  const Maze maze = Maze::builtin("cross");
  World w(maze, WorldParams{}, 5);
  std::stringstream buf;
  w.save(buf);
  // The payload: the generator's text (a u64 length, its bytes), the episode counter (i64),
  // then the start index (i32).
  const std::string bytes =
      gtsom_nav::testing::reseal(buf.str(), "WORLD", 3, [](std::string& payload) {
        std::uint64_t len = 0;
        std::memcpy(&len, payload.data(), sizeof len);
        const std::int32_t bad = -1;
        std::memcpy(payload.data() + sizeof len + len + sizeof(std::int64_t), &bad, sizeof bad);
      });
  World b(maze, WorldParams{}, 6);
  std::istringstream is(bytes);
  try {
    b.load_state(is);
    FAIL() << "a start index of -1 was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("start index -1"), std::string::npos) << e.what();
  }
}
