#pragma once
// Test helpers for the checkpoint frame (detail/binary_io.hpp): take a frame apart, change its
// payload, and seal it again with a valid checksum, so that a test reaches the checks behind
// the checksum (a corrupt field must be refused by its own check too).
#include <cstring>
#include <functional>
#include <sstream>
#include <string>

#include "detail/binary_io.hpp"

namespace gtsom_nav::testing {

/// The payload of the frame `bytes` (tag and version as written).
inline std::string frame_payload(const std::string& bytes, const std::string& tag,
                                 std::uint32_t version) {
  std::istringstream is(bytes, std::ios::binary);
  return detail::io::read_frame(is, tag, version);
}

/// `bytes` (one frame) with its payload changed by `mutate`, sealed again.
inline std::string reseal(const std::string& bytes, const std::string& tag, std::uint32_t version,
                          const std::function<void(std::string&)>& mutate) {
  std::string payload = frame_payload(bytes, tag, version);
  mutate(payload);
  std::ostringstream os(std::ios::binary);
  detail::io::write_frame(os, tag, version, payload);
  return os.str();
}

/// The format version stored in a frame (after the tag).
inline std::uint32_t frame_version(const std::string& bytes) {
  std::uint32_t len = 0, version = 0;
  std::memcpy(&len, bytes.data(), sizeof len);
  std::memcpy(&version, bytes.data() + sizeof len + len, sizeof version);
  return version;
}

}  // namespace gtsom_nav::testing
