// Tests of the GTSOM network: each equation against values computed by hand, then the
// properties the network must have (growth to the data, removal, memory, determinism).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>

#include "gtsom_nav/gtsom.hpp"
#include "gtsom_test_util.hpp"

using gtsom_nav::Gtsom;
using gtsom_nav::GtsomParams;
using gtsom_nav::GtsomStep;
using gtsom_nav::StimulusMode;
using gtsom_nav::UnitId;

using gtsom_test::no_memory;
using gtsom_test::vec;

// Eq. 1: x̄(t) = 0.3 x + 0.7 x̄(t-1); y(t) = 0.7 (x̄(t) - x̄(t-1)) + 0.3 y(t-1), from zero.
TEST(GtsomMemory, StepResponseMatchesHandValues) {
  Gtsom g(1);
  const double xbar[] = {0.3, 0.51, 0.657};
  const double y[] = {0.21, 0.21, 0.1659};  // 0.7*0.3; 0.7*0.21 + 0.3*0.21; 0.7*0.147 + 0.063
  for (int t = 0; t < 3; ++t) {
    g.step(vec({1.0}));
    EXPECT_NEAR(g.memory_integrator()[0], xbar[t], 1e-12) << "t=" << t + 1;
    EXPECT_NEAR(g.memory_output()[0], y[t], 1e-12) << "t=" << t + 1;
    EXPECT_DOUBLE_EQ(g.last_input()[0], 1.0);  // z = [x, y]
    EXPECT_DOUBLE_EQ(g.last_input()[1], g.memory_output()[0]);
  }
  // The integrator converges to the input and the differentiator decays to zero.
  for (int t = 0; t < 200; ++t) g.step(vec({1.0}));
  EXPECT_NEAR(g.memory_integrator()[0], 1.0, 1e-12);
  EXPECT_NEAR(g.memory_output()[0], 0.0, 1e-12);
  g.reset_memory();
  EXPECT_EQ(g.memory_integrator()[0], 0.0);
  EXPECT_EQ(g.memory_output()[0], 0.0);
  EXPECT_EQ(g.n_units(), 2);  // units survive a memory reset
}

TEST(GtsomMemory, WithoutTemporalMemoryZIsTheInput) {
  Gtsom g(3, no_memory());
  EXPECT_EQ(g.weight_dim(), 3);
  g.step(vec({0.1, 0.2, 0.3}));
  EXPECT_TRUE(g.last_input().isApprox(vec({0.1, 0.2, 0.3})));
  EXPECT_EQ(Gtsom(3).weight_dim(), 6);
}

// The first two inputs seed two linked units; step 3 adapts with e_v = d/p (eq. 5) and
// habituates every unit with S = exp(-d) (eqs. 2, 3); step 4 uses the running max p.
TEST(GtsomEquations, AdaptationAndHabituationByHand) {
  Gtsom g(1, no_memory());
  GtsomStep s1 = g.step(vec({0.0}));
  EXPECT_EQ(s1.winner, 0);
  EXPECT_EQ(s1.inserted, 0);
  GtsomStep s2 = g.step(vec({1.0}));
  EXPECT_EQ(s2.inserted, 1);
  ASSERT_EQ(g.n_units(), 2);
  ASSERT_EQ(g.n_edges(), 1);

  GtsomStep s3 = g.step(vec({0.2}));
  EXPECT_EQ(s3.winner, 0);
  EXPECT_EQ(s3.second, 1);
  EXPECT_NEAR(s3.distance, 0.2, 1e-15);
  EXPECT_EQ(s3.inserted, -1);  // activity 0.82 < 0.9, but h_v = 1 is not < 0.7
  EXPECT_NEAR(g.max_distance_seen(), 0.2, 1e-15);
  // e_v = 0.2/0.2 = 1, h_v = 1: the winner lands on the input; e_n = 0.1.
  EXPECT_NEAR(g.weight(0)[0], 0.2, 1e-15);
  EXPECT_NEAR(g.weight(1)[0], 1.0 + 0.1 * (0.2 - 1.0), 1e-15);
  const Eigen::VectorXd h = g.habituation();
  EXPECT_NEAR(h[0], 1.0 - 0.002 * std::exp(-0.2), 1e-15);
  EXPECT_NEAR(h[1], 1.0 - 0.002 * std::exp(-0.8), 1e-15);

  // p stays 0.2, d = 0.1, so e_v = 0.5, scaled by h_v.
  const double h0 = h[0];
  g.step(vec({0.3}));
  EXPECT_NEAR(g.weight(0)[0], 0.2 + 0.5 * h0 * 0.1, 1e-15);
}

