// QLearnerParams::validate: the learner's parameter checks (the dynamics: q_learner.cpp).
#include <cmath>

#include "detail/fields.hpp"
#include "gtsom_nav/q_learner.hpp"

namespace gtsom_nav {

void QLearnerParams::validate() const {
  // Written so that NaN fails every check.
  detail::check(&QLearnerParams::n_actions, n_actions >= 1 && n_actions <= QLearner::kMaxActions,
                "must be in [1, ", QLearner::kMaxActions, "], got ", n_actions);
  detail::check(&QLearnerParams::learning_rate, learning_rate > 0.0 && learning_rate <= 1.0,
                "must be in (0, 1], got ", learning_rate);
  detail::check(&QLearnerParams::discount, discount >= 0.0 && discount <= 1.0,
                "must be in [0, 1], got ", discount);
  detail::check(&QLearnerParams::epsilon, epsilon >= 0.0 && epsilon <= 1.0,
                "must be in [0, 1], got ", epsilon);
  detail::check(&QLearnerParams::reward_mode,
                reward_mode == RewardMode::sum || reward_mode == RewardMode::semi_markov,
                "is not a RewardMode");
  detail::check(&QLearnerParams::initial_value,
                std::abs(initial_value) <= QLearner::kMaxAbsValue,  // false for NaN
                "must be finite with |initial_value| <= ", detail::g(QLearner::kMaxAbsValue),
                ", got ", detail::g(initial_value));
  detail::check(&QLearnerParams::max_hold_steps, max_hold_steps >= 0,
                "must be >= 0 (0: never), got ", max_hold_steps);
  detail::check(&QLearnerParams::trace_decay, trace_decay >= 0.0 && trace_decay <= 1.0,
                "must be in [0, 1] (lambda; 0: off), got ", trace_decay);
  detail::check(&QLearnerParams::count_bonus,
                count_bonus >= 0.0 && count_bonus <= QLearner::kMaxAbsValue, "must be in [0, ",
                detail::g(QLearner::kMaxAbsValue), "] (0: off), got ", detail::g(count_bonus));
  detail::check(&QLearnerParams::planning_bonus,
                planning_bonus >= 0.0 && planning_bonus <= QLearner::kMaxAbsValue,
                "must be in [0, ", detail::g(QLearner::kMaxAbsValue), "] (0: off), got ",
                detail::g(planning_bonus));
  detail::check(&QLearnerParams::random_action_margin,
                random_action_margin >= 0.0 && random_action_margin <= QLearner::kMaxAbsValue,
                "must be in [0, ", detail::g(QLearner::kMaxAbsValue), "] (0: off), got ",
                detail::g(random_action_margin));
  detail::check(&QLearnerParams::planning_steps,
                planning_steps >= 0 && planning_steps <= QLearner::kMaxPlanningSteps,
                "must be in [0, ", QLearner::kMaxPlanningSteps, "] (0: off), got ", planning_steps);
  detail::check(
      &QLearnerParams::planning_order,
      planning_order == PlanningOrder::random || planning_order == PlanningOrder::prioritized,
      "is not a PlanningOrder");
}

}  // namespace gtsom_nav
