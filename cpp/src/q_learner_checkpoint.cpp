// QLearner::save / load: the learner's checkpoint (the dynamics: q_learner.cpp).
#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "detail/binary_io.hpp"
#include "detail/fields.hpp"
#include "gtsom_nav/q_learner.hpp"

namespace gtsom_nav {

namespace {

namespace io = detail::io;
constexpr const char* kTag = "QLEARNER";
// 3: one frame (tag, version, length, payload, checksum over the whole frame).
// 4: planning_steps and the planning model. 5: random_action_margin. 6: planning_order and
// the prioritized sweep's queue. Older versions are refused.
constexpr std::uint32_t kVersion = 6;

// The most actions a checkpoint may claim.
constexpr int kMaxLoadedActions = 1 << 16;

QLearnerParams read_params(std::istream& is) {
  QLearnerParams p;
  detail::read_fields(is, p);
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("QLEARNER checkpoint corrupt: ") + e.what());
  }
  // The learner allocates per action before any state row is read (a row holds 24 bytes per
  // action): a corrupt count is refused here, not allocated.
  if (p.n_actions > kMaxLoadedActions) {
    throw std::runtime_error("QLEARNER checkpoint corrupt: n_actions " +
                             std::to_string(p.n_actions) + " (at most " +
                             std::to_string(kMaxLoadedActions) + ")");
  }
  return p;
}

}  // namespace

void QLearner::save(std::ostream& stream) const {
  std::ostringstream os(std::ios::binary);
  detail::write_fields(os, params_);
  io::write_pod(os, seed_);
  std::ostringstream rng_text;  // the standard's textual form of the engine state: exact
  rng_text << rng_;
  const std::string rng_state = rng_text.str();
  io::write_vector(os, std::vector<char>(rng_state.begin(), rng_state.end()));
  // Rows in state-id order, so the file does not depend on the history of removals.
  const auto ids = states();
  io::write_pod<std::uint64_t>(os, ids.size());
  for (StateId s : ids) {
    io::write_pod(os, s);
    const int r = row_of_.at(s);
    os.write(reinterpret_cast<const char*>(row_values(r)),
             static_cast<std::streamsize>(sizeof(double) * n_actions_));
    os.write(reinterpret_cast<const char*>(row_traces(r)),
             static_cast<std::streamsize>(sizeof(double) * n_actions_));
    os.write(
        reinterpret_cast<const char*>(counts_.data() + static_cast<std::size_t>(r) * n_actions_),
        static_cast<std::streamsize>(sizeof(std::int64_t) * n_actions_));
  }
  io::write_pod(os, current_state_);
  io::write_pod(os, current_action_);
  io::write_pod(os, pending_steps_);
  io::write_pod(os, pending_return_);
  io::write_pod(os, pending_discount_);
  io::write_pod(os, static_cast<std::uint8_t>(in_episode_));
  io::write_pod(os, n_updates_);
  io::write_pod(os, n_decisions_);
  io::write_pod(os, n_explorations_);
  // The planning model, in its draw order (the order is part of the generator's future).
  io::write_pod<std::uint64_t>(os, modelled_.size());
  for (const auto& [s, a] : modelled_) {
    const Transition& t =
        models_[static_cast<std::size_t>(row_of_.at(s)) * n_actions_ + static_cast<std::size_t>(a)];
    io::write_pod(os, s);
    io::write_pod(os, a);
    io::write_pod(os, t.return_value);
    io::write_pod(os, t.bootstrap);
    io::write_pod(os, t.next_state);
    io::write_pod(os, t.updated_at);
  }
  io::write_pod(os, n_planning_updates_);
  // The sweep's queue in its order (its predecessor lists follow from the models).
  io::write_pod<std::uint64_t>(os, queue_.size());
  for (const auto& [neg_priority, s, a] : queue_) {
    io::write_pod(os, -neg_priority);
    io::write_pod(os, s);
    io::write_pod(os, a);
  }
  io::write_frame(stream, kTag, kVersion, os.str());
  if (!stream) throw std::runtime_error("QLearner.save: write failed");
}