TEST(GtsomEquations, WinnerRateCapLimitsTheJump) {
  GtsomParams p = no_memory();
  p.max_winner_rate = 0.1;
  Gtsom g(1, p);
  g.step(vec({0.0}));
  g.step(vec({1.0}));
  g.step(vec({0.2}));  // uncapped e_v would be 1
  EXPECT_NEAR(g.weight(0)[0], 0.1 * 0.2, 1e-15);
  EXPECT_NEAR(g.weight(1)[0], 1.0 + 0.01 * (0.2 - 1.0), 1e-15);
}

// Habituation fixed point of eq. 2 under a constant stimulus S: h* = kappa / (kappa + gamma S).
TEST(GtsomEquations, HabituationFixedPoint) {
  for (double gamma : {1.0, 3.0}) {
    GtsomParams p = no_memory();
    p.tau = 0.05;
    p.gamma = gamma;
    p.kappa = 1.0;
    Gtsom g(1, p);
    g.step(vec({0.0}));
    g.step(vec({2.0}));
    for (int t = 0; t < 3000; ++t) g.step(vec({0.0}));
    ASSERT_EQ(g.n_units(), 2);
    const Eigen::VectorXd h = g.habituation();
    for (int i = 0; i < 2; ++i) {
      const double d = std::abs(g.weights()(i, 0) - 0.0);
      const double s = std::exp(-d);
      EXPECT_NEAR(h[i], 1.0 / (1.0 + gamma * s), 1e-9) << "unit " << i << " gamma " << gamma;
    }
    EXPECT_NEAR(h[g.index_of(0)], 1.0 / (1.0 + gamma), 1e-9);  // the winner sits on the input
  }
}

// The library's reading (the defaults): only the winner is stimulated, with S = 1 however far
// the input is, so it settles at kappa / (kappa + gamma) and the others recover towards 1.
TEST(GtsomEquations, WinnerOnlyStimulusByHand) {
  GtsomParams p;
  p.temporal_memory = false;
  ASSERT_EQ(p.stimulus, StimulusMode::winner_only);
  p.removal_min_age = 1000000;  // unit 1 never wins for 20k steps: keep it (see GtsomRemoval)
  Gtsom g(1, p);
  g.step(vec({0.0}));
  g.step(vec({5.0}));
  g.step(vec({0.4}));  // winner unit 0, far from the input: S = 1 all the same
  Eigen::VectorXd h = g.habituation();
  EXPECT_NEAR(h[0], 1.0 - 0.002 * 1.0 * 1.0, 1e-15);  // tau (kappa (1 - 1) - gamma 1 S)
  EXPECT_EQ(h[1], 1.0);                               // not stimulated, already at 1
  for (int t = 0; t < 20000; ++t) g.step(vec({0.0}));
  h = g.habituation();
  const double fixed = p.kappa / (p.kappa + p.gamma);
  EXPECT_NEAR(h[g.index_of(0)], fixed, 1e-9);
  EXPECT_EQ(h[g.index_of(1)], 1.0);
  // Input at unit 1: it fires (h = 1 - tau gamma), unit 0 recovers as h += tau kappa (1 - h).
  const double h0 = h[g.index_of(0)];
  const GtsomStep s = g.step(vec({5.0}));
  ASSERT_EQ(s.winner, 1);
  ASSERT_EQ(s.inserted, -1);
  h = g.habituation();
  EXPECT_NEAR(h[g.index_of(1)], 1.0 - 0.002 * 1.0, 1e-15);
  EXPECT_NEAR(h[g.index_of(0)], h0 + 0.002 * 0.1 * (1.0 - h0), 1e-15);
}

