// The maze world on Box2D 2.4: see world.hpp for the model.
#include "gtsom_nav/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "detail/angles.hpp"
#include "detail/binary_io.hpp"
#include "detail/fields.hpp"

namespace gtsom_nav {

namespace {

using detail::kPi;
using detail::kTwoPi;
namespace io = detail::io;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

using detail::wrap_angle;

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
    for (;;) {
      const std::size_t c = std::size_t(iy) * nx_ + ix;
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const std::uint32_t i = ids_[k];
        if (stamp_[i] == query_) continue;
        stamp_[i] = query_;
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
  double x0_ = 0, y0_ = 0, cell_ = 1, margin_ = 0.02;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_, ids_;  // cell c lists ids_[start_[c] .. start_[c + 1])
  std::vector<std::uint32_t> stamp_;        // query_ when the wall was last tested
  std::uint32_t query_ = 0;
};

}  // namespace

void WorldParams::validate() const {
  // The upper bounds keep every derived Box2D quantity (single precision: time step, density,
  // ray end points) finite and meaningful; none limits a sensible robot.
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  detail::check(&WorldParams::robot_radius, in(robot_radius, 1e-3, 100.0), "must be ",
                "in [0.001, 100] (metres)", ", got ", detail::g(robot_radius));
  detail::check(&WorldParams::robot_mass, in(robot_mass, 1e-6, 1e6), "must be ",
                "in [1e-6, 1e6] (kg)", ", got ", detail::g(robot_mass));
  detail::check(&WorldParams::forward_step, in(forward_step, 1e-4, 100.0), "must be ",
                "in [0.0001, 100] (metres)", ", got ", detail::g(forward_step));
  detail::check(&WorldParams::turn_angle,
                std::isfinite(turn_angle) && turn_angle > 0 && turn_angle <= kPi, "must be ",
                "in (0, pi] (radians)", ", got ", detail::g(turn_angle));
  detail::check(&WorldParams::forward_speed, in(forward_speed, 1e-3, 1e3), "must be ",
                "in [0.001, 1000] (m/s)", ", got ", detail::g(forward_speed));
  detail::check(&WorldParams::substeps, substeps >= 1 && substeps <= 10000, "must be ",
                "in [1, 10000]", ", got ", detail::g(substeps));
  detail::check(&WorldParams::substeps, forward_step / substeps <= 2.0, "must be ",
                "large enough that forward_step / substeps <= 2 m (Box2D's b2_maxTranslation)",
                ", got ", detail::g(substeps));
  detail::check(&WorldParams::velocity_iterations,
                velocity_iterations >= 1 && velocity_iterations <= 1000, "must be ", "in [1, 1000]",
                ", got ", detail::g(velocity_iterations));
  detail::check(&WorldParams::position_iterations,
                position_iterations >= 1 && position_iterations <= 1000, "must be ", "in [1, 1000]",
                ", got ", detail::g(position_iterations));
  detail::check(&WorldParams::n_rays, n_rays >= 1 && n_rays <= 4096, "must be ", "in [1, 4096]",
                ", got ", detail::g(n_rays));
  detail::check(&WorldParams::fov, std::isfinite(fov) && fov > 0 && fov <= kTwoPi + 1e-9,
                "must be ", "in (0, 2 pi] (radians)", ", got ", detail::g(fov));
  detail::check(&WorldParams::range_max, in(range_max, 1e-3, 1e4), "must be ",
                "in [0.001, 10000] (metres)", ", got ", detail::g(range_max));
  detail::check(&WorldParams::range_noise_sigma, in(range_noise_sigma, 0.0, 1e4), "must be ",
                "in [0, 10000] (metres)", ", got ", detail::g(range_noise_sigma));
  detail::check(&WorldParams::odom_alpha1, in(odom_alpha1, 0.0, 1e6), "must be ", "finite and >= 0",
                ", got ", detail::g(odom_alpha1));
  detail::check(&WorldParams::odom_alpha2, in(odom_alpha2, 0.0, 1e6), "must be ", "finite and >= 0",
                ", got ", detail::g(odom_alpha2));
  detail::check(&WorldParams::odom_alpha3, in(odom_alpha3, 0.0, 1e6), "must be ", "finite and >= 0",
                ", got ", detail::g(odom_alpha3));
  detail::check(&WorldParams::odom_alpha4, in(odom_alpha4, 0.0, 1e6), "must be ", "finite and >= 0",
                ", got ", detail::g(odom_alpha4));
  detail::check(&WorldParams::move_reward, std::isfinite(move_reward), "must be ", "finite",
                ", got ", detail::g(move_reward));
  detail::check(&WorldParams::turn_reward, std::isfinite(turn_reward), "must be ", "finite",
                ", got ", detail::g(turn_reward));
  detail::check(&WorldParams::collision_reward, std::isfinite(collision_reward), "must be ",
                "finite", ", got ", detail::g(collision_reward));
  detail::check(&WorldParams::goal_reward, std::isfinite(goal_reward), "must be ", "finite",
                ", got ", detail::g(goal_reward));
  detail::check(&WorldParams::goal_radius, in(goal_radius, 0.0, 1e4), "must be ",
                "in [0, 10000] (metres; 0 = the maze's)", ", got ", detail::g(goal_radius));
  detail::check(&WorldParams::max_steps, max_steps >= 1, "must be ", ">= 1", ", got ",
                detail::g(max_steps));
}

RayLayout ray_layout(int n_rays, double fov) {
  if (n_rays <= 1) return {0.0, 0.0};
  if (fov >= kTwoPi - 1e-9) return {-kPi, kTwoPi / n_rays};
  return {-fov / 2.0, fov / (n_rays - 1)};
}

// ---- implementation ----------------------------------------------------------------------

struct World::Impl : public b2ContactListener {
  Maze maze;
  WorldParams params;
  double goal_radius;
  RayLayout layout;
  std::vector<double> ray_cos, ray_sin;  // ray directions in the robot frame

