// Golden rollouts: hashes of a fixed World rollout and of a fixed Agent run, pinned to the
// values today's code gives, as Box2D's test_determinism pins a scene. Self-consistency tests
// (same seed twice) cannot catch a refactor or a build change that alters every run the same
// way; these can. When a change is *meant* to alter these runs, re-pin the values in the same
// commit and say why in CHANGELOG.md.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "gtsom_nav/agent.hpp"
#include "gtsom_nav/world.hpp"

using namespace gtsom_nav;

namespace {

// FNV-1a over the exact bytes of the values fed to it (doubles bit for bit).
class Hash {
 public:
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= p[i];
      h_ *= 1099511628211ULL;
    }
  }
  void add(double v) { add(&v, sizeof v); }
  void add(std::int64_t v) { add(&v, sizeof v); }
  void add(const Pose2D& p) {
    add(p.x);
    add(p.y);
    add(p.theta);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ULL;
};

void add_step(Hash& h, const WorldStep& s) {
  for (double r : s.scan.ranges) h.add(r);
  h.add(s.odometry.dx);
  h.add(s.odometry.dy);
  h.add(s.odometry.dtheta);
  h.add(s.reward);
  h.add(static_cast<std::int64_t>(s.outcome));
  h.add(s.true_pose);
  h.add(static_cast<std::int64_t>(s.episode_step));
}

}  // namespace

// 3,000 steps of the cross maze with the default WorldParams, seed 11, actions from a fixed
// linear congruential sequence (forward twice as often as each turn); a new episode after
// each one ends.
TEST(Golden, WorldRolloutOnTheCrossMaze) {
  World world(Maze::builtin("cross"), WorldParams{}, 11);
  Hash h;
  add_step(h, world.reset());
  std::uint64_t lcg = 12345;
  for (int i = 0; i < 3000; ++i) {
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    const int pick = static_cast<int>((lcg >> 33) % 4);
    const Action a = pick == 0   ? Action::turn_left
                     : pick == 1 ? Action::turn_right
                                 : Action::forward;
    add_step(h, world.step(a));
    if (world.episode_over()) add_step(h, world.reset());
  }
  EXPECT_EQ(h.value(), 0x4e6e9a729957bcadULL) << std::hex << "0x" << h.value();
}

// The Agent with its built-in parameters (the paper's reading, scan_to_map mapper), seed 3,
// 60 episodes of the cross maze: every episode record and the final network.
TEST(Golden, AgentRunOnTheCrossMaze) {
  AgentParams p;
  p.seed = 3;
  Agent agent(Maze::builtin("cross"), p);
  Hash h;
  for (const EpisodeRecord& r : agent.run(60)) {
    h.add(r.episode);
    h.add(r.total_reward);
    h.add(static_cast<std::int64_t>(r.steps));
    h.add(static_cast<std::int64_t>(r.outcome));
    h.add(static_cast<std::int64_t>(r.n_units));
    h.add(static_cast<std::int64_t>(r.n_groups));
    h.add(static_cast<std::int64_t>(r.n_states));
    h.add(r.ate);
    h.add(r.final_position_error);
  }
  const Eigen::MatrixXd w = agent.gtsom().weights();
  h.add(static_cast<std::int64_t>(w.rows()));
  for (Eigen::Index i = 0; i < w.size(); ++i) h.add(w.data()[i]);
  // Re-pinned when the GTSOM defaults became the winner-only reading, and again when they
  // kept a unit's last edge and asked two novel steps for an insertion (CHANGELOG, Unreleased).
  EXPECT_EQ(h.value(), 0x7dcd8b1a364846e0ULL) << std::hex << "0x" << h.value();
}
