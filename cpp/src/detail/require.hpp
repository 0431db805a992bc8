#pragma once
// detail/require.hpp: the one argument check of the library (private; not installed).
//
//     detail::require(x > 0.0, "GtsomParams.tau must be in (0, 1], got ", x);
//
// The message parts are taken by reference and joined only when the check fails: no string
// is built on the success path (docs/notes.md §9.9: building the message first was 37.5% of
// the agent's time in a per-ray check). Parts: C strings, std::string, integers (decimal),
// doubles (std::to_string's fixed form) and detail::g(x) (six significant digits, "%g").
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace gtsom_nav::detail {

/// A double printed with six significant digits (ostream's default), e.g. 0.5 or 1e-07.
struct G {
  double value;
};
inline G g(double v) { return G{v}; }

inline void append(std::string& s, const char* part) { s += part; }
inline void append(std::string& s, const std::string& part) { s += part; }
inline void append(std::string& s, char part) { s += part; }
inline void append(std::string& s, G part) {
  std::ostringstream o;
  o.precision(6);
  o << part.value;
  s += o.str();
}
template <class T, std::enable_if_t<std::is_arithmetic_v<T> && !std::is_same_v<T, char> &&
                                        !std::is_same_v<T, bool>,
                                    int> = 0>
void append(std::string& s, T part) {
  s += std::to_string(part);
}

/// Throws E with the parts joined. Out of line of the caller's hot path.
template <class E = std::invalid_argument, class... Parts>
[[noreturn]] __attribute__((cold, noinline)) void fail(const Parts&... parts) {
  std::string message;
  (append(message, parts), ...);
  throw E(message);
}

/// Throws std::invalid_argument with the parts joined when `ok` is false.
template <class... Parts>
inline void require(bool ok, const Parts&... parts) {
  if (__builtin_expect(!ok, 0)) fail<std::invalid_argument>(parts...);
}

}  // namespace gtsom_nav::detail
