// GtsomParams: the paper's values and the parameter checks (the dynamics: gtsom.cpp).
#include <cmath>

#include "detail/fields.hpp"
#include "gtsom_nav/gtsom.hpp"

namespace gtsom_nav {

namespace {

bool in_unit_interval_open_left(double v) { return v > 0.0 && v <= 1.0; }

}  // namespace

GtsomParams GtsomParams::paper() {
  GtsomParams p;
  p.kappa = 1.0;
  p.max_edge_age = 100;
  p.stimulus = StimulusMode::all_units;
  p.removal_habituation = 0.99;
  p.removal_guard = RemovalGuard::once_habituated;
  p.keep_last_edge = false;
  p.novelty_steps = 1;
  return p;
}

void GtsomParams::validate() const {
  // Written so that NaN fails every check.
  detail::check(&GtsomParams::alpha, alpha >= 0.0 && alpha < 1.0, "must be in [0, 1), got ", alpha);
  detail::check(&GtsomParams::beta, beta >= 0.0 && beta < 1.0, "must be in [0, 1), got ", beta);
  detail::check(&GtsomParams::tau, in_unit_interval_open_left(tau), "must be in (0, 1], got ", tau);
  detail::check(&GtsomParams::kappa, kappa >= 0.0 && std::isfinite(kappa),
                "must be finite and >= 0, got ", kappa);
  detail::check(&GtsomParams::gamma, gamma >= 0.0 && std::isfinite(gamma),
                "must be finite and >= 0, got ", gamma);
  detail::check(&GtsomParams::activity_threshold, in_unit_interval_open_left(activity_threshold),
                "must be in (0, 1], got ", activity_threshold);
  detail::check(&GtsomParams::habituation_threshold,
                in_unit_interval_open_left(habituation_threshold), "must be in (0, 1], got ",
                habituation_threshold);
  detail::check(&GtsomParams::max_edge_age, max_edge_age >= 1, "must be >= 1, got ", max_edge_age);
  detail::check(&GtsomParams::novelty_steps, novelty_steps >= 1, "must be >= 1, got ",
                novelty_steps);
  detail::check(&GtsomParams::neighbour_rate_divisor,
                neighbour_rate_divisor >= 1.0 && std::isfinite(neighbour_rate_divisor),
                "must be finite and >= 1, got ", neighbour_rate_divisor);
  detail::check(&GtsomParams::max_winner_rate, in_unit_interval_open_left(max_winner_rate),
                "must be in (0, 1], got ", max_winner_rate);
  detail::check(&GtsomParams::stimulus,
                stimulus == StimulusMode::all_units ||
                    stimulus == StimulusMode::winner_and_neighbours ||
                    stimulus == StimulusMode::winner_only,
                "is not a StimulusMode");
  detail::check(&GtsomParams::removal_habituation, in_unit_interval_open_left(removal_habituation),
                "must be in (0, 1], got ", removal_habituation);
  detail::check(&GtsomParams::removal_guard,
                removal_guard == RemovalGuard::none ||
                    removal_guard == RemovalGuard::once_habituated ||
                    removal_guard == RemovalGuard::min_age,
                "is not a RemovalGuard");
  detail::check(&GtsomParams::removal_min_age, removal_min_age >= 1, "must be >= 1, got ",
                removal_min_age);
  detail::check(&GtsomParams::edge_aging,
                edge_aging == EdgeAging::every_win || edge_aging == EdgeAging::novel_win,
                "is not an EdgeAging");
  detail::check(&GtsomParams::max_units, max_units == 0 || max_units >= 2,
                "must be 0 (no cap) or >= 2, got ", max_units);
}

}  // namespace gtsom_nav
