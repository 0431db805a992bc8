// GtsomStateSpace's spatial index against a brute-force scan over every state: on random
// queries crowded into a few square metres (many units, many states at one place, headings near
// the axes and anywhere, far from the origin, past +-pi and many turns), identify() returns
// what the documented rule computed over the whole state list returns (state_space.hpp), for
// every anchor, inheritance scope, sharing and frontier setting, through removals and a
// checkpoint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <vector>

#include "gtsom_nav/state_space.hpp"

namespace gtsom_nav {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Stored {
  StateId id;
  UnitId unit;
  Pose2D pose;
};

// The rule, over every state, in plain loops.
class BruteForce {
 public:
  explicit BruteForce(const StateSpaceParams& p) : p_(p) {}

  StateObservation identify(const StateQuery& q) {
    const auto any = [](const Stored&) { return true; };
    const auto in_group = [&](UnitId u) {
      return std::find(q.winner_group.begin(), q.winner_group.end(), u) != q.winner_group.end();
    };
    const StateId own =
        nearest(q.pose, p_.radius, [&](const Stored& s) { return s.unit == q.winner; });
    if (own != kNoState) return {own, false, kNoState};
    if (p_.share_in_group) {
      const StateId shared = nearest(q.pose, p_.radius, [&](const Stored& s) {
        return s.unit != q.winner && in_group(s.unit);
      });
      if (shared != kNoState) return {shared, false, kNoState};
    }
    StateObservation obs{next_, true, kNoState};
    if (p_.inherit_values) {
      if (p_.inherit_scope == InheritScope::same_unit_first)
        obs.inherit_from =
            nearest(q.pose, p_.inherit_radius, [&](const Stored& s) { return s.unit == q.winner; });
      if (obs.inherit_from == kNoState) {
        obs.inherit_from = nearest(q.pose, p_.inherit_radius, [&](const Stored& s) {
          switch (p_.inherit_scope) {
            case InheritScope::any_unit:
              return true;
            case InheritScope::same_group:
              return in_group(s.unit);
            case InheritScope::same_unit:
              return s.unit == q.winner;
            case InheritScope::same_unit_first:
              return s.unit != q.winner && in_group(s.unit);
          }
          return false;
        });
      }
    }
    if (p_.frontier_optimism) obs.frontier = nearest(q.pose, p_.radius, any) == kNoState;
    states_.push_back({next_++, q.winner, q.pose});
    return obs;
  }

  void remove_unit(UnitId u) {
    states_.erase(std::remove_if(states_.begin(), states_.end(),
                                 [u](const Stored& s) { return s.unit == u; }),
                  states_.end());
  }

 private:
  template <class Keep>
  StateId nearest(const Pose2D& p, double radius, Keep keep) const {
    StateId best = kNoState;
    double best_d2 = 0.0;
    for (const Stored& s : states_) {
      const double dx = s.pose.x - p.x, dy = s.pose.y - p.y;
      const double d2 = dx * dx + dy * dy;
      if (d2 > radius * radius || !keep(s)) continue;
      if (p_.anchor == AnchorMode::position_heading) {
        double d = std::fmod(std::fabs(s.pose.theta - p.theta), 2.0 * kPi);
        if (d > kPi) d = 2.0 * kPi - d;
        if (d > p_.heading_tolerance) continue;
      }
      if (best == kNoState || d2 < best_d2 || (d2 == best_d2 && s.id < best)) {
        best = s.id;
        best_d2 = d2;
      }
    }
    return best;
  }

  StateSpaceParams p_;
  std::vector<Stored> states_;
  StateId next_ = 0;
};

TEST(GtsomStateSpaceIndex, ReturnsWhatABruteForceScanOverEveryStateReturns) {
  std::mt19937_64 rng(424242);
  int compared = 0, fresh = 0, inherited = 0, reused = 0;
  for (int config = 0; config < 24; ++config) {
    StateSpaceParams p;
    p.anchor = config % 2 == 0 ? AnchorMode::position_heading : AnchorMode::position;
    p.heading_tolerance = config % 4 < 2 ? kPi / 4 : (config % 3 == 0 ? kPi : 0.3);
    p.radius = config % 3 == 0 ? 0.4 : 0.25;
    p.inherit_values = config % 5 != 4;
    p.inherit_radius = config % 3 == 1 ? 0.6 : 0.4;
    p.inherit_scope = static_cast<InheritScope>(config % 4);
    p.share_in_group = config % 6 >= 3;
    p.frontier_optimism = p.inherit_values && config % 7 < 3;
    std::unique_ptr<StateSpace> space = std::make_unique<GtsomStateSpace>(p);
    BruteForce brute(p);
    // A few places, far from the origin for some configurations (rounding of x / cell).
    const double ox = config % 8 == 7 ? 9.9e4 : 0.0;
    std::uniform_real_distribution<double> pos(-1.5, 1.5), noise(-0.02, 0.02), any(-40.0, 40.0);
    std::uniform_int_distribution<int> unit(0, 11), axis(-6, 6), kind(0, 9);
    for (int step = 0; step < 1500; ++step) {
      StateQuery q;
      q.winner = unit(rng);
      const int k = kind(rng);
      double theta = axis(rng) * kPi / 2 + noise(rng);  // near an axis, possibly many turns
      if (k == 0) theta = any(rng);                     // anywhere
      if (k == 1) theta = (axis(rng) % 2 == 0 ? 1 : -1) * (kPi / 4 + noise(rng));  // a diagonal
      if (k == 2) theta = 1.0e4 + noise(rng);                                      // far past +-pi
      // Snapped to a 0.05 m lattice now and then: exact distance ties between states.
      double x = ox + pos(rng), y = pos(rng);
      if (k == 3) {
        x = ox + std::round((x - ox) * 20) / 20;
        y = std::round(y * 20) / 20;
      }
      q.pose = {x, y, theta};
      // Groups: units 0-5 and 6-11 (sorted, holding the winner).
      for (UnitId u = q.winner < 6 ? 0 : 6; u < (q.winner < 6 ? 6 : 12); ++u)
        q.winner_group.push_back(u);
      const StateObservation want = brute.identify(q);
      const StateObservation got = space->identify(q);
      ASSERT_EQ(got.state, want.state) << "config " << config << " step " << step;
      ASSERT_EQ(got.is_new, want.is_new) << "config " << config << " step " << step;
      ASSERT_EQ(got.inherit_from, want.inherit_from) << "config " << config << " step " << step;
      ASSERT_EQ(got.frontier, want.frontier) << "config " << config << " step " << step;
      ++compared;
      fresh += got.is_new;
      inherited += got.inherit_from != kNoState;
      reused += !got.is_new;
      if (step == 700) {  // a unit goes; then the identifier continues from a checkpoint
        space->remove_unit(3);
        brute.remove_unit(3);
        std::stringstream buf;
        space->save(buf);
        space = load_state_space(buf);
      }
    }
  }
  EXPECT_EQ(compared, 24 * 1500);
  EXPECT_GT(fresh, 2000);      // states were made
  EXPECT_GT(reused, 2000);     // and found again
  EXPECT_GT(inherited, 1000);  // and inherited from
}

}  // namespace
}  // namespace gtsom_nav
