// World::save / load_state: a world loaded from a checkpoint continues bit for bit.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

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
