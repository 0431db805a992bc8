#pragma once
/// \file agent.hpp
/// The whole system of the paper, one step at a time (docs/design.md §1): World --(RangeScan,
/// Odometry)--> Gtsom (winner) + GridMapper (pose) --(StateQuery)--> StateSpace
/// --(StateObservation)--> QLearner --> Action, each level seeing the one below only through
/// those small structs. Exploration bonuses are learning-only (never in a recorded reward). One
/// run seed; each component's generator is seeded from it (component_seed), so the same seed
/// gives the same run, bit for bit. The step in detail: docs/notes/core.md §6.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "gtsom_nav/grid_mapper.hpp"
#include "gtsom_nav/gtsom.hpp"
#include "gtsom_nav/maze.hpp"
#include "gtsom_nav/q_learner.hpp"
#include "gtsom_nav/state_space.hpp"
#include "gtsom_nav/world.hpp"

namespace gtsom_nav {

/// The checkpoint tag of Agent::save and Agent::load when none is given.
inline constexpr const char* kDefaultCheckpointTag = "";

/// The frontier bonus: an incentive to go where the map is still unknown, from the occupancy
/// grid. Per primitive step, the learner's reward gets
///
///     frontier_bonus * (area, m², of the cells within frontier_radius of the pose estimated
///                       before the step that this step's scan turned from unknown to known)
///
/// (the information this step gained near the robot, in m²; MRPT's never-observed cells are
/// those at probability 0.5). Chosen over "the fraction of unknown cells near the robot": in a
/// maze the cells behind the walls are never observed, so that fraction never reaches 0 and
/// rewards standing near outer walls forever; the gain is 0 once the neighbourhood is mapped,
/// which is when exploring it has nothing left to give. Cost: two reads of a bounded window of
/// (2 frontier_radius / resolution)² cells per step (GridMapper::count_cells), not the map.
struct ExplorationParams {
  /// Reward per m² of the disc newly observed by a step; finite, >= 0; 0 = off (the paper).
  /// A forward step of 0.5 m into an unmapped corridor observes about 0.5 m² in a 1.5 m disc.
  double frontier_bonus = 0.0;
  /// Radius of the disc around the robot, metres, in (0, 10].
  double frontier_radius = 1.5;
  /// Before each decision, a forward step the scan shows blocked (collision_check.hpp: a return
  /// within the disc the step would sweep) is learnt as the collision it would be, without
  /// taking it (QLearner::learn_outcome with world.collision_reward): what one place taught
  /// about walls, the sensor tells in every other. false = off (the paper: the robot learns a
  /// wall by hitting it).
  bool predict_collisions = false;

  /// Throws std::invalid_argument naming the first bad field ("ExplorationParams.<field> ...").
  void validate() const;

  /// The struct's name, for messages ("ExplorationParams.<field> must be ...").
  static constexpr const char* kName = "ExplorationParams";
  /// Calls f(name, &ExplorationParams::field) for every field, in one order: the checkpoint's
  /// layout, validate()'s messages and the Python properties follow it (every field listed: checked
  /// at compile time where the list is used).
  template <class F>
  static constexpr void for_each_field(F&& f) {
    f("frontier_bonus", &ExplorationParams::frontier_bonus);
    f("frontier_radius", &ExplorationParams::frontier_radius);
    f("predict_collisions", &ExplorationParams::predict_collisions);
  }
};

/// What the GTSOM is fed. The paper's robot feeds the network its raw scan, each
/// range divided by range_max (sectors = 0, the default). A real scanner's
/// 181 or 361 rays are reduced instead (scan_reduction.hpp, the same reduction as `gtsom-nav
/// replay`): `sectors` equal angular sectors, each its shortest valid range clipped at
/// clip_range and divided by it, a sector with no valid return reading 1.
struct GtsomInputParams {
  /// Sectors of the reduced scan, the network's input size, in [0, world.n_rays]; 0 = the raw
  /// scan (n_rays inputs, range / range_max).
  int sectors = 0;
  /// Clipping distance of the reduction, metres, in [0, 10000]; 0 = the world's range_max.
  /// Ignored when sectors = 0.
  double clip_range = 0.0;

  /// Throws std::invalid_argument naming the first bad field ("GtsomInputParams.<field> ...").
  void validate() const;
  /// The network's input size for a sensor of n_rays rays: sectors, or n_rays when 0.
  int input_dim(int n_rays) const { return sectors > 0 ? sectors : n_rays; }

  /// The struct's name, for messages ("GtsomInputParams.<field> must be ...").
  static constexpr const char* kName = "GtsomInputParams";
  /// Calls f(name, &GtsomInputParams::field) for every field, in one order: the checkpoint's
  /// layout, validate()'s messages and the Python properties follow it (every field listed: checked
  /// at compile time where the list is used).
  template <class F>
  static constexpr void for_each_field(F&& f) {
    f("sectors", &GtsomInputParams::sectors);
    f("clip_range", &GtsomInputParams::clip_range);
  }
};

/// Every parameter of every level, and the run's seed.
struct AgentParams {
  WorldParams world;              ///< execution level: robot, sensors, odometry noise, task
  GtsomParams gtsom;              ///< clustering: the network
  GridMapperParams mapper;        ///< clustering: map and localization
  StateSpaceParams state_space;   ///< clustering: state identification
  QLearnerParams q_learning;      ///< planning
  ExplorationParams exploration;  ///< learning-only exploration bonuses that need the map
  GtsomInputParams gtsom_input;   ///< what the network is fed: the raw or a reduced scan
  std::uint64_t seed = 0;         ///< the run's seed; every generator is derived from it