// The paper's literal parameters stay available by name.
TEST(GtsomParamsTest, PaperIsTheLiteralReading) {
  const GtsomParams p = GtsomParams::paper();
  EXPECT_EQ(p.stimulus, StimulusMode::all_units);
  EXPECT_EQ(p.kappa, 1.0);
  EXPECT_EQ(p.gamma, 1.0);
  EXPECT_EQ(p.tau, 0.002);
  EXPECT_EQ(p.activity_threshold, 0.9);
  EXPECT_EQ(p.habituation_threshold, 0.7);
  EXPECT_EQ(p.max_edge_age, 100);
  EXPECT_EQ(p.max_winner_rate, 1.0);
  EXPECT_EQ(p.neighbour_rate_divisor, 10.0);
  EXPECT_EQ(p.alpha, 0.70);
  EXPECT_EQ(p.beta, 0.30);
  EXPECT_EQ(p.removal_habituation, 0.99);
  EXPECT_EQ(p.removal_guard, gtsom_nav::RemovalGuard::once_habituated);
  EXPECT_FALSE(p.keep_last_edge);
  EXPECT_EQ(p.novelty_steps, 1);
  EXPECT_EQ(p.edge_aging, gtsom_nav::EdgeAging::every_win);
  EXPECT_NO_THROW(p.validate());
}

TEST(GtsomEquations, WinnerAndNeighboursStimulusLeavesOthersRecovering) {
  GtsomParams p = no_memory();
  p.stimulus = StimulusMode::winner_and_neighbours;
  Gtsom g(1, p);
  g.step(vec({0.0}));
  g.step(vec({1.0}));
  g.step(vec({0.2}));
  // Both units are linked, so both are stimulated, exactly as with AllUnits here.
  EXPECT_NEAR(g.habituation()[1], 1.0 - 0.002 * std::exp(-0.8), 1e-15);
}

// Eq. 6: a unit is inserted only when the activity is below a_T and the winner's habituation
// is below h_T; the new unit sits halfway between the winner and the input, linked to v and s,
// and the edge v-s goes.
TEST(GtsomEquations, InsertionNeedsBothThresholds) {
  GtsomParams p = no_memory();
  p.habituation_threshold = 1.0;  // any stimulated unit qualifies
  p.removal_habituation = 1.0;    // (and would count as habituated: no removal here)
  Gtsom g(1, p);
  g.step(vec({0.0}));
  g.step(vec({1.0}));
  EXPECT_EQ(g.step(vec({0.2})).inserted, -1);   // h_v = 1 (fresh): not below h_T
  EXPECT_EQ(g.step(vec({0.21})).inserted, -1);  // activity exp(-0.01) > 0.9
  const double w0 = g.weight(0)[0];
  const GtsomStep s = g.step(vec({0.5}));  // d_0 = 0.29 < d_1 = 0.42; activity 0.75 < 0.9, h_v < 1
  ASSERT_EQ(s.inserted, 2);
  EXPECT_EQ(s.winner, 0);
  EXPECT_NEAR(g.weight(2)[0], 0.5 * (w0 + 0.5), 1e-15);
  EXPECT_DOUBLE_EQ(g.weight(0)[0], w0);  // a step inserts or adapts, not both
  EXPECT_EQ(g.habituation()[g.index_of(2)], 1.0);
  const auto edges = g.edges();
  ASSERT_EQ(edges.endpoints.size(), 2u);
  EXPECT_EQ(edges.endpoints[0], std::make_pair(UnitId{0}, UnitId{2}));
  EXPECT_EQ(edges.endpoints[1], std::make_pair(UnitId{1}, UnitId{2}));

  // With the paper's h_T = 0.7 the same inputs insert nothing: h_v is still ~0.998.
  Gtsom paper(1, no_memory());
  paper.step(vec({0.0}));
  paper.step(vec({1.0}));
  for (double x : {0.2, 0.21, 0.6}) EXPECT_EQ(paper.step(vec({x})).inserted, -1) << x;
  EXPECT_EQ(paper.n_units(), 2);
}

