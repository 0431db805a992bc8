#pragma once
// The busy guard (busy.hpp) of an Agent. Its world and mapper are reachable from Python on
// their own (Agent.world, Agent.mapper are live views), so they are part of it: a GIL-free call
// on the agent marks them busy too ("World: busy in Agent.run() on another thread"), and a call
// on the agent raises while one of them is busy in a call of its own (World.rollout).
#include "busy.hpp"
#include "gtsom_nav/agent.hpp"

namespace gtsom_nav::bindings {

template <>
struct BusyParts<Agent> {
  static void require_idle(const Agent& a) {
    bindings::require_idle(
        {&a, &a.world(), &a.mapper(), &a.gtsom(), &a.state_space(), &a.learner()});
  }
};

/// Marks the agent and all its components busy in `call` ("run()") for the guard's lifetime.
inline BusyGuard busy_agent(const Agent& a, const char* call) {
  return BusyGuard(&a, "Agent", call,
                   {{&a.world(), "World"},
                    {&a.mapper(), "GridMapper"},
                    {&a.gtsom(), "Gtsom"},
                    {&a.state_space(), "StateSpace"},
                    {&a.learner(), "QLearner"}});
}

}  // namespace gtsom_nav::bindings
