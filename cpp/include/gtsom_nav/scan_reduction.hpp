#pragma once
/// \file scan_reduction.hpp
/// The GTSOM's input from a range scan of any size: `sectors` angular sectors, each the shortest
/// valid range in it, clipped to `clip` and scaled to [0, 1] (a sector with no valid return
/// reads 1). One definition for the agent (GtsomInputParams, agent.hpp) and for `gtsom-nav
/// replay` (reduce_scans, bound to Python). Details: docs/notes/core.md §8.

#include <vector>

namespace gtsom_nav {

/// Largest sector count a reduction takes (the World's largest ray count).
inline constexpr int kMaxSectors = 4096;

/// Reduce ranges[0..n_rays) into out[0..sectors) (ray i of n falls in sector floor(i * sectors /
/// n)). No validation: sectors in [1, kMaxSectors], clip finite and > 0, n_rays >= 0 (see
/// check_reduction).
void reduce_ranges(const double* ranges, int n_rays, int sectors, double clip, double* out);

/// Throws std::invalid_argument naming `what` ("sectors", "clip") unless sectors is in
/// [1, kMaxSectors] and clip is finite and > 0 metres.
void check_reduction(int sectors, double clip);

/// reduce_ranges on a vector, checked (check_reduction).
std::vector<double> reduce_ranges(const std::vector<double>& ranges, int sectors, double clip);

}  // namespace gtsom_nav
