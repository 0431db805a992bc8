// The GTSOM state space's spatial index: its states bucketed by a square cell of the pose, as a
// whole and per unit, so that identify() reads the 3 x 3 cells around a pose instead of every
// state (state_space.cpp holds the search; the checkpoint refills the index on load).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "gtsom_nav/state_space.hpp"

namespace gtsom_nav {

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

void GtsomStateSpace::index_add(const Placed& s) {
  const std::int64_t key = cell_of(s.pose.x, s.pose.y);
  by_cell_[key].push_back(s);
  by_unit_cell_[s.unit][key].push_back(s);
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
