#pragma once
// A small exact simulator of the paper's cross maze for the mapper's tests: walls as
// segments, an exact ray caster, a robot that turns by 90 degrees or drives 0.5 m, and
// odometry noise from the standard odometry motion model. It stands in for the Box2D World
// so that the mapper can be tested alone; its geometry is docs/design.md §6's.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "detail/angles.hpp"
#include "gtsom_nav/grid_mapper.hpp"
#include "gtsom_nav/types.hpp"

namespace gtsom_nav::testing {

using detail::kPi;

/// Four corridors 1 m wide meeting at the origin, each arm ending 4 m from the centre.
inline std::vector<Segment> cross_maze_walls(double half_width = 0.5, double arm = 4.0) {
  const double w = half_width, a = arm;
  const std::vector<std::array<double, 4>> ends = {
      {w, w, a, w},   {w, -w, a, -w},   {a, -w, a, w},    // east arm
      {-w, w, -a, w}, {-w, -w, -a, -w}, {-a, -w, -a, w},  // west arm
      {w, w, w, a},   {-w, w, -w, a},   {-w, a, w, a},    // north arm
      {w, -w, w, -a}, {-w, -w, -w, -a}, {-w, -a, w, -a},  // south arm
  };
  std::vector<Segment> out;
  for (const auto& e : ends) out.push_back({{e[0], e[1]}, {e[2], e[3]}});
  return out;
}

/// The arm ends 3.5 m from the centre, facing the centre: east, north, west, south.
inline std::vector<Pose2D> cross_maze_starts() {
  return {{3.5, 0.0, kPi}, {0.0, 3.5, -kPi / 2}, {-3.5, 0.0, 0.0}, {0.0, -3.5, kPi / 2}};
}

/// Distance along the ray from (x, y) at angle a to the first wall, or +inf.
inline double ray_distance(double x, double y, double a, const std::vector<Segment>& walls) {
  const double dx = std::cos(a), dy = std::sin(a);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& w : walls) {
    const double ex = w.b.x() - w.a.x(), ey = w.b.y() - w.a.y();
    const double den = dx * ey - dy * ex;
    if (std::abs(den) < 1e-12) continue;  // parallel
    const double qx = w.a.x() - x, qy = w.a.y() - y;
    const double t = (qx * ey - qy * ex) / den;  // along the ray
    const double u = (qx * dy - qy * dx) / den;  // along the wall
    if (t > 1e-12 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  return best;
}

/// A scan in the ROS convention: n rays over 360 degrees starting at -pi, no echo reads
/// exactly range_max, Gaussian noise of sd `sigma` on every echo (clamped to the range).
inline RangeScan cast_scan(const Pose2D& p, const std::vector<Segment>& walls, int n,
                           double range_max, double sigma, std::mt19937_64* rng) {
  RangeScan s;
  s.angle_min = -kPi;
  s.angle_increment = 2.0 * kPi / n;
  s.range_max = range_max;
  s.ranges.resize(static_cast<std::size_t>(n));
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    double r = ray_distance(p.x, p.y, p.theta + s.angle_min + i * s.angle_increment, walls);
    if (r >= range_max) {
      r = range_max;
    } else if (sigma > 0.0 && rng != nullptr) {
      r = std::clamp(r + sigma * noise(*rng), 0.0, range_max - 1e-6);
    }
    s.ranges[static_cast<std::size_t>(i)] = r;
  }
  return s;
}

enum class SimAction { TurnLeft = 0, TurnRight = 1, Forward = 2 };

/// What one simulated step gives the mapper.
struct SimStep {
  RangeScan scan;
  Odometry odometry;
  Pose2D true_pose;
  bool collided = false;
};

/// The robot: exact motion, odometry with the World's noise model (the standard odometry
/// motion model in variance form, defaults WorldParams'), exact walls.
class CrossMazeSim {
 public:
  struct Config {
    int rays = 16;
    double range_max = 4.0;
    double range_sigma = 0.01;
    double step = 0.5;
    double radius = 0.15;
    double alpha1 = 0.0004, alpha2 = 0.0004, alpha3 = 0.0004, alpha4 = 0.0001;
  };

  CrossMazeSim(Config c, std::uint64_t seed) : cfg_(c), rng_(seed), walls_(cross_maze_walls()) {}

  const std::vector<Segment>& walls() const { return walls_; }
  const Pose2D& pose() const { return pose_; }
  void place(const Pose2D& p) { pose_ = p; }
  RangeScan scan() {
    return cast_scan(pose_, walls_, cfg_.rays, cfg_.range_max, cfg_.range_sigma, &rng_);
  }

  /// Free distance ahead of the robot's centre before its body touches a wall, metres.
  double clearance_ahead() const {
    double best = std::numeric_limits<double>::infinity();
    for (double off : {-cfg_.radius, 0.0, cfg_.radius}) {
      const double x = pose_.x - std::sin(pose_.theta) * off;
      const double y = pose_.y + std::cos(pose_.theta) * off;
      best = std::min(best, ray_distance(x, y, pose_.theta, walls_) - cfg_.radius);
    }
    return best;
  }

  SimStep step(SimAction a) {
    SimStep out;
    double rot = 0.0, trans = 0.0;
    if (a == SimAction::TurnLeft) rot = kPi / 2;
    if (a == SimAction::TurnRight) rot = -kPi / 2;
    if (a == SimAction::Forward) {
      trans = cfg_.step;
      if (clearance_ahead() < trans) {  // the body would hit the wall: stop at it
        trans = std::max(0.0, clearance_ahead());
        out.collided = true;
      }
    }
    pose_.x += trans * std::cos(pose_.theta);
    pose_.y += trans * std::sin(pose_.theta);
    pose_.theta = std::remainder(pose_.theta + rot, 2.0 * kPi);
    // What the wheels report: rot1 = 0 (a turn is rot2 alone, a move is trans alone), each
    // part perturbed with the variance of the motion model.
    std::normal_distribution<double> n01(0.0, 1.0);
    const double t2 = trans * trans, r2sq = rot * rot;
    const double r1 = std::sqrt(cfg_.alpha2 * t2) * n01(rng_);
    const double t = trans + std::sqrt(cfg_.alpha3 * t2 + cfg_.alpha4 * r2sq) * n01(rng_);
    const double r2 = rot + std::sqrt(cfg_.alpha1 * r2sq + cfg_.alpha2 * t2) * n01(rng_);
    out.odometry = {t * std::cos(r1), t * std::sin(r1), r1 + r2};
    out.true_pose = pose_;
    out.scan = scan();
    return out;
  }

  /// A collision-free random walk: forward when there is room (with probability p_forward),
  /// otherwise a random turn.
  SimAction random_action(double p_forward = 0.7) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (clearance_ahead() >= cfg_.step + 0.02 && u(rng_) < p_forward) return SimAction::Forward;
    return u(rng_) < 0.5 ? SimAction::TurnLeft : SimAction::TurnRight;
  }

 private:
  Config cfg_;
  std::mt19937_64 rng_;
  std::vector<Segment> walls_;
  Pose2D pose_;
};

}  // namespace gtsom_nav::testing
