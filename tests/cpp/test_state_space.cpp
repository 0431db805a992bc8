// State identification (state_space.hpp): GTSOM unit x anchor, and the fixed grid.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gtsom_nav/state_space.hpp"

namespace gtsom_nav {
namespace {

constexpr double kPi = 3.14159265358979323846;

StateQuery at(UnitId unit, double x, double y, double theta = 0.0) {
  return StateQuery{unit, Pose2D{x, y, theta}, {}};
}

TEST(StateSpaceParams, DefaultsAreThePapersReading) {
  const StateSpaceParams p;
  EXPECT_EQ(p.kind, StateSpaceKind::gtsom);
  EXPECT_DOUBLE_EQ(p.radius, 0.40);
  EXPECT_EQ(p.anchor, AnchorMode::position);
  EXPECT_FALSE(p.inherit_values);
  EXPECT_NO_THROW(p.validate());
}

TEST(StateSpaceParams, ValidateNamesTheField) {
  auto message_of = [](StateSpaceParams p) {
    try {
      p.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  StateSpaceParams p;
  p.radius = 0.0;
  EXPECT_NE(message_of(p).find("StateSpaceParams.radius"), std::string::npos);
  p = {};
  p.radius = std::nan("");
  EXPECT_NE(message_of(p).find("radius"), std::string::npos);
  p = {};
  p.heading_tolerance = 4.0;
  EXPECT_NE(message_of(p).find("heading_tolerance"), std::string::npos);
  p = {};
  p.heading_bins = 0;
  EXPECT_NE(message_of(p).find("heading_bins"), std::string::npos);
  p = {};
  p.inherit_radius = -0.1;
  EXPECT_NE(message_of(p).find("inherit_radius"), std::string::npos);
  p = {};
  p.cell_size = -1.0;
  EXPECT_THROW(GridStateSpace{p}, std::invalid_argument);
  EXPECT_THROW(make_state_space(p), std::invalid_argument);
}

TEST(GtsomStateSpace, SameUnitWithinRadiusIsTheSameState) {
  GtsomStateSpace space;  // R = 0.40 m
  const auto first = space.identify(at(3, 1.0, 2.0));
  EXPECT_TRUE(first.is_new);
  EXPECT_EQ(first.state, 0);
  EXPECT_EQ(first.inherit_from, kNoState);
  const auto again = space.identify(at(3, 1.0 + 0.39, 2.0));
  EXPECT_FALSE(again.is_new);
  EXPECT_EQ(again.state, first.state);
  EXPECT_EQ(again.inherit_from, kNoState);
  // Anchors do not move: a pose 0.39 m the other way is within R of the anchor too.
  EXPECT_EQ(space.identify(at(3, 1.0, 2.0 - 0.39)).state, first.state);
  EXPECT_EQ(space.n_states(), 1);
}

TEST(GtsomStateSpace, BeyondRadiusIsANewStateAnchoredThere) {
  GtsomStateSpace space;
  const auto a = space.identify(at(0, 0.0, 0.0));
  const auto b = space.identify(at(0, 0.41, 0.0));
  EXPECT_TRUE(b.is_new);
  EXPECT_NE(b.state, a.state);
  EXPECT_EQ(space.n_states(), 2);
  const StateInfo info = space.state_info(b.state);
  EXPECT_EQ(info.unit, 0);
  EXPECT_DOUBLE_EQ(info.anchor.x, 0.41);
  // Between the two anchors, the nearer one wins.
  EXPECT_EQ(space.identify(at(0, 0.30, 0.0)).state, b.state);
  EXPECT_EQ(space.identify(at(0, 0.10, 0.0)).state, a.state);
}

TEST(GtsomStateSpace, DifferentUnitsNeverShareAState) {
  GtsomStateSpace space;
  const auto a = space.identify(at(1, 0.0, 0.0));
  const auto b = space.identify(at(2, 0.0, 0.0));
  EXPECT_TRUE(b.is_new);
  EXPECT_NE(a.state, b.state);
  EXPECT_EQ(space.state_info(b.state).unit, 2);
  EXPECT_EQ(space.n_units(), 2);
}

TEST(GtsomStateSpace, PositionAnchorIgnoresHeading) {
  GtsomStateSpace space;
  const auto a = space.identify(at(0, 0.0, 0.0, 0.0));
  EXPECT_EQ(space.identify(at(0, 0.0, 0.0, kPi)).state, a.state);
}

TEST(GtsomStateSpace, HeadingAnchorSeparatesHeadingsBeyondTheTolerance) {
  StateSpaceParams p;
  p.anchor = AnchorMode::position_heading;  // tolerance pi/4
  GtsomStateSpace space(p);
  const auto east = space.identify(at(0, 0.0, 0.0, 0.0));
  const auto west = space.identify(at(0, 0.0, 0.0, kPi));
  EXPECT_TRUE(west.is_new);
  EXPECT_NE(east.state, west.state);
  // Within the tolerance, across the +-pi seam too.
  EXPECT_EQ(space.identify(at(0, 0.1, 0.0, 0.7)).state, east.state);
  EXPECT_EQ(space.identify(at(0, 0.0, 0.1, -kPi + 0.2)).state, west.state);
  EXPECT_EQ(space.identify(at(0, 0.0, 0.0, 3.0 * kPi)).state, west.state);  // unwrapped input
  // North is a third state.
  EXPECT_TRUE(space.identify(at(0, 0.0, 0.0, kPi / 2)).is_new);
  EXPECT_EQ(space.n_states(), 3);
}

TEST(GtsomStateSpace, RemoveUnitDropsItsStatesOnly) {
  GtsomStateSpace space;
  const auto a0 = space.identify(at(5, 0.0, 0.0));
  const auto a1 = space.identify(at(5, 2.0, 0.0));
  const auto b0 = space.identify(at(6, 0.0, 0.0));
  const std::vector<StateId> removed = space.remove_unit(5);
  EXPECT_EQ(removed, (std::vector<StateId>{a0.state, a1.state}));
  EXPECT_FALSE(space.has_state(a0.state));
  EXPECT_FALSE(space.has_state(a1.state));
  EXPECT_TRUE(space.has_state(b0.state));
  EXPECT_EQ(space.n_states(), 1);
  EXPECT_THROW(space.state_info(a0.state), std::out_of_range);
  EXPECT_TRUE(space.remove_unit(5).empty());   // already gone
  EXPECT_TRUE(space.remove_unit(42).empty());  // never won
  // Ids are never reused: the unit's next state (if its id came back) gets a fresh one.
  const auto again = space.identify(at(5, 0.0, 0.0));
  EXPECT_TRUE(again.is_new);
  EXPECT_EQ(again.state, 3);
  EXPECT_EQ(space.n_created(), 4);
}

TEST(GtsomStateSpace, InheritanceNamesTheNearestStateOfAnyUnitWithinTheRadius) {
  StateSpaceParams p;
  p.inherit_values = true;
  p.inherit_radius = 0.40;
  GtsomStateSpace space(p);
  const auto far = space.identify(at(1, 0.35, 0.0));
  const auto near = space.identify(at(2, -0.20, 0.0));
  const auto fresh = space.identify(at(3, 0.0, 0.0));
  EXPECT_TRUE(fresh.is_new);
  EXPECT_EQ(fresh.inherit_from, near.state);
  (void)far;
  // Nothing within the radius: nothing to inherit.
  EXPECT_EQ(space.identify(at(3, 5.0, 5.0)).inherit_from, kNoState);
  // An existing state never reports inheritance.
  EXPECT_EQ(space.identify(at(3, 0.0, 0.0)).inherit_from, kNoState);
}

TEST(GtsomStateSpace, InheritanceRespectsTheHeadingAnchorAndIsOffByDefault) {
  StateSpaceParams p;
  p.anchor = AnchorMode::position_heading;
  p.inherit_values = true;
  GtsomStateSpace space(p);
  space.identify(at(1, 0.0, 0.0, kPi));  // facing west
  const auto east = space.identify(at(1, 0.3, 0.0, 0.0));
  EXPECT_EQ(east.inherit_from, kNoState);  // only the west-facing state is near
  EXPECT_EQ(space.identify(at(2, 0.0, 0.0, 0.1)).inherit_from, east.state);

  GtsomStateSpace plain;  // inherit_values = false
  plain.identify(at(1, 0.0, 0.0));
  EXPECT_EQ(plain.identify(at(2, 0.0, 0.0)).inherit_from, kNoState);
}

// Units 1 and 2 form one group, unit 3 another; the nearest state to (0, 0) belongs to unit 3.
TEST(GtsomStateSpace, InheritScopeLimitsWhoseStatesAreCandidates) {
  StateSpaceParams p;
  p.inherit_values = true;
  p.inherit_radius = 0.60;
  const std::vector<UnitId> group12 = {1, 2};
  const std::vector<UnitId> group3 = {3};
  auto query = [](UnitId unit, double x, const std::vector<UnitId>& group) {
    return StateQuery{unit, Pose2D{x, 0.0, 0.0}, group};
  };
  for (InheritScope scope : {InheritScope::any_unit, InheritScope::same_group,
                             InheritScope::same_unit, InheritScope::same_unit_first}) {
    p.inherit_scope = scope;
    GtsomStateSpace space(p);
    const StateId of_unit1 = space.identify(query(1, 0.55, group12)).state;   // 0.55 m away
    const StateId of_unit2 = space.identify(query(2, -0.45, group12)).state;  // 0.45 m away
    const StateId of_unit3 = space.identify(query(3, 0.10, group3)).state;    // 0.10 m away
    // A new state of unit 1 at (0, 0): unit 1's own state at 0.55 m is beyond R = 0.40, so the
    // state is new, and what it inherits depends on the scope alone.
    const StateObservation fresh = space.identify(query(1, 0.0, group12));
    ASSERT_TRUE(fresh.is_new);
    switch (scope) {
      case InheritScope::any_unit:
        EXPECT_EQ(fresh.inherit_from, of_unit3);  // the nearest of all
        break;
      case InheritScope::same_group:
        EXPECT_EQ(fresh.inherit_from, of_unit2);  // unit 3 is in another group
        break;
      case InheritScope::same_unit:
        EXPECT_EQ(fresh.inherit_from, of_unit1);  // only the winner's own states
        break;
      case InheritScope::same_unit_first:
        EXPECT_EQ(fresh.inherit_from, of_unit1);  // its own, though unit 2's is nearer
        break;
    }
  }
}

TEST(GtsomStateSpace, SameUnitFirstFallsBackToTheGroupsNearest) {
  StateSpaceParams p;
  p.inherit_values = true;
  p.inherit_radius = 0.6;
  p.inherit_scope = InheritScope::same_unit_first;
  GtsomStateSpace space(p);
  const std::vector<UnitId> group12{1, 2}, group3{3};
  auto query = [](UnitId unit, double x, const std::vector<UnitId>& group) {
    return StateQuery{unit, Pose2D{x, 0.0, 0.0}, group};
  };
  const StateId of_unit2 = space.identify(query(2, -0.45, group12)).state;
  space.identify(query(3, 0.10, group3));  // nearer, but of another group
  const StateId far_of_unit1 = space.identify(query(1, 5.0, group12)).state;
  // Unit 1 has a state, but not within inherit_radius: the group's nearest, unit 2's.
  const StateObservation fresh = space.identify(query(1, 0.0, group12));
  ASSERT_TRUE(fresh.is_new);
  EXPECT_EQ(fresh.inherit_from, of_unit2);
  EXPECT_NE(fresh.inherit_from, far_of_unit1);
  // It needs the group, like same_group.
  EXPECT_TRUE(needs_winner_group(p));
  EXPECT_THROW(space.identify(StateQuery{4, Pose2D{0.0, 0.0, 0.0}, {1, 2}}), std::invalid_argument);
}

TEST(StateSpaces, FrontierMarksANewStateAtAPlaceNoStateCovers) {
  StateSpaceParams p;
  p.inherit_values = true;
  p.inherit_radius = 0.6;
  p.frontier_optimism = true;
  GtsomStateSpace space(p);
  const StateObservation first = space.identify(at(1, 0.0, 0.0));
  EXPECT_TRUE(first.is_new);
  EXPECT_TRUE(first.frontier);  // nothing anywhere yet
  // Unit 2 at 0.3 m: within R = 0.4 of unit 1's state, a known place.
  const StateObservation known = space.identify(at(2, 0.3, 0.0));
  EXPECT_TRUE(known.is_new);
  EXPECT_FALSE(known.frontier);
  EXPECT_EQ(known.inherit_from, first.state);
  // Unit 1 at 0.5 m: its own state is 0.5 m away (a new state), unit 2's 0.2 m (within R):
  // a known place, not a frontier.
  EXPECT_FALSE(space.identify(at(1, 0.5, 0.0)).frontier);
  // 0.95 m: 0.45 m from the nearest state (at 0.5): a frontier, inheriting from it (0.6 m).
  const StateObservation ahead = space.identify(at(1, 0.95, 0.0));
  EXPECT_TRUE(ahead.is_new);
  EXPECT_TRUE(ahead.frontier);
  EXPECT_NE(ahead.inherit_from, kNoState);
  // An existing state is never a frontier; off, no new state is one.
  EXPECT_FALSE(space.identify(at(1, 0.95, 0.0)).frontier);
  StateSpaceParams off = p;
  off.frontier_optimism = false;
  GtsomStateSpace plain(off);
  EXPECT_FALSE(plain.identify(at(1, 0.0, 0.0)).frontier);
  // Every new grid cell is a place of its own (with the option on).
  GridStateSpace grid(p);
  EXPECT_TRUE(grid.identify(at(1, 0.0, 0.0)).frontier);
  EXPECT_FALSE(grid.identify(at(2, 0.01, 0.0)).frontier);  // the same cell: not new
  // The option survives a checkpoint.
  std::stringstream buf;
  space.save(buf);
  EXPECT_TRUE(load_state_space(buf)->params().frontier_optimism);
}

TEST(GtsomStateSpace, SameGroupScopeRequiresTheWinnersGroupAndChangesNothingWithoutIt) {
  StateSpaceParams p;
  p.inherit_values = true;
  p.inherit_scope = InheritScope::same_group;
  GtsomStateSpace space(p);
  try {
    space.identify(StateQuery{4, Pose2D{0.0, 0.0, 0.0}, {1, 2}});  // 4 is not in {1, 2}
    FAIL() << "a group without the winner was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("winner_group"), std::string::npos) << e.what();
  }
  EXPECT_EQ(space.n_states(), 0);
  EXPECT_EQ(space.n_created(), 0);
  // Without inheritance the group is never read.
  GtsomStateSpace plain;
  EXPECT_TRUE(plain.identify(at(4, 0.0, 0.0)).is_new);
}

TEST(GtsomStateSpace, ShareInGroupReusesTheNearestStateOfTheGroupWithinTheRadius) {
  StateSpaceParams p;
  p.share_in_group = true;
  p.anchor = AnchorMode::position_heading;
  const std::vector<UnitId> group12 = {1, 2, 5};
  const std::vector<UnitId> group3 = {3};
  auto query = [](UnitId unit, double x, const std::vector<UnitId>& group, double th = 0.0) {
    return StateQuery{unit, Pose2D{x, 0.0, th}, group};
  };
  GtsomStateSpace space(p);
  const StateId far1 = space.identify(query(1, 0.35, group12)).state;    // 0.35 m from 0
  const StateId near2 = space.identify(query(2, -0.30, group12)).state;  // 0.30 m from 0
  const StateId of3 = space.identify(query(3, 0.05, group3)).state;      // another group
  EXPECT_EQ(space.n_states(), 3);
  // Unit 5 has no state: at x = 0 it takes the group's nearest within R (unit 2's at 0.30 m),
  // not unit 3's nearer one of another group, and makes none.
  const StateObservation shared = space.identify(query(5, 0.0, group12));
  EXPECT_FALSE(shared.is_new);
  EXPECT_EQ(shared.state, near2);
  EXPECT_EQ(space.n_states(), 3);
  EXPECT_EQ(space.state_info(near2).unit, 2);  // it stays its creator's
  // Beyond R of every state of the group, or facing another way: a new state of unit 5.
  EXPECT_TRUE(space.identify(query(5, 0.80, group12)).is_new);
  EXPECT_TRUE(space.identify(query(5, 0.0, group12, kPi / 2)).is_new);
  // The winner's own state within R comes first, even when another unit's is nearer.
  EXPECT_EQ(space.identify(query(1, 0.0, group12)).state, far1);
  // Removing the creator removes the shared state: unit 5 then gets unit 1's.
  space.remove_unit(2);
  EXPECT_FALSE(space.has_state(near2));
  EXPECT_TRUE(space.has_state(of3));
  EXPECT_EQ(space.identify(query(5, 0.0, group12)).state, far1);
  // Without share_in_group each unit keeps its own states (the paper).
  GtsomStateSpace own;
  own.identify(query(1, 0.0, group12));
  EXPECT_TRUE(own.identify(query(2, 0.0, group12)).is_new);
}

TEST(GtsomStateSpace, ShareInGroupNeedsTheWinnersGroupAndKeepsItThroughACheckpoint) {
  StateSpaceParams p;
  p.share_in_group = true;
  EXPECT_TRUE(needs_winner_group(p));
  GtsomStateSpace space(p);
  EXPECT_THROW(space.identify(at(4, 0.0, 0.0)), std::invalid_argument);  // no group given
  EXPECT_EQ(space.n_states(), 0);
  space.identify(StateQuery{4, Pose2D{0.0, 0.0, 0.0}, {4, 6}});
  std::stringstream buf;
  space.save(buf);
  const auto loaded = load_state_space(buf);
  EXPECT_TRUE(loaded->params().share_in_group);
  EXPECT_EQ(loaded->identify(StateQuery{6, Pose2D{0.1, 0.0, 0.0}, {4, 6}}).state, 0);
  // The grid ignores the group; without sharing or same-group inheritance nobody reads it.
  StateSpaceParams grid = p;
  grid.kind = StateSpaceKind::grid;
  EXPECT_FALSE(needs_winner_group(grid));
  EXPECT_FALSE(needs_winner_group(StateSpaceParams{}));
}

TEST(GtsomStateSpace, ForgetIdleDropsTheStatesNotReturnedForForgetAfterCalls) {
  StateSpaceParams p;
  p.forget_after = 3;
  GtsomStateSpace space(p);
  const StateId a = space.identify(at(1, 0.0, 0.0)).state;      // call 1
  const StateId b = space.identify(at(2, 5.0, 0.0)).state;      // call 2
  for (int k = 0; k < 3; ++k) space.identify(at(2, 5.0, 0.0));  // calls 3-5: b again
  // a was last returned by call 1: idle 4 > 3; b by call 5: idle 0.
  EXPECT_EQ(space.forget_idle(), std::vector<StateId>{a});
  EXPECT_FALSE(space.has_state(a));
  EXPECT_TRUE(space.has_state(b));
  EXPECT_EQ(space.n_units(), 1);  // unit 1 owns nothing now
  EXPECT_TRUE(space.forget_idle().empty());
  // At exactly forget_after calls idle a state stays; one more and it goes.
  for (int k = 0; k < 3; ++k) space.identify(at(3, 9.0, 0.0));
  EXPECT_TRUE(space.forget_idle().empty());
  space.identify(at(3, 9.0, 0.0));
  EXPECT_EQ(space.forget_idle(), std::vector<StateId>{b});
  // Off (0, the paper): nothing is ever forgotten.
  GtsomStateSpace keep;
  keep.identify(at(1, 0.0, 0.0));
  for (int k = 0; k < 100; ++k) keep.identify(at(2, 5.0, 0.0));
  EXPECT_TRUE(keep.forget_idle().empty());
  EXPECT_EQ(keep.n_states(), 2);
  p.forget_after = -1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(GtsomStateSpace, ForgetClockAndLastUsesSurviveACheckpoint) {
  StateSpaceParams p;
  p.forget_after = 2;
  p.share_in_group = true;
  GtsomStateSpace space(p);
  space.identify(StateQuery{1, Pose2D{0.0, 0.0, 0.0}, {1, 2}});  // state 0, call 1
  space.identify(StateQuery{2, Pose2D{4.0, 0.0, 0.0}, {1, 2}});  // state 1, call 2
  space.identify(StateQuery{2, Pose2D{0.1, 0.0, 0.0}, {1, 2}});  // shares state 0: call 3
  std::stringstream buf;
  space.save(buf);
  const auto loaded = load_state_space(buf);
  for (StateSpace* s : {static_cast<StateSpace*>(&space), loaded.get()}) {
    s->identify(StateQuery{2, Pose2D{9.0, 0.0, 0.0}, {1, 2}});  // state 2, call 4
    s->identify(StateQuery{2, Pose2D{9.0, 0.0, 0.0}, {1, 2}});  // call 5
    // state 1 (call 2) is 3 calls idle; state 0, refreshed by the sharing call 3, only 2
    EXPECT_EQ(s->forget_idle(), std::vector<StateId>{1});
  }
}

TEST(GtsomStateSpace, InheritScopeSurvivesACheckpoint) {
  StateSpaceParams p;
  p.inherit_values = true;
  p.inherit_scope = InheritScope::same_unit;
  GtsomStateSpace space(p);
  space.identify(at(1, 0.0, 0.0));
  std::stringstream buf;
  space.save(buf);
  const auto loaded = load_state_space(buf);
  EXPECT_EQ(loaded->params().inherit_scope, InheritScope::same_unit);
  StateSpaceParams bad = p;
  bad.inherit_scope = static_cast<InheritScope>(7);
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(GtsomStateSpace, RefusesBadQueriesWithoutChangingAnything) {
  GtsomStateSpace space;
  EXPECT_THROW(space.identify(at(-1, 0.0, 0.0)), std::invalid_argument);
  EXPECT_THROW(space.identify(at(0, std::nan(""), 0.0)), std::invalid_argument);
  EXPECT_THROW(space.identify(at(0, 0.0, 0.0, INFINITY)), std::invalid_argument);
  EXPECT_EQ(space.n_states(), 0);
  EXPECT_EQ(space.n_created(), 0);
}

TEST(GtsomStateSpace, SaveLoadContinuesIdentically) {
  StateSpaceParams p;
  p.anchor = AnchorMode::position_heading;
  p.inherit_values = true;
  GtsomStateSpace space(p);
  for (int k = 0; k < 40; ++k) space.identify(at(k % 4, 0.13 * k, -0.07 * k, 0.3 * k));
  space.remove_unit(2);
  std::stringstream buf;
  space.save(buf);
  auto loaded = load_state_space(buf);
  ASSERT_NE(dynamic_cast<GtsomStateSpace*>(loaded.get()), nullptr);
  EXPECT_EQ(loaded->n_states(), space.n_states());
  EXPECT_EQ(loaded->n_created(), space.n_created());
  EXPECT_EQ(loaded->params().anchor, AnchorMode::position_heading);
  for (int k = 0; k < 40; ++k) {
    const auto q = at(k % 5, 0.11 * k, -0.05 * k, -0.2 * k);
    const auto a = space.identify(q);
    const auto b = loaded->identify(q);
    EXPECT_EQ(a.state, b.state);
    EXPECT_EQ(a.is_new, b.is_new);
    EXPECT_EQ(a.inherit_from, b.inherit_from);
  }
  std::stringstream garbage("not a checkpoint at all");
  EXPECT_THROW(load_state_space(garbage), std::runtime_error);
  std::string bytes;
  {
    std::stringstream again;
    space.save(again);
    bytes = again.str();
  }
  std::stringstream truncated(bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(load_state_space(truncated), std::runtime_error);
}

TEST(GridStateSpace, CellsAreFixedAndIgnoreTheWinner) {
  GridStateSpace grid;  // 0.40 m cells, 4 heading bins
  const auto a = grid.identify(at(-1, 0.05, 0.05, 0.0));
  EXPECT_TRUE(a.is_new);
  EXPECT_EQ(a.inherit_from, kNoState);
  EXPECT_EQ(grid.identify(at(7, 0.35, 0.39, 0.7)).state, a.state);  // same cell, same bin
  EXPECT_FALSE(grid.identify(at(7, 0.35, 0.39, 0.7)).is_new);
  EXPECT_NE(grid.identify(at(-1, 0.41, 0.05, 0.0)).state, a.state);      // next cell
  EXPECT_NE(grid.identify(at(-1, -0.01, 0.05, 0.0)).state, a.state);     // floor, not truncation
  EXPECT_NE(grid.identify(at(-1, 0.05, 0.05, kPi / 2)).state, a.state);  // next heading bin
  EXPECT_TRUE(grid.remove_unit(7).empty());
  EXPECT_EQ(grid.n_states(), 4);
}

TEST(GridStateSpace, HeadingBinsAreCentredOnTheAxes) {
  GridStateSpace grid;
  const Pose2D origin{0.1, 0.1, 0.0};
  auto bin = [&](double theta) {
    Pose2D p = origin;
    p.theta = theta;
    return grid.cell_of(p).heading;
  };
  EXPECT_EQ(bin(0.0), 0);
  EXPECT_EQ(bin(0.7), 0);
  EXPECT_EQ(bin(-0.7), 0);
  EXPECT_EQ(bin(kPi / 2), 1);
  EXPECT_EQ(bin(kPi), 2);
  EXPECT_EQ(bin(-kPi), 2);
  EXPECT_EQ(bin(-kPi / 2), 3);
  EXPECT_EQ(bin(2 * kPi + 0.1), 0);
  const StateInfo info = grid.state_info(grid.identify(at(-1, 0.9, -0.1, -kPi / 2)).state);
  EXPECT_DOUBLE_EQ(info.anchor.x, 1.0);  // centre of cell i = 2
  EXPECT_DOUBLE_EQ(info.anchor.y, -0.2);
  EXPECT_NEAR(info.anchor.theta, -kPi / 2, 1e-12);
}

TEST(GridStateSpace, InheritanceNamesTheNearestVisitedCellOfTheSameHeadingBin) {
  StateSpaceParams p;
  p.inherit_values = true;
  p.inherit_radius = 0.60;  // 0.40 m cells: the 8 neighbours (0.40, 0.57 m), not 0.80 m
  GridStateSpace grid(p);
  const StateId a = grid.identify(at(-1, 0.2, 0.2, 0.0)).state;            // cell (0, 0), bin 0
  EXPECT_EQ(grid.identify(at(-1, 0.2, 0.2, kPi)).inherit_from, kNoState);  // other bin
  const auto diag = grid.identify(at(-1, 0.6, 0.6, 0.0));  // cell (1, 1): 0.57 m away
  EXPECT_TRUE(diag.is_new);
  EXPECT_EQ(diag.inherit_from, a);
  // Cell (1, 0): (0, 0) and (1, 1) are both 0.40 m away; the older wins the tie.
  EXPECT_EQ(grid.identify(at(-1, 0.6, 0.2, 0.0)).inherit_from, a);
  // Cell (3, 0): 0.80 m from (1, 0) and more from the rest: beyond the radius.
  EXPECT_EQ(grid.identify(at(-1, 1.4, 0.2, 0.0)).inherit_from, kNoState);
  // Cell (2, 0): (1, 0) and (3, 0) at 0.40 m, (1, 1) at 0.57 m: the older of the two nearest.
  const StateId c10 = grid.identify(at(-1, 0.6, 0.2, 0.0)).state;
  EXPECT_EQ(grid.identify(at(-1, 1.0, 0.2, 0.0)).inherit_from, c10);
  // A visited cell inherits nothing (it is not new).
  EXPECT_EQ(grid.identify(at(-1, 0.6, 0.6, 0.0)).inherit_from, kNoState);
}

TEST(GridStateSpace, InheritanceMatchesABruteForceSearchWhetherItLooksUpOrScans) {
  // Few cells visited: identify scans them; many: it looks up the neighbourhood. Either way
  // the answer is the brute-force nearest visited cell of the bin within the radius.
  StateSpaceParams p;
  p.inherit_values = true;
  p.inherit_radius = 1.0;  // 2.5 cells: a 5 x 5 neighbourhood
  GridStateSpace grid(p);
  std::vector<GridStateSpace::Cell> visited;  // by state id
  for (int k = 0; k < 400; ++k) {
    const auto q = at(-1, 0.37 * ((k * 7) % 23) - 3.0, 0.41 * ((k * 5) % 19) - 2.0, 1.3 * k);
    const GridStateSpace::Cell c = grid.cell_of(q.pose);
    StateId expected = kNoState;
    std::int64_t best = 0;
    bool seen = false;
    for (std::size_t id = 0; id < visited.size(); ++id) {
      const auto& o = visited[id];
      if (o == c) seen = true;
      if (o.heading != c.heading) continue;
      const std::int64_t d2 =
          std::int64_t{o.i - c.i} * (o.i - c.i) + std::int64_t{o.j - c.j} * (o.j - c.j);
      if (d2 == 0 || d2 * 0.16 > 1.0 + 1e-12) continue;
      if (expected == kNoState || d2 < best) expected = static_cast<StateId>(id), best = d2;
    }
    const auto r = grid.identify(q);
    EXPECT_EQ(r.is_new, !seen);
    EXPECT_EQ(r.inherit_from, seen ? kNoState : expected) << "query " << k;
    if (!seen) visited.push_back(c);
  }
  EXPECT_GT(visited.size(), 100u);  // the look-up branch ran
}

TEST(StateSpaces, ClearDropsEveryStateAndTheIdsGoOnThroughACheckpoint) {
  for (const StateSpaceKind kind : {StateSpaceKind::gtsom, StateSpaceKind::grid}) {
    StateSpaceParams p;
    p.kind = kind;
    auto space = make_state_space(p);
    for (int k = 0; k < 5; ++k) space->identify(at(k % 2, 1.0 * k, 0.0));
    const std::vector<StateId> dropped = space->clear();
    EXPECT_EQ(dropped, (std::vector<StateId>{0, 1, 2, 3, 4}));
    EXPECT_EQ(space->n_states(), 0);
    EXPECT_FALSE(space->has_state(0));
    EXPECT_EQ(space->n_created(), 5);
    std::stringstream buf;
    space->save(buf);
    auto loaded = load_state_space(buf);
    // The same place as before the clear is a new state, with the next id, in both copies.
    const auto a = space->identify(at(0, 0.0, 0.0)), b = loaded->identify(at(0, 0.0, 0.0));
    EXPECT_TRUE(a.is_new);
    EXPECT_EQ(a.state, 5);
    EXPECT_EQ(b.state, 5);
    EXPECT_TRUE(space->has_state(5));
    EXPECT_EQ(space->state_info(5).anchor.x, loaded->state_info(5).anchor.x);
  }
}

TEST(GridStateSpace, SaveLoadAndFactory) {
  StateSpaceParams p;
  p.kind = StateSpaceKind::grid;
  p.cell_size = 0.5;
  p.heading_bins = 8;
  auto grid = make_state_space(p);
  ASSERT_NE(dynamic_cast<GridStateSpace*>(grid.get()), nullptr);
  for (int k = 0; k < 30; ++k) grid->identify(at(-1, 0.2 * k, 0.1 * k, 0.4 * k));
  std::stringstream buf;
  grid->save(buf);
  auto loaded = load_state_space(buf);
  ASSERT_NE(dynamic_cast<GridStateSpace*>(loaded.get()), nullptr);
  EXPECT_EQ(loaded->n_states(), grid->n_states());
  EXPECT_EQ(loaded->params().heading_bins, 8);
  for (int k = 0; k < 30; ++k) {
    const auto q = at(-1, -0.15 * k, 0.1 * k, 0.4 * k);
    EXPECT_EQ(grid->identify(q).state, loaded->identify(q).state);
  }
  EXPECT_THROW(grid->identify(at(-1, 1e12, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace gtsom_nav
