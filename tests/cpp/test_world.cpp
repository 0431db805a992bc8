// World: Box2D physics, sensors, odometry, task semantics, determinism.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gtsom_nav/world.hpp"
#include "test_world_mazes.hpp"

using namespace gtsom_nav;

namespace {

constexpr double kPi = 3.14159265358979323846;

WorldParams noiseless() {
  WorldParams p;
  p.range_noise_sigma = 0.0;
  p.odom_alpha1 = p.odom_alpha2 = p.odom_alpha3 = p.odom_alpha4 = 0.0;
  return p;
}

// The cross with a single start, so that tests know where the robot begins.
Maze cross_from(const Pose2D& start) {
  const Maze c = Maze::builtin("cross");
  return Maze(c.walls(), {start}, c.goal(), "cross1");
}

// A corridor 1 m wide along +x from x = 0 to x = length, start at x = 0.5 facing east; a tiny
// goal off the robot's path (0.3 m to its left), so that only walls end a move.
Maze corridor(double length) {
  std::vector<Segment> w = {{{0, -0.5}, {length, -0.5}},
                            {{length, -0.5}, {length, 0.5}},
                            {{length, 0.5}, {0, 0.5}},
                            {{0, 0.5}, {0, -0.5}}};
  return Maze(w, {{0.5, 0.0, 0.0}}, Goal{0.5, 0.3, 0.05}, "corridor", 0.0);
}

void expect_same(const WorldStep& a, const WorldStep& b) {
  ASSERT_EQ(a.scan.ranges.size(), b.scan.ranges.size());
  for (std::size_t i = 0; i < a.scan.ranges.size(); ++i)
    EXPECT_EQ(a.scan.ranges[i], b.scan.ranges[i]) << "ray " << i;
  EXPECT_EQ(a.odometry.dx, b.odometry.dx);
  EXPECT_EQ(a.odometry.dy, b.odometry.dy);
  EXPECT_EQ(a.odometry.dtheta, b.odometry.dtheta);
  EXPECT_EQ(a.reward, b.reward);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.true_pose.x, b.true_pose.x);
  EXPECT_EQ(a.true_pose.y, b.true_pose.y);
  EXPECT_EQ(a.true_pose.theta, b.true_pose.theta);
  EXPECT_EQ(a.episode_step, b.episode_step);
}

}  // namespace

TEST(WorldParams, DefaultsAreTheDesignValues) {
  const WorldParams p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_DOUBLE_EQ(p.robot_radius, 0.15);
  EXPECT_DOUBLE_EQ(p.forward_step, 0.5);
  EXPECT_DOUBLE_EQ(p.turn_angle, kPi / 2);
  EXPECT_EQ(p.n_rays, 16);
  EXPECT_DOUBLE_EQ(p.fov, 2 * kPi);
  EXPECT_DOUBLE_EQ(p.range_max, 4.0);
  EXPECT_DOUBLE_EQ(p.move_reward, -1.0);
  EXPECT_DOUBLE_EQ(p.turn_reward, -1.0);
  EXPECT_DOUBLE_EQ(p.collision_reward, -100.0);
  EXPECT_DOUBLE_EQ(p.goal_reward, 100.0);
}

