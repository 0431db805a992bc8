#pragma once
/// \file q_learner.hpp
/// Tabular Q-learning over a state set that grows and shrinks while it learns (docs/design.md
/// §5). A decision is held while the state stays the same and updated once when it changes, by
/// the plain or the semi-Markov return (RewardMode); options: Watkins's Q(lambda) traces
/// (trace_decay), a count bonus (count_bonus) and Dyna-Q planning (planning_steps). Removing a
/// state takes its Q-values, traces and models with it. One seeded std::mt19937_64, turned into
/// numbers here, so a seed gives the same actions on every platform. The equations, and why the
/// updates stay sound when states vanish: docs/notes/core.md §2.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <random>
#include <set>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "gtsom_nav/state_space.hpp"

namespace gtsom_nav {

/// Which return a held decision is updated with (docs/design.md §5 leaves it open).
enum class RewardMode : std::uint8_t {
  /// G = r_0 + ... + r_{k-1}, bootstrap discount^1: the rewards gathered since the last update
  /// count as one reward. The literal reading of docs/design.md §5 (the paper's formula).
  sum = 0,
  /// G = sum_{i<k} discount^i r_i, bootstrap discount^k: the discounted semi-Markov return of an
  /// option that lasted k steps. Consistent with the per-step discount.
  semi_markov = 1,
};

/// Which modelled pairs Dyna-Q planning replays (planning_steps of them per real update).
enum class PlanningOrder : std::uint8_t {
  /// Drawn uniformly at random (Dyna-Q, Sutton 1990).
  random = 0,
  /// The largest expected change first (prioritized sweeping, Moore & Atkeson 1993): a pair
  /// is queued when the value of the state its model predicts changed its target by more
  /// than QLearner::kSweepThreshold, so one visit to the goal reaches back along every
  /// observed transition that leads there, planning_steps updates per real update.
  prioritized = 1,
};

/// Parameters of the learner. Defaults are the paper's values (docs/design.md §3).
struct QLearnerParams {
  /// Number of actions (the robot: 0 turn left, 1 turn right, 2 forward, per the World), in
  /// [1, QLearner::kMaxActions = 1024].
  int n_actions = 3;
  /// Step size of the update, in (0, 1]. The paper: 0.9.
  double learning_rate = 0.9;
  /// Discount gamma_Q per primitive step, in [0, 1]. The paper: 0.95.
  double discount = 0.95;
  /// Probability of a uniformly random action at a decision, in [0, 1]. The paper: 0.05.
  double epsilon = 0.05;
  /// How the rewards of a held decision are turned into its return.
  RewardMode reward_mode = RewardMode::sum;
  /// Q-value of every action of a new state that inherits nothing, |.| <= 1e100
  /// (QLearner::kMaxAbsValue). docs/design.md §5: 0.
  double initial_value = 0.0;
  /// A decision held this many steps in one state ends as if the state had changed (updated
  /// from that same state and decided anew; docs/notes/core.md §2). Primitive steps, >= 0;
  /// 0 = never (the paper).
  int max_hold_steps = 0;
  /// lambda of Watkins's Q(lambda) (docs/notes/core.md §2), in [0, 1]; config key
  /// q_learning.lambda (an alias). 0 = one-step Q-learning, the paper's learner, bit for bit.
  double trace_decay = 0.0;
  /// beta of the count bonus beta / sqrt(n(s, a)) added to the return of every update (see
  /// docs/notes/core.md §2). Reward units, in [0, 1e100]; 0 = off.
  double count_bonus = 0.0;
  /// Dyna-Q planning updates after every real update (docs/notes/core.md §2), in
  /// [0, QLearner::kMaxPlanningSteps]; 0 = off (the paper's learner).
  int planning_steps = 0;
  /// kappa of Dyna-Q+'s bonus kappa * sqrt(tau) in planning updates (docs/notes/core.md §2).
  /// Reward units per sqrt(update), in [0, 1e100]; 0 = off (Dyna-Q).
  double planning_bonus = 0.0;
  /// An epsilon-random action skips the actions tried in the state whose value is more than
  /// this below the state's best (docs/notes/core.md §2). Reward units, in [0, 1e100]; 0 = off
  /// (the paper's uniform draw).
  double random_action_margin = 0.0;
  /// Which pairs planning replays (with planning_steps > 0).
  PlanningOrder planning_order = PlanningOrder::random;

  /// Throws std::invalid_argument naming the first bad field ("QLearnerParams.<field> ...").
  void validate() const;

