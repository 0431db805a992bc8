#pragma once
/// \file gtsom.hpp
/// The growing temporal self-organizing map (GTSOM, Bastos 2007) as read in docs/design.md §2.
///
/// Each step takes one raw input vector x(t) (for the robot: ranges normalised to [0, 1]),
/// passes it through the differentiator-integrator memory (eq. 1), and lets the units compete
/// for z(t) = [x(t), y(t)]. The network grows where the input is new (eq. 6), adapts the winner
/// and its graph neighbours (eq. 4, 5), habituates (eq. 2, 3), and prunes old edges and unused
/// units. Unit ids are stable: a removal is reported so that callers can drop per-unit tables.
///
/// Nothing here is random: the first two units are the first two inputs.

#include <Eigen/Core>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "gtsom_nav/types.hpp"

namespace gtsom_nav {

/// Which units receive a stimulus S_i in the habituation update (eq. 2).
enum class StimulusMode : std::uint8_t {
  /// Every unit: S_i = exp(-||z - w_i||) (eq. 3 read literally; the paper's reading).
  all_units = 0,
  /// As in GWR: the winner and its graph neighbours get S_i = exp(-||z - w_i||), others 0.
  winner_and_neighbours = 1,
  /// Only the winner, with S_v = 1 ("it fired", as GWR's firing counter); others 0. Under a
  /// steady input the winner's h settles at kappa / (kappa + gamma), independent of how far the
  /// input is, so insertion (h_v < h_T) stays possible for distant inputs (docs/design.md §2.3).
  winner_only = 2,
};

/// What keeps a fresh unit (h = 1 at insertion) from being removed as "unused" at once.
enum class RemovalGuard : std::uint8_t {
  /// No guard: any unit above removal_habituation goes (removes most new units at once).
  none = 0,
  /// Only a unit whose habituation has once fallen below habituation_threshold (docs/design.md §2).
  /// A unit that is never used enough to habituate is never removed by this rule.
  once_habituated = 1,
  /// Only a unit that has been in the network for at least removal_min_age steps.
  min_age = 2,
};

/// When the winner's edges age (the graph's rule, docs/design.md §2.1 "Edges"; §2.4).
enum class EdgeAging : std::uint8_t {
  /// At every win (GNG's and GWR's rule, the paper's reading): an edge the two nearest units
  /// no longer refresh goes after max_edge_age wins of one of its ends.
  every_win = 0,
  /// Only at a novel win, one whose activity exp(-||z - w_v||) is below a_T (the insertion
  /// test of eq. 6): an input the winner already matches says nothing about the links
  /// between units, so a route repeated exactly does not take the graph apart.
  novel_win = 1,
};

/// Parameters of the network. The defaults are this library's reading of eqs. 1-6 (docs/design.md
/// §2.3): the paper's values except where that reading stalls or never forgets; paper() is the
/// paper's reading, literally (docs/design.md §3).
struct GtsomParams {
  /// Integrator constant alpha of the temporal memory (eq. 1), in [0, 1).
  double alpha = 0.70;
  /// Differentiator constant beta of the temporal memory (eq. 1), in [0, 1).
  double beta = 0.30;
  /// Habituation rate tau (eq. 2), per step, in (0, 1].
  double tau = 0.002;
  /// Habituation recovery constant kappa (eq. 2), >= 0. A steadily firing winner settles at
  /// h = kappa / (kappa + gamma) = 0.09 (the paper: 1.0, which settles at 0.5).
  double kappa = 0.1;
  /// Habituation decay constant gamma (eq. 2), >= 0.
  double gamma = 1.0;
  /// a_T of eq. 6 (activity threshold): insert when exp(-||z - w_v||) < a_T. In (0, 1]; sets
  /// the granularity (higher: more units).
  double activity_threshold = 0.9;
  /// Habituation threshold h_T (eq. 6): insert only when the winner's h_v < h_T. In (0, 1]; sets
  /// the growing speed (higher: faster growth).
  double habituation_threshold = 0.7;
  /// I_max: an edge whose age exceeds this many steps is removed. >= 1. (The paper: 100; at
  /// 50 the agent's network falls into the paper's kind of groups, docs/design.md §2.3.)
  int max_edge_age = 50;
  /// An edge that is its other end's last edge does not age out, so a unit goes only as unused
  /// (removal_habituation; docs/notes/core.md §9). The paper: false (GNG's pruning).
  bool keep_last_edge = true;
  /// Insert (eq. 6) only once the activity has stayed below a_T for this many consecutive
  /// steps. >= 1 (the paper: 1, the first such step). At 2 a lone noise sample past the
  /// threshold no longer makes a unit; a new situation, which lasts, still does
  /// (docs/design.md §2.3).
  int novelty_steps = 2;
  /// When the winner's edges age (the paper: every_win). novel_win keeps the groups of a long
  /// run on one route (docs/design.md §2.4); it is an option, off by default.
  EdgeAging edge_aging = EdgeAging::every_win;
  /// Neighbour learning rate e_n = e_v / neighbour_rate_divisor (eq. 5). >= 1.
  double neighbour_rate_divisor = 10.0;
  /// Upper bound on the winner's learning rate e_v (eq. 5 gives e_v = 1 whenever the
  /// quantisation error is the largest seen so far). In (0, 1]; 1 = no cap (the paper).
  double max_winner_rate = 1.0;
  /// Which units are stimulated in the habituation update (the paper: all_units).
  StimulusMode stimulus = StimulusMode::winner_only;
  /// A unit is "unused", and removed, when its habituation exceeds this value ("very close to
  /// 1"). In (0, 1]. Recovering from 0.09 at rate tau * kappa, a unit passes 0.999 after
  /// ~34k steps without a win (the paper's 0.99: ~23k).
  double removal_habituation = 0.999;
  /// Guard against removing a fresh unit (h = 1 at insertion) by habituation (the paper's
  /// reading: once_habituated).
  RemovalGuard removal_guard = RemovalGuard::min_age;
  /// With RemovalGuard::min_age: steps a unit must have lived before it can be removed as
  /// unused. >= 1.
  int removal_min_age = 1000;
  /// Feed z = [x, y] (true) or z = x alone (false: a plain growing network, no temporal memory).
  bool temporal_memory = true;
  /// Hard cap on the number of units (0: no cap). Insertion stops at the cap.
  int max_units = 0;

