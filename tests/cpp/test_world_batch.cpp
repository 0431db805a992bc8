// WorldBatch: rows equal to lone Worlds', NEXT_STEP autoreset, the same bits on any number of
// threads, argument checks.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include "gtsom_nav/world_batch.hpp"

using namespace gtsom_nav;

namespace {

// Every array of one batch call's output, owned.
struct Rows {
  std::vector<float> observation;
  std::vector<double> ranges, reward, true_pose, odometry;
  std::vector<std::uint8_t> terminated, truncated;  // bool storage, compared as bytes
  std::vector<std::int32_t> outcome;
  std::vector<std::int64_t> episode_step;
  BatchOutput out;

  Rows(int n, int rays)
      : observation(std::size_t(n * rays)),
        ranges(std::size_t(n * rays)),
        reward(std::size_t(n)),
        true_pose(std::size_t(3 * n)),
        odometry(std::size_t(3 * n)),
        terminated(std::size_t(n)),
        truncated(std::size_t(n)),
        outcome(std::size_t(n)),
        episode_step(std::size_t(n)) {
    out.observation = observation.data();
    out.ranges = ranges.data();
    out.reward = reward.data();
    out.true_pose = true_pose.data();
    out.odometry = odometry.data();
    out.terminated = reinterpret_cast<bool*>(terminated.data());
    out.truncated = reinterpret_cast<bool*>(truncated.data());
    out.outcome = outcome.data();
    out.episode_step = episode_step.data();
  }
  bool operator==(const Rows& o) const {
    auto same = [](const auto& a, const auto& b) {
      return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
    };
    return same(observation, o.observation) && same(ranges, o.ranges) && same(reward, o.reward) &&
           same(true_pose, o.true_pose) && same(odometry, o.odometry) &&
           same(terminated, o.terminated) && same(truncated, o.truncated) &&
           same(outcome, o.outcome) && same(episode_step, o.episode_step);
  }
};

WorldParams short_episodes() {
  WorldParams p;
  p.max_steps = 12;  // timeouts as well as collisions and goals within a short run
  return p;
}

std::vector<std::int64_t> random_actions(std::mt19937_64& rng, int n) {
  std::uniform_int_distribution<int> pick(0, 2);
  std::vector<std::int64_t> a(static_cast<std::size_t>(n));
  for (auto& x : a) x = pick(rng);
  return a;
}

// A whole run of a batch: reset with seeds 100 + i, then `steps` random steps; every row kept.
std::vector<Rows> run(int n, int threads, int steps) {
  const Maze maze = Maze::builtin("cross");
  WorldBatch batch(maze, short_episodes(), n, threads);
  EXPECT_EQ(batch.num_threads(), threads);
  std::vector<BatchReset> kinds(std::size_t(n), BatchReset::reseed);
  std::vector<std::uint64_t> seeds;
  for (int i = 0; i < n; ++i) seeds.push_back(100 + std::uint64_t(i));
  std::vector<Rows> rows;
  rows.emplace_back(n, batch.params().n_rays);
  batch.reset(kinds.data(), seeds.data(), rows.back().out);
  std::mt19937_64 rng(7);
  for (int t = 0; t < steps; ++t) {
    const auto a = random_actions(rng, n);
    rows.emplace_back(n, batch.params().n_rays);
    batch.step(a.data(), rows.back().out);
  }
  return rows;
}

}  // namespace

TEST(WorldBatch, MatchesLoneWorldsAcrossAutoresets) {
  const int n = 5, steps = 60, rays = WorldParams{}.n_rays;
  const Maze maze = Maze::builtin("cross");
  WorldBatch batch(maze, short_episodes(), n, 2);
  std::vector<World> lone;
  for (int i = 0; i < n; ++i) lone.emplace_back(maze, short_episodes(), 0);
  std::vector<BatchReset> kinds(n, BatchReset::reseed);
  std::vector<std::uint64_t> seeds = {3, 1, 4, 1, 5};
  Rows r(n, rays);
  batch.reset(kinds.data(), seeds.data(), r.out);
  for (int i = 0; i < n; ++i) {
    const WorldStep& s = lone[i].reset(seeds[i]);
    for (int k = 0; k < rays; ++k) {
      EXPECT_EQ(r.ranges[i * rays + k], s.scan.ranges[k]);
      EXPECT_EQ(r.observation[i * rays + k], float(s.scan.ranges[k] / 4.0));
    }
  }
  std::mt19937_64 rng(11);
  int autoresets = 0, ends = 0;
  for (int t = 0; t < steps; ++t) {
    const auto a = random_actions(rng, n);
    batch.step(a.data(), r.out);
    for (int i = 0; i < n; ++i) {
      // NEXT_STEP: the step after an episode's end is its reset.
      const bool was_over = lone[i].episode_over();
      const WorldStep& s = was_over ? lone[i].reset() : lone[i].step(Action(a[i]));
      autoresets += was_over;
      ends += s.outcome != Outcome::running;
      for (int k = 0; k < rays; ++k) ASSERT_EQ(r.ranges[i * rays + k], s.scan.ranges[k]);
      ASSERT_EQ(r.reward[i], s.reward);
      ASSERT_EQ(r.outcome[i], int(s.outcome));
      ASSERT_EQ(r.episode_step[i], s.episode_step);
      ASSERT_EQ(r.true_pose[3 * i], s.true_pose.x);
      ASSERT_EQ(r.odometry[3 * i + 2], s.odometry.dtheta);
      ASSERT_EQ(bool(r.terminated[i]),
                s.outcome == Outcome::goal || s.outcome == Outcome::collision);
      ASSERT_EQ(bool(r.truncated[i]), s.outcome == Outcome::timeout);
      if (was_over) {
        ASSERT_EQ(r.reward[i], 0.0);
        ASSERT_EQ(r.episode_step[i], 0);
      }
    }
  }
  EXPECT_GT(ends, 5);  // the run did cross episode ends
  EXPECT_GT(autoresets, 5);
}