TEST(WorldParams, ValidateNamesTheField) {
  auto check = [](auto mutate, const std::string& field) {
    WorldParams p;
    mutate(p);
    try {
      p.validate();
      ADD_FAILURE() << field << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("WorldParams." + field), std::string::npos) << e.what();
    }
  };
  check([](WorldParams& p) { p.robot_radius = 0; }, "robot_radius");
  check([](WorldParams& p) { p.robot_mass = -1; }, "robot_mass");
  check([](WorldParams& p) { p.forward_step = std::nan(""); }, "forward_step");
  check([](WorldParams& p) { p.turn_angle = 4; }, "turn_angle");
  check([](WorldParams& p) { p.forward_speed = 0; }, "forward_speed");
  check([](WorldParams& p) { p.forward_speed = 1e-300; }, "forward_speed");  // dt would be inf
  check([](WorldParams& p) { p.robot_mass = 1e300; }, "robot_mass");
  check([](WorldParams& p) { p.substeps = 0; }, "substeps");
  check(
      [](WorldParams& p) {
        p.forward_step = 10;
        p.substeps = 2;
      },
      "substeps");
  check([](WorldParams& p) { p.velocity_iterations = 0; }, "velocity_iterations");
  check([](WorldParams& p) { p.position_iterations = 0; }, "position_iterations");
  check([](WorldParams& p) { p.n_rays = 0; }, "n_rays");
  check([](WorldParams& p) { p.fov = 7; }, "fov");
  check([](WorldParams& p) { p.range_max = 0; }, "range_max");
  check([](WorldParams& p) { p.range_noise_sigma = -0.1; }, "range_noise_sigma");
  check([](WorldParams& p) { p.odom_alpha1 = -1; }, "odom_alpha1");
  check([](WorldParams& p) { p.odom_alpha4 = INFINITY; }, "odom_alpha4");
  check([](WorldParams& p) { p.collision_reward = INFINITY; }, "collision_reward");
  check([](WorldParams& p) { p.goal_radius = -1; }, "goal_radius");
  check([](WorldParams& p) { p.max_steps = 0; }, "max_steps");
}

TEST(World, RejectsBadParamsAndUnfitMazes) {
  WorldParams p;
  p.n_rays = -3;
  EXPECT_THROW(World(Maze::builtin("cross"), p), std::invalid_argument);
  p = WorldParams{};
  p.robot_radius = 0.6;  // wider than the 1 m corridors
  EXPECT_THROW(World(Maze::builtin("cross"), p), std::invalid_argument);
  p = WorldParams{};
  p.goal_radius = 5.0;  // the east and west starts (4.95 m away) would begin inside it
  try {
    World w(Maze::builtin("cross"), p);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("within the goal radius"), std::string::npos);
  }
}

TEST(World, RayLayout) {
  const RayLayout full = ray_layout(16, 2 * kPi);
  EXPECT_DOUBLE_EQ(full.angle_min, -kPi);
  EXPECT_DOUBLE_EQ(full.angle_increment, kPi / 8);
  const RayLayout half = ray_layout(5, kPi);
  EXPECT_DOUBLE_EQ(half.angle_min, -kPi / 2);
  EXPECT_DOUBLE_EQ(half.angle_increment, kPi / 4);
  const RayLayout one = ray_layout(1, kPi);
  EXPECT_DOUBLE_EQ(one.angle_min, 0.0);
}

TEST(World, RangesComputedByHand) {
  // East arm end (3.5, 0) facing west: the corridor is 1 m wide, the end wall 0.5 m behind.
  World w(cross_from({3.5, 0.0, kPi}), noiseless(), 1);
  const RangeScan& s = w.last_step().scan;
  ASSERT_EQ(s.ranges.size(), 16u);
  EXPECT_DOUBLE_EQ(s.angle_min, -kPi);
  EXPECT_DOUBLE_EQ(s.angle_increment, kPi / 8);
  EXPECT_DOUBLE_EQ(s.range_max, 4.0);
  const double tol = 1e-5;              // Box2D computes in float
  EXPECT_NEAR(s.ranges[0], 0.5, tol);   // straight back: the end wall at x = 4
  EXPECT_NEAR(s.ranges[4], 0.5, tol);   // right of west is north: the wall y = 0.5
  EXPECT_NEAR(s.ranges[12], 0.5, tol);  // left of west is south
  EXPECT_EQ(s.ranges[8], 4.0);          // ahead: 7.5 m of corridor, no echo, exactly range_max
  EXPECT_NEAR(s.ranges[6], 0.5 * std::sqrt(2.0), tol);     // 45 deg to the right
  EXPECT_NEAR(s.ranges[7], 0.5 / std::sin(kPi / 8), tol);  // 22.5 deg: wall y = 0.5 at 1.31 m
  EXPECT_NEAR(s.ranges[1], 0.5 / std::cos(kPi / 8), tol);  // 22.5 deg off straight back
  // Noise-free casting from any pose agrees, without moving the robot.
  const RangeScan c = w.cast_rays({0.0, 0.0, 0.0});
  EXPECT_NEAR(c.ranges[8], 4.0, tol);              // east, wall at x = 4
  EXPECT_NEAR(c.ranges[10], std::sqrt(0.5), tol);  // 45 deg: the inner corner (0.5, 0.5)
  EXPECT_NEAR(c.ranges[4], 4.0, tol);              // south: wall at y = -4
  EXPECT_DOUBLE_EQ(w.true_pose().x, 3.5);
}