// Units u0 = 0, u1 = 10 and u2 = 2.5 inserted between them. Presenting x = 4 makes u2 the
// winner and u0 the second, so the edge u2-u1 ages by one per step; it goes once its age
// passes I_max, and u1, left without edges, goes with it.
// novelty_steps = 2: an input past a_T inserts only if the step before was past it too; a
// step within a_T, or reset_memory, starts the count again; a checkpoint keeps it.
TEST(GtsomEquations, NoveltyStepsAsksForConsecutiveNovelInputs) {
  GtsomParams p = no_memory();
  p.habituation_threshold = 1.0;
  p.removal_habituation = 1.0;
  p.max_winner_rate = 1e-12;  // the units stay put: every step below sees the same distances
  p.novelty_steps = 2;
  Gtsom g(1, p);
  g.step(vec({0.0}));
  g.step(vec({1.0}));
  g.step(vec({0.0}));                           // h_0 < 1
  EXPECT_EQ(g.step(vec({0.5})).inserted, -1);   // novel (activity exp(-0.5) < 0.9): the first
  EXPECT_EQ(g.step(vec({0.05})).inserted, -1);  // within a_T: the run ends
  EXPECT_EQ(g.step(vec({0.4})).inserted, -1);   // the first again
  g.reset_memory();
  EXPECT_EQ(g.step(vec({0.4})).inserted, -1);  // the cut ended the run: the first again
  std::stringstream buf;
  g.save(buf);
  Gtsom h = Gtsom::load(buf);
  const GtsomStep s = g.step(vec({0.4}));  // the second in a row
  ASSERT_EQ(s.inserted, 2);
  EXPECT_EQ(s.winner, 0);
  EXPECT_NEAR(g.weight(2)[0], 0.5 * (g.weight(0)[0] + 0.4), 1e-12);
  EXPECT_EQ(h.step(vec({0.4})).inserted, 2);  // the loaded copy counted the same run

  GtsomParams one = p;
  one.novelty_steps = 1;
  Gtsom first(1, one);
  first.step(vec({0.0}));
  first.step(vec({1.0}));
  first.step(vec({0.0}));
  EXPECT_EQ(first.step(vec({0.5})).inserted, 2);  // the paper's: on the first novel step
}

// A fresh unit (h = 1) is never removed by habituation until it has once been habituated.
TEST(GtsomRemoval, GuardKeepsFreshUnits) {
  GtsomParams guarded = no_memory();
  guarded.habituation_threshold = 1.0;
  guarded.activity_threshold = 0.1;
  GtsomParams unguarded = guarded;
  unguarded.removal_guard = gtsom_nav::RemovalGuard::none;
  unguarded.habituation_threshold = 0.5;  // fresh units stay above h_T...
  guarded.habituation_threshold = 0.5;    // ...in both networks
  for (bool guard : {true, false}) {
    Gtsom g(1, guard ? guarded : unguarded);
    g.step(vec({0.0}));
    g.step(vec({10.0}));
    const GtsomStep s = g.step(vec({0.0}));  // u1 far away: h1 = 1 - 0.002 e^-10 > 0.99
    if (guard) {
      EXPECT_TRUE(s.removed.empty());
      EXPECT_EQ(g.n_units(), 2);
    } else {
      ASSERT_EQ(s.removed.size(), 1u);  // the obvious rule removes it at once
      EXPECT_EQ(s.removed[0], 1);
    }
  }
}

