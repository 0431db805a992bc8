// QLearner's Dyna-Q planning (q_learner.hpp, planning_steps): the model of each held decision
// and the replays after each real update. Split from q_learner.cpp to keep files short.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "gtsom_nav/q_learner.hpp"

namespace gtsom_nav {

void QLearner::remember(int r, std::size_t a, const Transition& t) {
  const std::size_t k = static_cast<std::size_t>(r) * n_actions_ + a;
  models_[k] = t;
  if (model_pos_[k] < 0) {
    model_pos_[k] = static_cast<int>(modelled_.size());
    modelled_.emplace_back(state_of_row_[static_cast<std::size_t>(r)], static_cast<int>(a));
  }
}

void QLearner::forget_model(StateId state, int r, std::size_t a) {
  int& pos = model_pos_[static_cast<std::size_t>(r) * n_actions_ + a];
  if (pos < 0) return;
  const auto moved = modelled_.back();  // swap-remove: the last pair takes pos
  modelled_[static_cast<std::size_t>(pos)] = moved;
  if (moved.first != state || static_cast<std::size_t>(moved.second) != a) {
    const auto m = static_cast<std::size_t>(row_of_.at(moved.first)) * n_actions_ +
                   static_cast<std::size_t>(moved.second);
    model_pos_[m] = pos;
  }
  modelled_.pop_back();
  pos = -1;
}

void QLearner::plan() {
  for (int i = 0; i < params_.planning_steps && !modelled_.empty(); ++i) {
    const auto [state, action] =
        modelled_[static_cast<std::size_t>(uniform_index(static_cast<int>(modelled_.size())))];
    const int r = row_of_.at(state);  // a removed state takes its models with it
    const auto a = static_cast<std::size_t>(action);
    const Transition& t = models_[static_cast<std::size_t>(r) * n_actions_ + a];
    double target = t.return_value;
    if (t.next_state != kNoState) {
      auto next = row_of_.find(t.next_state);
      if (next == row_of_.end()) {  // s' is gone: so is what this model predicts
        forget_model(state, r, a);
        continue;
      }
      const double* qn = row_values(next->second);
      target += t.bootstrap * *std::max_element(qn, qn + n_actions_);
    }
    if (params_.count_bonus > 0.0) {
      const auto n = std::max<std::int64_t>(row_counts(r)[a], 1);
      target += params_.count_bonus / std::sqrt(static_cast<double>(n));
    }
    if (params_.planning_bonus > 0.0) {
      target += params_.planning_bonus * std::sqrt(static_cast<double>(n_updates_ - t.updated_at));
    }
    double& q = row_values(r)[a];
    q += params_.learning_rate * (target - q);
    ++n_planning_updates_;
  }
}

std::optional<Transition> QLearner::model(StateId state, int action) const {
  const int r = row(state, "QLearner.model");
  if (action < 0 || action >= params_.n_actions) {
    throw std::out_of_range("QLearner.model: action " + std::to_string(action) + " not in [0, " +
                            std::to_string(params_.n_actions) + ")");
  }
  if (!planning()) return std::nullopt;
  const auto k = static_cast<std::size_t>(r) * n_actions_ + static_cast<std::size_t>(action);
  if (model_pos_[k] < 0) return std::nullopt;
  return models_[k];
}

}  // namespace gtsom_nav
