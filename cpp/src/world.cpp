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
#include "detail/require.hpp"
#include "world_state.hpp"
#include "world_wall_grid.hpp"

namespace gtsom_nav {

namespace {

using detail::kPi;
using detail::kTwoPi;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

using detail::wrap_angle;
using world_detail::WallGrid;

}  // namespace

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
  int start_index = 0;  // the index into maze.starts() the current (or last) episode began at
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
    return begin_episode_at(static_cast<int>(pick(rng)));
  }

  WorldStep& begin_episode_at(int index) {
    // The walls stay; the robot's body is new (place_robot).
    start_index = index;
    place_robot(maze.starts()[static_cast<std::size_t>(index)]);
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
  return impl_->begin_episode_at(start_index);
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
int World::start_index() const { return impl_->start_index; }
const Maze& World::maze() const { return impl_->maze; }
const WorldParams& World::params() const { return impl_->params; }

// ---- the checkpointed state (world_checkpoint.cpp writes and reads it) -------------------

World::State World::state() const {
  const Impl& m = *impl_;
  return {m.rng, m.normal, m.episodes, m.start_index, m.over, m.last};
}

void World::set_state(State s) {
  Impl& m = *impl_;
  m.rng = s.rng;
  m.normal = s.normal;
  m.episodes = s.episodes;
  m.start_index = s.start_index;
  m.place_robot(s.last.true_pose);
  m.over = s.over;
  m.last = std::move(s.last);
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
