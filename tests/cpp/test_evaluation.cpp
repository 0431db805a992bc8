// Greedy evaluation (evaluation.hpp): kept apart from learning, deterministic, covering every
// start, and greedy as predicted on a hand-made policy.
#include <gtest/gtest.h>

#include <sstream>

#include "gtsom_nav/evaluation.hpp"

using namespace gtsom_nav;

namespace {

AgentParams small_params(std::uint64_t seed) {
  AgentParams p;  // the default mapper and GTSOM states
  p.seed = seed;
  p.world.max_steps = 60;
  return p;
}

std::string checkpoint(const Agent& a) {
  std::ostringstream os(std::ios::binary);
  a.save(os);
  return os.str();
}

// One state for the whole cross maze (a grid cell larger than the maze, one heading bin), so a
// hand-set Q-table of that state is a constant action everywhere.
AgentParams one_state_params() {
  AgentParams p;
  p.mapper.mode = LocalizationMode::ground_truth;
  p.state_space.kind = StateSpaceKind::grid;
  p.state_space.cell_size = 100.0;
  p.state_space.heading_bins = 1;
  p.state_space.origin_x = -50.0;
  p.state_space.origin_y = -50.0;
  p.world.max_steps = 40;
  return p;
}

}  // namespace

TEST(Evaluation, DoesNotPerturbLearning) {
  Agent plain(Maze::builtin("cross"), small_params(3));
  Agent evaluated(Maze::builtin("cross"), small_params(3));
  for (int e = 0; e < 6; ++e) {
    plain.run_episode();
    evaluated.run_episode();
    if (e % 2 == 1) {
      EvaluationParams ep;
      ep.index = e + 1;
      evaluate(evaluated, ep);
    }
  }
  // The whole agent, generators included, is the same bit for bit.
  EXPECT_EQ(checkpoint(plain), checkpoint(evaluated));
  EXPECT_EQ(plain.total_steps(), evaluated.total_steps());
}

TEST(Evaluation, IsDeterministicAndCoversEveryStart) {
  Agent a(Maze::builtin("cross"), small_params(5)), b(Maze::builtin("cross"), small_params(5));
  a.run(3);
  b.run(3);
  EvaluationParams ep;
  ep.episodes_per_start = 2;
  ep.index = 3;
  const auto ra = evaluate(a, ep), ra2 = evaluate(a, ep), rb = evaluate(b, ep);
  ASSERT_EQ(ra.size(), 6u);  // the cross has 3 starts
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(ra[i].eval_episode, static_cast<int>(i));
    EXPECT_EQ(ra[i].start_index, static_cast<int>(i % 3));
    for (const auto* r : {&ra2[i], &rb[i]}) {
      EXPECT_EQ(ra[i].total_reward, r->total_reward);
      EXPECT_EQ(ra[i].steps, r->steps);
      EXPECT_EQ(ra[i].outcome, r->outcome);
      EXPECT_EQ(ra[i].new_states, r->new_states);
      EXPECT_EQ(ra[i].final_position_error, r->final_position_error);
      EXPECT_EQ(ra[i].noise_seed, r->noise_seed);
    }
    EXPECT_EQ(ra[i].noise_seed, evaluation_seed(5, 3, static_cast<int>(i)));
    EXPECT_NE(ra[i].outcome, Outcome::running);
  }
  // Another index draws other noise.
  EXPECT_NE(evaluation_seed(5, 3, 0), evaluation_seed(5, 4, 0));
  EXPECT_NE(evaluation_seed(5, 3, 0), evaluation_seed(5, 3, 1));
  EXPECT_NE(evaluation_seed(5, 3, 0), evaluation_seed(6, 3, 0));
}

TEST(Evaluation, HandSetPolicyDoesWhatItSays) {
  Agent a(Maze::builtin("cross"), one_state_params());
  a.run_episode();  // creates the one state
  ASSERT_EQ(a.learner().n_states(), 1);
  const StateId s = a.learner().states()[0];

  // Always forward: the east and west starts face the centre and drive through it into the
  // far wall; the south start drives north into the goal.
  a.set_q_values(s, {0.0, 0.0, 1.0});
  const auto forward = evaluate(a);
  ASSERT_EQ(forward.size(), 3u);
  EXPECT_EQ(forward[0].outcome, Outcome::collision);
  EXPECT_EQ(forward[1].outcome, Outcome::collision);
  EXPECT_EQ(forward[2].outcome, Outcome::goal);
  EXPECT_EQ(forward[2].total_reward, 100.0 - (forward[2].steps - 1));

  // Ties are broken at random, but only among the best: left and right tied above forward
  // turn in place (never a collision) until the time-out.
  a.set_q_values(s, {0.5, 0.5, 0.0});
  for (const auto& e : evaluate(a)) {
    EXPECT_EQ(e.outcome, Outcome::timeout);
    EXPECT_EQ(e.steps, 40);
    EXPECT_EQ(e.total_reward, -40.0);
  }
  // All three tied: forward gets drawn too, so the robot leaves its start (a fixed
  // lowest-index rule would turn left for all 40 steps); the draws repeat exactly.
  a.set_q_values(s, {0.5, 0.5, 0.5});
  const auto tied = evaluate(a);
  int ended_early = 0;
  for (const auto& e : tied) ended_early += e.outcome != Outcome::timeout;
  EXPECT_GT(ended_early, 0);
  const auto again = evaluate(a);
  for (std::size_t i = 0; i < tied.size(); ++i) {
    EXPECT_EQ(tied[i].steps, again[i].steps);
    EXPECT_EQ(tied[i].outcome, again[i].outcome);
  }
  // The agent's own Q-values are what was set: evaluation changed nothing.
  EXPECT_EQ(a.learner().q_values(s), (std::vector<double>{0.5, 0.5, 0.5}));
}

TEST(Evaluation, RefusesBadParamsAndMidEpisode) {
  Agent a(Maze::builtin("cross"), one_state_params());
  EvaluationParams bad;
  bad.episodes_per_start = 0;
  try {
    evaluate(a, bad);
    FAIL() << "episodes_per_start = 0 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("EvaluationParams.episodes_per_start"), std::string::npos);
  }
  bad = {};
  bad.index = -1;
  EXPECT_THROW(evaluate(a, bad), std::invalid_argument);
  a.begin_episode();
  EXPECT_THROW(evaluate(a), std::logic_error);
  EXPECT_THROW(a.set_learning(false), std::logic_error);
  EXPECT_THROW(a.reseed_world(1), std::logic_error);
}

TEST(World, ResetAtStartsWhereAskedAndRefusesBadIndices) {
  World w(Maze::builtin("cross"), {}, 1);
  for (int i = 0; i < 3; ++i) {
    const Pose2D p = w.reset_at(i).true_pose;
    EXPECT_NEAR(p.x, w.maze().starts()[static_cast<std::size_t>(i)].x, 1e-6);
    EXPECT_NEAR(p.y, w.maze().starts()[static_cast<std::size_t>(i)].y, 1e-6);
  }
  EXPECT_THROW(w.reset_at(3), std::out_of_range);
  EXPECT_THROW(w.reset_at(-1), std::out_of_range);
  // reseed: the same seed gives the same noisy scan at the same start.
  w.reseed(9);
  const auto first = w.reset_at(0).scan.ranges;
  w.reseed(9);
  EXPECT_EQ(w.reset_at(0).scan.ranges, first);
  w.reseed(10);
  EXPECT_NE(w.reset_at(0).scan.ranges, first);
}
