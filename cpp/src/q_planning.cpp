// QLearner's Dyna-Q planning (q_learner.hpp, planning_steps): the model of each held decision,
// the replays after each real update (random draws or prioritized sweeping) and the outcomes
// learnt without a step (learn_outcome), which feed the same model. Split from q_learner.cpp
// to keep files short.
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
  if (prioritized() && t.next_state != kNoState &&
      (model_pos_[k] < 0 || models_[k].next_state != t.next_state)) {
    auto& preds = predecessors_[t.next_state];
    const std::pair<StateId, int> pair{state_of_row_[static_cast<std::size_t>(r)],
                                       static_cast<int>(a)};
    if (std::find(preds.begin(), preds.end(), pair) == preds.end()) preds.push_back(pair);
  }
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

std::optional<double> QLearner::model_target(int r, std::size_t a) {
  const std::size_t k = static_cast<std::size_t>(r) * n_actions_ + a;
  if (model_pos_[k] < 0) return std::nullopt;
  const Transition& t = models_[k];
  double target = t.return_value;
  if (t.next_state != kNoState) {
    auto next = row_of_.find(t.next_state);
    if (next == row_of_.end()) {  // s' is gone: so is what this model predicts
      forget_model(state_of_row_[static_cast<std::size_t>(r)], r, a);
      return std::nullopt;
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
  return target;
}

void QLearner::queue_pair(StateId state, int action, double priority) {
  if (!(priority > kSweepThreshold)) return;
  const std::int64_t key = state * kMaxActions + action;
  auto it = queued_.find(key);
  if (it != queued_.end()) {
    if (it->second >= priority) return;
    queue_.erase({-it->second, state, action});
    it->second = priority;
  } else {
    queued_.emplace(key, priority);
  }
  queue_.emplace(-priority, state, action);
}

int QLearner::row_predicting(StateId pred, int action, StateId state) const {
  auto pr = row_of_.find(pred);
  if (pr == row_of_.end()) return -1;
  const auto k =
      static_cast<std::size_t>(pr->second) * n_actions_ + static_cast<std::size_t>(action);
  return model_pos_[k] >= 0 && models_[k].next_state == state ? pr->second : -1;
}

void QLearner::queue_predecessors(StateId state) {
  auto it = predecessors_.find(state);
  if (it == predecessors_.end()) return;
  auto& preds = it->second;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < preds.size(); ++i) {
    const auto [p, b] = preds[i];
    const int r = row_predicting(p, b, state);
    if (r < 0) continue;  // gone, or predicts another state now: dropped from the list
    preds[kept++] = preds[i];
    const std::optional<double> target = model_target(r, static_cast<std::size_t>(b));
    if (target) queue_pair(p, b, std::abs(*target - row_values(r)[b]));
  }
  preds.resize(kept);
}

void QLearner::forget_models_into(StateId state) {
  // Dyna-Q's draws drop such a model when they meet it; the sweep drops them now, so that a
  // state id seen again later is never predicted by a model from before (a loaded learner,
  // which rebuilds the lists from the models, would otherwise sweep them and this one not).
  auto it = predecessors_.find(state);
  if (it == predecessors_.end()) return;
  for (const auto& [p, b] : it->second) {
    const int r = row_predicting(p, b, state);
    if (r >= 0) forget_model(p, r, static_cast<std::size_t>(b));
  }
  predecessors_.erase(it);
}

void QLearner::plan() {
  if (prioritized()) {
    for (int i = 0; i < params_.planning_steps && !queue_.empty(); ++i) {
      const auto [neg_priority, state, action] = *queue_.begin();
      queue_.erase(queue_.begin());
      queued_.erase(state * kMaxActions + action);
      auto it = row_of_.find(state);
      if (it == row_of_.end()) continue;
      const std::optional<double> target =
          model_target(it->second, static_cast<std::size_t>(action));
      if (!target) continue;
      double& q = row_values(it->second)[action];
      q += params_.learning_rate * (*target - q);
      ++n_planning_updates_;
      queue_predecessors(state);
    }
    return;
  }
  for (int i = 0; i < params_.planning_steps && !modelled_.empty(); ++i) {
    const auto [state, action] =
        modelled_[static_cast<std::size_t>(uniform_index(static_cast<int>(modelled_.size())))];
    const int r = row_of_.at(state);  // a removed state takes its models with it
    const std::optional<double> target = model_target(r, static_cast<std::size_t>(action));
    if (!target) continue;
    double& q = row_values(r)[static_cast<std::size_t>(action)];
    q += params_.learning_rate * (*target - q);
    ++n_planning_updates_;
  }
}

void QLearner::learn_outcome(StateId state, int action, double return_value) {
  const int r = row(state, "QLearner.learn_outcome");
  if (action < 0 || action >= params_.n_actions) {
    throw std::out_of_range("QLearner.learn_outcome: action " + std::to_string(action) +
                            " not in [0, " + std::to_string(params_.n_actions) + ")");
  }
  if (!(std::abs(return_value) <= kMaxAbsValue)) {  // NaN too
    throw std::invalid_argument(
        "QLearner.learn_outcome: return_value must be finite with |.| <= "
        "1e100 (QLearner::kMaxAbsValue), got " +
        std::to_string(return_value));
  }
  if (current_state_ == state && current_action_ == action) {
    // The held decision would take the action now known: end it where it stands.
    if (pending_steps_ > 0) update_held(state);
    clear_held();
  }
  const auto a = static_cast<std::size_t>(action);
  ++row_counts(r)[a];
  ++n_updates_;
  if (planning()) remember(r, a, {return_value, 0.0, kNoState, n_updates_});
  double& q = row_values(r)[a];
  q += params_.learning_rate * (return_value - q);
  if (prioritized()) queue_predecessors(state);
  if (planning()) plan();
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
