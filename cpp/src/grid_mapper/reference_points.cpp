// ReferencePoints: scan_to_map's points map with a bucket grid for CICP's nearest-point search
// (why: impl.hpp). determineMatching2D answers as CPointsMap's does for CICP's classic
// algorithm (onlyKeepTheClosest; onlyUniqueRobust is left to MRPT's own code): the scan is
// moved to the pose in single precision, each moved point is paired with its nearest
// reference point when that is closer than the correspondence distance (the linear one plus
// the angular one times the distance from the pivot), and the ratio and mean squared distance
// are the same sums. The moved points are computed as MRPT 2.5's source does (SSE packets of
// four, the rest in double); against Debian's build their squared distances still differ in
// the last float bits (tests/cpp/test_reference_points.cpp), so a pair can differ only for a
// point within float rounding of the correspondence distance. CICP's classic algorithm reads
// the pairs' coordinates and the ratio, not these distances.
#include <emmintrin.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "grid_mapper/impl.hpp"

namespace gtsom_nav::grid_mapper {

namespace {
constexpr int kGrowthBuckets = 64;  // buckets added beyond a point that falls outside
}  // namespace

void ReferencePoints::set_bucket_size(double bucket) {
  bucket_ = bucket;
  reindex();
}

void ReferencePoints::reset() {
  clear();
  head_.clear();
  next_.clear();
  start_.clear();
  packed_.clear();
  nx_ = ny_ = 0;
}

void ReferencePoints::add(float x, float y) {
  insertPointFast(x, y, 0.0f);
  index_point(static_cast<std::uint32_t>(size() - 1));
}

void ReferencePoints::reindex() {
  head_.clear();
  next_.clear();
  start_.clear();
  packed_.clear();
  nx_ = ny_ = 0;
  const std::size_t n = size();
  for (std::size_t i = 0; i < n; ++i) index_point(static_cast<std::uint32_t>(i));
  pack();
}

void ReferencePoints::pack() {
  // A counting sort of every point (packed before or recent) by bucket, by index within one.
  const std::size_t buckets = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  if (buckets == 0) {  // no points
    start_.clear();
    packed_.clear();
    return;
  }
  const std::size_t n = next_.size();
  auto bucket_of = [this](std::size_t i) {
    const auto bx = static_cast<std::size_t>(std::floor((m_x[i] - ox_) / bucket_));
    const auto by = static_cast<std::size_t>(std::floor((m_y[i] - oy_) / bucket_));
    return by * static_cast<std::size_t>(nx_) + bx;  // index_point grew the buckets to hold it
  };
  start_.assign(buckets + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++start_[bucket_of(i) + 1];
  for (std::size_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
  packed_.resize(n);
  std::fill(head_.begin(), head_.end(), -1);  // the recent lists are empty again
  std::vector<std::int32_t> cursor(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t b = bucket_of(i);
    packed_[static_cast<std::size_t>(cursor[b]++)] =
        Packed{m_x[i], m_y[i], static_cast<std::int32_t>(i)};
  }
}

void ReferencePoints::grow_to(float x, float y) {
  int lo_x = 0, lo_y = 0, hi_x = nx_, hi_y = ny_;  // new extent, in buckets of the old grid
  const auto bx = static_cast<int>(std::floor((x - ox_) / bucket_));
  const auto by = static_cast<int>(std::floor((y - oy_) / bucket_));
  if (nx_ == 0) {
    ox_ = std::floor(x / bucket_) * bucket_ - kGrowthBuckets * bucket_;
    oy_ = std::floor(y / bucket_) * bucket_ - kGrowthBuckets * bucket_;
    nx_ = ny_ = 2 * kGrowthBuckets + 1;
    head_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), -1);
    start_.clear();  // nothing was packed: there were no buckets
    packed_.clear();
    return;
  }
  if (bx < 0) lo_x = bx - kGrowthBuckets;
  if (by < 0) lo_y = by - kGrowthBuckets;
  if (bx >= nx_) hi_x = bx + 1 + kGrowthBuckets;
  if (by >= ny_) hi_y = by + 1 + kGrowthBuckets;
  ox_ += lo_x * bucket_;
  oy_ += lo_y * bucket_;
  nx_ = hi_x - lo_x;
  ny_ = hi_y - lo_y;
  // Re-thread every point: rare (the extent grows by kGrowthBuckets at least). The packed
  // points were laid out for the old buckets: pack them again if there were any.
  head_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), -1);
  const std::size_t n = next_.size();
  const bool packed = !start_.empty();
  next_.clear();
  start_.clear();
  packed_.clear();
  for (std::size_t i = 0; i < n; ++i) index_point(static_cast<std::uint32_t>(i));
  if (packed) pack();
}

