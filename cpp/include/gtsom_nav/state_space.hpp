#pragma once
/// \file state_space.hpp
/// State identification (docs/design.md §4): turns what the clustering level knows (the GTSOM
/// winner and the estimated pose) into a discrete Markov state id for the planning level.
/// GtsomStateSpace anchors states at locations per GTSOM unit (the paper); GridStateSpace is a
/// fixed grid of (x, y, heading) cells, the baseline that tests the planning level alone. State
/// ids are stable int64 values, never reused; nothing here is random. More: docs/notes/core.md
/// §3.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "gtsom_nav/types.hpp"

namespace gtsom_nav {

/// Stable identifier of a Markov state. Ids are never reused within one identifier.
using StateId = std::int64_t;

/// "No state": returned as StateObservation::inherit_from when there is nothing to inherit.
inline constexpr StateId kNoState = -1;

/// Which state identifier to build (make_state_space).
enum class StateSpaceKind : std::uint8_t {
  /// GTSOM unit x anchored location (docs/design.md §4; the paper).
  gtsom = 0,
  /// Fixed (x, y, heading) grid cells from the pose estimate alone (the baseline).
  grid = 1,
};

/// What a GTSOM state's anchor holds, and so what "within R" means.
enum class AnchorMode : std::uint8_t {
  /// Position (x, y) only: the paper's reading.
  position = 0,
  /// Position and heading: a state matches when its anchor is within R and its heading within
  /// heading_tolerance. The working reading of docs/notes.md §8 (the same readings facing either
  /// way across a corridor need opposite turns).
  position_heading = 1,
};

/// Which existing states a new GTSOM state may inherit its Q-values from (with inherit_values).
enum class InheritScope : std::uint8_t {
  /// The nearest state of any unit: pure spatial generalisation (docs/notes.md §8's prototype).
  /// Near a junction it can copy a value learnt facing a wall into a state facing open space.
  any_unit = 0,
  /// Only states of units in the winner's group (its connected component in the GTSOM graph):
  /// nearby and perceptually alike, so the copied values were learnt in the same kind of
  /// situation (the paper's groups put to use).
  same_group = 1,
  /// Only the winner's own states (same prototype, another place).
  same_unit = 2,
  /// The winner's own nearest state within inherit_radius when it has one (the same situation
  /// one step away), else the group's nearest (same_group). A group links situations the
  /// robot passes through in a row, so its nearest state may face a wall where the new one
  /// faces open space; the winner's own state never does.
  same_unit_first = 3,
};

/// Parameters of state identification, for both kinds (each kind reads its own fields).
/// Defaults are the paper's reading (docs/design.md §3, §4).
struct StateSpaceParams {
  /// Which identifier make_state_space builds.
  StateSpaceKind kind = StateSpaceKind::gtsom;

  // ---- GtsomStateSpace -------------------------------------------------------------------
  /// R: a state of the winner whose anchor lies within this distance of the pose is the
  /// state (inclusive). Metres, > 0. The paper's "40", read as centimetres.
  double radius = 0.40;
  /// What an anchor holds: (x, y) (the paper) or (x, y, theta).
  AnchorMode anchor = AnchorMode::position;
  /// With AnchorMode::position_heading: largest heading difference at which a state still
  /// matches (inclusive). Radians, in (0, pi]. Default pi/4: half of a 90-degree turn, so the
  /// four headings of the cross maze never share a state.
  double heading_tolerance = 0.7853981633974483;
  /// A new state inherits the Q-values of the nearest existing state (of any unit) within
  /// inherit_radius (and, with a heading anchor, within heading_tolerance). docs/notes.md §8:
  /// makes up for the network's instability. Off in the paper. Both kinds: a new grid cell
  /// inherits from the nearest visited cell of its heading bin (GridStateSpace::identify).
  bool inherit_values = false;
  /// With inherit_values: how far an existing state may be from the new state's anchor to be
  /// inherited from (inclusive; for grid cells, centre to centre). Metres, >= 0. docs/notes.md §8
  /// measured R and 0.6 m.
  double inherit_radius = 0.40;
  /// With inherit_values: whose states may be inherited from (see InheritScope).
  InheritScope inherit_scope = InheritScope::any_unit;
  /// When the winner has no state within R of the pose, take the nearest state of another unit
  /// of its group within R instead of making one (docs/notes/core.md §3). Needs
  /// StateQuery::winner_group. Off in the paper (each unit its own states).
  bool share_in_group = false;
  /// After Agent::set_maze moved the agent, a new GTSOM state with nothing to inherit starts
  /// from its unit's mean Q-values of the old place, best action shifted to the initial value
  /// (docs/notes/core.md §3). Off in the paper; ignored by grid states.
  bool unit_prior = false;
  /// A GTSOM state not returned by identify() for more than this many calls is dropped, with
  /// its Q-values, by forget_idle at an episode's end (docs/notes/core.md §3). Agent steps,
  /// >= 0; 0 = never (the paper). Ignored by grid states.
  int forget_after = 0;
  /// With inherit_values: a new state at a frontier (StateObservation::frontier) inherits
  /// Q-values shifted so that the best action is at the initial value (docs/notes/core.md §3).
  /// Off in the paper.
  bool frontier_optimism = false;

