#pragma once
/// \file scan_reduction.hpp
/// The GTSOM's input from a range scan of any size (issue 13): a few angular sectors, each the
/// shortest valid range in it, clipped and scaled to [0, 1]. One definition for the agent
/// (GtsomInputParams, agent.hpp) and for `gtsom-nav replay` (python/gtsom_nav/experiments/
/// replay.py calls reduce_scans, bound to Python).
///
/// The rays are cut into `sectors` equal groups by index: ray i of n is in sector
/// floor(i * sectors / n) (with equally spaced rays, equal angular sectors of the aperture). A
/// sector reads min(its shortest valid range, clip) / clip, so in [0, 1]; a sector with no valid
/// return (every ray NaN: a real scanner's "no return", or no ray at all when sectors > n)
/// reads 1, like a sector that sees nothing closer than clip. The simulator's "no echo" reads
/// range_max (a valid range), hence 1 when clip <= range_max.

#include <vector>

namespace gtsom_nav {

/// Largest sector count a reduction takes (the World's largest ray count).
inline constexpr int kMaxSectors = 4096;

/// Reduce ranges[0..n_rays) into out[0..sectors) (see the file comment). No validation:
/// sectors in [1, kMaxSectors], clip finite and > 0, n_rays >= 0 (see check_reduction).
void reduce_ranges(const double* ranges, int n_rays, int sectors, double clip, double* out);

/// Throws std::invalid_argument naming `what` ("sectors", "clip") unless sectors is in
/// [1, kMaxSectors] and clip is finite and > 0 metres.
void check_reduction(int sectors, double clip);

/// reduce_ranges on a vector, checked (check_reduction).
std::vector<double> reduce_ranges(const std::vector<double>& ranges, int sectors, double clip);

}  // namespace gtsom_nav
