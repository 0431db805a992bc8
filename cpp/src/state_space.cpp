#include "gtsom_nav/state_space.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "detail/angles.hpp"
#include "detail/require.hpp"

namespace gtsom_nav {

namespace {

using detail::kPi;

std::string num(double v) {
  std::string s = std::to_string(v);
  return s;
}

// Finite, and within kMaxCoordinate of the origin (squared distances stay far from overflow).
void require_finite_pose(const Pose2D& p, const char* who) {
  detail::require(
      std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate && std::isfinite(p.theta),
      who, ": pose must be finite with |x|, |y| <= ", detail::g(kMaxCoordinate),
      " m (kMaxCoordinate), got (", detail::g(p.x), ", ", detail::g(p.y), ", ", detail::g(p.theta),
      ")");
}

}  // namespace

// ---- the factory ------------------------------------------------------------------------

std::unique_ptr<StateSpace> make_state_space(const StateSpaceParams& params) {
  params.validate();
  switch (params.kind) {
    case StateSpaceKind::gtsom:
      return std::make_unique<GtsomStateSpace>(params);
    case StateSpaceKind::grid:
      return std::make_unique<GridStateSpace>(params);
  }
  throw std::invalid_argument("StateSpaceParams.kind is not a StateSpaceKind");
}

// ---- GtsomStateSpace ----------------------------------------------------------------------

GtsomStateSpace::GtsomStateSpace(StateSpaceParams params) : params_(params) {
  params_.validate();
  params_.kind = StateSpaceKind::gtsom;
  // 1% over the largest radius searched: a state within it of the pose lies in the 3 x 3
  // cells around the pose's whatever the rounding of x / cell.
  index_cell_ = 1.01 * std::max(params_.radius, params_.inherit_radius);
  if (!(index_cell_ > 0.0)) index_cell_ = 1.0;
  // Headings near the axes (90-degree turns) fill every other sector of eight: a search with
  // tolerance pi/4 reads its own axis' states only.
  by_heading_ =
      params_.anchor == AnchorMode::position_heading && params_.heading_tolerance < 0.5 * kPi;
}

template <class Keep>
StateId GtsomStateSpace::nearest(UnitId unit, const Pose2D& p, double radius, Keep&& keep) const {
  const std::unordered_map<std::int64_t, std::vector<Placed>>* cells = &by_cell_;
  if (unit >= 0) {
    auto u = by_unit_cell_.find(unit);
    if (u == by_unit_cell_.end()) return kNoState;
    cells = &u->second;
  }
  StateId best = kNoState;
  double best_d2 = 0.0;
  auto consider = [&](const Placed* from, const Placed* to) {
    for (const Placed* s = from; s != to; ++s) {
      const Anchor a{s->id, s->pose, 0};
      if (!matches(a, p, radius) || !keep(s->unit)) continue;
      const double ex = s->pose.x - p.x, ey = s->pose.y - p.y;
      const double d2 = ex * ex + ey * ey;
      if (best == kNoState || d2 < best_d2 || (d2 == best_d2 && s->id < best)) {
        best = s->id;
        best_d2 = d2;
      }
    }
  };
  // All states' cells are sorted by heading sector: read the sectors that can match only.
  int sectors[kHeadingSectors + 1];
  const int n_sectors = unit < 0 ? sectors_near(p.theta, sectors) : -1;
  const double fx = std::floor(p.x / index_cell_), fy = std::floor(p.y / index_cell_);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const auto it =
          cells->find(cell_of((fx + dx + 0.5) * index_cell_, (fy + dy + 0.5) * index_cell_));
      if (it == cells->end()) continue;
      const Placed* first = it->second.data();
      const Placed* last = first + it->second.size();
      if (n_sectors < 0) {
        consider(first, last);
        continue;
      }
      for (int k = 0; k < n_sectors; ++k) {
        const auto [lo, hi] = sector_range(first, last, sectors[k]);
        consider(lo, hi);
      }
    }
  }
  return best;
}