  /// The struct's name, for messages ("QLearnerParams.<field> must be ...").
  static constexpr const char* kName = "QLearnerParams";
  /// Calls f(name, &QLearnerParams::field) for every field, in one order: the checkpoint's layout,
  /// validate()'s messages and the Python properties follow it (every field listed: checked
  /// at compile time where the list is used).
  template <class F>
  static constexpr void for_each_field(F&& f) {
    f("n_actions", &QLearnerParams::n_actions);
    f("learning_rate", &QLearnerParams::learning_rate);
    f("discount", &QLearnerParams::discount);
    f("epsilon", &QLearnerParams::epsilon);
    f("reward_mode", &QLearnerParams::reward_mode);
    f("initial_value", &QLearnerParams::initial_value);
    f("max_hold_steps", &QLearnerParams::max_hold_steps);
    f("trace_decay", &QLearnerParams::trace_decay);
    f("count_bonus", &QLearnerParams::count_bonus);
    f("planning_steps", &QLearnerParams::planning_steps);
    f("planning_bonus", &QLearnerParams::planning_bonus);
    f("random_action_margin", &QLearnerParams::random_action_margin);
    f("planning_order", &QLearnerParams::planning_order);
  }
};

/// Adds one constant to [first, last) so that its largest value becomes `best`: the learnt
/// preferences between actions stay, their level goes (the shift of QLearner::add_state's
/// shifted copy and of StateSpaceParams::unit_prior). Nothing for an empty range.
void shift_best_to(double* first, double* last, double best);

/// The outcome of a held decision, as the planning model keeps it.
struct Transition {
  /// The return G of the decision (reward units, per reward_mode; no count bonus).
  double return_value = 0.0;
  /// The factor of max_a' Q(next_state, a') in the target: discount^m, 0 when terminal.
  double bootstrap = 0.0;
  /// The state the decision ended in; kNoState when terminal.
  StateId next_state = kNoState;
  /// QLearner::n_updates() after this decision's last real update (the clock of
  /// planning_bonus).
  std::int64_t updated_at = 0;
};

/// Epsilon-greedy tabular Q-learning with held decisions over a changing state set.
class QLearner {
 public:
  /// A trace below this (absolute; traces are in [0, 1]) is dropped as 0.
  static constexpr double kTraceCutoff = 1e-6;
  /// Largest |reward|, |Q-value| (set_q_values, initial_value) and count_bonus the learner
  /// takes. With rewards this small a held return summed over 1e9 steps and its Q-value
  /// stay finite for any discount < 1 (|Q| <= max |G| / (1 - discount)); 1e308 three
  /// times overflowed to inf.
  static constexpr double kMaxAbsValue = 1e100;
  /// Largest n_actions: every state stores a value, a trace and a count per action (24 bytes).
  static constexpr int kMaxActions = 1024;
  /// Largest planning_steps: each costs one draw and one max over n_actions values.
  static constexpr int kMaxPlanningSteps = 100000;
  /// PlanningOrder::prioritized queues a pair only when its target moved by more than this
  /// (reward units): a hundredth of the robot's step cost.
  static constexpr double kSweepThreshold = 0.01;

  /// Validates params. seed: the generator's seed (every random draw of the learner).
  explicit QLearner(QLearnerParams params = {}, std::uint64_t seed = kDefaultSeed);

  // ---- the state set ---------------------------------------------------------------------
  /// Create the Q-values of a new state: a copy of inherit_from's (when it is not kNoState),
  /// else initial_value. shifted (with inherit_from): the copy is shifted so that its best
  /// action is at initial_value (the preferences without the cost-to-go; what
  /// StateSpaceParams::frontier_optimism asks at a frontier). Throws std::invalid_argument if
  /// state < 0 or already present, and std::out_of_range if inherit_from is not a known state.
  void add_state(StateId state, StateId inherit_from = kNoState, bool shifted = false);
  /// Drop a state and all its per-state data; returns false for an unknown state. If the held
  /// decision was made in it, that decision is dropped without an update (there is nothing
  /// left to update) and the next act() decides afresh.
  bool remove_state(StateId state);
  /// Drop several states (e.g. what StateSpace::remove_unit returned); returns how many.
  /// All or nothing: an id listed twice (std::invalid_argument) or unknown (std::out_of_range)
  /// is refused before any state is removed.
  int remove_states(const std::vector<StateId>& states);
  /// Whether a state has Q-values here.
  bool has_state(StateId state) const { return row_of_.count(state) > 0; }
  /// Number of states with Q-values.
  int n_states() const { return static_cast<int>(state_of_row_.size()); }
  /// Every state with Q-values, sorted by id.
  std::vector<StateId> states() const;

