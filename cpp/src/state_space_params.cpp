// StateSpaceParams::validate and needs_winner_group: what the state spaces' parameters allow
// and ask for (the dynamics: state_space.cpp).
#include <cmath>

#include "detail/angles.hpp"
#include "detail/fields.hpp"
#include "gtsom_nav/state_space.hpp"

namespace gtsom_nav {

using detail::kPi;

void StateSpaceParams::validate() const {
  // Written so that NaN fails every check.
  detail::check(&StateSpaceParams::kind,
                kind == StateSpaceKind::gtsom || kind == StateSpaceKind::grid,
                "is not a StateSpaceKind");
  detail::check(&StateSpaceParams::radius, radius > 0.0 && std::isfinite(radius),
                "must be finite and > 0 (metres), got ", radius);
  detail::check(&StateSpaceParams::anchor,
                anchor == AnchorMode::position || anchor == AnchorMode::position_heading,
                "is not an AnchorMode");
  detail::check(&StateSpaceParams::heading_tolerance,
                heading_tolerance > 0.0 && heading_tolerance <= kPi,
                "must be in (0, pi] (radians), got ", heading_tolerance);
  detail::check(&StateSpaceParams::inherit_radius,
                inherit_radius >= 0.0 && std::isfinite(inherit_radius),
                "must be finite and >= 0 (metres), got ", inherit_radius);
  detail::check(&StateSpaceParams::forget_after, forget_after >= 0, "must be >= 0 (steps), got ",
                forget_after);
  detail::check(&StateSpaceParams::inherit_scope,
                inherit_scope == InheritScope::any_unit ||
                    inherit_scope == InheritScope::same_group ||
                    inherit_scope == InheritScope::same_unit ||
                    inherit_scope == InheritScope::same_unit_first,
                "is not an InheritScope");
  detail::check(&StateSpaceParams::cell_size, cell_size > 0.0 && std::isfinite(cell_size),
                "must be finite and > 0 (metres), got ", cell_size);
  detail::check(&StateSpaceParams::heading_bins, heading_bins >= 1, "must be >= 1, got ",
                heading_bins);
  detail::check(&StateSpaceParams::origin_x, std::isfinite(origin_x), "must be finite, got ",
                origin_x);
  detail::check(&StateSpaceParams::origin_y, std::isfinite(origin_y), "must be finite, got ",
                origin_y);
}

bool needs_winner_group(const StateSpaceParams& params) {
  return params.kind == StateSpaceKind::gtsom &&
         (params.share_in_group ||
          (params.inherit_values && (params.inherit_scope == InheritScope::same_group ||
                                     params.inherit_scope == InheritScope::same_unit_first)));
}

}  // namespace gtsom_nav