StateObservation GtsomStateSpace::identify(const StateQuery& query) {
  if (query.winner < 0) {
    throw std::invalid_argument("GtsomStateSpace.identify: winner must be a unit id (>= 0), got " +
                                std::to_string(query.winner));
  }
  require_finite_pose(query.pose, "GtsomStateSpace.identify");
  if (needs_winner_group(params_) &&
      !std::binary_search(query.winner_group.begin(), query.winner_group.end(), query.winner)) {
    throw std::invalid_argument(
        "GtsomStateSpace.identify: inherit_scope same_group or same_unit_first, and "
        "share_in_group, need query.winner_group, the sorted units of the winner's group "
        "(Gtsom.group_of), "
        "containing the winner " +
        std::to_string(query.winner));
  }
  const Pose2D& p = query.pose;
  const auto any = [](UnitId) { return true; };
  // Marks a state found as used (the forget_after clock); each unit's list ascends by id.
  auto use = [this](StateId id, UnitId unit) {
    auto& anchors = states_of_unit_.at(unit);
    const auto it = std::lower_bound(anchors.begin(), anchors.end(), id,
                                     [](const Anchor& a, StateId v) { return a.id < v; });
    it->last_seen = ++calls_;
  };

  // The nearest matching state of the winner (ties to the older, smaller id).
  const StateId own = nearest(query.winner, p, params_.radius, any);
  if (own != kNoState) {
    use(own, query.winner);
    return {own, false, kNoState};
  }
  auto in_group = [&](UnitId unit) {
    return std::binary_search(query.winner_group.begin(), query.winner_group.end(), unit);
  };

  // Else the nearest matching state of another unit of the group (ties to the older id).
  if (params_.share_in_group) {
    const StateId shared = nearest(
        -1, p, params_.radius, [&](UnitId unit) { return unit != query.winner && in_group(unit); });
    if (shared != kNoState) {
      use(shared, unit_of_state_.at(shared));
      return {shared, false, kNoState};
    }
  }

  // A new state: first find what it inherits from (before it exists, so never itself). The
  // states of every unit the scope allows are candidates; ties go to the smaller (older) id.
  StateObservation obs{next_id_, true, kNoState};
  if (params_.inherit_values) {
    auto allowed = [&](UnitId unit) {
      switch (params_.inherit_scope) {
        case InheritScope::any_unit:
          return true;
        case InheritScope::same_group:
          return in_group(unit);
        case InheritScope::same_unit:
          return unit == query.winner;
        case InheritScope::same_unit_first:  // the winner's own states were searched first
          return unit != query.winner && in_group(unit);
      }
      return false;
    };
    if (params_.inherit_scope == InheritScope::same_unit_first) {
      obs.inherit_from = nearest(query.winner, p, params_.inherit_radius, any);
    }
    if (obs.inherit_from == kNoState) {
      obs.inherit_from = nearest(-1, p, params_.inherit_radius, allowed);
    }
  }
  if (params_.frontier_optimism) {
    obs.frontier = nearest(-1, p, params_.radius, any) == kNoState;  // no state covers the pose
  }
  states_of_unit_[query.winner].push_back({next_id_, p, ++calls_});
  unit_of_state_.emplace(next_id_, query.winner);
  index_add({next_id_, query.winner, p});
  ++next_id_;
  return obs;
}

std::vector<StateId> GtsomStateSpace::remove_unit(UnitId unit) {
  std::vector<StateId> removed;
  auto it = states_of_unit_.find(unit);
  if (it == states_of_unit_.end()) return removed;
  removed.reserve(it->second.size());
  for (const Anchor& a : it->second) {
    removed.push_back(a.id);
    unit_of_state_.erase(a.id);
    index_remove(a.id, unit, a.pose);
  }
  states_of_unit_.erase(it);
  return removed;
}

std::vector<StateId> GtsomStateSpace::clear() {
  std::vector<StateId> removed;
  removed.reserve(unit_of_state_.size());
  for (const auto& [id, unit] : unit_of_state_) removed.push_back(id);
  std::sort(removed.begin(), removed.end());
  states_of_unit_.clear();
  unit_of_state_.clear();
  by_cell_.clear();
  by_unit_cell_.clear();
  return removed;
}

