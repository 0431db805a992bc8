#pragma once
// detail/binary_io.hpp: the checkpoint format shared by every component (private).
//
// Values are written in the machine's native byte order and exactly (doubles bit for bit),
// so a resumed run continues identically. Every component's blob (Agent, World, Gtsom,
// QLearner, state space, GridMapper) is one frame:
//
//     u32 tag length | tag bytes | u32 format version | u64 payload length | payload |
//     u64 FNV-1a 64 of every preceding byte of the frame (tag length .. payload)
//
// read_frame() checks the tag, the version (exactly this build's: older formats are
// refused), the length and the checksum before anything is parsed, and consumes exactly the
// frame's bytes, so frames nest (an Agent's payload holds its components' frames). FNV-1a
// detects every single-byte change of the frame (each step of the hash is a bijection of
// the state for a fixed prefix), hence every single-bit flip; it is no defence against an
// adversary. Errors are std::runtime_error naming the tag and what was wrong: every load()
// turns a value its constructors refuse (std::invalid_argument and the other
// std::logic_errors) into "checkpoint corrupt" too, so a corrupt checkpoint raises one
// exception (RuntimeError in Python), whichever field is wrong. Counts are checked before
// anything is allocated for them: memory grows with the bytes actually read (read_n), or with
// a count bounded by them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace gtsom_nav::detail::io {

[[noreturn]] inline void corrupt(const std::string& what) {
  throw std::runtime_error("checkpoint corrupt: " + what);
}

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

inline bool read_bool(std::istream& is, const char* what) {
  const auto b = read_pod<std::uint8_t>(is, what);
  if (b > 1) corrupt(std::string(what) + " is not a boolean");
  return b == 1;
}

inline double read_finite(std::istream& is, const char* what) {
  const double v = read_pod<double>(is, what);
  if (!std::isfinite(v)) corrupt(std::string(what) + " is not finite");
  return v;
}

/// Reads n elements without trusting n: memory grows with the bytes actually read, so a
/// corrupt count fails as a truncated stream instead of a huge allocation.
template <class T>
std::vector<T> read_n(std::istream& is, const char* what, std::uint64_t n) {
  static_assert(std::is_trivially_copyable_v<T>);
  std::vector<T> v;
  constexpr std::uint64_t kChunk = 1 << 16;
  for (std::uint64_t done = 0; done < n;) {
    const std::uint64_t k = std::min(kChunk, n - done);
    v.resize(static_cast<std::size_t>(done + k));
    if (!is.read(reinterpret_cast<char*>(v.data() + done),
                 static_cast<std::streamsize>(sizeof(T) * k))) {
      throw std::runtime_error(std::string("checkpoint truncated while reading ") + what);
    }
    done += k;
  }
  return v;
}

/// A u64 count, then that many elements.
template <class T, class Alloc>
void write_vector(std::ostream& os, const std::vector<T, Alloc>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  write_pod<std::uint64_t>(os, v.size());
  if (!v.empty())
    os.write(reinterpret_cast<const char*>(v.data()),
             static_cast<std::streamsize>(sizeof(T) * v.size()));
}

/// A count (at most max_size, else "corrupt"), then that many elements.
template <class T>
std::vector<T> read_vector(std::istream& is, const char* what,
                           std::uint64_t max_size = std::uint64_t{1} << 32) {
  const auto n = read_pod<std::uint64_t>(is, what);
  if (n > max_size) corrupt(std::string("count of ") + what + " (" + std::to_string(n) + ")");
  return read_n<T>(is, what, n);
}

/// A string as a length-prefixed byte run.
inline void write_string(std::ostream& os, const std::string& s) {
  write_pod<std::uint64_t>(os, s.size());
  os.write(s.data(), static_cast<std::streamsize>(s.size()));
}

inline std::string read_string(std::istream& is, const char* what,
                               std::uint64_t max_size = std::uint64_t{1} << 20) {
  const auto v = read_vector<char>(is, what, max_size);
  return std::string(v.begin(), v.end());
}

/// Reads standard-library objects (a random engine, a distribution) from the string that
/// write_string(os, text) stored, where text is `x0 << ' ' << x1 ...` on a fresh stream: their
/// exact text form. Refused ("corrupt") unless writing them back gives that very text, so that
/// a loaded checkpoint saves back to its own bytes (stray spaces, signs or digits that
/// operator>> skips are no longer ignored).
template <class... T>
void read_text_state(std::istream& is, const char* what, T&... xs) {
  const std::string text = read_string(is, what, std::uint64_t{1} << 16);
  std::istringstream in(text);
  bool ok = true;
  ((ok = ok && static_cast<bool>(in >> xs)), ...);
  std::ostringstream back;
  const char* sep = "";
  ((back << sep << xs, sep = " "), ...);
  if (!ok || back.str() != text) corrupt(what);
}

