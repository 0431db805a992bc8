#include "gtsom_nav/gtsom.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "distance_kernel.hpp"

namespace gtsom_nav {

Gtsom::Gtsom(int input_dim, GtsomParams params) : input_dim_(input_dim), params_(params) {
  if (input_dim < 1) {
    throw std::invalid_argument("Gtsom: input_dim must be >= 1, got " + std::to_string(input_dim));
  }
  params_.validate();
  weight_dim_ = params_.temporal_memory ? 2 * input_dim : input_dim;
  xbar_ = Eigen::VectorXd::Zero(input_dim);
  y_ = Eigen::VectorXd::Zero(input_dim);
  z_ = Eigen::VectorXd::Zero(weight_dim_);
  x_scratch_.resize(input_dim);
  constexpr int kInitialCapacity = 16;
  weights_ = Eigen::MatrixXd::Zero(kInitialCapacity, weight_dim_);
  hab_.resize(kInitialCapacity);
  min_hab_.resize(kInitialCapacity);
}

GtsomStep Gtsom::step(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != input_dim_) {
    throw std::invalid_argument(
        "Gtsom.step: input has " + std::to_string(x.size()) +
        " components, the network expects input_dim = " + std::to_string(input_dim_));
  }
  // Ref may be strided; the implementation reads a contiguous buffer.
  x_scratch_ = x;
  const Eigen::Index bad = first_bad_input(x_scratch_.data(), x_scratch_.size());
  if (bad >= 0) {
    throw std::invalid_argument("Gtsom.step: input component " + std::to_string(bad) + " is " +
                                why_refused(x_scratch_[bad]));
  }
  return step_impl(x_scratch_.data());
}

std::string Gtsom::why_refused(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return "infinite";
  std::ostringstream msg;
  msg << value << ", beyond the +-" << kMaxAbsInput << " the network accepts";
  return msg.str();
}

Eigen::Index Gtsom::first_bad_input(const double* x, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(std::abs(x[i]) <= kMaxAbsInput)) return i;  // NaN fails the comparison too
  }
  return -1;
}

GtsomStep Gtsom::step(const double* x) { return step_impl(x); }

void Gtsom::reset_memory() {
  xbar_.setZero();
  y_.setZero();
  z_.setZero();
  novel_run_ = 0;  // a run of novel inputs does not continue across the cut
}

void Gtsom::update_memory(const double* x) {
  const double a = params_.alpha, b = params_.beta;
  for (int i = 0; i < input_dim_; ++i) {
    const double xbar_new = (1.0 - a) * x[i] + a * xbar_[i];  // integrator, eq. 1
    y_[i] = (1.0 - b) * (xbar_new - xbar_[i]) + b * y_[i];    // differentiator, eq. 1
    xbar_[i] = xbar_new;
    z_[i] = x[i];
  }
  if (params_.temporal_memory) z_.tail(input_dim_) = y_;
}

