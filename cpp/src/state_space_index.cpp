// The GTSOM state space's spatial index: its states bucketed by a square cell of the pose, as a
// whole and per unit, so that identify() reads the 3 x 3 cells around a pose instead of every
// state (state_space.cpp holds the search; the checkpoint refills the index on load).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "detail/angles.hpp"
#include "gtsom_nav/state_space.hpp"

namespace gtsom_nav {

namespace {

/// Smallest absolute difference between two headings, in [0, pi].
double heading_difference(double a, double b) {
  using detail::kPi;
  double d = std::fmod(std::fabs(a - b), 2.0 * kPi);
  return d > kPi ? 2.0 * kPi - d : d;
}

}  // namespace

bool GtsomStateSpace::matches(const Anchor& a, const Pose2D& p, double radius) const {
  const double dx = a.pose.x - p.x, dy = a.pose.y - p.y;
  if (dx * dx + dy * dy > radius * radius) return false;
  return params_.anchor == AnchorMode::position ||
         heading_difference(a.pose.theta, p.theta) <= params_.heading_tolerance;
}

std::pair<const GtsomStateSpace::Placed*, const GtsomStateSpace::Placed*>
GtsomStateSpace::sector_range(const Placed* first, const Placed* last, int sector) {
  const Placed* lo =
      std::lower_bound(first, last, sector, [](const Placed& q, int v) { return q.sector < v; });
  const Placed* hi = lo;
  while (hi != last && hi->sector == sector) ++hi;
  return {lo, hi};
}

std::int64_t GtsomStateSpace::cell_of(double x, double y) const {
  // Clamped to 32 bits a coordinate (past ~10^9 m every pose shares the edge cells: slower,
  // still exact, as every candidate is checked).
  auto axis = [this](double v) {
    const double c = std::floor(v / index_cell_);
    return static_cast<std::int64_t>(std::clamp(c, -2147483647.0, 2147483647.0));
  };
  return static_cast<std::int64_t>((static_cast<std::uint64_t>(axis(x)) << 32) ^
                                   (static_cast<std::uint64_t>(axis(y)) & 0xffffffffULL));
}

int GtsomStateSpace::heading_sector(double theta) const {
  if (!by_heading_) return 0;
  if (!(std::abs(theta) <= kSectorHeadingLimit)) return kHeadingSectors;
  constexpr double two_pi = 2.0 * detail::kPi;
  const double r = theta - two_pi * std::floor(theta / two_pi);  // [0, 2 pi], to rounding
  // Sector k is centred on k * 2 pi / kHeadingSectors: the axes are centres, not boundaries.
  int k = static_cast<int>(std::floor(r / (two_pi / kHeadingSectors) + 0.5));
  k %= kHeadingSectors;
  return k < 0 ? k + kHeadingSectors : k;
}

int GtsomStateSpace::sectors_near(double theta, int* out) const {
  if (!by_heading_ || !(std::abs(theta) <= kSectorHeadingLimit)) return -1;
  // A state's heading within tolerance lies within [r - tol, r + tol] of the query's r on the
  // circle, to the rounding of a few operations on headings under kSectorHeadingLimit
  // (~1e-12 rad): a margin of 1e-6 of a sector covers it. tol < pi/2 spans under 5 sectors.
  constexpr double two_pi = 2.0 * detail::kPi;
  constexpr double width = two_pi / kHeadingSectors;
  const double r = theta - two_pi * std::floor(theta / two_pi);
  const double tol = params_.heading_tolerance;
  const auto lo = static_cast<int>(std::floor((r - tol) / width + 0.5 - 1e-6));
  const auto hi = static_cast<int>(std::floor((r + tol) / width + 0.5 + 1e-6));
  int n = 0;
  for (int k = lo; k <= hi; ++k)
    out[n++] = ((k % kHeadingSectors) + kHeadingSectors) % kHeadingSectors;
  out[n++] = kHeadingSectors;  // far headings: always read
  return n;
}

void GtsomStateSpace::index_add(const Placed& s) {
  const std::int64_t key = cell_of(s.pose.x, s.pose.y);
  Placed p = s;
  p.sector = heading_sector(s.pose.theta);
  // Sorted by sector, and within one by insertion (the order is not read: ties go by id).
  std::vector<Placed>& cell = by_cell_[key];
  cell.insert(std::upper_bound(cell.begin(), cell.end(), p.sector,
                               [](int sector, const Placed& q) { return sector < q.sector; }),
              p);
  by_unit_cell_[s.unit][key].push_back(p);
}

void GtsomStateSpace::index_remove(StateId id, UnitId unit, const Pose2D& pose) {
  const std::int64_t key = cell_of(pose.x, pose.y);
  auto drop = [id](std::vector<Placed>& v) {
    v.erase(std::remove_if(v.begin(), v.end(), [id](const Placed& s) { return s.id == id; }),
            v.end());
  };
  auto c = by_cell_.find(key);
  if (c != by_cell_.end()) {
    drop(c->second);
    if (c->second.empty()) by_cell_.erase(c);
  }
  auto u = by_unit_cell_.find(unit);
  if (u == by_unit_cell_.end()) return;
  auto uc = u->second.find(key);
  if (uc != u->second.end()) {
    drop(uc->second);
    if (uc->second.empty()) u->second.erase(uc);
  }
  if (u->second.empty()) by_unit_cell_.erase(u);
}

}  // namespace gtsom_nav