TEST(WorldBatch, SameBitsOnAnyNumberOfThreads) {
  const auto one = run(7, 1, 80);
  EXPECT_TRUE(one == run(7, 2, 80));
  EXPECT_TRUE(one == run(7, 3, 80));  // uneven chunks, more threads than cores
  EXPECT_TRUE(one == run(7, 7, 80));
}

TEST(WorldBatch, ResetKinds) {
  const Maze maze = Maze::builtin("cross");
  WorldBatch batch(maze, WorldParams{}, 3, 1);
  Rows r(3, 16);
  std::vector<BatchReset> kinds = {BatchReset::reseed, BatchReset::reseed, BatchReset::reseed};
  std::vector<std::uint64_t> seeds = {9, 9, 9};
  batch.reset(kinds.data(), seeds.data(), r.out);
  const std::vector<std::int64_t> fwd = {2, 2, 2};
  batch.step(fwd.data(), r.out);
  const Rows after_step = r;
  // keep: the latest observation; reseed with the same seed: the first observation again.
  kinds = {BatchReset::keep, BatchReset::reseed, BatchReset::reset};
  Rows k(3, 16);
  batch.reset(kinds.data(), seeds.data(), k.out);
  for (int j = 0; j < 16; ++j) EXPECT_EQ(k.ranges[j], after_step.ranges[j]);
  EXPECT_EQ(k.episode_step[0], 1);
  EXPECT_EQ(k.episode_step[1], 0);
  EXPECT_EQ(k.episode_step[2], 0);
  World lone(maze, WorldParams{}, 0);
  const WorldStep& s = lone.reset(9);
  for (int j = 0; j < 16; ++j) EXPECT_EQ(k.ranges[16 + j], s.scan.ranges[j]);
  // A reseed without seeds, or a kind outside the enum: refused before any world changes.
  kinds = {BatchReset::reseed, BatchReset::keep, BatchReset::keep};
  EXPECT_THROW(batch.reset(kinds.data(), nullptr, k.out), std::invalid_argument);
  kinds[0] = static_cast<BatchReset>(7);
  EXPECT_THROW(batch.reset(kinds.data(), seeds.data(), k.out), std::invalid_argument);
}

TEST(WorldBatch, RefusesBadArguments) {
  const Maze maze = Maze::builtin("cross");
  EXPECT_THROW(WorldBatch(maze, WorldParams{}, 0), std::invalid_argument);
  EXPECT_THROW(WorldBatch(maze, WorldParams{}, WorldBatch::kMaxWorlds + 1), std::invalid_argument);
  EXPECT_THROW(WorldBatch(maze, WorldParams{}, 2, -1), std::invalid_argument);
  EXPECT_THROW(WorldBatch(maze, WorldParams{}, 2, WorldBatch::kMaxThreads + 1),
               std::invalid_argument);
  WorldParams bad;
  bad.n_rays = 0;
  EXPECT_THROW(WorldBatch(maze, bad, 2), std::invalid_argument);
  // More threads than worlds: one per world.
  EXPECT_EQ(WorldBatch(maze, WorldParams{}, 2, 8).num_threads(), 2);
  EXPECT_GE(WorldBatch(maze, WorldParams{}, 16).num_threads(), 1);

  WorldBatch batch(maze, WorldParams{}, 3, 2);
  Rows r(3, 16);
  const Rows before = r;
  const std::vector<std::int64_t> bad_action = {2, 3, 0};
  try {
    batch.step(bad_action.data(), r.out);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("actions[1]"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(r == before);  // nothing written, no world moved
  EXPECT_EQ(batch.world(1).last_step().episode_step, 0);
  EXPECT_THROW(batch.world(3), std::out_of_range);
}