  // ---- acting and learning ---------------------------------------------------------------
  /// The action for the current state. At an episode start (or after the held decision was
  /// dropped) decides epsilon-greedily. In the same state as the held decision: returns the
  /// held action, no update (unless max_hold_steps ended it). In a new state, after at least
  /// one observe_reward: updates the held decision (docs/notes/core.md §2), then decides.
  /// Throws std::out_of_range for a state without Q-values (add it first).
  int act(StateId state);
  /// add_state(obs.state, obs.inherit_from, obs.frontier) when obs.is_new, then act(obs.state).
  int act(const StateObservation& obs);
  /// The reward of the primitive step just taken with the held action (finite). Throws
  /// std::logic_error when no decision has been made this episode. Rewards that arrive after
  /// the held decision was dropped (its state removed) are discarded until the next act().
  void observe_reward(double reward);
  /// The episode ends. terminal (goal, collision): the held decision is updated with
  /// bootstrap 0. Not terminal (a time-out): updated bootstrapping from next_state, the state
  /// the robot is in (it may equal the held state), or dropped if next_state is kNoState.
  /// Nothing is updated when no reward was observed since the last decision. Then the held
  /// decision and every trace are cleared. Throws std::out_of_range for an unknown next_state.
  void end_episode(bool terminal, StateId next_state = kNoState);
  /// Forget the held decision and every trace without an update (e.g. before the first
  /// episode of a resumed run). Q-values and counts stay.
  void reset_episode();

  // ---- inspection ------------------------------------------------------------------------
  /// Q-values of one state (n_actions values, a copy); throws std::out_of_range.
  std::vector<double> q_values(StateId state) const;
  /// Overwrite the Q-values of one state (n_actions values, |.| <= kMaxAbsValue); throws
  /// std::out_of_range for an unknown state, std::invalid_argument for a wrong size or a
  /// non-finite or too large value.
  void set_q_values(StateId state, const std::vector<double>& values);
  /// max_a Q(state, a); throws std::out_of_range.
  double value(StateId state) const;
  /// argmax_a Q(state, a), the lowest index on ties (no random draw); throws std::out_of_range.
  int greedy_action(StateId state) const;
  /// argmax_a Q(state, a) with ties broken uniformly at random by the learner's generator (one
  /// index draw, as a greedy decision of act() makes); no update, nothing else changes. What
  /// greedy evaluation uses: the fixed lowest-index rule would turn left forever in a state
  /// whose values are still all equal. Throws std::out_of_range.
  int sample_greedy_action(StateId state);
  /// Eligibility traces of one state (n_actions values in [0, 1], a copy); throws
  /// std::out_of_range.
  std::vector<double> traces(StateId state) const;
  /// Number of states with a live (nonzero) trace.
  int n_active_traces() const { return static_cast<int>(active_rows_.size()); }
  /// Updates made of each action of one state (n_actions counts, a copy; the n of the count
  /// bonus); throws std::out_of_range.
  std::vector<std::int64_t> update_counts(StateId state) const;
  /// What an action would give, learnt without taking it (a sensor's prediction: a forward
  /// step the scan shows blocked ends in a collision): a terminal one-step update of
  /// (state, action) toward return_value, counted as an update of the pair (n(s, a), the
  /// planning model, then planning as after a real update), applied to the pair alone (no
  /// traces). A decision held in state with this action ends first, updated as if the state
  /// had changed; the next act(state) decides anew. Throws std::out_of_range for an unknown
  /// state or an action outside [0, n_actions) and std::invalid_argument for a return that is
  /// not finite or beyond kMaxAbsValue, before anything changes.
  void learn_outcome(StateId state, int action, double return_value);

  /// The planning model of one (state, action): its last real outcome, or nullopt when there
  /// is none (never updated, planning off, or dropped since its next state was removed).
  /// Throws std::out_of_range for an unknown state or action.
  std::optional<Transition> model(StateId state, int action) const;
  /// Number of (state, action) pairs with a model (what planning draws from).
  int n_modelled() const { return static_cast<int>(modelled_.size()); }
  /// Planning updates made so far.
  std::int64_t n_planning_updates() const { return n_planning_updates_; }

  const QLearnerParams& params() const { return params_; }
  /// The seed the generator was created with.
  std::uint64_t seed() const { return seed_; }
  /// State of the held decision, or kNoState.
  StateId current_state() const { return current_state_; }
  /// The held action, or -1.
  int current_action() const { return current_action_; }
  /// Primitive steps (observe_reward calls) since the held decision was made.
  int pending_steps() const { return pending_steps_; }
  /// G accumulated so far for the held decision (per reward_mode).
  double pending_return() const { return pending_return_; }
  /// Q-updates made so far.
  std::int64_t n_updates() const { return n_updates_; }
  /// Decisions made so far (epsilon-greedy draws).
  std::int64_t n_decisions() const { return n_decisions_; }
  /// Decisions that took the random (exploring) branch.
  std::int64_t n_explorations() const { return n_explorations_; }