// The same input now, reached rising (0 -> 1) or falling (2 -> 1), gives z = (1, +0.21) or
// (1, -0.21): a network trained on both histories tells them apart; without memory it cannot.
TEST(GtsomMemory, HistoryDecidesTheWinner) {
  for (bool memory : {true, false}) {
    GtsomParams p;
    p.temporal_memory = memory;
    Gtsom g(1, p);
    for (int rep = 0; rep < 300; ++rep) {
      for (double level : {0.0, 1.0, 2.0, 1.0}) {
        for (int k = 0; k < 20; ++k) g.step(vec({level}));
      }
    }
    auto winner_after = [&](double from) {
      g.reset_memory();
      for (int k = 0; k < 40; ++k) g.step(vec({from}));
      return g.step(vec({1.0})).winner;
    };
    const UnitId rising = winner_after(0.0);
    const UnitId falling = winner_after(2.0);
    if (memory) {
      EXPECT_NE(rising, falling);
    } else {
      EXPECT_EQ(rising, falling);
    }
  }
}

namespace {
void expect_identical(const Gtsom& a, const Gtsom& b) {
  EXPECT_EQ(a.ids(), b.ids());
  EXPECT_TRUE(a.weights() == b.weights());
  EXPECT_TRUE(a.habituation() == b.habituation());
  EXPECT_EQ(a.edges().endpoints, b.edges().endpoints);
  EXPECT_EQ(a.edges().ages, b.edges().ages);
  EXPECT_TRUE(a.last_input() == b.last_input());
  EXPECT_EQ(a.max_distance_seen(), b.max_distance_seen());
}

Eigen::MatrixXd random_walk(int steps, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> step(0.0, 0.05);
  Eigen::MatrixXd x(16, steps);
  Eigen::VectorXd cur = Eigen::VectorXd::Constant(16, 0.5);
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < 16; ++i) cur[i] = std::clamp(cur[i] + step(rng), 0.0, 1.0);
    x.col(t) = cur;
  }
  return x;
}
}  // namespace

TEST(GtsomDeterminism, SameStreamTwiceGivesIdenticalNetworks) {
  const Eigen::MatrixXd xs = random_walk(5000, 3);
  // The defaults, and GNG's pruning (keep_last_edge off), under which units also go often.
  GtsomParams pruning;
  pruning.keep_last_edge = false;
  for (const GtsomParams& params : {GtsomParams{}, pruning}) {
    Gtsom a(16, params), b(16, params);
    int inserted = 0, removed = 0;
    for (int t = 0; t < xs.cols(); ++t) {
      const GtsomStep sa = a.step(xs.col(t)), sb = b.step(xs.col(t));
      EXPECT_EQ(sa.winner, sb.winner);
      EXPECT_EQ(sa.removed, sb.removed);
      inserted += sa.inserted >= 0;
      removed += static_cast<int>(sa.removed.size());
    }
    // Not a trivial run: the walk keeps moving, units come (and, pruning, go).
    EXPECT_GT(inserted, 10);
    if (!params.keep_last_edge) {
      EXPECT_GT(removed, 5);
    }
    expect_identical(a, b);
  }
}

TEST(GtsomCheckpoint, SavedAndLoadedNetworkContinuesBitForBit) {
  const Eigen::MatrixXd xs = random_walk(4000, 11);
  Gtsom a(16);
  for (int t = 0; t < 2000; ++t) a.step(xs.col(t));
  std::stringstream buf;
  a.save(buf);
  Gtsom b = Gtsom::load(buf);
  expect_identical(a, b);
  for (int t = 2000; t < 4000; ++t) EXPECT_EQ(a.step(xs.col(t)).winner, b.step(xs.col(t)).winner);
  expect_identical(a, b);
  // Equal networks write equal bytes.
  std::stringstream sa, sb;
  a.save(sa);
  b.save(sb);
  EXPECT_EQ(sa.str(), sb.str());
}

