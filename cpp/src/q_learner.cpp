#include "gtsom_nav/q_learner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include "detail/require.hpp"

namespace gtsom_nav {

QLearner::QLearner(QLearnerParams params, std::uint64_t seed)
    : params_(params), seed_(seed), rng_(seed) {
  params_.validate();
  n_actions_ = static_cast<std::size_t>(params_.n_actions);
  ties_.reserve(n_actions_);
}

// ---- the state set --------------------------------------------------------------------------

void QLearner::add_state(StateId state, StateId inherit_from, bool shifted) {
  if (state < 0) {
    throw std::invalid_argument("QLearner.add_state: state id must be >= 0, got " +
                                std::to_string(state));
  }
  if (has_state(state)) {
    throw std::invalid_argument("QLearner.add_state: state " + std::to_string(state) +
                                " already has Q-values");
  }
  const int source = inherit_from == kNoState ? -1 : row(inherit_from, "QLearner.add_state");
  const int r = static_cast<int>(state_of_row_.size());
  values_.resize(values_.size() + n_actions_, params_.initial_value);
  if (source >= 0) {
    double* q = row_values(r);
    std::copy_n(row_values(source), n_actions_, q);
    if (shifted) shift_best_to(q, q + n_actions_, params_.initial_value);
  }
  // Only the Q-values are inherited: a new state starts with no trace and no count.
  traces_.resize(traces_.size() + n_actions_, 0.0);
  counts_.resize(counts_.size() + n_actions_, 0);
  if (planning()) {
    models_.resize(models_.size() + n_actions_);
    model_pos_.resize(model_pos_.size() + n_actions_, -1);
  }
  active_pos_.push_back(-1);
  state_of_row_.push_back(state);
  row_of_.emplace(state, r);
}

bool QLearner::remove_state(StateId state) {
  auto it = row_of_.find(state);
  if (it == row_of_.end()) return false;
  const int r = it->second;
  const int last = static_cast<int>(state_of_row_.size()) - 1;
  deactivate_row(r);  // its trace leaves with it
  if (planning()) {   // and its models
    for (std::size_t a = 0; a < n_actions_; ++a) forget_model(state, r, a);
  }
  if (prioritized()) forget_models_into(state);  // and, for the sweep, those that predict it
  if (r != last) {  // move the last row into the hole: every per-state array moves together
    std::copy_n(row_values(last), n_actions_, row_values(r));
    std::copy_n(row_traces(last), n_actions_, row_traces(r));
    std::copy_n(row_counts(last), n_actions_, row_counts(r));
    if (planning()) {
      const auto from = static_cast<std::size_t>(last) * n_actions_;
      const auto to = static_cast<std::size_t>(r) * n_actions_;
      std::copy_n(models_.begin() + from, n_actions_, models_.begin() + to);
      std::copy_n(model_pos_.begin() + from, n_actions_, model_pos_.begin() + to);
    }
    active_pos_[r] = active_pos_[last];
    if (active_pos_[r] >= 0) active_rows_[static_cast<std::size_t>(active_pos_[r])] = r;
    state_of_row_[r] = state_of_row_[last];
    row_of_[state_of_row_[r]] = r;
  }
  state_of_row_.pop_back();
  values_.resize(values_.size() - n_actions_);
  traces_.resize(traces_.size() - n_actions_);
  counts_.resize(counts_.size() - n_actions_);
  if (planning()) {
    models_.resize(models_.size() - n_actions_);
    model_pos_.resize(model_pos_.size() - n_actions_);
  }
  active_pos_.pop_back();
  row_of_.erase(state);  // its queued pairs are skipped when they come up
  if (state == current_state_) {
    // The pending decision's TD error will never exist, so the TD errors along the traces
    // would no longer be consecutive: cut them (docs/notes/core.md §2).
    clear_held();  // in_episode_ stays: later rewards are dropped
    clear_traces();
  }
  return true;
}

int QLearner::remove_states(const std::vector<StateId>& states) {
  // All or nothing: a duplicate or an unknown id is refused before any state goes (a caller
  // passing the wrong list would otherwise lose some states and never hear of it).
  std::unordered_set<StateId> seen;
  seen.reserve(states.size());
  for (StateId s : states) {
    if (!seen.insert(s).second)
      throw std::invalid_argument("QLearner.remove_states: state " + std::to_string(s) +
                                  " is listed twice; nothing was removed");
    if (row_of_.count(s) == 0)
      throw std::out_of_range("QLearner.remove_states: no state " + std::to_string(s) +
                              "; nothing was removed");
  }
  int n = 0;
  for (StateId s : states) n += remove_state(s) ? 1 : 0;
  return n;
}

std::vector<StateId> QLearner::states() const {
  std::vector<StateId> out(state_of_row_);
  std::sort(out.begin(), out.end());
  return out;
}

int QLearner::row(StateId state, const char* who) const {
  auto it = row_of_.find(state);
  if (it == row_of_.end()) {
    throw std::out_of_range(std::string(who) + ": no state " + std::to_string(state));
  }
  return it->second;
}

// ---- acting and learning ----------------------------------------------------------------

int QLearner::act(StateId state) {
  row(state, "QLearner.act");  // throws before anything changes
  if (current_state_ == kNoState) {
    decide(state);
  } else if (state != current_state_) {
    // No step taken since the decision: nothing to learn from, decide for the new state.
    if (pending_steps_ > 0) update_held(state);
    decide(state);
  } else if (params_.max_hold_steps > 0 && pending_steps_ >= params_.max_hold_steps) {
    update_held(state);
    decide(state);
  }
  in_episode_ = true;
  return current_action_;
}

int QLearner::act(const StateObservation& obs) {
  if (obs.is_new) add_state(obs.state, obs.inherit_from, obs.frontier);
  return act(obs.state);
}

void QLearner::observe_reward(double reward) {
  if (!(std::abs(reward) <= kMaxAbsValue)) {  // NaN too
    detail::fail("QLearner.observe_reward: reward must be finite with |reward| <= ",
                 detail::g(kMaxAbsValue), " (QLearner::kMaxAbsValue), got ", detail::g(reward));
  }
  if (!in_episode_) {
    throw std::logic_error("QLearner.observe_reward: no decision this episode (call act first)");
  }
  if (current_state_ == kNoState) return;  // the held decision's state was removed
  if (params_.reward_mode == RewardMode::sum) {
    pending_return_ += reward;
  } else {
    pending_return_ += pending_discount_ * reward;
  }
  pending_discount_ *= params_.discount;
  ++pending_steps_;
}

void QLearner::end_episode(bool terminal, StateId next_state) {
  if (next_state != kNoState) row(next_state, "QLearner.end_episode");
  if (current_state_ != kNoState && pending_steps_ > 0) {
    if (terminal) {
      update_held(kNoState);
    } else if (next_state != kNoState) {
      update_held(next_state);
    }
  }
  reset_episode();
}

void QLearner::reset_episode() {
  clear_held();
  clear_traces();
  in_episode_ = false;
}

void QLearner::update_held(StateId next_state) {
  const int r = row(current_state_, "QLearner.update");
  const auto a = static_cast<std::size_t>(current_action_);
  double target = pending_return_;
  double bootstrap = 0.0;  // discount^m, 0 for a terminal transition
  if (next_state != kNoState) {
    bootstrap = params_.reward_mode == RewardMode::sum ? params_.discount : pending_discount_;
    target += bootstrap * value(next_state);
  }
  const std::int64_t n = ++row_counts(r)[a];
  if (params_.count_bonus > 0.0) target += params_.count_bonus / std::sqrt(static_cast<double>(n));
  ++n_updates_;
  if (planning()) remember(r, a, {pending_return_, bootstrap, next_state, n_updates_});
  double& q = row_values(r)[a];
  if (params_.trace_decay == 0.0) {  // one-step Q-learning: the code path of before
    q += params_.learning_rate * (target - q);
  } else {
    update_along_traces(r, a, params_.learning_rate * (target - q), bootstrap);
  }
  if (prioritized()) queue_predecessors(current_state_);
  if (planning()) plan();
}

void QLearner::update_along_traces(int r, std::size_t a, double step, double bootstrap) {
  // Replacing trace: (s, a) gets 1, s's other actions 0.
  double* e = row_traces(r);
  std::fill_n(e, n_actions_, 0.0);
  e[a] = 1.0;
  activate_row(r);
  const double decay = bootstrap * params_.trace_decay;
  // Backwards, so that a row swap-removed from the list is one already visited.
  for (std::size_t i = active_rows_.size(); i-- > 0;) {
    const int k = active_rows_[i];
    double* qk = row_values(k);
    double* ek = row_traces(k);
    double live = 0.0;
    for (std::size_t b = 0; b < n_actions_; ++b) {
      qk[b] += step * ek[b];
      ek[b] *= decay;
      if (ek[b] < kTraceCutoff) ek[b] = 0.0;
      live = std::max(live, ek[b]);
    }
    if (live == 0.0) deactivate_row(k);
  }
}

void shift_best_to(double* first, double* last, double best) {
  if (first == last) return;
  const double shift = best - *std::max_element(first, last);
  for (double* v = first; v != last; ++v) *v += shift;
}

void QLearner::decide(StateId state) {
  const int r = row(state, "QLearner.act");
  const double* q = row_values(r);
  const double best = *std::max_element(q, q + n_actions_);
  int action;
  // One uniform draw per decision, then one index draw on either branch (never skipped), so
  // the number of draws does not depend on the Q-values.
  if (uniform01() < params_.epsilon) {
    if (params_.random_action_margin > 0.0) {
      // Not an action tried here and found worse than the best by more than the margin (the
      // best itself always stays; an inherited value that was never tried here does not
      // count: in this state it is a guess).
      const std::int64_t* n = row_counts(r);
      ties_.clear();
      for (std::size_t a = 0; a < n_actions_; ++a) {
        if (n[a] == 0 || q[a] >= best - params_.random_action_margin) {
          ties_.push_back(static_cast<int>(a));
        }
      }
      action = ties_[static_cast<std::size_t>(uniform_index(static_cast<int>(ties_.size())))];
    } else {
      action = uniform_index(params_.n_actions);
    }
    ++n_explorations_;
    // Watkins: after a non-greedy action the returns are no longer the greedy policy's. A
    // random action that happens to be among the argmax keeps the traces.
    if (q[action] != best) clear_traces();
  } else {
    ties_.clear();
    for (std::size_t a = 0; a < n_actions_; ++a) {
      if (q[a] == best) ties_.push_back(static_cast<int>(a));
    }
    action = ties_[static_cast<std::size_t>(uniform_index(static_cast<int>(ties_.size())))];
  }
  ++n_decisions_;
  current_state_ = state;
  current_action_ = action;
  pending_steps_ = 0;
  pending_return_ = 0.0;
  pending_discount_ = 1.0;
}

void QLearner::clear_traces() {
  for (int r : active_rows_) {
    std::fill_n(row_traces(r), n_actions_, 0.0);
    active_pos_[static_cast<std::size_t>(r)] = -1;
  }
  active_rows_.clear();
}

void QLearner::activate_row(int r) {
  auto& pos = active_pos_[static_cast<std::size_t>(r)];
  if (pos >= 0) return;
  pos = static_cast<int>(active_rows_.size());
  active_rows_.push_back(r);
}

void QLearner::deactivate_row(int r) {
  auto& pos = active_pos_[static_cast<std::size_t>(r)];
  if (pos < 0) return;
  const int moved = active_rows_.back();
  active_rows_[static_cast<std::size_t>(pos)] = moved;
  active_pos_[static_cast<std::size_t>(moved)] = pos;
  active_rows_.pop_back();
  pos = -1;  // after the move: moved may be r itself
}

void QLearner::clear_held() {
  current_state_ = kNoState;
  current_action_ = -1;
  pending_steps_ = 0;
  pending_return_ = 0.0;
  pending_discount_ = 1.0;
}

double QLearner::uniform01() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

int QLearner::uniform_index(int n) {
  // Rejection sampling: x is accepted when it lies in the largest multiple of n below 2^64.
  const auto un = static_cast<std::uint64_t>(n);
  const std::uint64_t threshold = (0 - un) % un;  // 2^64 mod n
  std::uint64_t x;
  do {
    x = rng_();
  } while (x < threshold);
  return static_cast<int>(x % un);
}

// ---- inspection -------------------------------------------------------------------------

std::vector<double> QLearner::q_values(StateId state) const {
  const double* q = row_values(row(state, "QLearner.q_values"));
  return std::vector<double>(q, q + n_actions_);
}

void QLearner::set_q_values(StateId state, const std::vector<double>& values) {
  const int r = row(state, "QLearner.set_q_values");
  if (values.size() != n_actions_) {
    throw std::invalid_argument("QLearner.set_q_values: expected " + std::to_string(n_actions_) +
                                " values (n_actions), got " + std::to_string(values.size()));
  }
  for (std::size_t a = 0; a < values.size(); ++a) {
    if (!std::isfinite(values[a])) {
      throw std::invalid_argument("QLearner.set_q_values: value " + std::to_string(a) +
                                  " is not finite");
    }
    if (std::abs(values[a]) > kMaxAbsValue) {
      detail::fail("QLearner.set_q_values: value ", a, " = ", detail::g(values[a]),
                   " is beyond |.| <= ", detail::g(kMaxAbsValue), " (QLearner::kMaxAbsValue)");
    }
  }
  std::copy(values.begin(), values.end(), row_values(r));
}

double QLearner::value(StateId state) const {
  const double* q = row_values(row(state, "QLearner.value"));
  return *std::max_element(q, q + n_actions_);
}

int QLearner::greedy_action(StateId state) const {
  const double* q = row_values(row(state, "QLearner.greedy_action"));
  return static_cast<int>(std::max_element(q, q + n_actions_) - q);  // first maximum
}

int QLearner::sample_greedy_action(StateId state) {
  const double* q = row_values(row(state, "QLearner.sample_greedy_action"));
  const double best = *std::max_element(q, q + n_actions_);
  ties_.clear();
  for (std::size_t a = 0; a < n_actions_; ++a) {
    if (q[a] == best) ties_.push_back(static_cast<int>(a));
  }
  return ties_[static_cast<std::size_t>(uniform_index(static_cast<int>(ties_.size())))];
}

std::vector<double> QLearner::traces(StateId state) const {
  const double* e = row_traces(row(state, "QLearner.traces"));
  return std::vector<double>(e, e + n_actions_);
}

std::vector<std::int64_t> QLearner::update_counts(StateId state) const {
  const auto* c =
      counts_.data() + static_cast<std::size_t>(row(state, "QLearner.update_counts")) * n_actions_;
  return std::vector<std::int64_t>(c, c + n_actions_);
}

}  // namespace gtsom_nav