TEST(World, ResetObservation) {
  World w(Maze::builtin("cross"), WorldParams{}, 3);
  const WorldStep& r = w.reset();
  EXPECT_EQ(r.outcome, Outcome::running);
  EXPECT_EQ(r.episode_step, 0);
  EXPECT_EQ(r.reward, 0.0);
  EXPECT_EQ(r.odometry.dx, 0.0);
  EXPECT_EQ(r.odometry.dy, 0.0);
  EXPECT_EQ(r.odometry.dtheta, 0.0);
  bool at_a_start = false;
  for (const Pose2D& s : w.maze().starts())
    at_a_start |= s.x == r.true_pose.x && s.y == r.true_pose.y && s.theta == r.true_pose.theta;
  EXPECT_TRUE(at_a_start);
  EXPECT_FALSE(w.episode_over());
}

TEST(World, ResetsVisitEveryStart) {
  World w(Maze::builtin("cross"), WorldParams{}, 11);
  std::set<std::pair<double, double>> seen;
  for (int i = 0; i < 100; ++i) {
    const WorldStep& r = w.reset();
    seen.insert({r.true_pose.x, r.true_pose.y});
  }
  EXPECT_EQ(seen.size(), 3u);
  EXPECT_EQ(w.episodes(), 101);
}

TEST(World, ForwardMovesHalfAMetreThroughBox2D) {
  World w(cross_from({-3.5, 0.0, 0.0}), noiseless(), 1);
  const WorldStep s = w.step(Action::forward);
  EXPECT_EQ(s.outcome, Outcome::running);
  EXPECT_EQ(s.reward, -1.0);
  EXPECT_EQ(s.episode_step, 1);
  EXPECT_NEAR(s.true_pose.x, -3.0, 1e-6);
  EXPECT_NEAR(s.true_pose.y, 0.0, 1e-6);
  EXPECT_NEAR(s.odometry.dx, 0.5, 1e-6);
  EXPECT_NEAR(s.odometry.dy, 0.0, 1e-6);
  EXPECT_NEAR(s.odometry.dtheta, 0.0, 1e-9);
  EXPECT_NEAR(s.scan.ranges[0], 1.0, 1e-5);  // the end wall behind is now 1 m away
}

TEST(World, TurnsAreExactQuarterTurnsInPlace) {
  World w(cross_from({-3.5, 0.0, 0.0}), noiseless(), 1);
  const WorldStep l = w.step(Action::turn_left);
  EXPECT_EQ(l.reward, -1.0);
  EXPECT_DOUBLE_EQ(l.true_pose.theta, kPi / 2);
  EXPECT_EQ(l.true_pose.x, -3.5);
  EXPECT_EQ(l.true_pose.y, 0.0);
  EXPECT_DOUBLE_EQ(l.odometry.dtheta, kPi / 2);
  EXPECT_EQ(l.odometry.dx, 0.0);
  EXPECT_NEAR(l.scan.ranges[8], 0.5, 1e-5);  // now facing the north side wall
  const WorldStep r = w.step(Action::turn_right);
  EXPECT_DOUBLE_EQ(r.true_pose.theta, 0.0);
  EXPECT_DOUBLE_EQ(r.odometry.dtheta, -kPi / 2);
  w.step(Action::turn_right);
  const WorldStep b = w.step(Action::turn_right);
  EXPECT_NEAR(std::abs(b.true_pose.theta), kPi, 1e-12);  // wrapped into (-pi, pi]
  EXPECT_GT(b.true_pose.theta, 0.0);
}