  /// Throws std::invalid_argument naming the first bad field ("AgentParams.world.n_rays...").
  void validate() const;
};

/// The seed of one component's generator, from the run seed (SplitMix64 of seed and a
/// component tag), so that components draw independent streams.
std::uint64_t component_seed(std::uint64_t run_seed, std::uint64_t component);

/// One row of episodes.csv: what one episode did.
struct EpisodeRecord {
  std::int64_t episode = 0;            ///< 0-based index since the agent was built
  double total_reward = 0.0;           ///< sum of the step rewards
  int steps = 0;                       ///< primitive steps (actions) taken
  Outcome outcome = Outcome::running;  ///< Goal, Collision or Timeout
  int n_units = 0;                     ///< GTSOM units at the episode's end
  int n_groups = 0;                    ///< GTSOM groups (connected components) at the end
  int n_states = 0;                    ///< Markov states at the end
  double ate = 0.0;                    ///< mapper's absolute trajectory error, metres (RMSE)
  double final_position_error = 0.0;   ///< mapper's position error at the last step, metres
  /// Index into the maze's starts the episode began at (the world's start_index); -1 when it
  /// began on an observation made elsewhere (begin_episode with a scan and a start pose: a
  /// live robot's episode, which begins at no start of the maze).
  int start_index = -1;

  /// The struct's name, for messages and the Python repr.
  static constexpr const char* kName = "EpisodeRecord";
  /// Calls f(name, &EpisodeRecord::field) for every field, in order (the Python properties, to_dict
  /// and repr follow it).
  template <class F>
  static constexpr void for_each_field(F&& f) {
    f("episode", &EpisodeRecord::episode);
    f("total_reward", &EpisodeRecord::total_reward);
    f("steps", &EpisodeRecord::steps);
    f("outcome", &EpisodeRecord::outcome);
    f("n_units", &EpisodeRecord::n_units);
    f("n_groups", &EpisodeRecord::n_groups);
    f("n_states", &EpisodeRecord::n_states);
    f("ate", &EpisodeRecord::ate);
    f("final_position_error", &EpisodeRecord::final_position_error);
    f("start_index", &EpisodeRecord::start_index);
  }
};

/// What one Agent::step did (and, with action -1, what begin_episode observed).
struct AgentStep {
  std::int64_t episode = 0;            ///< 0-based episode index
  int action = -1;                     ///< action taken (Action as int); -1 at an episode start
  double reward = 0.0;                 ///< reward of the step
  Outcome outcome = Outcome::running;  ///< Running, or how the episode ended
  UnitId winner = -1;                  ///< GTSOM winner for the observation after the step
  StateId state = kNoState;            ///< Markov state after the step
  bool new_state = false;              ///< whether that state was created now
  Pose2D true_pose;                    ///< simulator's pose after the step (evaluation only)
  Pose2D estimated_pose;               ///< mapper's estimate after the step
  int episode_step = 0;                ///< steps since the episode began
  /// Learning-only bonus the learner got on top of `reward` this step (frontier bonus), reward
  /// units; 0 when off. Not part of any recorded reward.
  double exploration_bonus = 0.0;
};

/// The agent of the paper: owns the world and every level.
class Agent {
 public:
  /// Validates params and the maze (for the robot's radius); builds every component with
  /// its derived seed. Throws std::invalid_argument naming what is wrong.
  Agent(Maze maze, AgentParams params);
  ~Agent();
  Agent(Agent&&) noexcept;
  Agent& operator=(Agent&&) noexcept;
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  /// Start an episode: world reset at a random start, network memory cleared, the mapper
  /// told the start pose, the first observation identified. Throws std::logic_error while an
  /// episode is running.
  void begin_episode();
  /// begin_episode() at maze().starts()[start_index] instead of a random start (World::reset_at;
  /// std::out_of_range for a bad index).
  void begin_episode(int start_index);
  /// One primitive step of the running episode: choose_action(), the world steps, observe().
  /// Throws std::logic_error outside an episode.
  AgentStep step();