/// A string read from a checkpoint, fit to quote in an error: bytes outside printable ASCII as
/// \xNN, cut after 80 characters (an error message must stay valid UTF-8 for Python).
inline std::string quoted(const std::string& s) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  std::size_t i = 0;
  for (; i < s.size() && out.size() < 80; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out.push_back(static_cast<char>(c));
    } else {
      out += "\\x";
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    }
  }
  return i < s.size() ? out + "..." : out;
}

/// A pose (a Pose2D: x, y, theta) as three doubles, exactly.
template <class Pose>
void write_pose(std::ostream& os, const Pose& p) {
  write_pod(os, p.x);
  write_pod(os, p.y);
  write_pod(os, p.theta);
}

/// Reads what write_pose wrote: read_pose<Pose2D>(is, "anchor").
template <class Pose>
Pose read_pose(std::istream& is, const char* what) {
  Pose p;
  p.x = read_pod<double>(is, what);
  p.y = read_pod<double>(is, what);
  p.theta = read_pod<double>(is, what);
  return p;
}

/// FNV-1a, 64 bits, continuing from `h` (start: the offset basis).
inline std::uint64_t fnv1a(const char* data, std::size_t n,
                           std::uint64_t h = 14695981039346656037ULL) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ULL;
  }
  return h;
}
inline std::uint64_t fnv1a(const std::string& bytes) { return fnv1a(bytes.data(), bytes.size()); }

/// A 64-bit value as 16 hexadecimal digits, e.g. "0x00ff00ff00ff00ff" (hashes in messages).
inline std::string hex(std::uint64_t v) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s = "0x0000000000000000";
  for (int i = 17; i >= 2; --i, v >>= 4) s[static_cast<std::size_t>(i)] = kDigits[v & 0xf];
  return s;
}

/// The frame's bytes before its checksum: tag length, tag, version, payload length, payload.
inline std::string frame_body(const std::string& tag, std::uint32_t version,
                              const std::string& payload) {
  std::ostringstream os(std::ios::binary);
  write_pod<std::uint32_t>(os, static_cast<std::uint32_t>(tag.size()));
  os.write(tag.data(), static_cast<std::streamsize>(tag.size()));
  write_pod<std::uint32_t>(os, version);
  write_pod<std::uint64_t>(os, payload.size());
  os.write(payload.data(), static_cast<std::streamsize>(payload.size()));
  return os.str();
}

/// Writes one frame (see the file comment) around `payload`.
inline void write_frame(std::ostream& os, const std::string& tag, std::uint32_t version,
                        const std::string& payload) {
  const std::string body = frame_body(tag, version, payload);
  os.write(body.data(), static_cast<std::streamsize>(body.size()));
  write_pod<std::uint64_t>(os, fnv1a(body));
}

/// Writes one frame whose payload `write_payload(std::ostream&)` writes.
template <class F>
void save_frame(std::ostream& os, const std::string& tag, std::uint32_t version,
                F&& write_payload) {
  std::ostringstream payload(std::ios::binary);
  write_payload(static_cast<std::ostream&>(payload));
  write_frame(os, tag, version, payload.str());
}

/// Reads one frame with this tag and exactly this version, checks its checksum and returns
/// its payload. Throws std::runtime_error saying what was wrong.
inline std::string read_frame(std::istream& is, const std::string& tag, std::uint32_t version) {
  const auto len = read_pod<std::uint32_t>(is, "header");
  std::string got(len < 64 ? len : 0, '\0');
  if (len >= 64 || !is.read(got.data(), static_cast<std::streamsize>(len)) || got != tag) {
    throw std::runtime_error("not a " + tag + " checkpoint (bad header)");
  }
  const auto v = read_pod<std::uint32_t>(is, "format version");
  if (v != version) {
    throw std::runtime_error(tag + " checkpoint has format version " + std::to_string(v) +
                             "; this build reads version " + std::to_string(version) +
                             " only (older formats are refused: write the checkpoint again)");
  }
  const auto size = read_pod<std::uint64_t>(is, "payload size");
  if (size > (std::uint64_t{1} << 36)) {
    corrupt("payload size " + std::to_string(size) + " (" + tag + ")");
  }
  const auto bytes = read_n<char>(is, "payload", size);
  std::string payload(bytes.begin(), bytes.end());
  const auto sum = read_pod<std::uint64_t>(is, "checksum");
  if (sum != fnv1a(frame_body(tag, version, payload))) {
    corrupt("checksum mismatch (the " + tag + " checkpoint was altered)");
  }
  return payload;
}

/// Throws "corrupt" when `in` (a payload being parsed) has bytes left.
inline void expect_end(std::istream& in, const std::string& tag) {
  if (in.peek() != std::char_traits<char>::eof()) corrupt(tag + ": bytes left over");
}

}  // namespace gtsom_nav::detail::io