TEST(World, CollisionIsBox2DContactAndEndsTheEpisode) {
  // Facing the end wall 0.5 m away: a 0.5 m move must touch it.
  World w(cross_from({3.5, 0.0, 0.0}), noiseless(), 1);
  const WorldStep s = w.step(Action::forward);
  EXPECT_EQ(s.outcome, Outcome::collision);
  EXPECT_EQ(s.reward, -100.0);
  EXPECT_TRUE(w.episode_over());
  // Stopped at the wall: the circle touches x = 4 (within Box2D's skin and slop).
  EXPECT_NEAR(s.true_pose.x, 4.0 - 0.15, 0.02);
  EXPECT_LE(s.true_pose.x, 4.0 - 0.15 + 0.006);
  EXPECT_THROW(w.step(Action::turn_left), std::logic_error);
  const WorldStep r = w.reset();
  EXPECT_EQ(r.outcome, Outcome::running);
  EXPECT_NO_THROW(w.step(Action::turn_left));
}

TEST(World, ContactStartsAtBox2DsSkin) {
  // The move ends 2 cm short of the wall: no contact. 0.5 cm short: inside the 1 cm skin that
  // Box2D gives every edge, so Box2D reports a contact.
  const double r = 0.15;
  World clear(corridor(0.5 + 0.5 + r + 0.02), noiseless(), 1);
  EXPECT_EQ(clear.step(Action::forward).outcome, Outcome::running);
  World skin(corridor(0.5 + 0.5 + r + 0.005), noiseless(), 1);
  EXPECT_EQ(skin.step(Action::forward).outcome, Outcome::collision);
}

TEST(World, NoTunnellingAtOneSubstep) {
  // One Box2D step of 0.5 m against a wall 0.3 m ahead: continuous collision still stops it.
  WorldParams p = noiseless();
  p.substeps = 1;
  World w(corridor(0.5 + 0.3), p, 1);
  const WorldStep s = w.step(Action::forward);
  EXPECT_EQ(s.outcome, Outcome::collision);
  EXPECT_LT(s.true_pose.x, 0.8 - 0.15 + 0.006);
  EXPECT_GT(s.true_pose.x, 0.6);
}

TEST(World, ReachingTheGoal) {
  // From the south arm end facing north: 13 moves reach y = 3.0; the 14th reaches the goal
  // radius (0.3 m around (0, 3.5)) at its first sub-step, y = 3.25, and stops there.
  World w(cross_from({0.0, -3.5, kPi / 2}), noiseless(), 1);
  for (int i = 0; i < 13; ++i) {
    const WorldStep& s = w.step(Action::forward);
    ASSERT_EQ(s.outcome, Outcome::running) << "move " << i;
    ASSERT_EQ(s.reward, -1.0);
  }
  const WorldStep s = w.step(Action::forward);
  EXPECT_EQ(s.outcome, Outcome::goal);
  EXPECT_EQ(s.reward, 100.0);
  EXPECT_NEAR(s.true_pose.y, 3.25, 1e-5);
  EXPECT_TRUE(w.episode_over());
  // A goal radius from the params overrides the maze's.
  WorldParams p = noiseless();
  p.goal_radius = 1.1;
  World near(cross_from({0.0, -3.5, kPi / 2}), p, 1);
  EXPECT_DOUBLE_EQ(near.goal_radius(), 1.1);
  for (int i = 0; i < 11; ++i) ASSERT_EQ(near.step(Action::forward).outcome, Outcome::running);
  EXPECT_EQ(near.step(Action::forward).outcome, Outcome::goal);  // y = 2.5 at 1.0 m
}

TEST(World, TimeoutAtTheStepCap) {
  WorldParams p = noiseless();
  p.max_steps = 5;
  World w(Maze::builtin("cross"), p, 1);
  for (int i = 0; i < 4; ++i) ASSERT_EQ(w.step(Action::turn_left).outcome, Outcome::running);
  const WorldStep s = w.step(Action::turn_left);
  EXPECT_EQ(s.outcome, Outcome::timeout);
  EXPECT_EQ(s.reward, -1.0);
  EXPECT_EQ(s.episode_step, 5);
  EXPECT_THROW(w.step(Action::forward), std::logic_error);
}

TEST(World, BadActionIsRejected) {
  World w(Maze::builtin("cross"));
  EXPECT_THROW(w.step(static_cast<Action>(3)), std::invalid_argument);
  EXPECT_THROW(w.step(static_cast<Action>(-1)), std::invalid_argument);
  EXPECT_EQ(w.last_step().episode_step, 0);  // nothing changed
}

