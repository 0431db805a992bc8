#include "gtsom_nav/scan_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace gtsom_nav {

void reduce_ranges(const double* ranges, int n_rays, int sectors, double clip, double* out) {
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < sectors; ++k) out[k] = inf;
  for (int i = 0; i < n_rays; ++i) {
    const double r = ranges[i];
    if (std::isnan(r)) continue;  // no return
    // floor(i * sectors / n) in 64 bits: i, sectors <= 4096 would fit 32, n_rays need not.
    const auto k = static_cast<int>(std::int64_t{i} * sectors / n_rays);
    if (r < out[k]) out[k] = r;
  }
  // The same operations as numpy's np.minimum(min, clip) / clip: bit for bit.
  for (int k = 0; k < sectors; ++k) out[k] = out[k] == inf ? 1.0 : std::min(out[k], clip) / clip;
}

void check_reduction(int sectors, double clip) {
  if (sectors < 1 || sectors > kMaxSectors) {
    throw std::invalid_argument("sectors must be in [1, " + std::to_string(kMaxSectors) +
                                "], got " + std::to_string(sectors));
  }
  if (!(std::isfinite(clip) && clip > 0.0)) {
    throw std::invalid_argument("clip must be a distance > 0 metres, got " + std::to_string(clip));
  }
}

std::vector<double> reduce_ranges(const std::vector<double>& ranges, int sectors, double clip) {
  check_reduction(sectors, clip);
  if (ranges.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::invalid_argument("reduce_ranges: too many rays");
  }
  std::vector<double> out(static_cast<std::size_t>(sectors));
  reduce_ranges(ranges.data(), static_cast<int>(ranges.size()), sectors, clip, out.data());
  return out;
}

}  // namespace gtsom_nav