  std::mt19937_64 rng;
  std::normal_distribution<double> normal{0.0, 1.0};

  std::unique_ptr<b2World> world;
  b2Body* robot = nullptr;
  b2Fixture* robot_fixture = nullptr;

  double theta = 0.0;  // heading, double precision (Box2D's body does not rotate)
  bool contact = false;
  bool over = false;
  std::int64_t episodes = 0;
  WorldStep last;

  // The walls' ray index (built with the walls, once per World).
  std::optional<WallGrid> grid;

  Impl(Maze m, const WorldParams& p, std::uint64_t seed)
      : maze(std::move(m)), params(p), rng(seed) {
    goal_radius = params.goal_radius > 0 ? params.goal_radius : maze.goal().radius;
    layout = ray_layout(params.n_rays, params.fov);
    for (int i = 0; i < params.n_rays; ++i) {
      const double a = layout.angle_min + i * layout.angle_increment;
      ray_cos.push_back(std::cos(a));
      ray_sin.push_back(std::sin(a));
    }
    last.scan.ranges.resize(params.n_rays);
    build();
  }

  ~Impl() override = default;

  // The b2World, once per World: walls on one static body (and their ray index), the robot out
  // of the way until reset places it.
  void build() {
    world = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
    world->SetContactListener(this);
    b2BodyDef wall_def;
    b2Body* walls = world->CreateBody(&wall_def);
    std::vector<b2EdgeShape> edges;
    edges.reserve(maze.walls().size());
    for (const Segment& s : maze.walls()) {
      b2EdgeShape edge;
      edge.SetTwoSided(b2Vec2(float(s.a.x()), float(s.a.y())),
                       b2Vec2(float(s.b.x()), float(s.b.y())));
      b2FixtureDef fd;
      fd.shape = &edge;
      fd.friction = 0.0f;
      walls->CreateFixture(&fd);
      edges.push_back(edge);
    }
    grid.emplace(edges, walls->GetTransform());
    robot = nullptr;
    robot_fixture = nullptr;
  }

  void place_robot(const Pose2D& start) {
    // A new body every episode: no contact or warm-starting impulse survives a reset.
    if (robot) world->DestroyBody(robot);
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(float(start.x), float(start.y));
    bd.fixedRotation = true;
    bd.allowSleep = false;
    robot = world->CreateBody(&bd);
    b2CircleShape circle;
    circle.m_radius = float(params.robot_radius);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = float(params.robot_mass / (kPi * params.robot_radius * params.robot_radius));
    fd.friction = 0.0f;
    fd.restitution = 0.0f;
    robot_fixture = robot->CreateFixture(&fd);
    // Pair the new proxy with the walls now, as the next Step would do first (nothing moves in
    // between): Box2D's move buffer is emptied only there, and DestroyProxy scans it, so resets
    // without a Step in between (turns-only episodes) would otherwise grow it without bound.
    const_cast<b2ContactManager&>(world->GetContactManager()).FindNewContacts();
    theta = wrap_angle(start.theta);
    contact = false;
  }

