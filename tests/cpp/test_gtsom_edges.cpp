// Tests of the GTSOM's graph: edges past I_max go and take an isolated unit with them, the
// last-edge exception, and when the winner's edges age (edge_aging), against values by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>
#include <vector>

#include "gtsom_nav/gtsom.hpp"
#include "gtsom_test_util.hpp"

using gtsom_nav::Gtsom;
using gtsom_nav::GtsomParams;
using gtsom_nav::GtsomStep;
using gtsom_nav::UnitId;

using gtsom_test::no_memory;
using gtsom_test::vec;

TEST(GtsomEquations, EdgeRemovedOncePastMaxAgeAndIsolatedUnitRemoved) {
  GtsomParams p = no_memory();
  p.habituation_threshold = 1.0;
  p.activity_threshold = 0.1;   // insert only for d > 2.3
  p.max_winner_rate = 1e-12;    // keep the units where they are
  p.removal_habituation = 1.0;  // no removal by habituation in this test
  p.max_edge_age = 3;
  Gtsom g(1, p);
  g.step(vec({0.0}));
  g.step(vec({10.0}));
  g.step(vec({0.0}));                         // habituate u0
  ASSERT_EQ(g.step(vec({5.0})).inserted, 2);  // tie 5 = 5: the lower index wins
  EXPECT_NEAR(g.weight(2)[0], 2.5, 1e-9);
  for (int k = 1; k <= 3; ++k) {
    const GtsomStep s = g.step(vec({4.0}));
    EXPECT_EQ(s.winner, 2);
    EXPECT_EQ(s.second, 0);
    EXPECT_TRUE(s.removed.empty());
    const auto edges = g.edges();
    ASSERT_EQ(edges.endpoints.size(), 2u);
    EXPECT_EQ(edges.endpoints[1], std::make_pair(UnitId{1}, UnitId{2}));
    EXPECT_EQ(edges.ages[1], k);
    EXPECT_EQ(edges.ages[0], 0);  // u0-u2 is reset every step
  }
  const GtsomStep s = g.step(vec({4.0}));  // age 4 > I_max = 3
  ASSERT_EQ(s.removed.size(), 1u);
  EXPECT_EQ(s.removed[0], 1);
  EXPECT_FALSE(g.has_unit(1));
  EXPECT_EQ(g.n_units(), 2);
  EXPECT_THROW(g.index_of(1), std::out_of_range);
  // Ids are stable: the survivors keep theirs and their weights.
  EXPECT_NEAR(g.weight(0)[0], 0.0, 1e-9);
  EXPECT_NEAR(g.weight(2)[0], 2.5, 1e-9);
}

// The same network with keep_last_edge: the edge u2-u1 is u1's only one, so it outlives
// I_max (its age keeps counting) and u1 stays until habituation calls it unused; an edge that
// is not an end's last one still goes.
TEST(GtsomEquations, KeepLastEdgeSparesAUnitsOnlyEdge) {
  GtsomParams p = no_memory();
  p.habituation_threshold = 1.0;
  p.activity_threshold = 0.1;
  p.max_winner_rate = 1e-12;
  p.removal_habituation = 1.0;
  p.max_edge_age = 3;
  p.keep_last_edge = true;
  Gtsom g(1, p);
  g.step(vec({0.0}));
  g.step(vec({10.0}));
  g.step(vec({0.0}));
  ASSERT_EQ(g.step(vec({5.0})).inserted, 2);
  for (int k = 1; k <= 6; ++k) {
    const GtsomStep s = g.step(vec({4.0}));
    EXPECT_TRUE(s.removed.empty()) << k;
    const auto edges = g.edges();
    ASSERT_EQ(edges.endpoints.size(), 2u);
    EXPECT_EQ(edges.endpoints[1], std::make_pair(UnitId{1}, UnitId{2}));
    EXPECT_EQ(edges.ages[1], k);
  }
  EXPECT_TRUE(g.has_unit(1));
  // u1 wins (x = 9) and links to u2 again (age 0): the edge is refreshed, not duplicated.
  const GtsomStep back = g.step(vec({9.0}));
  EXPECT_EQ(back.winner, 1);
  EXPECT_EQ(g.edges().ages[1], 0);

  // An insertion still takes the edge v-s away (eq. 6): winner u1 (h < 1), second u2; the new
  // u3 links to both, and u1 keeps only its edge to u3.
  ASSERT_EQ(g.step(vec({20.0})).inserted, 3);
  ASSERT_EQ(g.neighbours(1).size(), 1u);
  EXPECT_EQ(g.neighbours(1)[0], 3);
}