TEST(GtsomCheckpoint, CorruptOrForeignStreamIsRefused) {
  Gtsom a(4);
  for (int t = 0; t < 50; ++t) a.step(vec({0.1 * t, 0.0, 1.0, 0.5}));
  std::stringstream buf;
  a.save(buf);
  const std::string bytes = buf.str();
  std::istringstream truncated(bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(Gtsom::load(truncated), std::runtime_error);
  std::istringstream foreign("definitely not a network");
  EXPECT_THROW(Gtsom::load(foreign), std::runtime_error);
  std::string bumped = bytes;
  bumped[4 + 5] = 99;  // the version field after the tag
  std::istringstream future(bumped);
  EXPECT_THROW(Gtsom::load(future), std::runtime_error);
}

// Regression: the largest inputs step() takes, mixed with small ones, for thousands of steps,
// under the defaults and the literal reading with temporal memory on, leave every stored
// number finite (1e155 once left 64 NaN weights and an infinite max_distance_seen).
TEST(GtsomInput, ExtremeFiniteInputsKeepEveryStoredNumberFinite) {
  for (GtsomParams p : {GtsomParams{}, GtsomParams::paper()}) {
    p.temporal_memory = true;
    Gtsom g(3, p);
    const double big = Gtsom::kMaxAbsInput;
    for (int k = 0; k < 3000; ++k) {
      const double s = (k % 3 == 0) ? big : (k % 3 == 1 ? -big : 1e-300);
      const GtsomStep out = g.step(vec({s, (k % 5) * 0.1, k % 2 == 0 ? -s : 0.5}));
      ASSERT_TRUE(std::isfinite(out.distance)) << k;
    }
    EXPECT_TRUE(g.weights().allFinite());
    EXPECT_TRUE(g.habituation().allFinite());
    EXPECT_TRUE(g.memory_integrator().allFinite());
    EXPECT_TRUE(g.memory_output().allFinite());
    EXPECT_TRUE(std::isfinite(g.max_distance_seen()));
    std::stringstream buf;
    g.save(buf);
    EXPECT_NO_THROW((void)Gtsom::load(buf));
  }
}

TEST(GtsomInput, BadInputIsRefusedAndChangesNothing) {
  Gtsom g(3);
  g.step(vec({0.1, 0.2, 0.3}));
  g.step(vec({0.3, 0.2, 0.1}));
  const auto before = g.weights();
  const auto memory = g.memory_integrator();
  EXPECT_THROW(g.step(vec({0.1, 0.2})), std::invalid_argument);
  EXPECT_THROW(g.step(vec({0.1, NAN, 0.3})), std::invalid_argument);
  EXPECT_THROW(g.step(vec({0.1, INFINITY, 0.3})), std::invalid_argument);
  // Finite but so large that the squared distances would overflow (eq. 5 would give NaN).
  EXPECT_THROW(g.step(vec({1e155, 1e155, 1e155})), std::invalid_argument);
  EXPECT_THROW(g.step(vec({0.1, -1e101, 0.3})), std::invalid_argument);
  EXPECT_EQ(g.steps(), 2);
  EXPECT_TRUE(g.weights() == before);
  EXPECT_TRUE(g.memory_integrator() == memory);
}

TEST(GtsomParamsTest, BadParametersAreRefusedAtConstruction) {
  EXPECT_THROW(Gtsom(0), std::invalid_argument);
  auto refuses = [](auto mutate) {
    GtsomParams p;
    mutate(p);
    EXPECT_THROW(Gtsom(2, p), std::invalid_argument);
  };
  refuses([](GtsomParams& p) { p.activity_threshold = 0.0; });
  refuses([](GtsomParams& p) { p.activity_threshold = 1.5; });
  refuses([](GtsomParams& p) { p.habituation_threshold = -0.1; });
  refuses([](GtsomParams& p) { p.habituation_threshold = NAN; });
  refuses([](GtsomParams& p) { p.tau = -0.002; });
  refuses([](GtsomParams& p) { p.kappa = -1.0; });
  refuses([](GtsomParams& p) { p.gamma = -1.0; });
  refuses([](GtsomParams& p) { p.alpha = 1.0; });
  refuses([](GtsomParams& p) { p.beta = -0.3; });
  refuses([](GtsomParams& p) { p.max_edge_age = 0; });
  refuses([](GtsomParams& p) { p.max_winner_rate = 0.0; });
  refuses([](GtsomParams& p) { p.neighbour_rate_divisor = 0.5; });
  refuses([](GtsomParams& p) { p.novelty_steps = 0; });
  refuses([](GtsomParams& p) { p.max_units = 1; });
  refuses([](GtsomParams& p) { p.edge_aging = static_cast<gtsom_nav::EdgeAging>(7); });
  try {
    GtsomParams p;
    p.max_edge_age = 0;
    p.validate();
    FAIL() << "validate() accepted max_edge_age = 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_edge_age"), std::string::npos);
  }
}

