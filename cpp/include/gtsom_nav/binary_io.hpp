#pragma once
/// \file binary_io.hpp
/// Little helpers for the versioned binary checkpoint format shared by every component
/// (Gtsom, StateSpace, QLearner, ...). Values are written in the machine's native byte order
/// and exactly (doubles bit for bit), so a resumed run continues identically. Each component
/// writes a tag and a version first; a reader that meets anything else throws
/// std::runtime_error saying what it expected.

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "gtsom_nav/types.hpp"

namespace gtsom_nav::io {

template <class T>
void write_pod(std::ostream& os, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T>
T read_pod(std::istream& is, const char* what) {
  static_assert(std::is_trivially_copyable_v<T>);
  T v{};
  if (!is.read(reinterpret_cast<char*>(&v), sizeof(T))) {
    throw std::runtime_error(std::string("checkpoint truncated while reading ") + what);
  }
  return v;
}

template <class T>
void write_vector(std::ostream& os, const std::vector<T>& v) {
  write_pod<std::uint64_t>(os, v.size());
  if (!v.empty()) os.write(reinterpret_cast<const char*>(v.data()), sizeof(T) * v.size());
}

template <class T>
std::vector<T> read_vector(std::istream& is, const char* what,
                           std::uint64_t max_size = std::uint64_t{1} << 32) {
  const auto n = read_pod<std::uint64_t>(is, what);
  if (n > max_size) throw std::runtime_error(std::string("checkpoint corrupt: size of ") + what);
  std::vector<T> v(n);
  if (n > 0 && !is.read(reinterpret_cast<char*>(v.data()), sizeof(T) * n)) {
    throw std::runtime_error(std::string("checkpoint truncated while reading ") + what);
  }
  return v;
}

/// A string as a length-prefixed byte run.
inline void write_string(std::ostream& os, const std::string& s) {
  write_vector(os, std::vector<char>(s.begin(), s.end()));
}

inline std::string read_string(std::istream& is, const char* what,
                               std::uint64_t max_size = std::uint64_t{1} << 20) {
  const auto v = read_vector<char>(is, what, max_size);
  return std::string(v.begin(), v.end());
}

/// A pose as three doubles (x, y, theta), exactly.
inline void write_pose(std::ostream& os, const Pose2D& p) {
  write_pod(os, p.x);
  write_pod(os, p.y);
  write_pod(os, p.theta);
}

inline Pose2D read_pose(std::istream& is, const char* what) {
  Pose2D p;
  p.x = read_pod<double>(is, what);
  p.y = read_pod<double>(is, what);
  p.theta = read_pod<double>(is, what);
  return p;
}

/// Writes a component header: a tag (e.g. "GTSOM") and a format version.
inline void write_header(std::ostream& os, const std::string& tag, std::uint32_t version) {
  write_pod<std::uint32_t>(os, static_cast<std::uint32_t>(tag.size()));
  os.write(tag.data(), static_cast<std::streamsize>(tag.size()));
  write_pod<std::uint32_t>(os, version);
}

/// Reads a component header and checks it; returns the version (<= max_version).
inline std::uint32_t read_header(std::istream& is, const std::string& tag,
                                 std::uint32_t max_version) {
  const auto len = read_pod<std::uint32_t>(is, "header");
  std::string got(len < 64 ? len : 0, '\0');
  if (len >= 64 || !is.read(got.data(), static_cast<std::streamsize>(len)) || got != tag) {
    throw std::runtime_error("not a " + tag + " checkpoint (bad header)");
  }
  const auto version = read_pod<std::uint32_t>(is, "format version");
  if (version == 0 || version > max_version) {
    throw std::runtime_error(tag + " checkpoint has format version " + std::to_string(version) +
                             "; this build reads versions 1.." + std::to_string(max_version));
  }
  return version;
}

/// FNV-1a, 64 bits, of a checkpoint payload: detects any flipped byte (not an adversary).
inline std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace gtsom_nav::io