// edge_aging = novel_win: the same network, capped at its three units so that no step
// inserts. Familiar inputs (activity within a_T) age no edge, however many; novel ones age the
// winner's edges as every win does by default, and the edge past I_max goes with its unit.
TEST(GtsomEquations, NovelWinAgingAgesEdgesOnlyAtNovelWins) {
  GtsomParams p = no_memory();
  p.habituation_threshold = 1.0;
  p.activity_threshold = 0.1;  // novel for d > ln 10 = 2.303
  p.max_winner_rate = 1e-12;
  p.removal_habituation = 1.0;
  p.max_edge_age = 3;
  p.max_units = 3;
  p.edge_aging = gtsom_nav::EdgeAging::novel_win;
  Gtsom g(1, p);
  g.step(vec({0.0}));
  g.step(vec({10.0}));
  g.step(vec({0.0}));
  ASSERT_EQ(g.step(vec({5.0})).inserted, 2);
  for (int k = 1; k <= 10; ++k) {  // d = 1.5 from u2: familiar
    const GtsomStep s = g.step(vec({4.0}));
    ASSERT_EQ(s.winner, 2);
    EXPECT_TRUE(s.removed.empty()) << k;
    EXPECT_EQ(g.edges().ages[1], 0) << k;  // u1-u2 does not age
  }
  for (int k = 1; k <= 3; ++k) {  // d = 2.4 from u2: novel (exp(-2.4) = 0.091 < 0.1)
    const GtsomStep s = g.step(vec({4.9}));
    ASSERT_EQ(s.winner, 2);
    ASSERT_EQ(s.inserted, -1);  // at max_units
    EXPECT_TRUE(s.removed.empty()) << k;
    EXPECT_EQ(g.edges().endpoints[1], std::make_pair(UnitId{1}, UnitId{2}));
    EXPECT_EQ(g.edges().ages[1], k);
  }
  std::stringstream buf;
  g.save(buf);
  Gtsom h = Gtsom::load(buf);
  EXPECT_EQ(h.params().edge_aging, gtsom_nav::EdgeAging::novel_win);
  const GtsomStep s = g.step(vec({4.9}));  // age 4 > I_max = 3
  ASSERT_EQ(s.removed.size(), 1u);
  EXPECT_EQ(s.removed[0], 1);
  EXPECT_EQ(h.step(vec({4.9})).removed, s.removed);  // the loaded copy ages alike
}

namespace {

// The component of `id` by a breadth-first walk over edges(): computed here from scratch, not
// through the network's own component code.
std::vector<UnitId> component_by_hand(const Gtsom& g, UnitId id) {
  const auto edges = g.edges();
  std::vector<UnitId> out{id};
  for (std::size_t k = 0; k < out.size(); ++k) {
    for (const auto& [a, b] : edges.endpoints) {
      const UnitId other = a == out[k] ? b : (b == out[k] ? a : -1);
      if (other >= 0 && std::find(out.begin(), out.end(), other) == out.end()) out.push_back(other);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

// group_of keeps the components between changes of the graph: on a network that inserts,
// connects, ages out and removes units all the time, it answers after every step as a walk
// over the current edges does, for the winner and for every unit, and a loaded copy (which
// starts without the kept components) answers alike.
TEST(GtsomGroups, GroupOfFollowsEveryChangeOfTheGraph) {
  GtsomParams p = no_memory();
  p.max_edge_age = 4;             // edges age out often: groups split, isolated units go
  p.habituation_threshold = 1.0;  // a far input always makes a unit
  p.activity_threshold = 0.5;     // far: beyond ln 2 of the winner
  p.removal_habituation = 1.0;    // units go by isolation only
  Gtsom g(2, p);
  std::mt19937_64 rng(20261225);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int changes = 0;
  std::size_t groups_before = 0;
  for (int t = 0; t < 1500; ++t) {
    const GtsomStep s = g.step(vec({u(rng), u(rng)}));
    changes += s.inserted >= 0 || !s.removed.empty();
    ASSERT_EQ(g.group_of(s.winner), component_by_hand(g, s.winner)) << "step " << t;
    if (t % 50 == 0) {
      for (UnitId id : g.ids()) ASSERT_EQ(g.group_of(id), component_by_hand(g, id));
      groups_before = std::max(groups_before, g.groups().size());
    }
    if (t == 700) {
      std::stringstream ss;
      g.save(ss);
      Gtsom h = Gtsom::load(ss);
      for (UnitId id : g.ids()) ASSERT_EQ(h.group_of(id), g.group_of(id));
      g = std::move(h);
    }
  }
  EXPECT_GT(changes, 50);        // the graph did change, often
  EXPECT_GT(groups_before, 1u);  // and had several groups at times
}
