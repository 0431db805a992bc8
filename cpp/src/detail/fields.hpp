#pragma once
// detail/fields.hpp: what the core and the bindings derive from a parameter struct's field list
// (private). Each struct P lists its fields beside its definition, in its public header:
// P::kName and P::for_each_field(f), which calls f(name, &P::field) for every field in one
// order. That list is the single source of
//  - the field names in P::validate()'s messages (check looks the name up, on failure only),
//  - the checkpoint layout of the parameters (write_fields / read_fields, in list order),
//  - the Python properties of P (bindings: one property per entry, in list order).
// A field missing from its list does not compile: for_each_field checks the list's length
// against the number of members of the aggregate P.
#include <cstddef>
#include <cstdint>
#include <istream>
#include <ostream>
#include <type_traits>
#include <utility>

#include "detail/binary_io.hpp"
#include "detail/require.hpp"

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
/// The number of entries of P's list.
template <class P>
constexpr std::size_t listed_count() {
  std::size_t n = 0;
  P::for_each_field([&n](const char*, auto) { ++n; });
  return n;
}

/// Calls f(field) (a Field<P, T>: name and member pointer) for every entry of P's list, in order.
template <class P, class F>
constexpr void for_each_field(F&& f) {
  static_assert(listed_count<P>() == member_count<P>(),
                "a field of the struct is missing from its for_each_field list");
  P::for_each_field([&](const char* name, auto member) { f(field(name, member)); });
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
    fail<std::invalid_argument>(P::kName, ".", field_name(member), " ", why...);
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

}  // namespace gtsom_nav::detail