GtsomStep Gtsom::step_impl(const double* x) {
  ++steps_;
  update_memory(x);
  GtsomStep out;
  const int n = n_units();

  // Seeding: the network starts from its first two inputs, linked by an edge.
  if (n < 2) {
    if (n == 1) out.distance = (weights_.row(0).transpose() - z_).norm();
    const int r = add_unit(z_);
    if (n == 1) {
      connect(0, r);
      out.second = ids_[0];
    }
    out.winner = out.inserted = ids_[r];
    return out;
  }

  // Winner v and second best s (ties go to the lower storage index: deterministic).
  dist_.resize(n);
  squared_distances(n, dist_.data());
  int v = 0, s = -1;
  double best = std::numeric_limits<double>::infinity(), second = best;
  for (int i = 0; i < n; ++i) {
    const double d = dist_[i];
    if (d < best) {
      second = best;
      s = v;
      best = d;
      v = i;
    } else if (d < second) {
      second = d;
      s = i;
    }
  }
  if (s == v || s < 0) s = (v == 0) ? 1 : 0;  // all distances equal
  const bool all_units = params_.stimulus == StimulusMode::all_units;
  // dist_ keeps the squared distances; the winner's distance is needed now, every unit's only
  // by the literal reading's habituation (in the fused kernel below).
  const double dv = std::sqrt(dist_[v]);
  out.winner = ids_[v];
  out.second = ids_[s];
  out.distance = dv;
  const UnitId winner_id = ids_[v];

  // Edges: age v's edges (with novel_win only when the input is new to v: eq. 6's activity
  // test), then (re)connect v-s with age 0.
  const double activity = kernels::exp_neg(dv);
  const bool novel = activity < params_.activity_threshold;
  if (params_.edge_aging == EdgeAging::every_win || novel) {
    for (Edge& e : adj_[v]) {
      ++e.age;
      find_edge(e.to, v)->age = e.age;
    }
  }
  if (Edge* vs = find_edge(v, s)) {
    vs->age = 0;
    find_edge(s, v)->age = 0;
  } else {
    connect(v, s);
  }

  // GWR's stimuli (eq. 3) for the winner and its neighbours, from the distances before
  // adaptation; the literal reading's come from dist_ in the habituation kernel.
  if (params_.stimulus == StimulusMode::winner_and_neighbours) {
    stim_.setZero(n);
    stim_[v] = kernels::exp_neg(dv);
    for (const Edge& e : adj_[v]) stim_[e.to] = kernels::exp_neg(std::sqrt(dist_[e.to]));
  } else if (params_.stimulus == StimulusMode::winner_only) {
    stim_.setZero(n);
    stim_[v] = 1.0;
  }

  p_ = std::max(dv, p_);  // eq. 5
  const bool room = params_.max_units == 0 || n < params_.max_units;
  // The run of novel steps, capped at novelty_steps (all that is asked of it).
  novel_run_ = novel ? std::min(novel_run_ + 1, params_.novelty_steps) : 0;
  if (novel_run_ >= params_.novelty_steps && hab_[v] < params_.habituation_threshold && room) {
    // Insertion (eq. 6). As in GWR, a step either inserts or adapts, never both.
    Eigen::VectorXd w_new = 0.5 * (weights_.row(v).transpose() + z_);
    const int r = add_unit(w_new);
    connect(r, v);
    connect(r, s);
    disconnect(v, s);
    out.inserted = ids_[r];
  } else {
    // Adaptation (eq. 4) with the adaptive rates of eq. 5, each scaled by the unit's habituation.
    const double e_v = std::min(p_ > 0.0 ? dv / p_ : 0.0, params_.max_winner_rate);
    const double e_n = e_v / params_.neighbour_rate_divisor;
    weights_.row(v) += (e_v * hab_[v]) * (z_.transpose() - weights_.row(v));
    for (const Edge& e : adj_[v]) {
      weights_.row(e.to) += (e_n * hab_[e.to]) * (z_.transpose() - weights_.row(e.to));
    }
  }

  // Habituation (eq. 2) of the n units that competed (a unit inserted now starts fresh at 1),
  // and each unit's lowest habituation so far (the once-habituated removal guard).
  const double tau = params_.tau, kappa = params_.kappa, gamma = params_.gamma;
  if (all_units) {
    habituate_all(n, tau, kappa, gamma);
  } else {
    auto h = hab_.head(n).array();
    h += tau * (kappa * (1.0 - h) - gamma * h * stim_);
    min_hab_.head(n) = min_hab_.head(n).cwiseMin(hab_.head(n));
  }

  // Edges of v older than I_max go (but another unit's last one with keep_last_edge); their
  // other ends may be left isolated.
  std::vector<int>& maybe_isolated = isolated_scratch_;
  maybe_isolated.clear();
  for (std::size_t k = 0; k < adj_[v].size();) {
    const int other = adj_[v][k].to;
    if (adj_[v][k].age > params_.max_edge_age &&
        !(params_.keep_last_edge && adj_[other].size() == 1)) {
      disconnect(v, other);  // swap-removes adj_[v][k]
      maybe_isolated.push_back(other);
    } else {
      ++k;
    }
  }

  // Unused units (habituation recovered close to 1), guarded, and isolated units. The winner
  // stays: it has just been matched to the input.
  std::vector<UnitId>& doomed = doomed_scratch_;
  doomed.clear();
  const double h_T = params_.habituation_threshold;
  // Any unit above the removal threshold at all? (Rare: the per-unit guard checks run only then.)
  if ((hab_.head(n).array() > params_.removal_habituation).any()) {
    for (int i = 0; i < n; ++i) {
      if (!(hab_[i] > params_.removal_habituation) || i == v) continue;
      bool guarded = false;
      switch (params_.removal_guard) {
        case RemovalGuard::none:
          break;
        case RemovalGuard::once_habituated:
          guarded = !(min_hab_[i] < h_T);
          break;
        case RemovalGuard::min_age:
          guarded = steps_ - born_[i] < params_.removal_min_age;
          break;
      }
      if (!guarded) doomed.push_back(ids_[i]);
    }
  }
  for (int i : maybe_isolated) {
    if (adj_[i].empty()) doomed.push_back(ids_[i]);
  }
  // Removing a unit may isolate its neighbours: follow the cascade within this step.
  for (std::size_t k = 0; k < doomed.size(); ++k) {
    const UnitId id = doomed[k];
    if (id == winner_id || !has_unit(id)) continue;
    const int idx = index_of_id_[id];
    std::vector<int> neighbours;
    for (const Edge& e : adj_[idx]) neighbours.push_back(ids_[e.to]);
    remove_unit(idx);
    out.removed.push_back(id);
    for (UnitId nb : neighbours) {
      if (adj_[index_of_id_[nb]].empty()) doomed.push_back(nb);
    }
  }
  return out;
}

