#pragma once
// Agent::Parts: references to the members of an Agent that its checkpoint holds (private).
// agent.cpp hands them out; agent_checkpoint.cpp writes them (save) and fills them (load).
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "gtsom_nav/agent.hpp"

namespace gtsom_nav {

struct Agent::Parts {
  AgentParams& params;
  World& world;
  Gtsom& gtsom;
  GridMapper& mapper;
  std::unique_ptr<StateSpace>& space;
  QLearner& learner;
  bool& in_episode;
  std::int64_t& total_steps;
  std::vector<EpisodeRecord>& history;
  std::map<UnitId, std::vector<double>>& moved_priors;  // see Agent::Impl
};

}  // namespace gtsom_nav