QLearner QLearner::load(std::istream& stream) try {
  std::istringstream is(io::read_frame(stream, kTag, kVersion), std::ios::binary);
  const QLearnerParams params = read_params(is);
  const auto seed = io::read_pod<std::uint64_t>(is, "seed");
  QLearner q(params, seed);
  io::read_text_state(is, "QLEARNER generator state", q.rng_);
  const auto n = io::read_pod<std::uint64_t>(is, "number of states");
  if (n > (std::uint64_t{1} << 32)) throw std::runtime_error("QLEARNER checkpoint corrupt");
  std::vector<double> values(q.n_actions_), traces(q.n_actions_, 0.0);
  std::vector<std::int64_t> counts(q.n_actions_, 0);
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto s = io::read_pod<StateId>(is, "state id");
    for (double& v : values) v = io::read_pod<double>(is, "Q-value");
    for (double& e : traces) e = io::read_pod<double>(is, "trace");
    for (std::int64_t& c : counts) c = io::read_pod<std::int64_t>(is, "update count");
    bool ok = s >= 0 && !q.has_state(s);
    for (double e : traces) ok = ok && e >= 0.0 && e <= 1.0;  // NaN fails
    for (std::int64_t c : counts) ok = ok && c >= 0;
    if (!ok) throw std::runtime_error("QLEARNER checkpoint corrupt: state " + std::to_string(s));
    q.add_state(s);
    const int r = q.row_of_.at(s);
    std::copy(values.begin(), values.end(), q.row_values(r));
    std::copy(traces.begin(), traces.end(), q.row_traces(r));
    std::copy(counts.begin(), counts.end(), q.row_counts(r));
    if (*std::max_element(traces.begin(), traces.end()) > 0.0) q.activate_row(r);
  }
  q.current_state_ = io::read_pod<StateId>(is, "held state");
  q.current_action_ = io::read_pod<int>(is, "held action");
  q.pending_steps_ = io::read_pod<int>(is, "pending steps");
  q.pending_return_ = io::read_pod<double>(is, "pending return");
  q.pending_discount_ = io::read_pod<double>(is, "pending discount");
  q.in_episode_ = io::read_bool(is, "in episode");
  q.n_updates_ = io::read_pod<std::int64_t>(is, "update count");
  q.n_decisions_ = io::read_pod<std::int64_t>(is, "decision count");
  q.n_explorations_ = io::read_pod<std::int64_t>(is, "exploration count");
  const bool held_ok = q.current_state_ == kNoState
                           ? q.current_action_ == -1
                           : q.has_state(q.current_state_) && q.current_action_ >= 0 &&
                                 q.current_action_ < params.n_actions;
  if (!held_ok || q.pending_steps_ < 0) {
    throw std::runtime_error("QLEARNER checkpoint corrupt: held decision");
  }
  const auto n_models = io::read_pod<std::uint64_t>(is, "number of models");
  if (n_models > (params.planning_steps > 0 ? n * q.n_actions_ : 0)) {
    throw std::runtime_error("QLEARNER checkpoint corrupt: number of models");
  }
  for (std::uint64_t k = 0; k < n_models; ++k) {
    const auto s = io::read_pod<StateId>(is, "model state");
    const auto a = io::read_pod<int>(is, "model action");
    Transition t;
    t.return_value = io::read_pod<double>(is, "model return");
    t.bootstrap = io::read_pod<double>(is, "model bootstrap");
    t.next_state = io::read_pod<StateId>(is, "model next state");
    t.updated_at = io::read_pod<std::int64_t>(is, "model update time");
    const bool ok = q.has_state(s) && a >= 0 && a < params.n_actions &&
                    std::abs(t.return_value) <= std::numeric_limits<double>::max() &&
                    t.bootstrap >= 0.0 && t.bootstrap <= 1.0 && t.next_state >= kNoState &&
                    t.updated_at >= 0 && t.updated_at <= q.n_updates_ &&
                    q.model_pos_[static_cast<std::size_t>(q.row_of_.at(s)) * q.n_actions_ +
                                 static_cast<std::size_t>(a)] < 0;
    if (!ok) {
      throw std::runtime_error("QLEARNER checkpoint corrupt: model " + std::to_string(k));
    }
    q.remember(q.row_of_.at(s), static_cast<std::size_t>(a), t);
  }
  q.n_planning_updates_ = io::read_pod<std::int64_t>(is, "planning update count");
  const auto n_queued = io::read_pod<std::uint64_t>(is, "number of queued pairs");
  if (n_queued > (q.prioritized() ? n * q.n_actions_ : 0)) {
    throw std::runtime_error("QLEARNER checkpoint corrupt: number of queued pairs");
  }
  for (std::uint64_t k = 0; k < n_queued; ++k) {
    const auto priority = io::read_pod<double>(is, "queued priority");
    const auto s = io::read_pod<StateId>(is, "queued state");
    const auto a = io::read_pod<int>(is, "queued action");
    const bool ok = priority > kSweepThreshold && priority <= std::numeric_limits<double>::max() &&
                    s >= 0 && a >= 0 && a < params.n_actions &&
                    q.queued_.count(s * kMaxActions + a) == 0;
    if (!ok)
      throw std::runtime_error("QLEARNER checkpoint corrupt: queued pair " + std::to_string(k));
    q.queue_pair(s, a, priority);
  }
  io::expect_end(is, kTag);
  return q;
} catch (const std::logic_error& e) {
  io::corrupt(std::string(kTag) + ": " + e.what());
}
}  // namespace gtsom_nav
