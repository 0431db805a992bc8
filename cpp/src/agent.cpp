#include "gtsom_nav/agent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "agent_parts.hpp"
#include "gtsom_nav/collision_check.hpp"
#include "gtsom_nav/scan_reduction.hpp"

namespace gtsom_nav {

namespace {

// Component tags for component_seed: fixed forever, so that old seeds stay reproducible.
constexpr std::uint64_t kWorldSeedTag = 1;
constexpr std::uint64_t kMapperSeedTag = 2;
constexpr std::uint64_t kLearnerSeedTag = 3;

}  // namespace

std::uint64_t component_seed(std::uint64_t run_seed, std::uint64_t component) {
  // SplitMix64 (Steele, Lea & Flood 2014) of the seed offset by the tag: well mixed, so that
  // consecutive run seeds give unrelated component streams.
  std::uint64_t z = run_seed + component * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

struct Agent::Impl {
  Impl(Maze maze_in, const AgentParams& p)
      : params(p),
        world(std::move(maze_in), p.world, component_seed(p.seed, kWorldSeedTag)),
        gtsom(p.gtsom_input.input_dim(p.world.n_rays), p.gtsom),
        mapper(p.mapper, component_seed(p.seed, kMapperSeedTag)),
        space(make_state_space(p.state_space)),
        learner(p.q_learning, component_seed(p.seed, kLearnerSeedTag)),
        inputs(static_cast<std::size_t>(p.gtsom_input.input_dim(p.world.n_rays))),
        clip(p.gtsom_input.clip_range > 0.0 ? p.gtsom_input.clip_range : p.world.range_max) {}

  // Clustering level on one observation: winner, pose, state (created and given Q-values
  // when new). At an episode start the mapper is told the start pose instead of an update.
  void observe(const WorldStep& ws, bool episode_start) {
    // A no return (a real scanner's, `valid` 0; the simulator has none) reads as the
    // reduction reads a sector without a return: 1, nothing seen.
    const std::vector<std::uint8_t>& valid = ws.scan.valid;
    if (params.gtsom_input.sectors > 0) {
      const double* ranges = ws.scan.ranges.data();
      if (!valid.empty()) {
        masked.assign(ws.scan.ranges.begin(), ws.scan.ranges.end());
        for (std::size_t i = 0; i < masked.size(); ++i)
          if (valid[i] == 0) masked[i] = std::numeric_limits<double>::quiet_NaN();
        ranges = masked.data();
      }
      reduce_ranges(ranges, static_cast<int>(ws.scan.ranges.size()), params.gtsom_input.sectors,
                    clip, inputs.data());
    } else {
      const double inv_range = 1.0 / ws.scan.range_max;
      for (std::size_t i = 0; i < inputs.size(); ++i)
        inputs[i] = valid.empty() || valid[i] != 0 ? ws.scan.ranges[i] * inv_range : 1.0;
    }
    const GtsomStep g = gtsom.step(inputs.data());
    for (UnitId unit : g.removed) {
      learner.remove_states(space->remove_unit(unit));
      if (!moved_priors.empty()) moved_priors.erase(unit);
    }
    bonus = 0.0;
    // An observation from outside without a ground truth has a NaN true pose: none for the
    // mapper (no error statistics; the ground_truth mode refuses it).
    const Pose2D* truth = std::isnan(ws.true_pose.x) ? nullptr : &ws.true_pose;
    if (episode_start) {
      mapper.reset_episode(ws.true_pose, &ws.scan);
    } else if (params.exploration.frontier_bonus > 0.0) {
      // The same disc (around the pose before the step) before and after the scan enters.
      const double r = params.exploration.frontier_radius;
      const Pose2D before = mapper.pose();
      const CellCount c0 = mapper.count_cells(before.x, before.y, r);
      mapper.update(ws.scan, ws.odometry, truth);
      const CellCount c1 = mapper.count_cells(before.x, before.y, r);
      // Clamped: a cell can (rarely) fall back to exactly 0.5 under hits and misses.
      const double gained = c0.unknown > c1.unknown ? double(c0.unknown - c1.unknown) : 0.0;
      const double res = mapper.params().resolution;
      bonus = params.exploration.frontier_bonus * gained * res * res;
    } else {
      mapper.update(ws.scan, ws.odometry, truth);
    }
    winner = g.winner;
    forward_blocked_now =
        params.exploration.predict_collisions &&
        forward_blocked(ws.scan, params.world.robot_radius, params.world.forward_step);
    pose = mapper.pose();
    query.winner = g.winner;
    query.pose = pose;
    // The winner's group only when the state space reads it (a graph walk per step).
    const StateSpaceParams& sp = space->params();
    if (needs_winner_group(sp)) gtsom.group_of(g.winner, query.winner_group);
    obs = space->identify(query);
    if (obs.is_new) {
      // frontier is only ever set with StateSpaceParams::frontier_optimism.
      learner.add_state(obs.state, obs.inherit_from, /*shifted=*/obs.frontier);
      if (obs.inherit_from == kNoState && sp.unit_prior && !moved_priors.empty())
        start_from_unit_prior(obs.state, g.winner);
    }
  }

  // StateSpaceParams::unit_prior: the mean Q-values the unit's states had when set_maze moved
  // the agent to a new place, shifted so that the best action starts at the initial value:
  // what transfers is how much worse each action is in the situation (forward, facing a wall),
  // not the value of the old place (how far its goal was), and a new state stays as
  // optimistic as any other. Within one place the prior is not used: there, early Q-values
  // are noise, and spread to every new state of a unit they made fresh agents worse
  // (docs/design.md §4.1).
  void start_from_unit_prior(StateId state, UnitId unit) {
    const auto it = moved_priors.find(unit);
    if (it == moved_priors.end()) return;
    std::vector<double> q = it->second;
    shift_best_to(q.data(), q.data() + q.size(), params.q_learning.initial_value);
    learner.set_q_values(state, q);
  }

  void finish_episode(Outcome outcome) {
    EpisodeRecord rec;
    rec.episode = static_cast<std::int64_t>(history.size());
    rec.start_index = episode_start;
    rec.total_reward = episode_reward;
    rec.steps = episode_steps;
    rec.outcome = outcome;
    rec.n_units = gtsom.n_units();
    rec.n_groups = static_cast<int>(gtsom.groups().size());
    // The states the robot no longer reaches go before the count (forget_after, §4.3; none
    // when it is 0).
    learner.remove_states(space->forget_idle());
    rec.n_states = space->n_states();
    const auto& stats = mapper.episode_records();
    rec.ate = stats.empty() ? 0.0 : stats.back().ate;
    rec.final_position_error = stats.empty() ? 0.0 : stats.back().final_position_error;
    history.push_back(rec);
    in_episode = false;
  }

  // Observations from outside must have the world's ray count (the network's input size).
  void check_scan(const RangeScan& scan, const char* where) const {
    const auto n = static_cast<std::size_t>(params.world.n_rays);
    if (scan.ranges.size() != n || (!scan.valid.empty() && scan.valid.size() != n)) {
      throw std::invalid_argument(std::string(where) + ": the scan has " +
                                  std::to_string(scan.ranges.size()) +
                                  " rays, the agent's world.n_rays is " + std::to_string(n));
    }
  }

  AgentParams params;
  World world;
  Gtsom gtsom;
  GridMapper mapper;
  std::unique_ptr<StateSpace> space;
  QLearner learner;

  std::vector<double> inputs;  // the network's input (normalised or reduced scan), reused
  std::vector<double> masked;  // a scan with no returns as NaN, for the reduction, reused
  double clip = 0.0;           // the reduction's clipping distance, metres (sectors > 0)
  StateObservation obs;
  StateQuery query;  // reused every step (its winner_group keeps its capacity)
  UnitId winner = -1;
  Pose2D pose;
  double bonus = 0.0;                // learning-only frontier bonus of the last observation
  bool forward_blocked_now = false;  // the last scan shows a forward step blocked (predicted)
  bool in_episode = false;
  int pending_action = -1;  // chosen by choose_action, not yet observed; -1: none
  double episode_reward = 0.0;
  int episode_steps = 0;
  int episode_start = -1;  // the world's start index of the running episode; -1: from outside
  std::int64_t total_steps = 0;
  std::vector<EpisodeRecord> history;
  bool recording = false;
  std::vector<AgentStep> trace;
  bool learning = true;  // off: greedy evaluation (set_learning)
  // Per unit, the mean Q-values of the states it had when set_maze(new_place) dropped them
  // (StateSpaceParams::unit_prior); ordered, so that a checkpoint is the same bytes.
  std::map<UnitId, std::vector<double>> moved_priors;
};

Agent::Agent(Maze maze, AgentParams params) {
  params.validate();
  impl_ = std::make_unique<Impl>(std::move(maze), params);
}

Agent::~Agent() = default;
Agent::Agent(Agent&&) noexcept = default;
Agent& Agent::operator=(Agent&&) noexcept = default;

void Agent::begin_episode() {
  if (impl_->in_episode) throw std::logic_error("Agent.begin_episode: an episode is running");
  start_episode(impl_->world.reset());
  impl_->episode_start = impl_->world.start_index();
}

void Agent::begin_episode(int start_index) {
  if (impl_->in_episode) throw std::logic_error("Agent.begin_episode: an episode is running");
  start_episode(impl_->world.reset_at(start_index));
  impl_->episode_start = start_index;
}

void Agent::start_episode(const WorldStep& ws) {
  Impl& m = *impl_;
  m.gtsom.reset_memory();
  m.learner.reset_episode();
  m.observe(ws, /*episode_start=*/true);
  m.in_episode = true;
  m.episode_reward = 0.0;
  m.episode_steps = 0;
  if (m.recording) {
    AgentStep start;
    start.episode = static_cast<std::int64_t>(m.history.size());
    start.winner = m.winner;
    start.state = m.obs.state;
    start.new_state = m.obs.is_new;
    start.true_pose = ws.true_pose;
    start.estimated_pose = m.pose;
    m.trace.push_back(start);
  }
}

AgentStep Agent::step() {
  Impl& m = *impl_;
  if (!m.in_episode) throw std::logic_error("Agent.step: no episode is running (begin_episode)");
  const int action = choose_action();
  return apply(action, m.world.step(static_cast<Action>(action)));
}

void Agent::begin_episode(const WorldStep& first) {
  if (impl_->in_episode) throw std::logic_error("Agent.begin_episode: an episode is running");
  impl_->check_scan(first.scan, "Agent.begin_episode");
  start_episode(first);
  impl_->episode_start = -1;
}

int Agent::choose_action() {
  Impl& m = *impl_;
  if (!m.in_episode) {
    throw std::logic_error("Agent.choose_action: no episode is running (begin_episode)");
  }
  if (m.pending_action >= 0) {
    throw std::logic_error("Agent.choose_action: the action chosen last awaits observe()");
  }
  if (m.learning && m.forward_blocked_now) {  // ExplorationParams::predict_collisions
    m.learner.learn_outcome(m.obs.state, static_cast<int>(Action::forward),
                            m.params.world.collision_reward);
  }
  // Learning off (greedy evaluation): the greedy action, no reward to the learner, no update.
  m.pending_action =
      m.learning ? m.learner.act(m.obs.state) : m.learner.sample_greedy_action(m.obs.state);
  return m.pending_action;
}

AgentStep Agent::observe(const WorldStep& ws) {
  Impl& m = *impl_;
  if (!m.in_episode || m.pending_action < 0) {
    throw std::logic_error("Agent.observe: no action awaits its observation (choose_action)");
  }
  m.check_scan(ws.scan, "Agent.observe");
  return apply(m.pending_action, ws);
}

AgentStep Agent::apply(int action, const WorldStep& ws) {
  Impl& m = *impl_;
  m.pending_action = -1;
  AgentStep out;
  out.episode = static_cast<std::int64_t>(m.history.size());
  out.action = action;
  m.episode_reward += ws.reward;  // the task's reward only: bonuses are for the learner
  ++m.episode_steps;
  ++m.total_steps;
  m.observe(ws, /*episode_start=*/false);
  // After observe (which computes the bonus): the same as before it, since a removal of the
  // held state in observe discards this reward either way.
  if (m.learning) m.learner.observe_reward(m.bonus > 0.0 ? ws.reward + m.bonus : ws.reward);
  out.exploration_bonus = m.bonus;
  if (!m.learning) {
    // Greedy evaluation: the learner is not driven, nothing to update.
  } else if (ws.outcome == Outcome::goal || ws.outcome == Outcome::collision) {
    m.learner.end_episode(/*terminal=*/true);
  } else if (ws.outcome == Outcome::timeout) {
    // The step cap is not part of the state: bootstrap from where the robot is.
    m.learner.end_episode(/*terminal=*/false, m.obs.state);
  }
  out.reward = ws.reward;
  out.outcome = ws.outcome;
  out.winner = m.winner;
  out.state = m.obs.state;
  out.new_state = m.obs.is_new;
  out.true_pose = ws.true_pose;
  out.estimated_pose = m.pose;
  out.episode_step = ws.episode_step;
  if (m.recording) m.trace.push_back(out);
  if (ws.outcome != Outcome::running) m.finish_episode(ws.outcome);
  return out;
}

bool Agent::in_episode() const { return impl_->in_episode; }

EpisodeRecord Agent::run_episode() {
  begin_episode();
  while (impl_->in_episode) step();
  return impl_->history.back();
}

std::vector<EpisodeRecord> Agent::run(int n_episodes) {
  if (n_episodes < 0) {
    throw std::invalid_argument("Agent.run: n_episodes must be >= 0, got " +
                                std::to_string(n_episodes));
  }
  std::vector<EpisodeRecord> out;
  out.reserve(static_cast<std::size_t>(n_episodes));
  for (int e = 0; e < n_episodes; ++e) out.push_back(run_episode());
  return out;
}

// ---- the checkpointed parts (agent_checkpoint.cpp writes and reads them) -----------------

Agent::Parts Agent::parts() const {
  Impl& m = *impl_;
  return {m.params,  m.world,      m.gtsom,       m.mapper,  m.space,
          m.learner, m.in_episode, m.total_steps, m.history, m.moved_priors};
}

void Agent::set_maze(Maze maze, bool new_place) {
  Impl& m = *impl_;
  if (m.in_episode) throw std::logic_error("Agent.set_maze: only between episodes");
  // Everything is built first (the new world validates the maze), then swapped in: a refused
  // maze changes nothing.
  std::stringstream world_state(std::ios::in | std::ios::out | std::ios::binary);
  m.world.save(world_state);
  World world(std::move(maze), m.params.world, component_seed(m.params.seed, kWorldSeedTag));
  world.load_state(world_state);
  if (!new_place) {
    m.world = std::move(world);
    return;
  }
  GridMapper mapper(m.params.mapper, component_seed(m.params.seed, kMapperSeedTag));
  std::map<UnitId, std::vector<double>> priors = m.moved_priors;
  std::map<UnitId, std::pair<std::vector<double>, int>> sums;
  for (const StateInfo& info : m.space->states()) {
    if (info.unit < 0) continue;  // a grid cell
    auto& [sum, n] = sums[info.unit];
    const std::vector<double> q = m.learner.q_values(info.id);
    if (sum.empty()) sum.assign(q.size(), 0.0);
    for (std::size_t a = 0; a < q.size(); ++a) sum[a] += q[a];
    ++n;
  }
  for (auto& [unit, acc] : sums) {
    for (double& v : acc.first) v /= acc.second;
    priors[unit] = std::move(acc.first);  // newer than a prior of an earlier move
  }
  m.learner.remove_states(m.space->clear());
  m.world = std::move(world);
  m.mapper = std::move(mapper);
  m.moved_priors = std::move(priors);
}

void Agent::set_learning(bool on) {
  if (impl_->in_episode) throw std::logic_error("Agent.set_learning: only between episodes");
  impl_->learning = on;
}
bool Agent::learning() const { return impl_->learning; }

void Agent::reseed_world(std::uint64_t seed) {
  if (impl_->in_episode) throw std::logic_error("Agent.reseed_world: only between episodes");
  impl_->world.reseed(seed);
}

void Agent::set_q_values(StateId state, const std::vector<double>& values) {
  impl_->learner.set_q_values(state, values);
}

const std::vector<EpisodeRecord>& Agent::history() const { return impl_->history; }
std::int64_t Agent::total_steps() const { return impl_->total_steps; }
void Agent::set_recording(bool on) { impl_->recording = on; }
bool Agent::recording() const { return impl_->recording; }
const std::vector<AgentStep>& Agent::trace() const { return impl_->trace; }
void Agent::clear_trace() { impl_->trace.clear(); }
const Maze& Agent::maze() const { return impl_->world.maze(); }
const AgentParams& Agent::params() const { return impl_->params; }
const World& Agent::world() const { return impl_->world; }
const Gtsom& Agent::gtsom() const { return impl_->gtsom; }
const GridMapper& Agent::mapper() const { return impl_->mapper; }
const StateSpace& Agent::state_space() const { return *impl_->space; }
const QLearner& Agent::learner() const { return impl_->learner; }

}  // namespace gtsom_nav
