#pragma once
/// \file evaluation.hpp
/// Greedy evaluation episodes, kept apart from learning: evaluate(agent, params) runs the
/// agent's current greedy policy from every start pose in turn on copies of the agent (an
/// in-memory checkpoint), so the agent itself is never touched, each copy's world noise
/// reseeded by evaluation_seed. The protocol and its choices: docs/notes/core.md §7.

#include <cstdint>
#include <vector>

#include "gtsom_nav/agent.hpp"

namespace gtsom_nav {

/// How an evaluation runs.
struct EvaluationParams {
  /// Rounds over the maze's start poses: episodes per start, >= 1.
  int episodes_per_start = 1;
  /// The evaluation's index, part of its noise seed (evaluation_seed). By convention the
  /// number of learning episodes finished when it runs. >= 0.
  std::int64_t index = 0;

  /// Throws std::invalid_argument naming the first bad field ("EvaluationParams.<field> ...").
  void validate() const;

  /// The struct's name, for messages ("EvaluationParams.<field> must be ...").
  static constexpr const char* kName = "EvaluationParams";
  /// Calls f(name, &EvaluationParams::field) for every field, in one order: the checkpoint's
  /// layout, validate()'s messages and the Python properties follow it (every field listed: checked
  /// at compile time where the list is used).
  template <class F>
  static constexpr void for_each_field(F&& f) {
    f("episodes_per_start", &EvaluationParams::episodes_per_start);
    f("index", &EvaluationParams::index);
  }
};

/// One greedy evaluation episode (a row of evaluation.csv, without after_episode).
struct EvaluationEpisode {
  int eval_episode = 0;                ///< 0-based within the evaluation
  int start_index = 0;                 ///< which start pose of the maze (Maze::starts)
  double total_reward = 0.0;           ///< sum of the step rewards
  int steps = 0;                       ///< primitive steps taken
  Outcome outcome = Outcome::running;  ///< Goal, Collision or Timeout
  int new_states = 0;                  ///< states the copy created (its start included)
  double final_position_error = 0.0;   ///< mapper's position error at the last step, metres
  std::uint64_t noise_seed = 0;        ///< the seed of the copy's world generator

  /// The struct's name, for messages and the Python repr.
  static constexpr const char* kName = "EvaluationEpisode";
  /// Calls f(name, &EvaluationEpisode::field) for every field, in order (the Python properties,
  /// to_dict and repr follow it).
  template <class F>
  static constexpr void for_each_field(F&& f) {
    f("eval_episode", &EvaluationEpisode::eval_episode);
    f("start_index", &EvaluationEpisode::start_index);
    f("total_reward", &EvaluationEpisode::total_reward);
    f("steps", &EvaluationEpisode::steps);
    f("outcome", &EvaluationEpisode::outcome);
    f("new_states", &EvaluationEpisode::new_states);
    f("final_position_error", &EvaluationEpisode::final_position_error);
    f("noise_seed", &EvaluationEpisode::noise_seed);
  }
};

/// The seed of evaluation episode eval_episode of evaluation `index` of a run: SplitMix64
/// mixes (component_seed) of the run seed with a fixed evaluation tag, then the index, then
/// the episode. Fixed forever, so that old evaluations stay reproducible.
std::uint64_t evaluation_seed(std::uint64_t run_seed, std::int64_t index, int eval_episode);

/// Greedy evaluation of the agent's current policy (docs/notes/core.md §7); the agent is not
/// changed. Only between episodes (std::logic_error otherwise); std::invalid_argument for bad
/// params. Returns n_starts * episodes_per_start episodes in evaluation order.
std::vector<EvaluationEpisode> evaluate(const Agent& agent, const EvaluationParams& params = {});

}  // namespace gtsom_nav