  // b2ContactListener: the robot is the only dynamic body, so every contact is a collision.
  void BeginContact(b2Contact*) override { contact = true; }

  double cast(const b2Vec2& from, double dx, double dy) {
    const float r = float(params.range_max);
    const b2Vec2 to(from.x + r * float(dx), from.y + r * float(dy));
    // Box2D asserts on a ray of zero float length; only far outside kMaxCoordinate can it be.
    const float len2 = (to - from).LengthSquared();
    if (!(len2 > 0.0f) || !std::isfinite(len2)) return params.range_max;
    // As b2World::RayCast over the walls alone (the robot's own circle was always skipped).
    float fraction = 1.0f;
    return grid->cast(from, to, fraction) ? double(fraction) * params.range_max : params.range_max;
  }

  void scan_into(const b2Vec2& from, double heading, RangeScan& out, bool noisy) {
    out.angle_min = layout.angle_min;
    out.angle_increment = layout.angle_increment;
    out.range_max = params.range_max;
    out.ranges.resize(params.n_rays);
    const double c = std::cos(heading), s = std::sin(heading);
    const bool noise = noisy && params.range_noise_sigma > 0.0;
    for (int i = 0; i < params.n_rays; ++i) {
      const double dx = c * ray_cos[i] - s * ray_sin[i];
      const double dy = s * ray_cos[i] + c * ray_sin[i];
      double r = cast(from, dx, dy);
      if (noise) {
        const double n = params.range_noise_sigma * normal(rng);  // drawn for every ray
        if (r < params.range_max) r = std::clamp(r + n, 0.0, params.range_max);
      }
      out.ranges[i] = r;
    }
  }

  Pose2D pose() const {
    const b2Vec2 p = robot->GetPosition();
    return {double(p.x), double(p.y), theta};
  }

  // Noisy odometry for the true motion a -> b (see world.hpp).
  Odometry odometry(const Pose2D& a, const Pose2D& b) {
    const double wx = b.x - a.x, wy = b.y - a.y;
    const double trans = std::hypot(wx, wy);
    const double rot1 = trans < 1e-9 ? 0.0 : wrap_angle(std::atan2(wy, wx) - a.theta);
    const double rot2 = wrap_angle(b.theta - a.theta - rot1);
    const double a1 = params.odom_alpha1, a2 = params.odom_alpha2, a3 = params.odom_alpha3,
                 a4 = params.odom_alpha4;
    double r1 = rot1, t = trans, r2 = rot2;
    if (a1 > 0 || a2 > 0 || a3 > 0 || a4 > 0) {
      // Fold rotations so that driving backwards is not a half-turn of noise (ROS amcl).
      const double f1 = std::min(std::abs(rot1), std::abs(kPi - std::abs(rot1)));
      const double f2 = std::min(std::abs(rot2), std::abs(kPi - std::abs(rot2)));
      r1 += std::sqrt(a1 * f1 * f1 + a2 * trans * trans) * normal(rng);
      t += std::sqrt(a3 * trans * trans + a4 * (f1 * f1 + f2 * f2)) * normal(rng);
      r2 += std::sqrt(a1 * f2 * f2 + a2 * trans * trans) * normal(rng);
    }
    return {t * std::cos(r1), t * std::sin(r1), r1 + r2};
  }

  WorldStep& begin_episode() {
    const auto& starts = maze.starts();
    std::uniform_int_distribution<std::size_t> pick(0, starts.size() - 1);
    return begin_episode_at(starts[pick(rng)]);
  }

  WorldStep& begin_episode_at(const Pose2D start) {
    // The walls stay; the robot's body is new (place_robot).
    place_robot(start);
    ++episodes;
    over = false;
    last.odometry = Odometry{};
    last.reward = 0.0;
    last.outcome = Outcome::running;
    last.episode_step = 0;
    last.true_pose = pose();
    scan_into(robot->GetPosition(), theta, last.scan, true);
    return last;
  }

