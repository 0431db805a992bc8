#pragma once
// io/rawlog_walk.hpp: a rawlog loaded whole (every entry checked, a truncated file refused
// with the entry and byte offset) and walked by entry type; shared by rawlog.cpp and
// replay.cpp (MRPT's reference ICP-SLAM over the same entries).
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace gtsom_nav::rawlog {

/// Reads every object of the rawlog at `path` into `out`; std::invalid_argument naming the
/// file (and the entry and byte offset) on failure.
void load(const std::string& path, mrpt::obs::CRawlog& out);

/// `text` cut to 300 characters with every byte outside printable ASCII replaced by '?' (for
/// error messages quoting a corrupt file's bytes: a Python str must be valid UTF-8).
std::string printable(const std::string& text);

/// The whole file at `path`, decompressed when gzip; `gzip_error` when the stream broke off.
std::vector<unsigned char> read_bytes(const std::string& path, bool& gzip_error);

/// Progress of a guarded parse: (entry index, byte offset) about to be read.
using Report = std::function<void(std::uint64_t, std::uint64_t)>;
enum class Guarded { finished, threw, died };
/// Runs `work` in a forked child with a capped address space (rawlog.cpp explains why):
/// finished (the caller may run it now), threw (`message` holds the exception's text) or
/// died (`entry`, `offset`: the last progress reported).
Guarded run_guarded(const std::function<void(const Report&)>& work, std::size_t input_bytes,
                    std::uint64_t& entry, std::uint64_t& offset, std::string& message);

/// The sensorLabel of the 2D scans to keep: `wanted`, or the only one when empty.
std::string choose_label(const std::string& path, const mrpt::obs::CRawlog& log,
                         const std::string& wanted);

/// MRPT's TTimeStamp: 100 ns ticks since 1601-01-01 (the Windows FILETIME epoch).
constexpr std::int64_t kUnixEpochTicks = 116444736000000000LL;
/// MRPT's TTimeStamp as integer nanoseconds since the Unix epoch.
std::int64_t unix_ns(const mrpt::Clock::time_point& t);

struct Visitor {
  std::function<void(std::size_t, const mrpt::obs::CActionCollection&)> action;
  /// An observation, standalone (frame null) or inside a sensory frame.
  std::function<void(std::size_t, const mrpt::obs::CObservation::Ptr&,
                     const mrpt::obs::CSensoryFrame*)>
      observation;
  std::function<void(std::size_t, const mrpt::obs::CSensoryFrame&)> frame_done;
};

/// Calls `visit` for every entry in order.
void walk(const std::string& path, const mrpt::obs::CRawlog& log, const std::string& label,
          const Visitor& visit);

}  // namespace gtsom_nav::rawlog
