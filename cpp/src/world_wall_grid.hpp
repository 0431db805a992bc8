#pragma once
// world_wall_grid.hpp: the World's static ray index (private; world.cpp only).
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace gtsom_nav::world_detail {

// The walls' static ray index: a uniform grid over the walls, built once per World, each cell
// listing the walls within `margin` of it. A ray walks its cells in order (Amanatides & Woo)
// and tests their walls with Box2D's own b2EdgeShape::RayCast on the very inputs
// b2World::RayCast would give it; the closest hit (smallest fraction) is what b2World::RayCast
// with a clipping callback returns, whatever the order the walls are tested in, so ranges are
// bit for bit those of b2World::RayCast over every fixture (tests/cpp/test_world.cpp,
// WorldLarge). b2World's tree walks ~log2(n) levels per ray and tests every wall whose fattened
// box the ray crosses; the grid tests the few walls of the cells before the first hit.
class WallGrid {
 public:
  // edges: the walls' shapes as the static body holds them; xf: that body's transform.
  WallGrid(const std::vector<b2EdgeShape>& edges, const b2Transform& xf) : edges_(edges), xf_(xf) {
    double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300, extent = 0.0;
    for (const b2EdgeShape& e : edges_) {
      for (const b2Vec2& v : {e.m_vertex1, e.m_vertex2}) {
        lo_x = std::min(lo_x, double(v.x));
        lo_y = std::min(lo_y, double(v.y));
        hi_x = std::max(hi_x, double(v.x));
        hi_y = std::max(hi_y, double(v.y));
        extent = std::max({extent, std::abs(double(v.x)), std::abs(double(v.y))});
      }
    }
    // A hit's computed point lies within float rounding of its wall (~1e-7 of the coordinates);
    // the margin covers that many times over, so a wall is listed in every cell a hit on it
    // can be computed in.
    margin_ = 0.02 + 1e-6 * extent;
    // Distance from a ray's line, metres, beyond which a wall's end counts as off the line in
    // cast()'s side test: over 100 times the float rounding of the coordinates (~6e-8 of them).
    side_margin_ = 1e-3 + 1e-5 * extent;
    lo_x -= 2 * margin_;
    lo_y -= 2 * margin_;
    hi_x += 2 * margin_;
    hi_y += 2 * margin_;
    // Cells of ~1/4 of the walls' mean spacing (a few walls per cell), at most 2^22 cells.
    const double area = (hi_x - lo_x) * (hi_y - lo_y);
    cell_ = std::max(0.5 * std::sqrt(area / double(edges_.size())), std::sqrt(area / 4194304.0));
    nx_ = std::max(1, int(std::ceil((hi_x - lo_x) / cell_)));
    ny_ = std::max(1, int(std::ceil((hi_y - lo_y) / cell_)));
    x0_ = lo_x;
    y0_ = lo_y;
    // Two passes (count, fill) into one flat array of wall indices per cell.
    start_.assign(std::size_t(nx_) * ny_ + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<std::uint32_t> fill;
      if (pass == 1) {
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        ids_.resize(start_.back());
        fill.assign(start_.begin(), start_.end() - 1);
      }
      for (std::uint32_t i = 0; i < edges_.size(); ++i) {
        for_cells_near(edges_[i], [&](std::size_t c) {
          if (pass == 0)
            ++start_[c + 1];
          else
            ids_[fill[c]++] = i;
        });
      }
    }
    stamp_.assign(edges_.size(), 0);
  }

  // The closest hit of the ray p1 -> p2 (fraction in [0, 1]) as b2World::RayCast reports it
  // to a callback that keeps the closest; false when no wall is hit.
  bool cast(const b2Vec2& p1, const b2Vec2& p2, float& fraction) {
    if (++query_ == 0) {  // the stamps wrapped: forget them all
      std::fill(stamp_.begin(), stamp_.end(), 0u);
      query_ = 1;
    }
    const double ox = double(p1.x) - x0_, oy = double(p1.y) - y0_;
    const double dx = double(p2.x) - double(p1.x), dy = double(p2.y) - double(p1.y);
    // Clip the ray's parameter to the grid's box (the walls, with their margin, lie inside).
    double t0 = 0.0, t1 = 1.0;
    if (!clip(ox, dx, nx_ * cell_, t0, t1) || !clip(oy, dy, ny_ * cell_, t0, t1)) return false;
    const double sx = ox + t0 * dx, sy = oy + t0 * dy;
    int ix = std::clamp(int(std::floor(sx / cell_)), 0, nx_ - 1);
    int iy = std::clamp(int(std::floor(sy / cell_)), 0, ny_ - 1);
    const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    // Ray parameter at the next vertical / horizontal cell boundary, and between boundaries.
    double next_x = dx != 0 ? ((ix + (dx > 0)) * cell_ - ox) / dx : inf;
    double next_y = dy != 0 ? ((iy + (dy > 0)) * cell_ - oy) / dy : inf;
    const double delta_x = dx != 0 ? cell_ / std::abs(dx) : inf;
    const double delta_y = dy != 0 ? cell_ / std::abs(dy) : inf;
    b2RayCastInput input;
    input.p1 = p1;
    input.p2 = p2;
    input.maxFraction = 1.0f;
    bool hit = false;
    // The ray in the walls' body frame, in double, for the side test below.
    const double qx = double(p1.x) - xf_.p.x, qy = double(p1.y) - xf_.p.y;
    const double c = xf_.q.c, s = xf_.q.s;
    const double lx = c * qx + s * qy, ly = -s * qx + c * qy;  // p1 in the body frame
    const double ldx = c * dx + s * dy, ldy = -s * dx + c * dy;
    const double side_margin = side_margin_ * std::sqrt(ldx * ldx + ldy * ldy);
    for (;;) {
      const std::size_t c = std::size_t(iy) * nx_ + ix;
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const std::uint32_t i = ids_[k];
        if (stamp_[i] == query_) continue;
        stamp_[i] = query_;
        // Both ends of the wall well to one side of the ray's line: Box2D cannot report a hit
        // (its intersection lies off the wall by more than its float rounding can carry, at
        // any angle: both scale with 1 / sin of the angle between wall and ray). Skipping
        // its call changes no range.
        const b2Vec2& v1 = edges_[i].m_vertex1;
        const b2Vec2& v2 = edges_[i].m_vertex2;
        const double s1 = ldx * (double(v1.y) - ly) - ldy * (double(v1.x) - lx);
        const double s2 = ldx * (double(v2.y) - ly) - ldy * (double(v2.x) - lx);
        if ((s1 > side_margin && s2 > side_margin) || (s1 < -side_margin && s2 < -side_margin))
          continue;
        b2RayCastOutput out;
        // A wall farther than the closest hit so far is rejected inside, as in b2World.
        if (edges_[i].b2EdgeShape::RayCast(&out, input, xf_, 0)) {
          hit = true;
          input.maxFraction = out.fraction;
        }
      }
      const double exit = std::min(next_x, next_y);  // where the ray leaves this cell
      // A wall not yet tested can only be hit beyond this cell (it is listed in every cell a
      // hit on it can lie in): stop once the closest hit lies before the exit.
      if (exit >= t1 || (hit && double(input.maxFraction) < exit)) break;
      if (next_x < next_y) {
        ix += step_x;
        next_x += delta_x;
        if (ix < 0 || ix >= nx_) break;
      } else {
        iy += step_y;
        next_y += delta_y;
        if (iy < 0 || iy >= ny_) break;
      }
    }
    fraction = input.maxFraction;
    return hit;
  }

 private:
  // Liang-Barsky on one axis: narrow [t0, t1] to where o + t d lies in [0, size].
  static bool clip(double o, double d, double size, double& t0, double& t1) {
    if (d == 0) return o >= 0 && o <= size;
    double a = (0 - o) / d, b = (size - o) / d;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    return t0 <= t1;
  }

  // Every cell within margin_ of the edge: the cells of its box, less those the edge's line
  // passes farther than margin_ from (separating axis along the edge's normal).
  template <class F>
  void for_cells_near(const b2EdgeShape& e, F&& f) const {
    const double ax = double(e.m_vertex1.x) - x0_, ay = double(e.m_vertex1.y) - y0_;
    const double bx = double(e.m_vertex2.x) - x0_, by = double(e.m_vertex2.y) - y0_;
    const int cx0 = std::clamp(int(std::floor((std::min(ax, bx) - margin_) / cell_)), 0, nx_ - 1);
    const int cx1 = std::clamp(int(std::floor((std::max(ax, bx) + margin_) / cell_)), 0, nx_ - 1);
    const int cy0 = std::clamp(int(std::floor((std::min(ay, by) - margin_) / cell_)), 0, ny_ - 1);
    const int cy1 = std::clamp(int(std::floor((std::max(ay, by) + margin_) / cell_)), 0, ny_ - 1);
    const double len = std::hypot(bx - ax, by - ay);
    const double nxv = len > 0 ? -(by - ay) / len : 0.0, nyv = len > 0 ? (bx - ax) / len : 0.0;
    const double half = 0.5 * cell_ + margin_;
    for (int y = cy0; y <= cy1; ++y) {
      for (int x = cx0; x <= cx1; ++x) {
        const double cxm = (x + 0.5) * cell_, cym = (y + 0.5) * cell_;
        const double dist = std::abs(nxv * (cxm - ax) + nyv * (cym - ay));
        if (dist > half * (std::abs(nxv) + std::abs(nyv))) continue;
        f(std::size_t(y) * nx_ + x);
      }
    }
  }

  std::vector<b2EdgeShape> edges_;
  b2Transform xf_;
  double x0_ = 0, y0_ = 0, cell_ = 1, margin_ = 0.02, side_margin_ = 1e-3;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_, ids_;  // cell c lists ids_[start_[c] .. start_[c + 1])
  std::vector<std::uint32_t> stamp_;        // query_ when the wall was last tested
  std::uint32_t query_ = 0;
};

}  // namespace gtsom_nav::world_detail