std::vector<StateId> GtsomStateSpace::forget_idle() {
  std::vector<StateId> removed;
  if (params_.forget_after == 0) return removed;
  const auto idle = [this](const Anchor& a) { return calls_ - a.last_seen > params_.forget_after; };
  for (auto it = states_of_unit_.begin(); it != states_of_unit_.end();) {
    auto& anchors = it->second;
    for (const Anchor& a : anchors) {
      if (!idle(a)) continue;
      removed.push_back(a.id);
      unit_of_state_.erase(a.id);
      index_remove(a.id, it->first, a.pose);
    }
    anchors.erase(std::remove_if(anchors.begin(), anchors.end(), idle), anchors.end());
    // A unit left without states is dropped from the table, as if it had never won.
    it = anchors.empty() ? states_of_unit_.erase(it) : std::next(it);
  }
  std::sort(removed.begin(), removed.end());
  return removed;
}

bool GtsomStateSpace::has_state(StateId state) const { return unit_of_state_.count(state) > 0; }

StateInfo GtsomStateSpace::state_info(StateId state) const {
  auto it = unit_of_state_.find(state);
  if (it == unit_of_state_.end()) {
    throw std::out_of_range("GtsomStateSpace: no state " + std::to_string(state));
  }
  for (const Anchor& a : states_of_unit_.at(it->second)) {
    if (a.id == state) return {a.id, it->second, a.pose};
  }
  throw std::logic_error("GtsomStateSpace: state table inconsistent");  // unreachable
}

std::vector<StateInfo> GtsomStateSpace::states() const {
  std::vector<StateInfo> out;
  out.reserve(unit_of_state_.size());
  for (const auto& [unit, anchors] : states_of_unit_) {
    for (const Anchor& a : anchors) out.push_back({a.id, unit, a.pose});
  }
  std::sort(out.begin(), out.end(),
            [](const StateInfo& a, const StateInfo& b) { return a.id < b.id; });
  return out;
}

std::vector<StateId> GtsomStateSpace::states_of_unit(UnitId unit) const {
  std::vector<StateId> out;
  auto it = states_of_unit_.find(unit);
  if (it != states_of_unit_.end()) {
    for (const Anchor& a : it->second) out.push_back(a.id);
  }
  return out;
}

// ---- GridStateSpace -----------------------------------------------------------------------

GridStateSpace::GridStateSpace(StateSpaceParams params) : params_(params) {
  params_.validate();
  params_.kind = StateSpaceKind::grid;
}

std::size_t GridStateSpace::CellHash::operator()(const Cell& c) const {
  // Mix the three indices into one 64-bit value (splitmix64 finaliser).
  std::uint64_t h = static_cast<std::uint32_t>(c.i);
  h = (h << 32) ^ static_cast<std::uint32_t>(c.j);
  h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.heading)) * 0x9E3779B97F4A7C15ull;
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBull;
  h ^= h >> 31;
  return static_cast<std::size_t>(h);
}

GridStateSpace::Cell GridStateSpace::cell_of(const Pose2D& pose) const {
  require_finite_pose(pose, "GridStateSpace");
  const double fi = std::floor((pose.x - params_.origin_x) / params_.cell_size);
  const double fj = std::floor((pose.y - params_.origin_y) / params_.cell_size);
  constexpr double lo = std::numeric_limits<std::int32_t>::min();
  constexpr double hi = std::numeric_limits<std::int32_t>::max();
  if (!(fi >= lo && fi <= hi && fj >= lo && fj <= hi)) {
    throw std::invalid_argument("GridStateSpace: pose (" + num(pose.x) + ", " + num(pose.y) +
                                ") is too far from the origin for the grid");
  }
  // Bin k covers headings within half a bin of k * width: heading 0 is the middle of bin 0.
  const double width = 2.0 * kPi / params_.heading_bins;
  const double k = std::floor(pose.theta / width + 0.5);
  std::int64_t bin = static_cast<std::int64_t>(std::fmod(k, params_.heading_bins));
  if (bin < 0) bin += params_.heading_bins;
  return {static_cast<std::int32_t>(fi), static_cast<std::int32_t>(fj),
          static_cast<std::int32_t>(bin)};
}

