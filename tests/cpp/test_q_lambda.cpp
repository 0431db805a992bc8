// Watkins's Q(lambda) over a changing state set, and the count bonus (q_learner.hpp,
// docs/learning.md).
// Every expected value is computed by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "checkpoint_util.hpp"
#include "detail/binary_io.hpp"
#include "gtsom_nav/q_learner.hpp"

namespace gtsom_nav {
namespace {

namespace io = detail::io;

// lr 0.5, discount 0.9, greedy, lambda as given.
QLearnerParams lam(double trace_decay, RewardMode mode = RewardMode::sum) {
  QLearnerParams p;
  p.learning_rate = 0.5;
  p.discount = 0.9;
  p.epsilon = 0.0;
  p.reward_mode = mode;
  p.trace_decay = trace_decay;
  return p;
}

// States 0..n-1, each with Q = {0, 0, 1}: "forward" (2) is the greedy action everywhere.
void add_chain(QLearner& q, int n) {
  for (StateId s = 0; s < n; ++s) {
    q.add_state(s);
    q.set_q_values(s, {0.0, 0.0, 1.0});
  }
}

std::string message_of(const QLearnerParams& p) {
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(QLambda, ParamsAreValidatedByName) {
  QLearnerParams p;
  EXPECT_EQ(p.trace_decay, 0.0);  // off by default
  EXPECT_EQ(p.count_bonus, 0.0);
  for (double bad : {-0.1, 1.5, std::nan("")}) {
    p.trace_decay = bad;
    EXPECT_NE(message_of(p).find("QLearnerParams.trace_decay must be in [0, 1] (lambda"),
              std::string::npos)
        << bad;
    EXPECT_THROW(QLearner{p}, std::invalid_argument);
  }
  p.trace_decay = 1.0;
  EXPECT_EQ(message_of(p), "no error");
  for (double bad : {-1.0, std::nan(""), HUGE_VAL}) {
    p.count_bonus = bad;
    EXPECT_NE(message_of(p).find("QLearnerParams.count_bonus must be in [0, 1e+100]"),
              std::string::npos)
        << bad;
  }
}

TEST(QLambda, ThreeStateChainComputedByHand) {
  QLearner q(lam(0.5));
  add_chain(q, 3);
  ASSERT_EQ(q.act(0), 2);
  q.observe_reward(-1.0);
  ASSERT_EQ(q.act(1), 2);
  // delta0 = -1 + 0.9 * max Q(1) - Q(0, 2) = -1 + 0.9 - 1 = -1.1; e(0, 2) = 1:
  // Q(0, 2) = 1 + 0.5 * -1.1 = 0.45; then e(0, 2) = 0.9 * 0.5 = 0.45.
  EXPECT_NEAR(q.q_values(0)[2], 0.45, 1e-12);
  EXPECT_EQ(q.traces(0), (std::vector<double>{0.0, 0.0, 0.45}));
  EXPECT_EQ(q.n_active_traces(), 1);
  q.observe_reward(-1.0);
  ASSERT_EQ(q.act(2), 2);
  // delta1 = -1 + 0.9 * 1 - 1 = -1.1: Q(1, 2) = 0.45; Q(0, 2) = 0.45 + 0.5 * -1.1 * 0.45 =
  // 0.2025. Traces: e(0, 2) = 0.45 * 0.45 = 0.2025, e(1, 2) = 0.45.
  EXPECT_NEAR(q.q_values(1)[2], 0.45, 1e-12);
  EXPECT_NEAR(q.q_values(0)[2], 0.2025, 1e-12);
  EXPECT_NEAR(q.traces(0)[2], 0.2025, 1e-12);
  EXPECT_NEAR(q.traces(1)[2], 0.45, 1e-12);
  q.observe_reward(10.0);
  q.end_episode(/*terminal=*/true);
  // delta2 = 10 - Q(2, 2) = 9 (bootstrap 0): Q(2, 2) = 1 + 4.5 = 5.5;
  // Q(1, 2) = 0.45 + 0.5 * 9 * 0.45 = 2.475; Q(0, 2) = 0.2025 + 0.5 * 9 * 0.2025 = 1.11375.
  EXPECT_NEAR(q.q_values(2)[2], 5.5, 1e-12);
  EXPECT_NEAR(q.q_values(1)[2], 2.475, 1e-12);
  EXPECT_NEAR(q.q_values(0)[2], 1.11375, 1e-12);
  for (StateId s = 0; s < 3; ++s) {
    EXPECT_EQ(q.q_values(s)[0], 0.0);  // untaken actions untouched
    EXPECT_EQ(q.q_values(s)[1], 0.0);
    EXPECT_EQ(q.traces(s), (std::vector<double>{0.0, 0.0, 0.0}));  // cleared at episode end
  }
  EXPECT_EQ(q.n_active_traces(), 0);
  EXPECT_EQ(q.n_updates(), 3);

  // The same episode with lambda = 0: only the last step learns the goal.
  QLearner one(lam(0.0));
  add_chain(one, 3);
  for (StateId s = 0; s < 3; ++s) {
    one.act(s);
    one.observe_reward(s == 2 ? 10.0 : -1.0);
  }
  one.end_episode(true);
  EXPECT_NEAR(one.q_values(0)[2], 0.45, 1e-12);
  EXPECT_NEAR(one.q_values(1)[2], 0.45, 1e-12);
  EXPECT_NEAR(one.q_values(2)[2], 5.5, 1e-12);
  EXPECT_EQ(one.n_active_traces(), 0);
}

TEST(QLambda, SemiMarkovTracesDecayByTheUpdatesDiscount) {
  QLearner q(lam(0.5, RewardMode::semi_markov));
  add_chain(q, 2);
  q.act(0);
  q.observe_reward(-1.0);
  q.act(0);  // held: no update
  q.observe_reward(-1.0);
  q.act(1);
  // k = 2: G = -1 + 0.9 * -1 = -1.9, bootstrap 0.9^2 = 0.81: delta0 = -1.9 + 0.81 - 1 = -2.09,
  // Q(0, 2) = 1 - 1.045 = -0.045; the trace decays by 0.81 * 0.5 = 0.405 (not 0.9 * 0.5).
  EXPECT_NEAR(q.q_values(0)[2], -0.045, 1e-12);
  EXPECT_NEAR(q.traces(0)[2], 0.405, 1e-12);
  q.observe_reward(10.0);
  q.end_episode(true);
  // delta1 = 10 - 1 = 9: Q(1, 2) = 5.5; Q(0, 2) = -0.045 + 0.5 * 9 * 0.405 = 1.7775.
  EXPECT_NEAR(q.q_values(1)[2], 5.5, 1e-12);
  EXPECT_NEAR(q.q_values(0)[2], 1.7775, 1e-12);
}

TEST(QLambda, ReplacingTracesResetTheStatesOtherActions) {
  QLearnerParams p = lam(1.0);
  p.discount = 1.0;
  QLearner q(p);
  q.add_state(0);
  q.add_state(1);
  q.set_q_values(0, {0.0, 0.0, 1.0});
  q.set_q_values(1, {0.0, 0.0, 1.0});
  q.act(0);  // (0, 2)
  q.observe_reward(-1.0);
  q.act(1);
  EXPECT_EQ(q.traces(0), (std::vector<double>{0.0, 0.0, 1.0}));  // decay 1 * 1
  // Q(0, 2) = 1 + 0.5 * (-1 + 1 - 1) = 0.5 < Q(0, 0) = 0? No: 0.5 > 0, still greedy. Make
  // action 0 greedy in state 0, come back, and the trace of (0, 2) must go.
  q.set_q_values(0, {3.0, 0.0, 0.5});
  q.observe_reward(-1.0);
  q.act(0);  // (1, 2) updated; decides (0, 0)
  q.observe_reward(-1.0);
  q.act(1);  // (0, 0) updated: e(0, 0) = 1, e(0, 2) = 0 (replaced, not accumulated)
  EXPECT_EQ(q.traces(0), (std::vector<double>{1.0, 0.0, 0.0}));
  EXPECT_EQ(q.traces(1), (std::vector<double>{0.0, 0.0, 1.0}));
  EXPECT_EQ(q.n_active_traces(), 2);
}

TEST(QLambda, WatkinsCutsEveryTraceAfterAnExploratoryAction) {
  // epsilon = 1: every decision draws a uniform action. In state 1 only action 2 is greedy;
  // over seeds, some draw 2 there (traces kept) and some draw 0 or 1 (traces cut).
  bool saw_cut = false, saw_kept = false;
  for (std::uint64_t seed = 0; seed < 40 && !(saw_cut && saw_kept); ++seed) {
    QLearnerParams p = lam(0.5);
    p.epsilon = 1.0;
    QLearner q(p, seed);
    add_chain(q, 3);
    q.act(0);
    q.observe_reward(-1.0);
    const int a1 = q.act(1);  // (0, *) updated and traced, then the decision in state 1
    if (a1 == 2) {
      saw_kept = true;
      EXPECT_EQ(q.n_active_traces(), 1) << seed;  // state 0's trace, decayed to 0.45
    } else {
      saw_cut = true;
      EXPECT_EQ(q.n_active_traces(), 0) << seed;
      EXPECT_EQ(q.traces(0), (std::vector<double>{0.0, 0.0, 0.0})) << seed;
      // The cut state no longer receives credit: the next TD error reaches (1, a1) only.
      const auto q0 = q.q_values(0);
      q.observe_reward(-1.0);
      q.act(2);
      EXPECT_EQ(q.q_values(0), q0) << seed;
    }
  }
  EXPECT_TRUE(saw_cut);
  EXPECT_TRUE(saw_kept);
}

// The chain 3 -> 0 -> 1 -> 2 -> goal (rewards -1, -1, -1, +10), with lambda 0.5. When
// remove_at_2 is set, state 0 (row 0: the last row, state 3's, moves into it) is removed while
// the robot is in state 2, with its trace still live.
QLearner chain_run(bool remove_at_2) {
  QLearner q(lam(0.5));
  add_chain(q, 4);
  for (StateId s : {3, 0, 1, 2}) {
    q.act(s);
    if (s == 2 && remove_at_2) {
      EXPECT_GT(q.traces(0)[2], 0.0);
      EXPECT_EQ(q.n_active_traces(), 3);
      EXPECT_TRUE(q.remove_state(0));
      EXPECT_EQ(q.n_active_traces(), 2);  // its trace left with it
      EXPECT_EQ(q.current_state(), 2);    // the held decision is elsewhere: kept
    }
    q.observe_reward(s == 2 ? 10.0 : -1.0);
  }
  q.end_episode(true);
  return q;
}

TEST(QLambda, RemovingAStateWithALiveTraceLeavesTheOthersAsTheyWere) {
  const QLearner kept = chain_run(false);
  const QLearner removed = chain_run(true);
  EXPECT_FALSE(removed.has_state(0));
  EXPECT_THROW(removed.traces(0), std::out_of_range);
  for (StateId s : {1, 2, 3}) EXPECT_EQ(removed.q_values(s), kept.q_values(s)) << s;
  // By hand (every delta before the goal is -1 + 0.9 * 1 - 1 = -1.1, step 0.5 * -1.1):
  // Q(3, 2) = 0.45 -> 0.2025 -> 0.091125 with trace 0.091125 at the goal; Q(1, 2) = 0.45 with
  // trace 0.45. The goal's delta 9 (step 4.5): Q(2, 2) = 5.5, Q(1, 2) = 0.45 + 4.5 * 0.45 =
  // 2.475, Q(3, 2) = 0.091125 * 5.5 = 0.5011875, and, only where it still exists, Q(0, 2) =
  // 0.2025 * 5.5 = 1.11375.
  EXPECT_NEAR(removed.q_values(3)[2], 0.5011875, 1e-12);
  EXPECT_NEAR(removed.q_values(1)[2], 2.475, 1e-12);
  EXPECT_NEAR(removed.q_values(2)[2], 5.5, 1e-12);
  EXPECT_NEAR(kept.q_values(0)[2], 1.11375, 1e-12);
}

TEST(QLambda, RemovingTheHeldStateCutsEveryTrace) {
  QLearner q(lam(0.9));
  add_chain(q, 3);
  q.act(0);
  q.observe_reward(-1.0);
  q.act(1);
  q.observe_reward(-1.0);
  q.act(2);
  EXPECT_EQ(q.n_active_traces(), 2);
  const auto q0 = q.q_values(0), q1 = q.q_values(1);
  q.remove_state(2);
  EXPECT_EQ(q.current_state(), kNoState);
  EXPECT_EQ(q.n_active_traces(), 0);
  EXPECT_EQ(q.traces(0), (std::vector<double>{0.0, 0.0, 0.0}));
  q.observe_reward(-1.0);  // discarded
  q.act(1);
  q.observe_reward(50.0);
  q.end_episode(true);
  EXPECT_EQ(q.q_values(0), q0);  // no credit across the gap
  EXPECT_NE(q.q_values(1), q1);
}

TEST(QLambda, ANewStateStartsWithoutTraceOrCountEvenWhenItInherits) {
  QLearner q(lam(0.9));
  add_chain(q, 2);
  q.act(0);
  q.observe_reward(-1.0);
  q.act(1);
  q.add_state(5, /*inherit_from=*/0);
  EXPECT_EQ(q.q_values(5), q.q_values(0));
  EXPECT_EQ(q.traces(5), (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_EQ(q.update_counts(0), (std::vector<std::int64_t>{0, 0, 1}));
  EXPECT_EQ(q.update_counts(5), (std::vector<std::int64_t>{0, 0, 0}));
}

TEST(QLambda, TracesBelowTheCutoffAreDropped) {
  // lambda * discount = 0.2: after m decays a trace is 0.2^m; 0.2^8 = 2.56e-6 lives,
  // 0.2^9 = 5.12e-7 is below kTraceCutoff = 1e-6 and dropped, so at most 8 rows are live.
  QLearnerParams p = lam(1.0);
  p.discount = 0.2;
  QLearner q(p);
  add_chain(q, 20);
  q.act(0);
  int max_active = 0;
  for (StateId s = 1; s < 20; ++s) {
    q.observe_reward(-1.0);
    q.act(s);
    max_active = std::max(max_active, q.n_active_traces());
  }
  EXPECT_EQ(max_active, 8);
  EXPECT_EQ(q.n_active_traces(), 8);
  EXPECT_EQ(q.traces(0)[2], 0.0);
}

TEST(QLambda, CountBonusComputedByHand) {
  QLearnerParams p = lam(0.0);
  p.count_bonus = 2.0;
  QLearner q(p);
  add_chain(q, 2);
  q.act(0);
  q.observe_reward(-1.0);
  q.act(1);
  // n(0, 2) = 1: target = -1 + 0.9 * 1 + 2 / sqrt(1) = 1.9; Q(0, 2) = 1 + 0.5 * 0.9 = 1.45.
  EXPECT_NEAR(q.q_values(0)[2], 1.45, 1e-12);
  EXPECT_EQ(q.update_counts(0), (std::vector<std::int64_t>{0, 0, 1}));
  q.end_episode(false);  // time-out without a next state: dropped, no count
  EXPECT_EQ(q.update_counts(1), (std::vector<std::int64_t>{0, 0, 0}));
  q.act(0);
  q.observe_reward(-1.0);
  q.act(1);
  // n = 2: target = -0.1 + 2 / sqrt(2) = 1.3142135623730951;
  // Q(0, 2) = 1.45 + 0.5 * (1.3142135623730951 - 1.45) = 1.3821067811865476.
  EXPECT_NEAR(q.q_values(0)[2], 1.3821067811865476, 1e-12);
  EXPECT_EQ(q.update_counts(0), (std::vector<std::int64_t>{0, 0, 2}));
}

// A seeded random drive of a QLearner through every code path (held decisions, new and
// inherited states, removals of held and other states, terminal and time-out ends), hashed:
// the actions taken and the final Q-table's bits (FNV-1a).
std::uint64_t drive_hash(const QLearnerParams& p, int steps) {
  std::mt19937_64 g(42);
  QLearner q(p, 5);
  std::vector<StateId> live;
  StateId next_id = 0;
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](std::uint64_t x) {
    for (int i = 0; i < 8; ++i) {
      h ^= (x >> (8 * i)) & 0xff;
      h *= 1099511628211ULL;
    }
  };
  auto fresh = [&]() {
    const StateId s = next_id++;
    const bool inherit = !live.empty() && g() % 2 == 0;
    q.add_state(s, inherit ? live[g() % live.size()] : kNoState);
    live.push_back(s);
    return s;
  };
  StateId s = fresh();
  for (int t = 0; t < steps; ++t) {
    const int a = q.act(s);
    mix(static_cast<std::uint64_t>(a));
    const std::uint64_t roll = g() % 100;
    const double reward = roll < 3 ? -100.0 : roll < 5 ? 100.0 : -1.0;
    q.observe_reward(reward);
    if (g() % 50 == 0 && live.size() > 2) {  // a removal, sometimes of the held state
      const std::size_t k = g() % live.size();
      q.remove_state(live[k]);
      live.erase(live.begin() + static_cast<std::ptrdiff_t>(k));
    }
    if (live.empty() || g() % 8 == 0) {
      s = fresh();
    } else if (g() % 3 != 0) {
      s = live[g() % live.size()];
    }  // else: the same state (a held decision), if it still exists
    if (!q.has_state(s)) s = fresh();
    if (roll < 5) {
      q.end_episode(true);
    } else if (g() % 60 == 0) {
      q.end_episode(false, s);
    }
    EXPECT_LE(q.n_active_traces(), q.n_states());
  }
  for (StateId id : q.states()) {
    mix(static_cast<std::uint64_t>(id));
    for (double v : q.q_values(id)) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      mix(bits);
    }
  }
  mix(static_cast<std::uint64_t>(q.n_updates()));
  return h;
}

TEST(QLambda, LambdaZeroIsTheLearnerOfBeforeBitForBit) {
  // The golden hashes were computed with the learner of commit a44946d (before Q(lambda)),
  // built from its own sources with this same drive.
  QLearnerParams a;
  a.epsilon = 0.2;
  QLearnerParams b = a;
  b.reward_mode = RewardMode::semi_markov;
  b.max_hold_steps = 3;
  b.learning_rate = 0.3;
  EXPECT_EQ(drive_hash(a, 20000), 4884060296889962990ULL);
  EXPECT_EQ(drive_hash(b, 20000), 2184358628353895595ULL);
  // Traces and the bonus change the run; the same seed repeats it.
  QLearnerParams c = a;
  c.trace_decay = 0.9;
  c.count_bonus = 1.0;
  EXPECT_NE(drive_hash(c, 20000), drive_hash(a, 20000));
  EXPECT_EQ(drive_hash(c, 20000), drive_hash(c, 20000));
}

// Drives a learner with its own generator; copyable, so that two learners can be given the
// same future.
struct Driver {
  std::mt19937_64 g{9};
  StateId s = 0;
  std::vector<int> actions;
  void run(QLearner& q, int steps) {
    for (int t = 0; t < steps; ++t) {
      if (!q.has_state(s)) q.add_state(s, q.has_state(s - 1) ? s - 1 : kNoState);
      actions.push_back(q.act(s));
      q.observe_reward(g() % 20 == 0 ? 50.0 : -1.0);
      if (g() % 30 == 0) q.remove_state(static_cast<StateId>(g() % 40));
      s = static_cast<StateId>(g() % 40);
      if (g() % 25 == 0) q.end_episode(g() % 2 == 0, q.has_state(s) ? s : kNoState);
    }
  }
};

TEST(QLambda, SaveLoadMidRunContinuesBitForBitWithTracesAndCounts) {
  QLearnerParams p;
  p.epsilon = 0.2;
  p.trace_decay = 0.9;
  p.count_bonus = 0.5;
  QLearner q(p, 3);
  Driver d;
  d.run(q, 700);
  ASSERT_GT(q.n_active_traces(), 0);  // mid-episode, with live traces
  std::stringstream buf;
  q.save(buf);
  QLearner copy = QLearner::load(buf);
  EXPECT_EQ(copy.params().trace_decay, 0.9);
  EXPECT_EQ(copy.params().count_bonus, 0.5);
  EXPECT_EQ(copy.n_active_traces(), q.n_active_traces());
  Driver d2 = d;
  d.actions.clear();
  d2.actions.clear();
  d.run(q, 1500);
  d2.run(copy, 1500);
  EXPECT_EQ(d.actions, d2.actions);
  ASSERT_EQ(q.states(), copy.states());
  for (StateId s : q.states()) {
    EXPECT_EQ(q.q_values(s), copy.q_values(s));
    EXPECT_EQ(q.traces(s), copy.traces(s));
    EXPECT_EQ(q.update_counts(s), copy.update_counts(s));
  }
}

TEST(QLambda, OlderCheckpointFormatsAreRefusedWithAClearMessage) {
  // A version-1 header (before Q(lambda) and before the checksummed frame): refused by name.
  std::stringstream os;
  io::write_pod<std::uint32_t>(os, 8);
  os.write("QLEARNER", 8);
  io::write_pod<std::uint32_t>(os, 1);
  io::write_pod(os, 3);  // n_actions, and so on: never read
  try {
    (void)QLearner::load(os);
    FAIL() << "a version-1 checkpoint was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("QLEARNER checkpoint has format version 1; this build "
                                         "reads version 6 only"),
              std::string::npos)
        << e.what();
  }
}

TEST(QLambda, CorruptTracesAreRefused) {
  QLearner q(lam(0.5));
  add_chain(q, 1);
  std::stringstream buf;
  q.save(buf);
  // The row's traces follow its Q-values {0, 0, 1}: the first 1.0 in the payload is Q(0, 2)
  // (the parameters hold 0.5, 0.9, 0 and 0.5). Make the trace after it 2 (> 1), and seal the
  // frame again, so that the trace check itself (not the checksum) must refuse it.
  bool found = false;
  const std::string bytes = testing::reseal(buf.str(), "QLEARNER", 6, [&](std::string& payload) {
    const double one = 1.0;
    const auto at = payload.find(std::string(reinterpret_cast<const char*>(&one), sizeof one));
    found = at != std::string::npos;  // Q(0, 2) = 1, the last Q-value of the row
    if (!found) return;
    const double two = 2.0;
    payload.replace(at + sizeof(double), sizeof two,
                    std::string(reinterpret_cast<const char*>(&two), sizeof two));
  });
  ASSERT_TRUE(found);
  std::stringstream bad(bytes);
  try {
    (void)QLearner::load(bad);
    FAIL() << "a trace of 2 was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint corrupt: state"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gtsom_nav