  // ---- observations from outside (a live robot: gtsom_nav.ros) ---------------------------
  // The same per-step logic as step(), with the world's part done by the caller: the agent's
  // own world is not touched. A step is choose_action() then observe() of what the action did.
  /// Start an episode on an observation made elsewhere: `first.scan` (the world's sensor
  /// layout: world.n_rays rays) and `first.true_pose`, the start pose the mapper is told (as
  /// begin_episode tells it the world's start). Throws std::logic_error while an episode runs,
  /// std::invalid_argument for a scan of another ray count.
  void begin_episode(const WorldStep& first);
  /// The action of the running episode's current state, chosen as step() chooses it (the
  /// learner's epsilon-greedy draw, or greedy with learning off); once per step. Throws
  /// std::logic_error outside an episode or when the last chosen action awaits observe().
  int choose_action();
  /// What the chosen action did, observed elsewhere: `ws.scan` and `ws.odometry` after it, the
  /// task's `ws.reward` and `ws.outcome` (running, or goal / collision / timeout: the episode
  /// ends), `ws.true_pose` (for the mapper's error figures and its ground_truth mode only; NaN
  /// when unknown) and `ws.episode_step`. A ray flagged invalid in `scan.valid` (no return)
  /// feeds the network as a ray that saw nothing. Returns the AgentStep as step() does. Throws
  /// std::logic_error without a chosen action, std::invalid_argument for a scan of another ray
  /// count.
  AgentStep observe(const WorldStep& ws);
  /// Whether an episode is running.
  bool in_episode() const;
  /// A whole episode (begin_episode, then step until it ends); its record is appended to
  /// history().
  EpisodeRecord run_episode();
  /// n_episodes episodes; returns their records.
  std::vector<EpisodeRecord> run(int n_episodes);

  /// Records of every finished episode, oldest first.
  const std::vector<EpisodeRecord>& history() const;
  /// Primitive steps taken since construction.
  std::int64_t total_steps() const;

  /// Keep a trace of every observation (an AgentStep per step, and one with action -1 per
  /// episode start) from now on, or stop keeping it (the trace kept so far stays). Off by
  /// default; ~100 bytes per step.
  void set_recording(bool on);
  bool recording() const;
  /// The trace kept so far, oldest first.
  const std::vector<AgentStep>& trace() const;
  /// Drop the trace kept so far.
  void clear_trace();

  // ---- greedy evaluation support (evaluation.hpp runs it on a copy) ----------------------
  /// Learning on (the default) or off. Off: every decision is greedy on the current Q-values,
  /// QLearner::sample_greedy_action (ties broken at random by the learner's generator), and no
  /// reward reaches the learner, so no Q-value changes and no exploration bonus applies. The
  /// network and the mapper still adapt (they must, to identify states), new states still get
  /// Q-values (inherited or initial) and removed units still take theirs away. Not saved: a loaded
  /// agent learns. Switch it only between episodes (std::logic_error otherwise).
  void set_learning(bool on);
  bool learning() const;
  /// Reseed the world's generator (range and odometry noise, start draws) between episodes:
  /// World::reseed. Evaluation copies take their noise from a seed of their own this way.
  /// std::logic_error while an episode is running.
  void reseed_world(std::uint64_t seed);
  /// Overwrite one state's Q-values (a hand-made policy, tests): QLearner::set_q_values and its
  /// errors.
  void set_q_values(StateId state, const std::vector<double>& values);

  /// Keep what the agent learnt and change its world: `maze` replaces the maze (the world is
  /// rebuilt on it; its generator goes on). With new_place false (a moved goal, a closed door:
  /// the same place), the map, the states and their Q-values stay, and the map updates as the
  /// robot sees the change. With new_place true (another building), what is bound to the old
  /// place goes: the map starts empty and every state is dropped with its Q-values; what holds
  /// anywhere stays: the network (its units and groups), the learner's generator and
  /// counters, and, for StateSpaceParams::unit_prior, each unit's mean Q-values over the
  /// states it had, which its new states then start from. Only between episodes
  /// (std::logic_error); a maze the robot does not fit is refused (std::invalid_argument)
  /// and nothing changes. A checkpoint written after it names the new maze.
  void set_maze(Maze maze, bool new_place = false);

  /// Write the whole agent exactly (network, state table, Q-values, map and localization,
  /// every generator's state, counters, episode records) in a versioned binary format, so
  /// that a loaded agent continues bit for bit. Only between episodes (std::logic_error
  /// otherwise). `tag` is stored and checked on load: the experiment layer passes a
  /// fingerprint of the resolved config so that a checkpoint is never resumed under another.
  void save(std::ostream& os, const std::string& tag = kDefaultCheckpointTag) const;
  /// An agent from a checkpoint written by save(), for the same maze and params (the world
  /// and the components are rebuilt from them, then their states read). Throws
  /// std::runtime_error on a wrong, corrupt or mismatched (tag, ray count) checkpoint.
  static Agent load(Maze maze, AgentParams params, std::istream& is,
                    const std::string& expected_tag = kDefaultCheckpointTag);
  /// The tag stored in a checkpoint, without loading it.
  static std::string checkpoint_tag(std::istream& is);

  const Maze& maze() const;
  const AgentParams& params() const;
  const World& world() const;
  const Gtsom& gtsom() const;
  const GridMapper& mapper() const;
  const StateSpace& state_space() const;
  const QLearner& learner() const;

 private:
  void start_episode(const WorldStep& ws);
  AgentStep apply(int action, const WorldStep& ws);
  struct Impl;
  struct Parts;         // what a checkpoint holds (cpp/src/agent_parts.hpp)
  Parts parts() const;  // references into *impl_: save reads them, load fills them
  std::unique_ptr<Impl> impl_;
};

}  // namespace gtsom_nav