void Gtsom::habituate_all(int n, double tau, double kappa, double gamma) {
  static const kernels::HabituateAllFn kernel = kernels::best_habituate_all();
  kernel(dist_.data(), n, tau, kappa, gamma, hab_.data(), min_hab_.data());
}

void Gtsom::squared_distances(int n, double* out) const {
  // Chosen once per process: AVX2 where the CPU has it; bit-identical to the SSE2 build.
  static const kernels::SquaredDistancesFn kernel = kernels::best_squared_distances();
  kernel(weights_.data(), static_cast<long>(weights_.rows()), weight_dim_, z_.data(), n, out);
}

int Gtsom::add_unit(const Eigen::Ref<const Eigen::VectorXd>& w) {
  const int n = n_units();
  if (n == weights_.rows()) {
    // Capacity stays a multiple of the kernel's 8-unit block; rows past n_units stay zero.
    const Eigen::Index cap = 2 * weights_.rows();
    Eigen::MatrixXd grown = Eigen::MatrixXd::Zero(cap, weight_dim_);
    grown.topRows(n) = weights_.topRows(n);
    weights_.swap(grown);
    hab_.conservativeResize(cap);
    min_hab_.conservativeResize(cap);
  }
  weights_.row(n) = w.transpose();
  hab_[n] = 1.0;
  min_hab_[n] = 1.0;
  born_.push_back(steps_);
  ids_.push_back(next_id_);
  adj_.emplace_back();
  groups_valid_ = false;
  index_of_id_.push_back(n);
  ++next_id_;
  return n;
}

void Gtsom::remove_unit(int index) {
  groups_valid_ = false;  // storage indices move
  while (!adj_[index].empty()) disconnect(index, adj_[index].back().to);
  index_of_id_[ids_[index]] = -1;
  const int last = n_units() - 1;
  if (index != last) {
    // Swap-remove: the last unit moves into the freed slot; fix the references to it.
    weights_.row(index) = weights_.row(last);
    hab_[index] = hab_[last];
    min_hab_[index] = min_hab_[last];
    born_[index] = born_[last];
    ids_[index] = ids_[last];
    adj_[index] = std::move(adj_[last]);
    index_of_id_[ids_[index]] = index;
    for (const Edge& e : adj_[index]) {
      for (Edge& back : adj_[e.to]) {
        if (back.to == last) back.to = index;
      }
    }
  }
  weights_.row(last).setZero();
  born_.pop_back();
  ids_.pop_back();
  adj_.pop_back();
}

void Gtsom::connect(int a, int b) {
  groups_valid_ = false;
  adj_[a].push_back({b, 0});
  adj_[b].push_back({a, 0});
}

void Gtsom::disconnect(int a, int b) {
  auto drop = [](std::vector<Edge>& list, int to) {
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (list[k].to == to) {
        list[k] = list.back();
        list.pop_back();
        return;
      }
    }
  };
  drop(adj_[a], b);
  drop(adj_[b], a);
  groups_valid_ = false;
}

Gtsom::Edge* Gtsom::find_edge(int a, int b) {
  for (Edge& e : adj_[a]) {
    if (e.to == b) return &e;
  }
  return nullptr;
}

bool Gtsom::has_unit(UnitId id) const {
  return id >= 0 && id < static_cast<UnitId>(index_of_id_.size()) && index_of_id_[id] >= 0;
}

int Gtsom::index_of(UnitId id) const {
  if (!has_unit(id)) throw std::out_of_range("Gtsom: no unit with id " + std::to_string(id));
  return index_of_id_[id];
}

}  // namespace gtsom_nav