  // ---- GridStateSpace --------------------------------------------------------------------
  /// Side of a square grid cell. Metres, > 0.
  double cell_size = 0.40;
  /// Number of heading bins (1 = position only). Bin 0 is centred on heading 0, bin k on
  /// k * 2 pi / heading_bins. >= 1.
  int heading_bins = 4;
  /// The grid's cell boundaries lie at origin_x + i * cell_size. Metres, finite.
  double origin_x = 0.0;
  /// The grid's cell boundaries lie at origin_y + j * cell_size. Metres, finite.
  double origin_y = 0.0;

  /// Throws std::invalid_argument naming the first bad field ("StateSpaceParams.<field> ...").
  void validate() const;

  /// The struct's name, for messages ("StateSpaceParams.<field> must be ...").
  static constexpr const char* kName = "StateSpaceParams";
  /// Calls f(name, &StateSpaceParams::field) for every field, in one order: the checkpoint's
  /// layout, validate()'s messages and the Python properties follow it (every field listed: checked
  /// at compile time where the list is used).
  template <class F>
  static constexpr void for_each_field(F&& f) {
    f("kind", &StateSpaceParams::kind);
    f("radius", &StateSpaceParams::radius);
    f("anchor", &StateSpaceParams::anchor);
    f("heading_tolerance", &StateSpaceParams::heading_tolerance);
    f("inherit_values", &StateSpaceParams::inherit_values);
    f("inherit_radius", &StateSpaceParams::inherit_radius);
    f("inherit_scope", &StateSpaceParams::inherit_scope);
    f("share_in_group", &StateSpaceParams::share_in_group);
    f("unit_prior", &StateSpaceParams::unit_prior);
    f("forget_after", &StateSpaceParams::forget_after);
    f("frontier_optimism", &StateSpaceParams::frontier_optimism);
    f("cell_size", &StateSpaceParams::cell_size);
    f("heading_bins", &StateSpaceParams::heading_bins);
    f("origin_x", &StateSpaceParams::origin_x);
    f("origin_y", &StateSpaceParams::origin_y);
  }
};

/// What the identifier is asked each step: the clustering level's output.
struct StateQuery {
  /// Winning GTSOM unit (GtsomStateSpace requires >= 0; GridStateSpace ignores it).
  UnitId winner = -1;
  /// Estimated pose from the mapper's localization (metres, radians).
  Pose2D pose;
  /// Units of the winner's group, sorted by id (Gtsom::group_of). Read only by a
  /// GtsomStateSpace with InheritScope::same_group or share_in_group, which requires it to
  /// hold the winner.
  std::vector<UnitId> winner_group;
};

/// Whether identify() with these params reads StateQuery::winner_group: a GtsomStateSpace with
/// inherit_values and InheritScope::same_group, or with share_in_group. Callers fill the group
/// only then (it is a graph walk per step).
bool needs_winner_group(const StateSpaceParams& params);

/// The answer: which state, whether it was just created, and what it should inherit.
struct StateObservation {
  /// The current Markov state.
  StateId state = kNoState;
  /// True when this call created the state (its Q-values must be created too).
  bool is_new = false;
  /// For a new state: an existing state whose Q-values the new one should copy, or kNoState
  /// (start from the learner's initial value). Always kNoState when is_new is false.
  StateId inherit_from = kNoState;
  /// For a new state, with StateSpaceParams::frontier_optimism: no state (of any unit) was
  /// within radius and heading_tolerance of the pose, a place not seen before (a new grid
  /// cell always is). False when is_new is false or the option is off.
  bool frontier = false;
};

/// A state as the identifier stores it, for inspection and figures.
struct StateInfo {
  /// The state's id.
  StateId id = kNoState;
  /// The GTSOM unit that owns it (-1 for grid states).
  UnitId unit = -1;
  /// Where it is anchored: the pose that created it (GTSOM; theta is kept but matched only in
  /// AnchorMode::position_heading), or the cell centre and heading-bin centre (grid).
  Pose2D anchor;
};

/// The interface through which the Agent turns (winner, pose) into a state id.
class StateSpace {
 public:
  virtual ~StateSpace() = default;

