// Q-learning over a changing state set (q_learner.hpp).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "error_message.hpp"
#include "gtsom_nav/q_learner.hpp"

namespace gtsom_nav {
namespace {

QLearnerParams greedy(double lr = 0.5, double discount = 0.9, RewardMode mode = RewardMode::sum) {
  QLearnerParams p;
  p.learning_rate = lr;
  p.discount = discount;
  p.epsilon = 0.0;
  p.reward_mode = mode;
  return p;
}

using testing::invalid_argument_message;

TEST(QLearnerParams, DefaultsAreThePapersValues) {
  const QLearnerParams p;
  EXPECT_EQ(p.n_actions, 3);
  EXPECT_DOUBLE_EQ(p.learning_rate, 0.9);
  EXPECT_DOUBLE_EQ(p.discount, 0.95);
  EXPECT_DOUBLE_EQ(p.epsilon, 0.05);
  EXPECT_EQ(p.reward_mode, RewardMode::sum);
  EXPECT_DOUBLE_EQ(p.initial_value, 0.0);
  EXPECT_DOUBLE_EQ(p.random_action_margin, 0.0);  // off: the paper's uniform draw
  EXPECT_NO_THROW(p.validate());
}

TEST(QLearnerParams, ValidateNamesTheField) {
  auto message_of = [](QLearnerParams p) {
    try {
      p.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  QLearnerParams p;
  p.learning_rate = 0.0;
  EXPECT_NE(message_of(p).find("QLearnerParams.learning_rate"), std::string::npos);
  p = {};
  p.discount = 1.5;
  EXPECT_NE(message_of(p).find("discount"), std::string::npos);
  p = {};
  p.epsilon = -0.1;
  EXPECT_NE(message_of(p).find("epsilon"), std::string::npos);
  p = {};
  p.n_actions = 0;
  EXPECT_NE(message_of(p).find("n_actions"), std::string::npos);
  p = {};
  p.random_action_margin = -1.0;
  EXPECT_NE(message_of(p).find("QLearnerParams.random_action_margin must be in [0, 1e+100]"),
            std::string::npos);
  p = {};
  p.max_hold_steps = -1;
  EXPECT_THROW(QLearner{p}, std::invalid_argument);
}

TEST(QLearner, SumRewardUpdateComputedByHand) {
  QLearner q(greedy());
  q.add_state(0);
  q.add_state(1);
  q.set_q_values(0, {0.0, 0.0, 3.0});
  q.set_q_values(1, {1.0, 5.0, 2.0});
  ASSERT_EQ(q.act(0), 2);
  q.observe_reward(-1.0);
  q.observe_reward(-1.0);
  EXPECT_EQ(q.n_updates(), 0);
  ASSERT_EQ(q.act(1), 1);
  // G = -1 - 1 = -2, bootstrap 0.9^1 * max Q(1) = 4.5: Q = 3 + 0.5 * (-2 + 4.5 - 3) = 2.75.
  EXPECT_DOUBLE_EQ(q.q_values(0)[2], 2.75);
  EXPECT_DOUBLE_EQ(q.q_values(0)[0], 0.0);
  EXPECT_EQ(q.n_updates(), 1);
  // Terminal: bootstrap 0. Q(1, 1) = 5 + 0.5 * (100 - 5) = 52.5.
  q.observe_reward(100.0);
  q.end_episode(/*terminal=*/true);
  EXPECT_DOUBLE_EQ(q.q_values(1)[1], 52.5);
  EXPECT_EQ(q.current_state(), kNoState);
  EXPECT_EQ(q.n_updates(), 2);
}

TEST(QLearner, SemiMarkovUpdateComputedByHand) {
  QLearner q(greedy(0.5, 0.9, RewardMode::semi_markov));
  q.add_state(0);
  q.add_state(1);
  q.set_q_values(0, {0.0, 0.0, 3.0});
  q.set_q_values(1, {1.0, 5.0, 2.0});
  ASSERT_EQ(q.act(0), 2);
  q.observe_reward(-1.0);
  q.observe_reward(-1.0);
  EXPECT_DOUBLE_EQ(q.pending_return(), -1.0 - 0.9);
  EXPECT_EQ(q.pending_steps(), 2);
  q.act(1);
  // G = -1 + 0.9 * -1 = -1.9, bootstrap 0.9^2 * 5 = 4.05: Q = 3 + 0.5 * (2.15 - 3) = 2.575.
  EXPECT_NEAR(q.q_values(0)[2], 2.575, 1e-12);
}

TEST(QLearner, TheActionIsHeldWhileTheStateStaysAndNothingIsLearnt) {
  QLearnerParams p;
  p.epsilon = 1.0;  // every decision random: a held action cannot be a greedy coincidence
  QLearner q(p, 7);
  q.add_state(0);
  const int a = q.act(0);
  for (int k = 0; k < 50; ++k) {
    q.observe_reward(-1.0);
    EXPECT_EQ(q.act(0), a);
  }
  EXPECT_EQ(q.n_updates(), 0);
  EXPECT_EQ(q.n_decisions(), 1);
  EXPECT_EQ(q.pending_steps(), 50);
  EXPECT_EQ(q.q_values(0), (std::vector<double>{0.0, 0.0, 0.0}));
}

TEST(QLearner, MaxHoldStepsEndsADecisionThatCannotLeaveItsState) {
  QLearnerParams p = greedy(1.0, 0.5);
  p.max_hold_steps = 3;
  QLearner q(p);
  q.add_state(0);
  q.set_q_values(0, {0.0, 0.0, 1.0});
  ASSERT_EQ(q.act(0), 2);
  for (int k = 0; k < 3; ++k) {
    q.observe_reward(-1.0);
    q.act(0);
    EXPECT_EQ(q.n_updates(), k == 2 ? 1 : 0);
  }
  // lr 1: Q(0, 2) = G + 0.5 * max Q(0) = -3 + 0.5 * 1 = -2.5; then greedy picks a 0-valued one.
  EXPECT_DOUBLE_EQ(q.q_values(0)[2], -2.5);
  EXPECT_NE(q.current_action(), 2);
  EXPECT_EQ(q.pending_steps(), 0);
}

TEST(QLearner, SameSeedGivesIdenticalActionSequences) {
  auto run = [](std::uint64_t seed) {
    QLearnerParams p;
    p.epsilon = 0.3;
    QLearner q(p, seed);
    std::vector<int> actions;
    for (StateId s = 0; s < 400; ++s) {
      q.add_state(s, s > 0 ? s - 1 : kNoState);
      actions.push_back(q.act(s));
      q.observe_reward(actions.back() == 2 ? 1.0 : -1.0);
    }
    q.end_episode(true);
    return actions;
  };
  EXPECT_EQ(run(42), run(42));
  EXPECT_NE(run(42), run(43));
}

TEST(QLearner, TiesAreBrokenAtRandom) {
  QLearner q(greedy(), 3);
  std::array<int, 3> counts{};
  for (StateId s = 0; s < 3000; ++s) {  // every new state has three tied zeros
    q.add_state(s);
    ++counts[static_cast<std::size_t>(q.act(s))];
    q.reset_episode();
  }
  for (int c : counts) {
    EXPECT_GT(c, 800);
    EXPECT_LT(c, 1200);
  }
  // Ties among the best only: action 2 is worse and never chosen greedily.
  q.add_state(9999);
  q.set_q_values(9999, {1.0, 1.0, 0.0});
  std::array<int, 3> best{};
  for (int k = 0; k < 400; ++k) {
    ++best[static_cast<std::size_t>(q.act(9999))];
    q.reset_episode();
  }
  EXPECT_GT(best[0], 100);
  EXPECT_GT(best[1], 100);
  EXPECT_EQ(best[2], 0);
  EXPECT_EQ(q.greedy_action(9999), 0);  // the deterministic query: the first maximum
  // The sampled greedy action: ties among the best at random, never the worse action, and
  // no decision, update or Q-value change.
  std::array<int, 3> sampled{};
  const auto decisions = q.n_decisions();
  for (int k = 0; k < 400; ++k) ++sampled[static_cast<std::size_t>(q.sample_greedy_action(9999))];
  EXPECT_GT(sampled[0], 100);
  EXPECT_GT(sampled[1], 100);
  EXPECT_EQ(sampled[2], 0);
  EXPECT_EQ(q.n_decisions(), decisions);
  EXPECT_EQ(q.q_values(9999), (std::vector<double>{1.0, 1.0, 0.0}));
}

TEST(QLearner, EpsilonIsTheExplorationRate) {
  QLearnerParams p;
  p.epsilon = 0.2;
  QLearner q(p, 11);
  q.add_state(0);
  q.set_q_values(0, {0.0, 9.0, 0.0});
  int not_greedy = 0;
  for (int k = 0; k < 20000; ++k) {
    not_greedy += q.act(0) != 1;
    q.reset_episode();
  }
  // A random action is the greedy one a third of the time: P(not greedy) = 0.2 * 2/3.
  EXPECT_NEAR(static_cast<double>(q.n_explorations()) / q.n_decisions(), 0.2, 0.01);
  EXPECT_NEAR(not_greedy / 20000.0, 0.2 * 2.0 / 3.0, 0.01);
}

// random_action_margin: a random action skips the actions tried in the state and found more
// than the margin below the best. Forward (2) ends in a wall once: Q(0, 2) = 0.9 * -100 = -90,
// tried; then every decision random (epsilon 1) with margin 50 never takes it, the two others
// about half each. The same value set by hand, never tried there (as an inherited one), is
// still drawn. With every action within the margin the draws are the uniform draw's, bit for
// bit (one index draw per decision either way).
TEST(QLearner, ARandomActionSkipsATriedActionBelowTheMargin) {
  QLearnerParams p;
  p.epsilon = 1.0;
  p.random_action_margin = 50.0;
  QLearner random(p, 5);
  random.add_state(0);
  random.set_q_values(0, {-10.0, -10.0, 0.0});
  while (random.act(0) != 2) random.reset_episode();  // until forward is drawn
  random.observe_reward(-100.0);
  random.end_episode(/*terminal=*/true);
  ASSERT_DOUBLE_EQ(random.q_values(0)[2], -90.0);
  const auto before = random.n_explorations();
  std::array<int, 3> counts{};
  for (int k = 0; k < 4000; ++k) {
    ++counts[static_cast<std::size_t>(random.act(0))];
    random.reset_episode();
  }
  EXPECT_EQ(counts[2], 0);
  EXPECT_NEAR(counts[0] / 4000.0, 0.5, 0.03);
  EXPECT_EQ(random.n_explorations() - before, 4000);

  QLearner untried(p, 5);  // the same values, never tried in this state
  untried.add_state(0);
  untried.set_q_values(0, {-10.0, -10.0, -90.0});
  int forward = 0;
  for (int k = 0; k < 3000; ++k) {
    forward += untried.act(0) == 2;
    untried.reset_episode();
  }
  EXPECT_NEAR(forward / 3000.0, 1.0 / 3.0, 0.03);

  QLearnerParams off = p;
  off.random_action_margin = 0.0;
  QLearner wide(p, 9), uniform(off, 9);
  for (QLearner* l : {&wide, &uniform}) {
    l->add_state(0);
    l->set_q_values(0, {0.0, -10.0, -49.0});  // all within 50 of the best
  }
  for (int k = 0; k < 500; ++k) {
    ASSERT_EQ(wide.act(0), uniform.act(0)) << k;
    wide.reset_episode();
    uniform.reset_episode();
  }
}

TEST(QLearner, RemovedStatesTakeTheirValuesAndLeaveTheOthersIntact) {
  QLearner q(greedy());
  for (StateId s = 0; s < 10; ++s) {
    q.add_state(s);
    q.set_q_values(s, {double(s), 10.0 + s, 20.0 + s});
  }
  EXPECT_TRUE(q.remove_state(3));
  // All or nothing: an unknown id (3 is gone, 77 never was) or one listed twice removes none.
  EXPECT_THROW(q.remove_states({0, 9, 3}), std::out_of_range);
  EXPECT_THROW(q.remove_states({0, 9, 77}), std::out_of_range);
  EXPECT_THROW(q.remove_states({0, 9, 0}), std::invalid_argument);
  EXPECT_EQ(q.n_states(), 9);
  EXPECT_EQ(q.remove_states({0, 9}), 2);
  EXPECT_FALSE(q.has_state(3));
  EXPECT_THROW(q.q_values(3), std::out_of_range);
  EXPECT_THROW(q.act(9), std::out_of_range);
  EXPECT_EQ(q.n_states(), 7);
  EXPECT_EQ(q.states(), (std::vector<StateId>{1, 2, 4, 5, 6, 7, 8}));
  for (StateId s : q.states()) {
    EXPECT_EQ(q.q_values(s), (std::vector<double>{double(s), 10.0 + s, 20.0 + s}));
  }
  q.add_state(3);  // an id may come back only if the caller brings it back: fresh values
  EXPECT_EQ(q.q_values(3), (std::vector<double>{0.0, 0.0, 0.0}));
}

TEST(QLearner, RemovingTheHeldStateDropsTheDecisionWithoutAnUpdate) {
  QLearner q(greedy());
  q.add_state(0);
  q.add_state(1);
  q.set_q_values(1, {0.0, 4.0, 0.0});
  q.act(0);
  q.observe_reward(-1.0);
  q.remove_state(0);
  EXPECT_EQ(q.current_state(), kNoState);
  q.observe_reward(-1.0);  // discarded, not an error
  EXPECT_EQ(q.act(1), 1);
  EXPECT_EQ(q.n_updates(), 0);
  EXPECT_EQ(q.q_values(1), (std::vector<double>{0.0, 4.0, 0.0}));
}

TEST(QLearner, InheritanceCopiesValuesOnce) {
  QLearner q(greedy());
  q.add_state(2);
  q.set_q_values(2, {1.0, -2.0, 3.0});
  q.add_state(5, 2);
  EXPECT_EQ(q.q_values(5), q.q_values(2));
  q.set_q_values(2, {0.0, 0.0, 0.0});
  EXPECT_EQ(q.q_values(5), (std::vector<double>{1.0, -2.0, 3.0}));
  EXPECT_THROW(q.add_state(6, 99), std::out_of_range);
  EXPECT_FALSE(q.has_state(6));
  EXPECT_THROW(q.add_state(5), std::invalid_argument);
  // Through a StateObservation, as the Agent will call it.
  EXPECT_EQ(q.act(StateObservation{7, true, 5}), 2);
  EXPECT_EQ(q.q_values(7), (std::vector<double>{1.0, -2.0, 3.0}));
}

TEST(QLearner, AShiftedCopyKeepsThePreferencesWithTheBestAtTheInitialValue) {
  QLearnerParams p = greedy();
  p.initial_value = 0.5;
  QLearner q(p);
  q.add_state(2);
  q.set_q_values(2, {-12.0, -30.0, -2.0});
  q.add_state(5, 2, /*shifted=*/true);  // shift = 0.5 - (-2) = 2.5
  EXPECT_EQ(q.q_values(5), (std::vector<double>{-9.5, -27.5, 0.5}));
  q.add_state(6, kNoState, /*shifted=*/true);  // nothing to shift: initial values
  EXPECT_EQ(q.q_values(6), (std::vector<double>(3, 0.5)));
  // Through a StateObservation marked a frontier (StateSpaceParams::frontier_optimism).
  StateObservation obs{7, true, 2};
  obs.frontier = true;
  q.act(obs);
  EXPECT_EQ(q.q_values(7), (std::vector<double>{-9.5, -27.5, 0.5}));
}

TEST(QLearner, EpisodeEndsTerminalTruncatedAndMisuse) {
  QLearner q(greedy(1.0, 0.5));
  q.add_state(0);
  q.add_state(1);
  q.set_q_values(1, {0.0, 8.0, 0.0});
  EXPECT_THROW(q.observe_reward(-1.0), std::logic_error);  // before the first act
  const int a = q.act(0);
  q.observe_reward(-1.0);
  q.end_episode(/*terminal=*/false, 1);  // time-out: bootstrap from where the robot is
  EXPECT_DOUBLE_EQ(q.q_values(0)[static_cast<std::size_t>(a)], -1.0 + 0.5 * 8.0);
  EXPECT_THROW(q.observe_reward(-1.0), std::logic_error);  // the episode is over
  const int b = q.act(0);
  q.observe_reward(-1.0);
  const auto before = q.q_values(0);
  q.end_episode(/*terminal=*/false);  // time-out, next state unknown: dropped
  EXPECT_EQ(q.q_values(0), before);
  q.act(0);
  EXPECT_THROW(q.end_episode(false, 42), std::out_of_range);
  EXPECT_THROW(q.observe_reward(std::nan("")), std::invalid_argument);
  (void)b;
}

// Regression: three observe_reward(1e308) made a Q-value inf, and n_actions = 1e9 was taken.
TEST(QLearner, RefusesMagnitudesThatWouldOverflowAndNamesTheLimit) {
  QLearner q(greedy(1.0, 0.5));
  q.add_state(0);
  q.act(0);
  const std::string msg = invalid_argument_message([&] { q.observe_reward(1e308); });
  EXPECT_NE(msg.find("|reward| <= 1e+100"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1e+308"), std::string::npos) << msg;
  EXPECT_THROW(q.observe_reward(-1e101), std::invalid_argument);
  EXPECT_NO_THROW(q.observe_reward(-1e100));
  EXPECT_THROW(q.set_q_values(0, {0.0, 2e100, 0.0}), std::invalid_argument);
  QLearnerParams p;
  p.n_actions = 1'000'000'000;
  EXPECT_NE(invalid_argument_message([&] { p.validate(); }).find("n_actions must be in [1, 1024]"),
            std::string::npos);
  p = QLearnerParams{};
  p.initial_value = -1e200;
  EXPECT_NE(invalid_argument_message([&] { p.validate(); }).find("initial_value"),
            std::string::npos);
  p = QLearnerParams{};
  p.count_bonus = 1e101;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

// The largest inputs the learner takes, for many steps, leave every stored number finite.
TEST(QLearner, ExtremeFiniteInputsKeepEveryStoredNumberFinite) {
  for (double lambda : {0.0, 0.9}) {
    for (RewardMode mode : {RewardMode::sum, RewardMode::semi_markov}) {
      QLearnerParams p;
      p.discount = 0.999;
      p.trace_decay = lambda;
      p.reward_mode = mode;
      p.count_bonus = QLearner::kMaxAbsValue;
      p.initial_value = QLearner::kMaxAbsValue;
      p.max_hold_steps = 50;
      QLearner q(p, 3);
      for (int k = 0; k < 20000; ++k) {
        const StateId s = (k / 7) % 5;
        if (!q.has_state(s)) q.add_state(s);
        q.act(s);
        q.observe_reward(k % 3 == 0 ? -QLearner::kMaxAbsValue : QLearner::kMaxAbsValue);
        if (k % 500 == 499) q.end_episode(false, s);
      }
      for (StateId s = 0; s < 5; ++s) {
        for (double v : q.q_values(s)) EXPECT_TRUE(std::isfinite(v)) << s;
        for (double e : q.traces(s)) EXPECT_TRUE(std::isfinite(e)) << s;
      }
      std::stringstream buf;
      q.save(buf);
      EXPECT_NO_THROW((void)QLearner::load(buf));
    }
  }
}

TEST(QLearner, SaveLoadContinuesBitForBit) {
  QLearnerParams p;
  p.epsilon = 0.25;
  p.reward_mode = RewardMode::semi_markov;
  QLearner q(p, 5);
  auto drive = [](QLearner& l, int from, int to, std::vector<int>& out) {
    for (int k = from; k < to; ++k) {
      const StateId s = (k * 7) % 13;
      if (!l.has_state(s)) l.add_state(s);
      out.push_back(l.act(s));
      l.observe_reward(k % 5 == 0 ? 3.0 : -1.0);
      if (k % 17 == 16) l.end_episode(true);
    }
  };
  std::vector<int> first;
  drive(q, 0, 100, first);
  std::stringstream buf;
  q.save(buf);
  QLearner copy = QLearner::load(buf);
  EXPECT_EQ(copy.seed(), 5u);
  EXPECT_EQ(copy.n_updates(), q.n_updates());
  std::vector<int> a, b;
  drive(q, 100, 300, a);
  drive(copy, 100, 300, b);
  EXPECT_EQ(a, b);
  for (StateId s : q.states()) EXPECT_EQ(q.q_values(s), copy.q_values(s));

  std::stringstream garbage("QLEARNER? no");
  EXPECT_THROW(QLearner::load(garbage), std::runtime_error);
  std::stringstream full;
  q.save(full);
  std::stringstream truncated(full.str().substr(0, full.str().size() - 9));
  EXPECT_THROW(QLearner::load(truncated), std::runtime_error);
}

}  // namespace
}  // namespace gtsom_nav