TEST(World, SameSeedSameActionsSameObservations) {
  std::mt19937 pick(5);
  std::vector<Action> actions;
  for (int i = 0; i < 3000; ++i) actions.push_back(static_cast<Action>(pick() % 3));
  World a(Maze::builtin("labyrinth"), WorldParams{}, 42);
  World b(Maze::builtin("labyrinth"), WorldParams{}, 42);
  // b first runs another history, then is reseeded: it must match a fresh world.
  for (int i = 0; i < 50; ++i)
    if (b.step(Action::forward).outcome != Outcome::running) b.reset();
  b.reset(42);
  a.reset(42);
  int episodes = 0;
  for (Action act : actions) {
    const WorldStep sa = a.step(act);
    const WorldStep sb = b.step(act);
    expect_same(sa, sb);
    if (::testing::Test::HasFailure()) return;
    if (sa.outcome != Outcome::running) {
      expect_same(a.reset(), b.reset());
      ++episodes;
    }
  }
  EXPECT_GT(episodes, 10);  // the rollout crossed many resets and collisions
}

TEST(World, DifferentSeedsDrawDifferentNoise) {
  World a(cross_from({3.5, 0.0, kPi}), WorldParams{}, 1);
  World b(cross_from({3.5, 0.0, kPi}), WorldParams{}, 2);
  EXPECT_NE(a.last_step().scan.ranges[0], b.last_step().scan.ranges[0]);
  EXPECT_NE(a.step(Action::forward).odometry.dx, b.step(Action::forward).odometry.dx);
}

TEST(World, RangeNoiseHasTheSetSigmaAndSparesNoEchoRays) {
  WorldParams p = noiseless();
  p.range_noise_sigma = 0.05;
  World w(cross_from({3.5, 0.0, kPi}), p, 9);
  const int n = 4000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const WorldStep& s = w.reset();
    sum += s.scan.ranges[0];
    sum2 += s.scan.ranges[0] * s.scan.ranges[0];
    ASSERT_EQ(s.scan.ranges[8], 4.0);  // no echo stays exactly range_max
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.5, 4 * 0.05 / std::sqrt(double(n)));
  EXPECT_NEAR(sd, 0.05, 0.005);
}

TEST(World, OdometryNoiseFollowsTheMotionModel) {
  // A forward move of 0.5 m: the translation noise has variance a3 * 0.25 (+ a4 * 0, straight);
  // a quarter turn: the rotation noise has variance a1 * (pi/2)^2.
  WorldParams p = noiseless();
  p.odom_alpha1 = 0.01;
  p.odom_alpha3 = 0.0016;  // 4% of the distance, 1 sigma
  World w(cross_from({-3.5, 0.0, 0.0}), p, 4);
  const int n = 4000;
  double s = 0, s2 = 0, t = 0, t2 = 0;
  for (int i = 0; i < n; ++i) {
    w.reset();
    const double dx = w.step(Action::forward).odometry.dx;
    s += dx;
    s2 += dx * dx;
    const double dth = w.step(Action::turn_left).odometry.dtheta;
    t += dth;
    t2 += dth * dth;
  }
  const double m = s / n, sd = std::sqrt(s2 / n - m * m);
  EXPECT_NEAR(m, 0.5, 0.002);
  EXPECT_NEAR(sd, 0.04 * 0.5, 0.002);
  const double mt = t / n, sdt = std::sqrt(t2 / n - mt * mt);
  EXPECT_NEAR(mt, kPi / 2, 0.005);
  EXPECT_NEAR(sdt, 0.1 * kPi / 2, 0.01);
}