  /// The paper's reading, literally: every value of docs/design.md §3, eq. 3 stimulating every
  /// unit, no cap on e_v, removal guarded by once_habituated.
  static GtsomParams paper();

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;

  /// The struct's name, for messages ("GtsomParams.<field> must be ...").
  static constexpr const char* kName = "GtsomParams";
  /// Calls f(name, &GtsomParams::field) for every field, in one order: the checkpoint's layout,
  /// validate()'s messages and the Python properties follow it (every field listed: checked
  /// at compile time where the list is used).
  template <class F>
  static constexpr void for_each_field(F&& f) {
    f("alpha", &GtsomParams::alpha);
    f("beta", &GtsomParams::beta);
    f("tau", &GtsomParams::tau);
    f("kappa", &GtsomParams::kappa);
    f("gamma", &GtsomParams::gamma);
    f("activity_threshold", &GtsomParams::activity_threshold);
    f("habituation_threshold", &GtsomParams::habituation_threshold);
    f("max_edge_age", &GtsomParams::max_edge_age);
    f("keep_last_edge", &GtsomParams::keep_last_edge);
    f("novelty_steps", &GtsomParams::novelty_steps);
    f("neighbour_rate_divisor", &GtsomParams::neighbour_rate_divisor);
    f("max_winner_rate", &GtsomParams::max_winner_rate);
    f("stimulus", &GtsomParams::stimulus);
    f("removal_habituation", &GtsomParams::removal_habituation);
    f("removal_guard", &GtsomParams::removal_guard);
    f("removal_min_age", &GtsomParams::removal_min_age);
    f("temporal_memory", &GtsomParams::temporal_memory);
    f("max_units", &GtsomParams::max_units);
    f("edge_aging", &GtsomParams::edge_aging);
  }
};

/// What one call of Gtsom::step did.
struct GtsomStep {
  UnitId winner = -1;           ///< best-matching unit v (the unit that won the competition)
  UnitId second = -1;           ///< second-best unit s (-1 while the network has one unit)
  double distance = 0.0;        ///< quantisation error ||z - w_v|| (before adaptation)
  UnitId inserted = -1;         ///< unit created in this step, or -1
  std::vector<UnitId> removed;  ///< units removed in this step (never the winner)
};

/// A growing temporal self-organizing map.
class Gtsom {
 public:
  /// \param input_dim number of raw input components (>= 1).
  explicit Gtsom(int input_dim, GtsomParams params = {});