  /// The state for this query; creates one when no existing state matches. Throws
  /// std::invalid_argument (and changes nothing) on a non-finite pose or a missing winner.
  virtual StateObservation identify(const StateQuery& query) = 0;
  /// The network removed a unit: drop every state it owns and return their ids (in creation
  /// order) so that per-state tables elsewhere can drop them too. An unknown unit (one that
  /// never won) owns nothing: returns an empty list. Grid states belong to no unit.
  virtual std::vector<StateId> remove_unit(UnitId unit) = 0;
  /// Drop every state (Agent::set_maze to a new place) and return their ids, sorted. The ids
  /// go on from where they were: never reused.
  virtual std::vector<StateId> clear() = 0;
  /// Drop every state not returned by identify() for more than params().forget_after calls
  /// and return their ids, sorted (nothing when forget_after is 0, or for grid states).
  virtual std::vector<StateId> forget_idle() { return {}; }

  /// Number of live states.
  virtual int n_states() const = 0;
  /// Total states ever created (the next id); ids are never reused.
  virtual std::int64_t n_created() const = 0;
  /// Whether a state id is live.
  virtual bool has_state(StateId state) const = 0;
  /// One live state; throws std::out_of_range for an unknown id.
  virtual StateInfo state_info(StateId state) const = 0;
  /// Every live state, sorted by id (a copy).
  virtual std::vector<StateInfo> states() const = 0;
  /// The parameters it was built with.
  virtual const StateSpaceParams& params() const = 0;

  /// Write the whole identifier (kind, parameters, states, counters) exactly, so that a loaded
  /// copy continues identically. Versioned binary format (binary_io.hpp).
  virtual void save(std::ostream& os) const = 0;
};

/// Build the identifier params.kind names (validates params).
std::unique_ptr<StateSpace> make_state_space(const StateSpaceParams& params);
/// Read an identifier written by StateSpace::save (either kind); throws
/// std::runtime_error on a wrong or corrupt stream.
std::unique_ptr<StateSpace> load_state_space(std::istream& is);

/// GTSOM unit x anchored location (docs/design.md §4). Different units never share a state.
class GtsomStateSpace final : public StateSpace {
 public:
  /// Validates params (its kind field is not read).
  explicit GtsomStateSpace(StateSpaceParams params = {});

  /// Among the winner's states whose anchor is within R of the pose (and, with a heading
  /// anchor, within heading_tolerance of its heading), the nearest by position is the state
  /// (ties: the older state). If none, a new state of the winner is anchored at the pose;
  /// with inherit_values, inherit_from names the nearest other state within inherit_radius
  /// (and heading_tolerance) among those inherit_scope allows, ties to the older one. Throws
  /// std::invalid_argument when inherit_scope is same_group and query.winner_group does not
  /// contain the winner.
  StateObservation identify(const StateQuery& query) override;
  std::vector<StateId> remove_unit(UnitId unit) override;
  std::vector<StateId> clear() override;
  std::vector<StateId> forget_idle() override;

  int n_states() const override { return static_cast<int>(unit_of_state_.size()); }
  std::int64_t n_created() const override { return next_id_; }
  bool has_state(StateId state) const override;
  StateInfo state_info(StateId state) const override;
  std::vector<StateInfo> states() const override;
  const StateSpaceParams& params() const override { return params_; }
  void save(std::ostream& os) const override;
  /// Read the body written by save() after the kind tag (load_state_space calls this).
  static std::unique_ptr<GtsomStateSpace> load_body(std::istream& is);

  /// Number of units that own at least one state.
  int n_units() const { return static_cast<int>(states_of_unit_.size()); }
  /// Ids of the states a unit owns, in creation order (empty for an unknown unit).
  std::vector<StateId> states_of_unit(UnitId unit) const;

 private:
  struct Anchor {
    StateId id;
    Pose2D pose;
    std::int64_t last_seen = 0;  // the identify() call that last returned it (calls_)
  };
  bool matches(const Anchor& a, const Pose2D& p, double radius) const;
  // The spatial index (state_space.cpp): every state under its cell, and under its unit's.
  struct Placed {
    StateId id;
    UnitId unit;
    Pose2D pose;
    int sector = 0;  // heading_sector(pose.theta)
  };
  std::int64_t cell_of(double x, double y) const;
  /// With a heading anchor of tolerance under pi/2, states are also sorted by one of
  /// kHeadingSectors sectors of their heading (a heading beyond kSectorHeadingLimit, whose
  /// rounding the sectors do not bound, in a sector of its own, kHeadingSectors), so a search
  /// reads only the states of the sectors that can match; else every state is in sector 0.
  static constexpr int kHeadingSectors = 8;
  static constexpr double kSectorHeadingLimit = 1000.0;  // radians
  int heading_sector(double theta) const;
  /// The sectors a state within heading_tolerance of `theta` can lie in, into out (at most
  /// kHeadingSectors + 1); returns how many, or -1 for every sector.
  int sectors_near(double theta, int* out) const;
  /// The states of `sector` in a cell's list [first, last) (sorted by sector).
  static std::pair<const Placed*, const Placed*> sector_range(const Placed* first,
                                                              const Placed* last, int sector);
  void index_add(const Placed& s);
  void index_remove(StateId id, UnitId unit, const Pose2D& pose);
  /// The state closest to p among those of `unit` (-1: of any unit) that match within radius
  /// and pass `keep`; ties go to the smaller id. kNoState when none.
  template <class Keep>
  StateId nearest(UnitId unit, const Pose2D& p, double radius, Keep&& keep) const;