TEST(World, CollisionsAgreeWithGeometryOverARandomRun) {
  // 45-degree turns send the robot into corners and walls at every angle. Box2D decides; the
  // geometry must agree: a running robot never overlaps a wall or sits inside the contact skin,
  // and a collided one is at the wall (within the skin and Box2D's linear slop).
  WorldParams p = noiseless();
  p.turn_angle = kPi / 4;
  World w(Maze::builtin("labyrinth"), p, 3);
  std::mt19937 pick(8);
  int collisions = 0;
  for (int i = 0; i < 20000; ++i) {
    const WorldStep& s = w.step(static_cast<Action>(pick() % 3));
    const double c = w.maze().clearance(s.true_pose.x, s.true_pose.y);
    if (s.outcome == Outcome::collision) {
      ++collisions;
      ASSERT_LT(c, p.robot_radius + kContactSkin + 1e-4) << "step " << i;
      ASSERT_GT(c, p.robot_radius - 0.01) << "step " << i;  // stopped at, not through, the wall
    } else {
      ASSERT_GE(c, p.robot_radius + kContactSkin - 1e-4) << "step " << i;
    }
    if (s.outcome != Outcome::running) w.reset();
  }
  EXPECT_GT(collisions, 500);
}

// ---- large mazes: the static wall index must not change a bit --------------------------------

namespace {

// FNV-1a over the exact bytes of a rollout (as test_golden.cpp).
struct RolloutHash {
  std::uint64_t h = 14695981039346656037ULL;
  void add(double v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    for (std::size_t i = 0; i < sizeof v; ++i) {
      h ^= p[i];
      h *= 1099511628211ULL;
    }
  }
  void add(const WorldStep& s) {
    for (double r : s.scan.ranges) add(r);
    add(s.odometry.dx);
    add(s.odometry.dy);
    add(s.odometry.dtheta);
    add(s.reward);
    add(double(s.outcome));
    add(s.true_pose.x);
    add(s.true_pose.y);
    add(s.true_pose.theta);
    add(double(s.episode_step));
  }
};

// `steps` actions of a fixed linear congruential sequence (forward twice as often as each turn),
// a new episode after each one ends; returns the hash and counts the episodes.
std::uint64_t rollout_hash(World& w, int steps, int* episodes = nullptr) {
  RolloutHash h;
  h.add(w.reset(11));
  std::uint64_t lcg = 12345;
  int n = 0;
  for (int i = 0; i < steps; ++i) {
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    const int pick = static_cast<int>((lcg >> 33) % 4);
    h.add(w.step(pick == 0 ? Action::turn_left : pick == 1 ? Action::turn_right : Action::forward));
    if (w.episode_over()) {
      h.add(w.reset());
      ++n;
    }
  }
  if (episodes) *episodes = n;
  return h.h;
}

// Ranges as the World computed them before its wall index: b2World::RayCast over every wall
// fixture of one static body, keeping the closest hit.
struct Box2DReference : b2RayCastCallback {
  b2World world{b2Vec2(0.0f, 0.0f)};
  float fraction = 1.0f;
  bool hit = false;
  explicit Box2DReference(const Maze& m) {
    b2BodyDef def;
    b2Body* walls = world.CreateBody(&def);
    for (const Segment& s : m.walls()) {
      b2EdgeShape e;
      e.SetTwoSided(b2Vec2(float(s.a.x()), float(s.a.y())), b2Vec2(float(s.b.x()), float(s.b.y())));
      b2FixtureDef fd;
      fd.shape = &e;
      walls->CreateFixture(&fd);
    }
  }
  float ReportFixture(b2Fixture*, const b2Vec2&, const b2Vec2&, float f) override {
    hit = true;
    fraction = f;
    return f;
  }
  // The World's ray arithmetic, verbatim (world.cpp, Impl::cast and scan_into).
  std::vector<double> scan(const WorldParams& p, const Pose2D& pose) {
    const RayLayout l = ray_layout(p.n_rays, p.fov);
    const b2Vec2 from(float(pose.x), float(pose.y));
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    std::vector<double> out;
    for (int i = 0; i < p.n_rays; ++i) {
      const double a = l.angle_min + i * l.angle_increment;
      const double rc = std::cos(a), rs = std::sin(a);
      const double dx = c * rc - s * rs, dy = s * rc + c * rs;
      const float r = float(p.range_max);
      const b2Vec2 to(from.x + r * float(dx), from.y + r * float(dy));
      hit = false;
      fraction = 1.0f;
      world.RayCast(this, from, to);
      out.push_back(hit ? double(fraction) * p.range_max : p.range_max);
    }
    return out;
  }
};

}  // namespace