  WorldStep& step(Action action) {
    if (over)
      throw std::logic_error("World.step: the episode is over (" +
                             std::string(last.outcome == Outcome::goal        ? "goal"
                                         : last.outcome == Outcome::collision ? "collision"
                                                                              : "timeout") +
                             "); call reset() first");
    const int a = static_cast<int>(action);
    detail::require(a >= 0 && a <= 2,
                    "World.step: action must be 0 (turn_left), 1 (turn_right) or 2 (forward), got ",
                    a);
    const Pose2D before = pose();
    Outcome outcome = Outcome::running;
    double reward;
    if (action == Action::forward) {
      reward = params.move_reward;
      const float v = float(params.forward_speed);
      const b2Vec2 vel(v * float(std::cos(theta)), v * float(std::sin(theta)));
      const float dt = float(params.forward_step / (params.forward_speed * params.substeps));
      const double g2 = goal_radius * goal_radius;
      contact = false;
      for (int k = 0; k < params.substeps; ++k) {
        robot->SetLinearVelocity(vel);
        world->Step(dt, params.velocity_iterations, params.position_iterations);
        if (contact) {
          outcome = Outcome::collision;
          break;
        }
        const b2Vec2 p = robot->GetPosition();
        const double gx = double(p.x) - maze.goal().x, gy = double(p.y) - maze.goal().y;
        if (gx * gx + gy * gy <= g2) {
          outcome = Outcome::goal;
          break;
        }
      }
      robot->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
      // Box2D evaluates contacts at the start of a step, at the positions the previous step
      // left. Evaluate them where the move ended, so that a move ending within the skin of a
      // wall is a collision now (and not a spurious one at the start of the next move). This is
      // the narrow phase of b2World::Step alone (the contact manager belongs to the non-const
      // world, so the const_cast is sound); a whole Step(0) costs twice as much here.
      if (outcome == Outcome::running) {
        const_cast<b2ContactManager&>(world->GetContactManager()).Collide();
        if (contact) outcome = Outcome::collision;
      }
    } else {
      reward = params.turn_reward;
      theta = wrap_angle(theta +
                         (action == Action::turn_left ? params.turn_angle : -params.turn_angle));
    }
    ++last.episode_step;
    if (outcome == Outcome::collision) reward = params.collision_reward;
    if (outcome == Outcome::goal) reward = params.goal_reward;
    if (outcome == Outcome::running && last.episode_step >= params.max_steps)
      outcome = Outcome::timeout;
    last.true_pose = pose();
    last.odometry = odometry(before, last.true_pose);
    last.reward = reward;
    last.outcome = outcome;
    scan_into(robot->GetPosition(), theta, last.scan, true);
    over = outcome != Outcome::running;
    return last;
  }
};

// ---- World -------------------------------------------------------------------------------

World::World(Maze maze, WorldParams params, std::uint64_t seed) {
  params.validate();
  const double gr = params.goal_radius > 0 ? params.goal_radius : maze.goal().radius;
  maze.check_navigable(params.robot_radius, gr);
  for (std::size_t i = 0; i < maze.starts().size(); ++i) {
    const Pose2D& s = maze.starts()[i];
    if (std::hypot(s.x - maze.goal().x, s.y - maze.goal().y) <= gr)
      throw std::invalid_argument("World: start " + std::to_string(i) + " at (" + fmt(s.x) + ", " +
                                  fmt(s.y) + ") is already within the goal radius (" + fmt(gr) +
                                  " m)");
  }
  impl_ = std::make_unique<Impl>(std::move(maze), params, seed);
  impl_->begin_episode();
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const WorldStep& World::reset() { return impl_->begin_episode(); }

const WorldStep& World::reset(std::uint64_t seed) {
  impl_->rng.seed(seed);
  impl_->normal.reset();
  impl_->episodes = 0;
  return impl_->begin_episode();
}

const WorldStep& World::reset_at(int start_index) {
  const auto& starts = impl_->maze.starts();
  if (start_index < 0 || static_cast<std::size_t>(start_index) >= starts.size()) {
    throw std::out_of_range("World.reset_at: start_index must be in [0, " +
                            std::to_string(starts.size()) + "), got " +
                            std::to_string(start_index));
  }
  return impl_->begin_episode_at(starts[static_cast<std::size_t>(start_index)]);
}

void World::reseed(std::uint64_t seed) {
  impl_->rng.seed(seed);
  impl_->normal.reset();
}

const WorldStep& World::step(Action action) { return impl_->step(action); }

Pose2D World::true_pose() const { return impl_->pose(); }
const WorldStep& World::last_step() const { return impl_->last; }
bool World::episode_over() const { return impl_->over; }
double World::goal_radius() const { return impl_->goal_radius; }
std::int64_t World::episodes() const { return impl_->episodes; }
const Maze& World::maze() const { return impl_->maze; }
const WorldParams& World::params() const { return impl_->params; }

namespace {
constexpr const char* kWorldTag = "WORLD";
// 2: one frame (tag, version, length, payload, checksum over the whole frame).
constexpr std::uint32_t kWorldVersion = 2;

}  // namespace

void World::save(std::ostream& os) const {
  const Impl& m = *impl_;
  if (!m.over && m.last.episode_step != 0) {
    throw std::logic_error(
        "World.save: only between episodes or at an episode's start (the Box2D state within an "
        "episode is not part of the checkpoint)");
  }
  std::ostringstream out(std::ios::binary);
  save_payload(m, out);
  io::write_frame(os, kWorldTag, kWorldVersion, out.str());
  if (!os) throw std::runtime_error("World.save: write failed");
}

void World::save_payload(const Impl& m, std::ostream& os) {
  std::ostringstream gen;  // the standard library's exact text form of the engine state
  gen << m.rng << ' ' << m.normal;
  io::write_string(os, gen.str());
  io::write_pod<std::int64_t>(os, m.episodes);
  io::write_pod<std::uint8_t>(os, m.over);
  io::write_pose(os, m.last.true_pose);
  io::write_vector(os, m.last.scan.ranges);
  io::write_pod(os, m.last.odometry.dx);
  io::write_pod(os, m.last.odometry.dy);
  io::write_pod(os, m.last.odometry.dtheta);
  io::write_pod(os, m.last.reward);
  io::write_pod<std::int32_t>(os, static_cast<std::int32_t>(m.last.outcome));
  io::write_pod<std::int32_t>(os, m.last.episode_step);
}

void World::load_state(std::istream& stream) try {
  Impl& m = *impl_;
  std::istringstream is(io::read_frame(stream, kWorldTag, kWorldVersion), std::ios::binary);
  std::mt19937_64 rng;
  std::normal_distribution<double> normal{0.0, 1.0};
  io::read_text_state(is, "WORLD generator", rng, normal);
  const auto episodes = io::read_pod<std::int64_t>(is, "episodes");
  const bool over = io::read_bool(is, "over");
  WorldStep last;
  last.true_pose = io::read_pose(is, "pose");
  last.scan = m.last.scan;
  last.scan.ranges = io::read_vector<double>(is, "scan", 1u << 16);
  if (last.scan.ranges.size() != m.last.scan.ranges.size()) {
    throw std::runtime_error("WORLD checkpoint has " + std::to_string(last.scan.ranges.size()) +
                             " rays; this world has " + std::to_string(m.last.scan.ranges.size()));
  }
  last.odometry.dx = io::read_pod<double>(is, "odometry");
  last.odometry.dy = io::read_pod<double>(is, "odometry");
  last.odometry.dtheta = io::read_pod<double>(is, "odometry");
  last.reward = io::read_pod<double>(is, "reward");
  const auto outcome = io::read_pod<std::int32_t>(is, "outcome");
  last.episode_step = io::read_pod<std::int32_t>(is, "episode step");
  if (outcome < 0 || outcome > 3 || last.episode_step < 0 || episodes < 0 ||
      !(std::abs(last.true_pose.x) <= kMaxCoordinate) ||
      !(std::abs(last.true_pose.y) <= kMaxCoordinate) || !std::isfinite(last.true_pose.theta)) {
    throw std::runtime_error("WORLD checkpoint corrupt: episode state");
  }
  last.outcome = static_cast<Outcome>(outcome);
  io::expect_end(is, kWorldTag);
  // Everything read: now change the world (nothing half-loaded on an error above).
  m.rng = rng;
  m.normal = normal;
  m.episodes = episodes;
  m.place_robot(last.true_pose);
  m.over = over;
  m.last = std::move(last);
} catch (const std::logic_error& e) {
  io::corrupt(std::string(kWorldTag) + ": " + e.what());
}

RangeScan World::cast_rays(const Pose2D& pose) const {
  if (!(std::isfinite(pose.theta) && std::abs(pose.x) <= kMaxCoordinate &&
        std::abs(pose.y) <= kMaxCoordinate))
    throw std::invalid_argument("World.cast_rays: the pose must be finite, within " +
                                fmt(kMaxCoordinate) + " m of the origin");
  RangeScan out;
  impl_->scan_into(b2Vec2(float(pose.x), float(pose.y)), pose.theta, out, false);
  return out;
}

}  // namespace gtsom_nav