  /// Write everything (parameters, seed, generator state, Q-table, held decision, counters)
  /// exactly, so that a loaded copy continues bit for bit. Versioned binary format.
  void save(std::ostream& os) const;
  /// Read a learner written by save(); throws std::runtime_error on a wrong or corrupt stream.
  static QLearner load(std::istream& is);

 private:
  int row(StateId state, const char* who) const;
  double* row_values(int r) { return values_.data() + static_cast<std::size_t>(r) * n_actions_; }
  const double* row_values(int r) const {
    return values_.data() + static_cast<std::size_t>(r) * n_actions_;
  }
  double* row_traces(int r) { return traces_.data() + static_cast<std::size_t>(r) * n_actions_; }
  const double* row_traces(int r) const {
    return traces_.data() + static_cast<std::size_t>(r) * n_actions_;
  }
  std::int64_t* row_counts(int r) {
    return counts_.data() + static_cast<std::size_t>(r) * n_actions_;
  }
  void update_held(StateId next_state);  // kNoState: terminal (bootstrap 0)
  void update_along_traces(int r, std::size_t a, double step, double bootstrap);
  bool planning() const { return params_.planning_steps > 0; }
  void remember(int r, std::size_t a, const Transition& t);  // the model of (row r, a)
  void forget_model(StateId state, int r, std::size_t a);    // drop it (if any), O(1)
  void plan();                                               // planning_steps Dyna-Q updates
  bool prioritized() const {
    return planning() && params_.planning_order == PlanningOrder::prioritized;
  }
  // The target of (row r, a)'s model (bonuses included), or nullopt without a model or when
  // the state it predicts is gone (the model is then dropped).
  std::optional<double> model_target(int r, std::size_t a);
  void queue_pair(StateId state, int action, double priority);  // keeps the larger priority
  void queue_predecessors(StateId state);  // the pairs whose model predicts state
  void forget_models_into(StateId state);  // drop the models that predict a removed state
  // The row of pred when its model of action still predicts state, else -1.
  int row_predicting(StateId pred, int action, StateId state) const;
  void decide(StateId state);
  void clear_held();
  void clear_traces();
  void activate_row(int r);    // put r in the live-trace list (if not there)
  void deactivate_row(int r);  // take r out of it (if there), O(1)
  double uniform01();          // [0, 1), 53 random bits
  int uniform_index(int n);    // [0, n), unbiased

  QLearnerParams params_;
  std::size_t n_actions_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;

  // Dense per-state storage: row r holds state_of_row_[r]; values_ is n_rows x n_actions.
  std::unordered_map<StateId, int> row_of_;
  std::vector<StateId> state_of_row_;
  std::vector<double> values_;
  std::vector<double> traces_;        // n_rows x n_actions, in [0, 1]
  std::vector<std::int64_t> counts_;  // n_rows x n_actions: updates of (s, a)
  std::vector<int> active_pos_;       // per row: index in active_rows_, or -1
  std::vector<int> active_rows_;      // rows with a live trace, in no particular order
  // Planning model (planning_steps > 0), n_rows x n_actions like values_:
  std::vector<Transition> models_;
  std::vector<int> model_pos_;  // index of (row's state, a) in modelled_, or -1: no model
  std::vector<std::pair<StateId, int>> modelled_;  // pairs with a model, in the draw order
  std::int64_t n_planning_updates_ = 0;
  // Prioritized sweeping: per predicted state, the pairs whose model predicted it (checked
  // when read: a model may since predict another state), and the queue, largest priority
  // first, ties by (state, action): (-priority, state, action), with each pair's priority.
  std::unordered_map<StateId, std::vector<std::pair<StateId, int>>> predecessors_;
  std::set<std::tuple<double, StateId, int>> queue_;
  std::unordered_map<std::int64_t, double> queued_;  // state * kMaxActions + action -> priority

  // The held decision.
  StateId current_state_ = kNoState;
  int current_action_ = -1;
  int pending_steps_ = 0;
  double pending_return_ = 0.0;
  double pending_discount_ = 1.0;  // discount^pending_steps_
  bool in_episode_ = false;        // a decision was made since the last episode end

  std::int64_t n_updates_ = 0;
  std::int64_t n_decisions_ = 0;
  std::int64_t n_explorations_ = 0;
  std::vector<int> ties_;  // scratch
};

}  // namespace gtsom_nav