// Pinned with the code before the static wall index (a fresh b2World every episode, rays by
// b2World::RayCast): the index and the long-lived static body must give the same rollouts bit
// for bit, on mazes of hundreds and thousands of walls, at right angles and at 45 degrees.
TEST(WorldLarge, RolloutsOnLargeMazesAreThoseOfTheFreshWorldCode) {
  const Maze maze41 = gtsom_nav::testing::ascii_maze(20, 1);
  const Maze building = gtsom_nav::testing::building_map(60.0, 40.0, 1);
  ASSERT_GT(maze41.walls().size(), 500u);
  ASSERT_GT(building.walls().size(), 3000u);
  int episodes = 0;
  World a(maze41, WorldParams{}, 11);
  EXPECT_EQ(rollout_hash(a, 4000, &episodes), 0x43db3607dddf218fULL)
      << std::hex << "0x" << rollout_hash(a, 4000);
  EXPECT_GT(episodes, 100);
  WorldParams diag;
  diag.turn_angle = kPi / 4;  // into corners: two contacts at once, where order would show
  World b(maze41, diag, 11);
  EXPECT_EQ(rollout_hash(b, 4000), 0x907260a518b72b1cULL)
      << std::hex << "0x" << rollout_hash(b, 4000);
  World c(building, diag, 11);
  EXPECT_EQ(rollout_hash(c, 4000), 0xff6c6200ac5e210aULL)
      << std::hex << "0x" << rollout_hash(c, 4000);
}

// Property: at random poses (free space and inside walls alike) in three mazes, every range
// equals b2World::RayCast over all wall fixtures (the World's rays before its index), bit for bit.
TEST(WorldLarge, RangesEqualBox2DRayCastOverAllWalls) {
  std::mt19937_64 rng(21);
  for (const Maze& m :
       std::vector<Maze>{Maze::builtin("cross"), gtsom_nav::testing::ascii_maze(20, 2, 40),
                         gtsom_nav::testing::building_map(60.0, 40.0, 2)}) {
    WorldParams p = noiseless();
    p.n_rays = 61;
    p.range_max = 7.5;
    World w(m, p, 1);
    Box2DReference ref(m);
    const Bounds& b = m.bounds();
    std::uniform_real_distribution<double> ux(b.min_x - 1.0, b.max_x + 1.0),
        uy(b.min_y - 1.0, b.max_y + 1.0), ut(-kPi, kPi);
    int echoes = 0;
    for (int k = 0; k < 3000; ++k) {
      Pose2D pose{ux(rng), uy(rng), ut(rng)};
      if (k % 10 == 0) pose = m.starts()[k % m.starts().size()];  // exact grid points too
      if (k % 10 == 1) pose = {std::round(pose.x), std::round(pose.y), kPi / 2 * (k % 4)};
      const std::vector<double> got = w.cast_rays(pose).ranges;
      const std::vector<double> want = ref.scan(p, pose);
      for (int i = 0; i < p.n_rays; ++i) {
        ASSERT_EQ(got[i], want[i]) << m.name() << " pose (" << pose.x << ", " << pose.y << ", "
                                   << pose.theta << ") ray " << i;
        echoes += got[i] < p.range_max;
      }
    }
    EXPECT_GT(echoes, 3000 * p.n_rays / 4) << m.name();
  }
}

// The world keeps its walls across episodes now: a world that has run hundreds of episodes
// must continue exactly like a brand-new World given the same state (checkpoint), episode by
// episode, so that nothing of the Box2D history (broad-phase tree, contact lists, allocators)
// leaks into the physics.
TEST(WorldLarge, ALongLivedWorldEqualsAFreshWorldEveryEpisode) {
  const Maze maze = gtsom_nav::testing::ascii_maze(20, 3, 40);
  WorldParams p;
  p.turn_angle = kPi / 4;
  World a(maze, p, 5);
  std::mt19937 pick(9);
  for (int episode = 0; episode < 150; ++episode) {
    std::stringstream state;
    a.save(state);
    World fresh(maze, p, 77);
    fresh.load_state(state);
    expect_same(a.last_step(), fresh.last_step());
    while (!a.episode_over()) {
      const Action act = static_cast<Action>(pick() % 3);
      expect_same(a.step(act), fresh.step(act));
      if (::testing::Test::HasFailure()) return;
    }
    a.reset();
  }
}