StateObservation GridStateSpace::identify(const StateQuery& query) {
  const Cell c = cell_of(query.pose);
  auto [it, inserted] = state_of_cell_.emplace(c, first_id_ + static_cast<StateId>(cells_.size()));
  if (!inserted) return {it->second, false, kNoState};
  const StateId inherit = params_.inherit_values ? nearest_visited(c) : kNoState;
  cells_.push_back(c);
  return {it->second, true, inherit, /*frontier=*/params_.frontier_optimism};
}

StateId GridStateSpace::nearest_visited(const Cell& c) const {
  // Centres k cells apart are k * cell_size apart: compare in cell units, squared.
  const double reach = params_.inherit_radius / params_.cell_size;
  const double reach2 = reach * reach;
  StateId best = kNoState;
  std::int64_t best_d2 = 0;
  const auto consider = [&](std::int64_t di, std::int64_t dj, StateId id) {
    const std::int64_t d2 = di * di + dj * dj;
    if (d2 == 0 || static_cast<double>(d2) > reach2) return;
    if (best == kNoState || d2 < best_d2 || (d2 == best_d2 && id < best)) {
      best = id;
      best_d2 = d2;
    }
  };
  const double side = 2.0 * std::floor(reach) + 1.0;
  if (side * side <= static_cast<double>(cells_.size())) {  // look up the neighbourhood
    const auto r = static_cast<std::int64_t>(std::floor(reach));
    for (std::int64_t di = -r; di <= r; ++di) {
      for (std::int64_t dj = -r; dj <= r; ++dj) {
        const std::int64_t i = c.i + di, j = c.j + dj;
        if (i < std::numeric_limits<std::int32_t>::min() ||
            i > std::numeric_limits<std::int32_t>::max() ||
            j < std::numeric_limits<std::int32_t>::min() ||
            j > std::numeric_limits<std::int32_t>::max())
          continue;
        const auto found = state_of_cell_.find(
            Cell{static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), c.heading});
        if (found != state_of_cell_.end()) consider(di, dj, found->second);
      }
    }
  } else {  // a reach wider than the cells visited: scan them
    for (std::size_t id = 0; id < cells_.size(); ++id) {
      const Cell& o = cells_[id];
      if (o.heading == c.heading)
        consider(std::int64_t{o.i} - c.i, std::int64_t{o.j} - c.j,
                 first_id_ + static_cast<StateId>(id));
    }
  }
  return best;
}

std::vector<StateId> GridStateSpace::remove_unit(UnitId /*unit*/) { return {}; }

std::vector<StateId> GridStateSpace::clear() {
  std::vector<StateId> removed(cells_.size());
  for (std::size_t k = 0; k < cells_.size(); ++k) removed[k] = first_id_ + static_cast<StateId>(k);
  first_id_ += static_cast<StateId>(cells_.size());
  cells_.clear();
  state_of_cell_.clear();
  return removed;
}

bool GridStateSpace::has_state(StateId state) const {
  return state >= first_id_ && state - first_id_ < static_cast<StateId>(cells_.size());
}

StateInfo GridStateSpace::info_of(StateId id) const {
  const Cell& c = cells_[static_cast<std::size_t>(id - first_id_)];
  const double width = 2.0 * kPi / params_.heading_bins;
  double theta = c.heading * width;
  if (theta > kPi) theta -= 2.0 * kPi;  // keep (-pi, pi]
  return {id, -1,
          Pose2D{params_.origin_x + (c.i + 0.5) * params_.cell_size,
                 params_.origin_y + (c.j + 0.5) * params_.cell_size, theta}};
}

StateInfo GridStateSpace::state_info(StateId state) const {
  if (!has_state(state)) {
    throw std::out_of_range("GridStateSpace: no state " + std::to_string(state));
  }
  return info_of(state);
}

std::vector<StateInfo> GridStateSpace::states() const {
  std::vector<StateInfo> out;
  out.reserve(cells_.size());
  for (std::size_t k = 0; k < cells_.size(); ++k)
    out.push_back(info_of(first_id_ + static_cast<StateId>(k)));
  return out;
}

}  // namespace gtsom_nav