  StateSpaceParams params_;
  // Per unit, its states in creation order (ids ascending).
  std::unordered_map<UnitId, std::vector<Anchor>> states_of_unit_;
  // The states by cell of index_cell_ metres (at least every radius identify() searches, so a
  // query reads the 3 x 3 cells around the pose): all of them, and per unit its own. A
  // building's run makes tens of thousands of states and a unit wins in many places: a scan
  // of a unit's states, or of all states for a new one, grew with the run.
  double index_cell_ = 1.0;
  bool by_heading_ = false;  // states sorted by heading sector within a cell (by_cell_ only)
  std::unordered_map<std::int64_t, std::vector<Placed>> by_cell_;
  std::unordered_map<UnitId, std::unordered_map<std::int64_t, std::vector<Placed>>> by_unit_cell_;
  std::unordered_map<StateId, UnitId> unit_of_state_;
  StateId next_id_ = 0;
  std::int64_t calls_ = 0;  // identify() calls that returned a state (the forget_after clock)
};

/// Fixed (x, y, heading) grid cells from the pose estimate alone; the winner is ignored.
/// Cells are numbered lazily in the order first visited, so the grid needs no bounds.
class GridStateSpace final : public StateSpace {
 public:
  /// Validates params (its kind field is not read).
  explicit GridStateSpace(StateSpaceParams params = {});

  /// The state of the cell (floor((x - origin_x) / cell_size), floor((y - origin_y) /
  /// cell_size), heading bin); is_new on the first visit of that cell. With inherit_values, a
  /// new cell's inherit_from is the visited cell of the same heading bin whose centre is
  /// nearest the new one's, within inherit_radius (inclusive; ties: the older), else kNoState:
  /// the grid baseline with the Q inheritance the GTSOM states get (the `grid_inherit` preset).
  StateObservation identify(const StateQuery& query) override;
  /// Grid states belong to no unit: always empty.
  std::vector<StateId> remove_unit(UnitId unit) override;
  /// Forget every visited cell; the next cell visited gets the next id (ids go on).
  std::vector<StateId> clear() override;

  int n_states() const override { return static_cast<int>(cells_.size()); }
  std::int64_t n_created() const override {
    return first_id_ + static_cast<std::int64_t>(cells_.size());
  }
  bool has_state(StateId state) const override;
  StateInfo state_info(StateId state) const override;
  std::vector<StateInfo> states() const override;
  const StateSpaceParams& params() const override { return params_; }
  void save(std::ostream& os) const override;
  /// Read the body written by save() after the kind tag (load_state_space calls this).
  static std::unique_ptr<GridStateSpace> load_body(std::istream& is);

  /// Integer cell (i, j, heading bin) of a pose. Throws std::invalid_argument on a
  /// non-finite pose or one too far from the origin for 32-bit cell indices.
  struct Cell {
    std::int32_t i = 0;        ///< column: floor((x - origin_x) / cell_size)
    std::int32_t j = 0;        ///< row: floor((y - origin_y) / cell_size)
    std::int32_t heading = 0;  ///< heading bin in [0, heading_bins)
    bool operator==(const Cell& o) const { return i == o.i && j == o.j && heading == o.heading; }
  };
  Cell cell_of(const Pose2D& pose) const;

 private:
  struct CellHash {
    std::size_t operator()(const Cell& c) const;
  };
  StateInfo info_of(StateId id) const;
  /// inherit_from for the cell just created (identify).
  StateId nearest_visited(const Cell& c) const;

  StateSpaceParams params_;
  std::unordered_map<Cell, StateId, CellHash> state_of_cell_;
  std::vector<Cell> cells_;  // cells_[id - first_id_]: dense, removed only all at once (clear)
  StateId first_id_ = 0;     // the id of cells_[0]: the states cleared before it
};

}  // namespace gtsom_nav
