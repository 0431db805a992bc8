// The agent's parameter checks: ExplorationParams, GtsomInputParams and AgentParams::validate
// (the dynamics: agent.cpp).
#include <cmath>
#include <stdexcept>
#include <string>

#include "detail/fields.hpp"
#include "gtsom_nav/agent.hpp"
#include "gtsom_nav/scan_reduction.hpp"

namespace gtsom_nav {

namespace {

template <class Params>
void validate_section(const Params& p, const char* section) {
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("AgentParams.") + section + ": " + e.what());
  }
}

}  // namespace

void ExplorationParams::validate() const {
  // Written so that NaN fails every check.
  detail::check(&ExplorationParams::frontier_bonus,
                std::isfinite(frontier_bonus) && frontier_bonus >= 0.0,
                "must be finite and >= 0 (0: off), got ", frontier_bonus);
  detail::check(&ExplorationParams::frontier_radius,
                frontier_radius > 0.0 && frontier_radius <= 10.0, "must be in (0, 10] metres, got ",
                frontier_radius);
}

void GtsomInputParams::validate() const {
  detail::check(&GtsomInputParams::sectors, sectors >= 0 && sectors <= kMaxSectors,
                "must be in [0, 4096] (0: the raw scan), got ", sectors);
  detail::check(&GtsomInputParams::clip_range,
                std::isfinite(clip_range) && clip_range >= 0.0 && clip_range <= 10000.0,
                "must be in [0, 10000] metres (0: the world's range_max), got ", clip_range);
}

void AgentParams::validate() const {
  validate_section(world, "world");
  validate_section(gtsom, "gtsom");
  validate_section(mapper, "mapper");
  validate_section(state_space, "state_space");
  validate_section(q_learning, "q_learning");
  validate_section(exploration, "exploration");
  validate_section(gtsom_input, "gtsom_input");
  if (gtsom_input.sectors > world.n_rays) {
    throw std::invalid_argument("AgentParams.gtsom_input.sectors must be <= world.n_rays (" +
                                std::to_string(world.n_rays) + "), got " +
                                std::to_string(gtsom_input.sectors));
  }
  if (q_learning.n_actions != 3) {
    throw std::invalid_argument(
        "AgentParams.q_learning.n_actions must be 3 (turn left, turn right, forward), got " +
        std::to_string(q_learning.n_actions));
  }
}

}  // namespace gtsom_nav