// The two builds of the winner-search kernel agree bit for bit (so results do not depend on
// the CPU), and both equal a plain scalar sum in the same order.
#include "../../cpp/src/distance_kernel.hpp"

TEST(GtsomKernel, Sse2AndAvx2BuildsAgreeBitForBit) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int dim : {1, 2, 7, 32}) {
    for (int n : {1, 8, 13, 100}) {
      const long stride = ((n + 7) / 8) * 8;
      std::vector<double> w(static_cast<std::size_t>(stride * dim), 0.0), z(dim);
      for (int j = 0; j < dim; ++j) {
        z[j] = u(rng);
        for (int i = 0; i < n; ++i) w[j * stride + i] = u(rng);
      }
      std::vector<double> a(n), b(n);
      gtsom_nav::kernels::sse2::squared_distances(w.data(), stride, dim, z.data(), n, a.data());
      if (__builtin_cpu_supports("avx2")) {
        gtsom_nav::kernels::avx2::squared_distances(w.data(), stride, dim, z.data(), n, b.data());
        EXPECT_EQ(a, b) << "dim " << dim << " n " << n;
      }
      for (int i = 0; i < n; ++i) {
        double even = 0.0, odd = 0.0;
        for (int j = 0; j < dim; ++j) {
          const double d = w[j * stride + i] - z[j];
          (j % 2 == 0 ? even : odd) += d * d;
        }
        EXPECT_EQ(a[i], even + odd);
      }
    }
  }
}

// The stimulus exp(-d) of the kernels is within 2 ulp of std::exp over the range that matters,
// and the all-units habituation kernel agrees bit for bit between its builds.
TEST(GtsomKernel, ExpMatchesStdExpAndHabituationBuildsAgree) {
  for (double d = 0.0; d < 40.0; d += 0.0137) {
    const double ours = gtsom_nav::kernels::exp_neg(d), ref = std::exp(-d);
    EXPECT_LE(std::abs(ours - ref), 2.0 * std::abs(std::nextafter(ref, 0.0) - ref)) << d;
  }
  EXPECT_EQ(gtsom_nav::kernels::exp_neg(0.0), 1.0);
  EXPECT_GT(gtsom_nav::kernels::exp_neg(1e9), 0.0);  // clamped at exp(-708), no NaN
  EXPECT_LT(gtsom_nav::kernels::exp_neg(1e9), 1e-300);

  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 9.0), hu(0.3, 1.0);
  for (int n : {1, 3, 4, 37}) {
    std::vector<double> q(n), h(n), low(n);
    for (int i = 0; i < n; ++i) q[i] = u(rng), h[i] = hu(rng), low[i] = hu(rng);
    std::vector<double> h2 = h, low2 = low, h3 = h;
    gtsom_nav::kernels::sse2::habituate_all(q.data(), n, 0.002, 1.0, 1.0, h.data(), low.data());
    if (__builtin_cpu_supports("avx2")) {
      gtsom_nav::kernels::avx2::habituate_all(q.data(), n, 0.002, 1.0, 1.0, h2.data(), low2.data());
      EXPECT_EQ(h, h2);
      EXPECT_EQ(low, low2);
    }
    for (int i = 0; i < n; ++i) {  // eq. 2 with eq. 3 by hand
      const double s = std::exp(-std::sqrt(q[i]));
      EXPECT_NEAR(h[i], h3[i] + 0.002 * ((1.0 - h3[i]) - h3[i] * s), 1e-16);
      EXPECT_LE(low[i], h[i]);
    }
  }
}