  /// Largest |x_i| an input may have. Beyond it the squared distances overflow to infinity
  /// and the adaptive rate of eq. 5 becomes inf / inf = NaN, which would poison every weight.
  static constexpr double kMaxAbsInput = 1e100;
  /// Index of the first of x[0..n) that is NaN, infinite or beyond ±kMaxAbsInput; -1 if none.
  static Eigen::Index first_bad_input(const double* x, Eigen::Index n);
  /// Why a value first_bad_input found is refused: "NaN", "infinite", or the value and the
  /// bound (for error messages that name the element themselves).
  static std::string why_refused(double value);

  /// One step on raw input x (size input_dim, every |x_i| <= kMaxAbsInput). Throws
  /// std::invalid_argument naming the component on a wrong size, NaN, infinity or a value
  /// beyond the bound, and then changes nothing.
  GtsomStep step(const Eigen::Ref<const Eigen::VectorXd>& x);
  /// Pointer form of step for callers that own plain buffers and have checked them (no
  /// validation: see first_bad_input).
  GtsomStep step(const double* x);

  /// Clear the temporal memory (x̄ = y = 0), e.g. at an episode start. Units and edges stay.
  void reset_memory();

  int input_dim() const { return input_dim_; }
  /// Dimension of z: 2 * input_dim with temporal memory, input_dim without.
  int weight_dim() const { return weight_dim_; }
  int n_units() const { return static_cast<int>(ids_.size()); }
  int n_edges() const;
  const GtsomParams& params() const { return params_; }
  /// Total steps taken.
  std::int64_t steps() const { return steps_; }
  /// The running maximum p(t) of eq. 5.
  double max_distance_seen() const { return p_; }

  /// Unit ids in storage order (the order of the rows of weights()).
  const std::vector<UnitId>& ids() const { return ids_; }
  /// Weights, one row per unit in ids() order (n_units x weight_dim); a copy.
  Eigen::MatrixXd weights() const;
  /// Habituation of each unit in ids() order; a copy.
  Eigen::VectorXd habituation() const;
  /// The current z(t) = [x(t), y(t)] (or x(t) without temporal memory).
  const Eigen::VectorXd& last_input() const { return z_; }
  /// The integrator state x̄(t) of eq. 1.
  const Eigen::VectorXd& memory_integrator() const { return xbar_; }
  /// The differentiator output y(t) of eq. 1.
  const Eigen::VectorXd& memory_output() const { return y_; }

  /// Edges as (id_a, id_b) with id_a < id_b, sorted; ages in the same order.
  struct EdgeList {
    std::vector<std::pair<UnitId, UnitId>> endpoints;
    std::vector<int> ages;
  };
  EdgeList edges() const;