void ReferencePoints::index_point(std::uint32_t i) {
  const float x = m_x[i], y = m_y[i];
  auto bx = static_cast<int>(std::floor((x - ox_) / bucket_));
  auto by = static_cast<int>(std::floor((y - oy_) / bucket_));
  if (nx_ == 0 || bx < 0 || by < 0 || bx >= nx_ || by >= ny_) {
    grow_to(x, y);
    if (next_.size() > i) return;  // grow_to re-threaded it
    bx = static_cast<int>(std::floor((x - ox_) / bucket_));
    by = static_cast<int>(std::floor((y - oy_) / bucket_));
  }
  if (i == 0) {
    min_x_ = min_y_ = FLT_MAX;
    max_x_ = max_y_ = FLT_MIN;
  }
  min_x_ = std::min(min_x_, x);
  min_y_ = std::min(min_y_, y);
  max_x_ = std::max(max_x_, x);
  max_y_ = std::max(max_y_, y);
  std::int32_t& h = head_[static_cast<std::size_t>(by) * static_cast<std::size_t>(nx_) +
                          static_cast<std::size_t>(bx)];
  next_.push_back(h);
  h = static_cast<std::int32_t>(i);
}

std::int64_t ReferencePoints::nearest(float qx, float qy, double limit, float& d2) const {
  std::int64_t best = -1;
  float best_d2 = FLT_MAX;
  const double fx = (static_cast<double>(qx) - ox_) / bucket_;
  const double fy = (static_cast<double>(qy) - oy_) / bucket_;
  if (!(std::isfinite(fx) && std::isfinite(fy))) return -1;
  const double reach = limit / bucket_ + 1.0;  // rings beyond this hold nothing within limit
  // A query far outside the buckets: nothing within limit unless the rings reach them.
  if (fx < -reach || fy < -reach || fx > nx_ + reach || fy > ny_ + reach) return -1;
  const auto cx = static_cast<int>(std::floor(fx)), cy = static_cast<int>(std::floor(fy));
  const int kmax = static_cast<int>(std::ceil(reach));
  const double edge =
      bucket_ * std::min(std::min(fx - cx, cx + 1 - fx), std::min(fy - cy, cy + 1 - fy));
  // A bucket is searched unless the gap between it and the query already exceeds the best
  // distance found or the limit (a margin for rounding: the distances are floats).
  const double limit_sq = limit * limit * (1.0 + 1e-6) + 1e-12;
  auto visit = [&](int bx, int by) {
    if (bx < 0 || by < 0 || bx >= nx_ || by >= ny_) return;
    const double gx = bx < cx ? fx - (bx + 1) : (bx > cx ? bx - fx : 0.0);
    const double gy = by < cy ? fy - (by + 1) : (by > cy ? by - fy : 0.0);
    const double gap_sq = (gx * gx + gy * gy) * bucket_ * bucket_;
    if (gap_sq > limit_sq) return;
    if (best >= 0 && gap_sq > static_cast<double>(best_d2) * (1.0 + 1e-6) + 1e-12) return;
    const std::size_t b =
        static_cast<std::size_t>(by) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(bx);
    // As nanoflann's L2_Simple_Adaptor over floats: (0 + dx²) + dy². Ties: the smaller index,
    // whichever list holds it.
    auto consider = [&](float px, float py, std::int32_t i) {
      const float dx = qx - px;
      const float dy = qy - py;
      const float d = dx * dx + dy * dy;
      if (d < best_d2 || (d == best_d2 && i < best)) {
        best_d2 = d;
        best = i;
      }
    };
    if (!start_.empty()) {
      const Packed* end = packed_.data() + start_[b + 1];
      for (const Packed* q = packed_.data() + start_[b]; q != end; ++q)
        consider(q->x, q->y, q->index);
    }
    for (std::int32_t i = head_[b]; i >= 0; i = next_[static_cast<std::size_t>(i)])
      consider(m_x[static_cast<std::size_t>(i)], m_y[static_cast<std::size_t>(i)], i);
  };
  for (int k = 0; k <= kmax; ++k) {
    if (k == 0) {
      visit(cx, cy);
    } else {
      const int y0 = std::max(cy - k, 0), y1 = std::min(cy + k, ny_ - 1);
      for (int by = y0; by <= y1; ++by) {
        if (by == cy - k || by == cy + k) {
          for (int bx = std::max(cx - k, 0); bx <= std::min(cx + k, nx_ - 1); ++bx) visit(bx, by);
        } else {
          visit(cx - k, by);
          visit(cx + k, by);
        }
      }
    }
    // Points in rings beyond k lie at least k buckets plus the query's distance to the edge
    // of its own bucket away.
    const double ring = static_cast<double>(k) * bucket_ + edge;
    if (ring * ring > limit_sq) break;
    if (best >= 0 && ring * ring > static_cast<double>(best_d2) * (1.0 + 1e-6) + 1e-12) break;
  }
  d2 = best_d2;
  return best;
}

