#pragma once
// detail/fields.hpp: every parameter struct's field list, written once (private).
//
// ParamFields<P>::list names each field of P with a pointer to it, in one order. It is the
// single source of
//  - the field names in P::validate()'s messages (detail::check looks the name up, on
//    failure only),
//  - the checkpoint layout of the parameters (write_fields / read_fields, in list order),
//  - the Python properties of P (bindings: one def_readwrite per entry, in list order).
// A field missing from its list does not compile: every list is checked against the number of
// members of its aggregate struct (static_assert at the end of this file).
#include <cstddef>
#include <cstdint>
#include <istream>
#include <ostream>
#include <tuple>
#include <type_traits>
#include <utility>

#include "detail/binary_io.hpp"
#include "detail/require.hpp"
#include "gtsom_nav/agent.hpp"
#include "gtsom_nav/evaluation.hpp"
#include "gtsom_nav/grid_mapper.hpp"
#include "gtsom_nav/gtsom.hpp"
#include "gtsom_nav/q_learner.hpp"
#include "gtsom_nav/state_space.hpp"
#include "gtsom_nav/world.hpp"

namespace gtsom_nav::detail {

template <class C, class T>
struct Field {
  const char* name;
  T C::* member;
};
template <class C, class T>
constexpr Field<C, T> field(const char* name, T C::* member) {
  return {name, member};
}

template <class P>
struct ParamFields;  // specialised below: `static constexpr const char* name; list`

#define GTSOM_NAV_F(P, NAME) field(#NAME, &P::NAME)

template <>
struct ParamFields<WorldParams> {
  using P = WorldParams;
  static constexpr const char* name = "WorldParams";
  static constexpr auto list = std::make_tuple(
      GTSOM_NAV_F(P, robot_radius), GTSOM_NAV_F(P, robot_mass), GTSOM_NAV_F(P, forward_step),
      GTSOM_NAV_F(P, turn_angle), GTSOM_NAV_F(P, forward_speed), GTSOM_NAV_F(P, substeps),
      GTSOM_NAV_F(P, velocity_iterations), GTSOM_NAV_F(P, position_iterations),
      GTSOM_NAV_F(P, n_rays), GTSOM_NAV_F(P, fov), GTSOM_NAV_F(P, range_max),
      GTSOM_NAV_F(P, range_noise_sigma), GTSOM_NAV_F(P, odom_alpha1), GTSOM_NAV_F(P, odom_alpha2),
      GTSOM_NAV_F(P, odom_alpha3), GTSOM_NAV_F(P, odom_alpha4), GTSOM_NAV_F(P, move_reward),
      GTSOM_NAV_F(P, turn_reward), GTSOM_NAV_F(P, collision_reward), GTSOM_NAV_F(P, goal_reward),
      GTSOM_NAV_F(P, goal_radius), GTSOM_NAV_F(P, max_steps));
};

template <>
struct ParamFields<GtsomParams> {
  using P = GtsomParams;
  static constexpr const char* name = "GtsomParams";
  static constexpr auto list = std::make_tuple(
      GTSOM_NAV_F(P, alpha), GTSOM_NAV_F(P, beta), GTSOM_NAV_F(P, tau), GTSOM_NAV_F(P, kappa),
      GTSOM_NAV_F(P, gamma), GTSOM_NAV_F(P, activity_threshold),
      GTSOM_NAV_F(P, habituation_threshold), GTSOM_NAV_F(P, max_edge_age),
      GTSOM_NAV_F(P, keep_last_edge), GTSOM_NAV_F(P, novelty_steps),
      GTSOM_NAV_F(P, neighbour_rate_divisor), GTSOM_NAV_F(P, max_winner_rate),
      GTSOM_NAV_F(P, stimulus), GTSOM_NAV_F(P, removal_habituation), GTSOM_NAV_F(P, removal_guard),
      GTSOM_NAV_F(P, removal_min_age), GTSOM_NAV_F(P, temporal_memory), GTSOM_NAV_F(P, max_units),
      GTSOM_NAV_F(P, edge_aging));
};

template <>
struct ParamFields<QLearnerParams> {
  using P = QLearnerParams;
  static constexpr const char* name = "QLearnerParams";
  static constexpr auto list = std::make_tuple(
      GTSOM_NAV_F(P, n_actions), GTSOM_NAV_F(P, learning_rate), GTSOM_NAV_F(P, discount),
      GTSOM_NAV_F(P, epsilon), GTSOM_NAV_F(P, reward_mode), GTSOM_NAV_F(P, initial_value),
      GTSOM_NAV_F(P, max_hold_steps), GTSOM_NAV_F(P, trace_decay), GTSOM_NAV_F(P, count_bonus),
      GTSOM_NAV_F(P, planning_steps), GTSOM_NAV_F(P, planning_bonus),
      GTSOM_NAV_F(P, random_action_margin));
};

template <>
struct ParamFields<StateSpaceParams> {
  using P = StateSpaceParams;
  static constexpr const char* name = "StateSpaceParams";
  static constexpr auto list = std::make_tuple(
      GTSOM_NAV_F(P, kind), GTSOM_NAV_F(P, radius), GTSOM_NAV_F(P, anchor),
      GTSOM_NAV_F(P, heading_tolerance), GTSOM_NAV_F(P, inherit_values),
      GTSOM_NAV_F(P, inherit_radius), GTSOM_NAV_F(P, inherit_scope), GTSOM_NAV_F(P, share_in_group),
      GTSOM_NAV_F(P, unit_prior), GTSOM_NAV_F(P, forget_after), GTSOM_NAV_F(P, frontier_optimism),
      GTSOM_NAV_F(P, cell_size), GTSOM_NAV_F(P, heading_bins), GTSOM_NAV_F(P, origin_x),
      GTSOM_NAV_F(P, origin_y));
};

template <>
struct ParamFields<GridMapperParams> {
  using P = GridMapperParams;
  static constexpr const char* name = "GridMapperParams";
  static constexpr auto list = std::make_tuple(
      GTSOM_NAV_F(P, mode), GTSOM_NAV_F(P, resolution), GTSOM_NAV_F(P, initial_half_extent),
      GTSOM_NAV_F(P, max_map_size), GTSOM_NAV_F(P, hit_probability),
      GTSOM_NAV_F(P, icp_min_goodness), GTSOM_NAV_F(P, icp_max_iterations),
      GTSOM_NAV_F(P, icp_threshold_dist), GTSOM_NAV_F(P, icp_threshold_ang),
      GTSOM_NAV_F(P, icp_alpha), GTSOM_NAV_F(P, icp_smallest_threshold_dist),
      GTSOM_NAV_F(P, icp_gate_sigmas), GTSOM_NAV_F(P, icp_gate_floor_xy),
      GTSOM_NAV_F(P, icp_gate_floor_theta), GTSOM_NAV_F(P, icp_heading_retries),
      GTSOM_NAV_F(P, icp_localization_lin_distance), GTSOM_NAV_F(P, icp_localization_ang_distance),
      GTSOM_NAV_F(P, icp_insertion_lin_distance), GTSOM_NAV_F(P, icp_insertion_ang_distance),
      GTSOM_NAV_F(P, icp_points_fuse_distance), GTSOM_NAV_F(P, icp_reference_rebuild_interval),
      GTSOM_NAV_F(P, icp_decimation), GTSOM_NAV_F(P, odom_alpha1), GTSOM_NAV_F(P, odom_alpha2),
      GTSOM_NAV_F(P, odom_alpha3), GTSOM_NAV_F(P, odom_alpha4), GTSOM_NAV_F(P, odom_min_std_xy),
      GTSOM_NAV_F(P, odom_min_std_theta), GTSOM_NAV_F(P, mcl_particles),
      GTSOM_NAV_F(P, mcl_init_std_xy), GTSOM_NAV_F(P, mcl_init_std_theta),
      GTSOM_NAV_F(P, mcl_sigma_hit));
};

template <>
struct ParamFields<ExplorationParams> {
  using P = ExplorationParams;
  static constexpr const char* name = "ExplorationParams";
  static constexpr auto list =
      std::make_tuple(GTSOM_NAV_F(P, frontier_bonus), GTSOM_NAV_F(P, frontier_radius));
};

template <>
struct ParamFields<GtsomInputParams> {
  using P = GtsomInputParams;
  static constexpr const char* name = "GtsomInputParams";
  static constexpr auto list = std::make_tuple(GTSOM_NAV_F(P, sectors), GTSOM_NAV_F(P, clip_range));
};

template <>
struct ParamFields<EvaluationParams> {
  using P = EvaluationParams;
  static constexpr const char* name = "EvaluationParams";
  static constexpr auto list =
      std::make_tuple(GTSOM_NAV_F(P, episodes_per_start), GTSOM_NAV_F(P, index));
};

#undef GTSOM_NAV_F

/// Calls f(field) for every entry of P's list, in order.
template <class P, class F>
constexpr void for_each_field(F&& f) {
  std::apply([&](const auto&... entry) { (f(entry), ...); }, ParamFields<P>::list);
}

/// The listed name of one field of P ("?" if it is not listed).
template <class P, class T>
const char* field_name(T P::* member) {
  const char* out = "?";
  for_each_field<P>([&](const auto& entry) {
    if constexpr (std::is_same_v<std::decay_t<decltype(entry)>, Field<P, T>>) {
      if (entry.member == member) out = entry.name;
    }
  });
  return out;
}

/// validate()'s check of one field: throws std::invalid_argument "<P>.<field> <why...>" when
/// `ok` is false. The name comes from P's list; nothing is formatted on success.
template <class P, class T, class... Why>
inline void check(T P::* member, bool ok, const Why&... why) {
  if (__builtin_expect(!ok, 0)) {
    fail<std::invalid_argument>(ParamFields<P>::name, ".", field_name(member), " ", why...);
  }
}

/// Writes every listed field of p, in list order: arithmetic types as themselves (size_t as
/// u64), enums as their underlying type, bool as one byte. No padding bytes.
template <class P>
void write_fields(std::ostream& os, const P& p) {
  for_each_field<P>([&](const auto& entry) {
    using T = std::decay_t<decltype(p.*entry.member)>;
    const T& v = p.*entry.member;
    if constexpr (std::is_enum_v<T>) {
      io::write_pod(os, static_cast<std::underlying_type_t<T>>(v));
    } else if constexpr (std::is_same_v<T, bool>) {
      io::write_pod<std::uint8_t>(os, v ? 1 : 0);
    } else if constexpr (std::is_same_v<T, std::size_t>) {
      io::write_pod<std::uint64_t>(os, v);
    } else {
      static_assert(std::is_arithmetic_v<T>);
      io::write_pod(os, v);
    }
  });
}

/// Reads what write_fields wrote into p (values are not validated here: call validate()).
template <class P>
void read_fields(std::istream& is, P& p) {
  for_each_field<P>([&](const auto& entry) {
    using T = std::decay_t<decltype(p.*entry.member)>;
    T& v = p.*entry.member;
    if constexpr (std::is_enum_v<T>) {
      v = static_cast<T>(io::read_pod<std::underlying_type_t<T>>(is, entry.name));
    } else if constexpr (std::is_same_v<T, bool>) {
      v = io::read_bool(is, entry.name);
    } else if constexpr (std::is_same_v<T, std::size_t>) {
      v = static_cast<std::size_t>(io::read_pod<std::uint64_t>(is, entry.name));
    } else {
      v = io::read_pod<T>(is, entry.name);
    }
  });
}

// ---- the number of members of an aggregate, to check each list against its struct ----------
struct AnyMember {
  template <class T>
  constexpr operator T() const;  // only in unevaluated contexts
};
template <class T, class... A>
constexpr auto brace_constructible(int) -> decltype(T{std::declval<A>()...}, true) {
  return true;
}
template <class T, class... A>
constexpr bool brace_constructible(...) {
  return false;
}
template <class T, std::size_t... I>
constexpr bool constructible_from_n(std::index_sequence<I...>) {
  return brace_constructible<T, decltype((void)I, AnyMember{})...>(0);
}
template <class T, std::size_t N = 0>
constexpr std::size_t member_count() {
  if constexpr (constructible_from_n<T>(std::make_index_sequence<N + 1>{})) {
    return member_count<T, N + 1>();
  } else {
    return N;
  }
}
template <class P>
constexpr bool lists_every_member() {
  return std::tuple_size_v<std::decay_t<decltype(ParamFields<P>::list)>> == member_count<P>();
}
static_assert(lists_every_member<WorldParams>(), "a WorldParams field is missing from its list");
static_assert(lists_every_member<GtsomParams>(), "a GtsomParams field is missing from its list");
static_assert(lists_every_member<QLearnerParams>(), "a QLearnerParams field is missing");
static_assert(lists_every_member<StateSpaceParams>(), "a StateSpaceParams field is missing");
static_assert(lists_every_member<GridMapperParams>(), "a GridMapperParams field is missing");
static_assert(lists_every_member<ExplorationParams>(), "an ExplorationParams field is missing");
static_assert(lists_every_member<GtsomInputParams>(), "a GtsomInputParams field is missing");
static_assert(lists_every_member<EvaluationParams>(), "an EvaluationParams field is missing");

}  // namespace gtsom_nav::detail