  bool has_unit(UnitId id) const;
  /// Storage row of a unit; throws std::out_of_range for an unknown id.
  int index_of(UnitId id) const;
  /// Weight vector of one unit (a copy); throws std::out_of_range for an unknown id.
  Eigen::VectorXd weight(UnitId id) const;
  /// Graph neighbours of one unit, sorted; throws std::out_of_range for an unknown id.
  std::vector<UnitId> neighbours(UnitId id) const;

  /// Connected components of the unit graph ("groups", the paper's figure 4): each sorted by
  /// id, the list sorted by smallest id.
  std::vector<std::vector<UnitId>> groups() const;
  /// The group (connected component) of one unit, sorted by id, into out (its capacity is
  /// reused: cheap enough to call every step). Throws std::out_of_range for an unknown id.
  /// The components are computed once per change of the graph (a unit or an edge added or
  /// removed; an edge's age is no change) and kept: a call between changes copies one group.
  /// That cache makes this const method unsafe to call from two threads at once on one network.
  void group_of(UnitId id, std::vector<UnitId>& out) const;
  /// The group of one unit, sorted by id (a new vector).
  std::vector<UnitId> group_of(UnitId id) const;
  /// Group index (into groups()) of every unit, in ids() order.
  std::vector<int> group_labels() const;

  /// Write the whole network (parameters, memory, units, edges, counters) exactly, so that a
  /// loaded copy continues bit for bit like the original. Versioned binary format.
  void save(std::ostream& os) const;
  /// Read a network written by save(); throws std::runtime_error on a wrong or corrupt stream.
  static Gtsom load(std::istream& is);

 private:
  struct Edge {
    int to;   // storage index of the other end
    int age;  // steps since v and s last were this pair
  };

  GtsomStep step_impl(const double* x);
  void squared_distances(int n, double* out) const;
  void habituate_all(int n, double tau, double kappa, double gamma);
  void update_memory(const double* x);
  int add_unit(const Eigen::Ref<const Eigen::VectorXd>& w);
  void remove_unit(int index);
  void connect(int a, int b);
  void disconnect(int a, int b);
  Edge* find_edge(int a, int b);

  int input_dim_;
  int weight_dim_;
  GtsomParams params_;

  // Temporal memory (eq. 1) and the current input z.
  Eigen::VectorXd xbar_, y_, z_;

  // Units in storage order. weights_ is capacity x weight_dim, row i = unit i, column-major:
  // component j of every unit is contiguous, so the winner search runs across units in SIMD
  // lanes. The capacity is a multiple of the kernel's block of 8 units (16, then doubling);
  // rows past n_units() are zero.
  Eigen::MatrixXd weights_;
  Eigen::VectorXd hab_;
  Eigen::VectorXd min_hab_;         // lowest habituation each unit has had (guard)
  std::vector<std::int64_t> born_;  // step at which each unit was inserted
  std::vector<UnitId> ids_;
  std::vector<std::vector<Edge>> adj_;
  std::vector<int> index_of_id_;  // id -> storage index, -1 once removed
  UnitId next_id_ = 0;

  double p_ = 0.0;  // running max of the quantisation error (eq. 5)
  std::int64_t steps_ = 0;
  int novel_run_ = 0;  // consecutive steps with activity below a_T (novelty_steps)

  // Scratch buffers reused every step (no allocation in the hot path).
  Eigen::ArrayXd dist_, stim_;
  Eigen::VectorXd x_scratch_;
  std::vector<int> isolated_scratch_;   // ends of the winner's aged-out edges
  std::vector<UnitId> doomed_scratch_;  // units to remove this step

  // group_of's cache of the connected components, valid until the graph changes (connect,
  // disconnect, add_unit, remove_unit clear groups_valid_; a loaded network starts without).
  // Derived from adj_ alone: a checkpoint need not store it.
  void compute_groups() const;
  mutable bool groups_valid_ = false;
  mutable std::vector<int> group_of_index_;                 // storage index -> component
  mutable std::vector<std::vector<UnitId>> group_members_;  // per component, sorted ids
};

}  // namespace gtsom_nav