void ReferencePoints::determineMatching2D(const mrpt::maps::CMetricMap* other_map,
                                          const mrpt::poses::CPose2D& other_pose,
                                          mrpt::tfest::TMatchingPairList& correspondences,
                                          const mrpt::maps::TMatchingParams& params,
                                          mrpt::maps::TMatchingExtraResults& extra) const {
  const auto* other = dynamic_cast<const mrpt::maps::CPointsMap*>(other_map);
  if (params.onlyUniqueRobust || other == nullptr || !params.onlyKeepTheClosest ||
      params.decimation_other_map_points == 0 ||
      params.offset_other_map_points >= params.decimation_other_map_points) {
    CSimplePointsMap::determineMatching2D(other_map, other_pose, correspondences, params, extra);
    return;
  }
  extra = mrpt::maps::TMatchingExtraResults();
  correspondences.clear();
  const std::size_t n_local = other->size();
  const std::size_t n_global = size();
  if (n_local == 0 || n_global == 0) return;
  correspondences.reserve(n_local);

  const double px = other_pose.x(), py = other_pose.y(), phi = other_pose.phi();
  const double sin_phi = std::sin(phi), cos_phi = std::cos(phi);
  const auto& xs = other->getPointsBufferRef_x();
  const auto& ys = other->getPointsBufferRef_y();
  const auto& zs = other->getPointsBufferRef_z();
  // The scan moved to the pose: packets of four in single precision, the rest in double.
  local_x_.resize(n_local);
  local_y_.resize(n_local);
  float lmin_x = FLT_MAX, lmin_y = FLT_MAX, lmax_x = FLT_MIN, lmax_y = FLT_MIN;
  const std::size_t packets = n_local / 4;
  {
    const __m128 c4 = _mm_set1_ps(static_cast<float>(cos_phi));
    const __m128 s4 = _mm_set1_ps(static_cast<float>(sin_phi));
    const __m128 x4 = _mm_set1_ps(static_cast<float>(px));
    const __m128 y4 = _mm_set1_ps(static_cast<float>(py));
    __m128 mnx = _mm_set1_ps(FLT_MAX), mxx = _mm_set1_ps(FLT_MIN), mny = mnx, mxy = mxx;
    for (std::size_t p = 0; p < packets; ++p) {
      const __m128 a = _mm_loadu_ps(&xs[4 * p]);
      const __m128 b = _mm_loadu_ps(&ys[4 * p]);
      const __m128 lx = _mm_add_ps(x4, _mm_sub_ps(_mm_mul_ps(a, c4), _mm_mul_ps(b, s4)));
      const __m128 ly = _mm_add_ps(y4, _mm_add_ps(_mm_mul_ps(a, s4), _mm_mul_ps(b, c4)));
      _mm_storeu_ps(&local_x_[4 * p], lx);
      _mm_storeu_ps(&local_y_[4 * p], ly);
      mnx = _mm_min_ps(mnx, lx);
      mxx = _mm_max_ps(mxx, lx);
      mny = _mm_min_ps(mny, ly);
      mxy = _mm_max_ps(mxy, ly);
    }
    alignas(16) float t[4];
    _mm_store_ps(t, mnx);
    lmin_x = std::min(std::min(t[0], t[1]), std::min(t[2], t[3]));
    _mm_store_ps(t, mny);
    lmin_y = std::min(std::min(t[0], t[1]), std::min(t[2], t[3]));
    _mm_store_ps(t, mxx);
    lmax_x = std::max(std::max(t[0], t[1]), std::max(t[2], t[3]));
    _mm_store_ps(t, mxy);
    lmax_y = std::max(std::max(t[0], t[1]), std::max(t[2], t[3]));
  }
  for (std::size_t i = 4 * packets; i < n_local; ++i) {
    const float x = xs[i], y = ys[i];
    const auto ox = static_cast<float>(px + cos_phi * x - sin_phi * y);
    const auto oy = static_cast<float>(py + sin_phi * x + cos_phi * y);
    lmin_x = std::min(lmin_x, ox);
    lmax_x = std::max(lmax_x, ox);
    lmin_y = std::min(lmin_y, oy);
    lmax_y = std::max(lmax_y, oy);
    local_x_[i] = ox;
    local_y_[i] = oy;
  }
  // No chance of an overlap: no pairs (with the bounding boxes MRPT's test uses).
  if (lmin_x > max_x_ || lmax_x < min_x_ || lmin_y > max_y_ || lmax_y < min_y_) return;

  float sum_sq = 0.0f;
  std::size_t n_paired = 0;
  const double pivot_x = params.angularDistPivotPoint.x;
  const double pivot_y = params.angularDistPivotPoint.y;
  for (std::size_t i = params.offset_other_map_points; i < n_local;
       i += params.decimation_other_map_points) {
    const float lx = local_x_[i], ly = local_y_[i];
    const double limit =
        params.maxAngularDistForCorrespondence *
            std::sqrt((pivot_x - lx) * (pivot_x - lx) + (pivot_y - ly) * (pivot_y - ly)) +
        params.maxDistForCorrespondence;
    float d2 = 0.0f;
    const std::int64_t g = nearest(lx, ly, limit, d2);
    if (g < 0 || !(d2 < limit * limit)) continue;
    auto& p = correspondences.emplace_back();
    const auto gi = static_cast<std::size_t>(g);
    p.globalIdx = static_cast<std::uint32_t>(g);
    p.global.x = m_x[gi];
    p.global.y = m_y[gi];
    p.global.z = m_z[gi];
    p.localIdx = static_cast<std::uint32_t>(i);
    p.local.x = xs[i];
    p.local.y = ys[i];
    p.local.z = zs[i];
    p.errorSquareAfterTransformation = d2;
    ++n_paired;
    sum_sq += d2;
  }
  extra.sumSqrDist = n_paired > 0 ? static_cast<float>(sum_sq / static_cast<double>(n_paired)) : 0;
  extra.correspondencesRatio = static_cast<float>(params.decimation_other_map_points * n_paired) /
                               static_cast<float>(n_local);
}

}  // namespace gtsom_nav::grid_mapper
