// The state spaces' checkpoints: load_state_space and each space's save / load_body (the
// dynamics: state_space.cpp).
#include <algorithm>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "detail/binary_io.hpp"
#include "detail/fields.hpp"
#include "gtsom_nav/state_space.hpp"

namespace gtsom_nav {

namespace {

namespace io = detail::io;
constexpr const char* kTag = "STATE_SPACE";
// 3: one frame (tag, version, length, payload, checksum over the whole frame).
// 4: StateSpaceParams.unit_prior; a grid's first id (GridStateSpace::clear).
// 5: StateSpaceParams.share_in_group and forget_after; each GTSOM state's last use.
// 6: StateSpaceParams.frontier_optimism.
constexpr std::uint32_t kVersion = 6;

StateSpaceParams read_params(std::istream& is, StateSpaceKind kind) {
  StateSpaceParams p;
  detail::read_fields(is, p);
  // The constructor would overwrite it: a kind other than the frame's is corrupt, not fixed.
  if (p.kind != kind) throw std::runtime_error("state space checkpoint corrupt: params.kind");
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("state space checkpoint corrupt: ") + e.what());
  }
  return p;
}

}  // namespace

std::unique_ptr<StateSpace> load_state_space(std::istream& stream) try {
  std::istringstream is(io::read_frame(stream, kTag, kVersion), std::ios::binary);
  const auto kind = static_cast<StateSpaceKind>(io::read_pod<std::uint8_t>(is, "identifier kind"));
  std::unique_ptr<StateSpace> space;
  switch (kind) {
    case StateSpaceKind::gtsom:
      space = GtsomStateSpace::load_body(is);
      break;
    case StateSpaceKind::grid:
      space = GridStateSpace::load_body(is);
      break;
    default:
      throw std::runtime_error("state space checkpoint corrupt: unknown identifier kind " +
                               std::to_string(static_cast<int>(kind)));
  }
  io::expect_end(is, kTag);
  return space;
} catch (const std::logic_error& e) {
  io::corrupt(std::string(kTag) + ": " + e.what());
}

// ---- GtsomStateSpace ----------------------------------------------------------------------

void GtsomStateSpace::save(std::ostream& stream) const {
  std::ostringstream os(std::ios::binary);
  io::write_pod(os, static_cast<std::uint8_t>(StateSpaceKind::gtsom));
  detail::write_fields(os, params_);
  io::write_pod(os, next_id_);
  io::write_pod(os, calls_);
  // Written in id order, so the file does not depend on the hash map's iteration order.
  std::vector<std::pair<const Anchor*, UnitId>> all;
  all.reserve(unit_of_state_.size());
  for (const auto& [unit, anchors] : states_of_unit_) {
    for (const Anchor& a : anchors) all.emplace_back(&a, unit);
  }
  std::sort(all.begin(), all.end(),
            [](const auto& a, const auto& b) { return a.first->id < b.first->id; });
  io::write_pod<std::uint64_t>(os, all.size());
  for (const auto& [a, unit] : all) {
    io::write_pod(os, a->id);
    io::write_pod(os, unit);
    io::write_pose(os, a->pose);
    io::write_pod(os, a->last_seen);
  }
  io::write_frame(stream, kTag, kVersion, os.str());
  if (!stream) throw std::runtime_error("GtsomStateSpace.save: write failed");
}

std::unique_ptr<GtsomStateSpace> GtsomStateSpace::load_body(std::istream& is) {
  auto space = std::make_unique<GtsomStateSpace>(read_params(is, StateSpaceKind::gtsom));
  space->next_id_ = io::read_pod<StateId>(is, "next state id");
  space->calls_ = io::read_pod<std::int64_t>(is, "identify calls");
  const auto n = io::read_pod<std::uint64_t>(is, "number of states");
  if (space->next_id_ < 0 || space->calls_ < 0 || n > static_cast<std::uint64_t>(space->next_id_)) {
    throw std::runtime_error("state space checkpoint corrupt: state count");
  }
  StateId previous = kNoState;
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto id = io::read_pod<StateId>(is, "state id");
    const auto unit = io::read_pod<UnitId>(is, "state unit");
    const Pose2D anchor = io::read_pose<Pose2D>(is, "anchor");
    const auto last_seen = io::read_pod<std::int64_t>(is, "state last use");
    // Ids ascend, so each unit's list comes back in creation order.
    if (id <= previous || id >= space->next_id_ || unit < 0 || last_seen < 0 ||
        last_seen > space->calls_) {
      throw std::runtime_error("state space checkpoint corrupt: state " + std::to_string(id));
    }
    previous = id;
    space->states_of_unit_[unit].push_back({id, anchor, last_seen});
    space->unit_of_state_.emplace(id, unit);
    space->index_add({id, unit, anchor});
  }
  return space;
}

// ---- GridStateSpace -----------------------------------------------------------------------

void GridStateSpace::save(std::ostream& stream) const {
  std::ostringstream os(std::ios::binary);
  io::write_pod(os, static_cast<std::uint8_t>(StateSpaceKind::grid));
  detail::write_fields(os, params_);
  io::write_pod<std::int64_t>(os, first_id_);
  io::write_pod<std::uint64_t>(os, cells_.size());
  for (const Cell& c : cells_) {
    io::write_pod(os, c.i);
    io::write_pod(os, c.j);
    io::write_pod(os, c.heading);
  }
  io::write_frame(stream, kTag, kVersion, os.str());
  if (!stream) throw std::runtime_error("GridStateSpace.save: write failed");
}

std::unique_ptr<GridStateSpace> GridStateSpace::load_body(std::istream& is) {
  auto space = std::make_unique<GridStateSpace>(read_params(is, StateSpaceKind::grid));
  space->first_id_ = io::read_pod<std::int64_t>(is, "first id");
  const auto n = io::read_pod<std::uint64_t>(is, "number of cells");
  if (n > (std::uint64_t{1} << 40) || space->first_id_ < 0 ||
      space->first_id_ > (std::int64_t{1} << 62))
    throw std::runtime_error("state space checkpoint corrupt");
  for (std::uint64_t k = 0; k < n; ++k) {
    Cell c;
    c.i = io::read_pod<std::int32_t>(is, "cell i");
    c.j = io::read_pod<std::int32_t>(is, "cell j");
    c.heading = io::read_pod<std::int32_t>(is, "cell heading");
    if (c.heading < 0 || c.heading >= space->params_.heading_bins ||
        !space->state_of_cell_.emplace(c, space->first_id_ + static_cast<StateId>(k)).second) {
      throw std::runtime_error("state space checkpoint corrupt: cell " + std::to_string(k));
    }
    space->cells_.push_back(c);
  }
  return space;
}

}  // namespace gtsom_nav
