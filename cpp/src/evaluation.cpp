#include "gtsom_nav/evaluation.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

#include "detail/fields.hpp"

namespace gtsom_nav {

namespace {
// Tag for component_seed, apart from the Agent's component tags: "EVAL" in ASCII.
constexpr std::uint64_t kEvaluationSeedTag = 0x4556414CULL;
}  // namespace

void EvaluationParams::validate() const {
  detail::check(&EvaluationParams::episodes_per_start, episodes_per_start >= 1,
                "must be >= 1, got ", episodes_per_start);
  detail::check(&EvaluationParams::index, index >= 0, "must be >= 0, got ", index);
}

std::uint64_t evaluation_seed(std::uint64_t run_seed, std::int64_t index, int eval_episode) {
  const std::uint64_t base = component_seed(run_seed, kEvaluationSeedTag);
  return component_seed(component_seed(base, static_cast<std::uint64_t>(index)),
                        static_cast<std::uint64_t>(eval_episode));
}

std::vector<EvaluationEpisode> evaluate(const Agent& agent, const EvaluationParams& params) {
  params.validate();
  if (agent.in_episode()) throw std::logic_error("evaluate: only between episodes");
  std::ostringstream snapshot(std::ios::binary);
  agent.save(snapshot);
  const std::string bytes = snapshot.str();

  const int n_starts = static_cast<int>(agent.maze().starts().size());
  std::vector<EvaluationEpisode> out;
  out.reserve(static_cast<std::size_t>(n_starts * params.episodes_per_start));
  for (int round = 0; round < params.episodes_per_start; ++round) {
    for (int start = 0; start < n_starts; ++start) {
      EvaluationEpisode e;
      e.eval_episode = static_cast<int>(out.size());
      e.start_index = start;
      e.noise_seed = evaluation_seed(agent.params().seed, params.index, e.eval_episode);
      // A fresh copy per episode: episodes are independent of each other and of their order.
      std::istringstream is(bytes, std::ios::binary);
      Agent copy = Agent::load(agent.maze(), agent.params(), is);
      copy.set_learning(false);
      copy.reseed_world(e.noise_seed);
      copy.set_recording(true);  // the copy's trace counts the states it creates
      copy.begin_episode(start);
      while (copy.in_episode()) copy.step();
      for (const AgentStep& s : copy.trace()) e.new_states += s.new_state ? 1 : 0;
      const EpisodeRecord& r = copy.history().back();
      e.total_reward = r.total_reward;
      e.steps = r.steps;
      e.outcome = r.outcome;
      e.final_position_error = r.final_position_error;
      out.push_back(e);
    }
  }
  return out;
}

}  // namespace gtsom_nav
