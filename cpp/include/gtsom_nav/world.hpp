#pragma once
/// \file world.hpp
/// The execution level (docs/design.md §1, §6): a circular robot among the walls of a Maze,
/// simulated with Box2D 2.4, with range sensors, noisy odometry and the task's rewards. Forward
/// drives the robot forward_step along its heading in `substeps` Box2D steps and stops at the
/// first wall contact (collision) or inside the goal radius (goal); a turn changes the heading
/// by exactly turn_angle. n_rays rays read the closest wall (Box2D's ray casts, through a grid of
/// the walls) plus Gaussian noise; odometry follows the standard odometry motion model. Every
/// draw comes from one seeded std::mt19937_64: the same seed and actions give the same
/// observations, bit for bit. Box2D computes in single precision (mazes within kMaxCoordinate).
/// The model in full: docs/notes/core.md §4.

#include <cstdint>
#include <iosfwd>
#include <memory>

#include "gtsom_nav/maze.hpp"
#include "gtsom_nav/types.hpp"

namespace gtsom_nav {

/// The three actions of the paper (section 4).
enum class Action : int {
  turn_left = 0,   ///< turn turn_angle counter-clockwise in place
  turn_right = 1,  ///< turn turn_angle clockwise in place
  forward = 2,     ///< drive forward_step along the heading
};

/// How a step left the episode.
enum class Outcome : int {
  running = 0,    ///< the episode goes on
  goal = 1,       ///< the robot reached the goal: episode over
  collision = 2,  ///< the robot touched a wall: episode over
  timeout = 3,    ///< max_steps reached without goal or collision: episode over (truncated)
};

/// Every parameter of the world, with the defaults of docs/design.md §6. Units in each comment.
struct WorldParams {
  // ---- robot and motion
  /// Robot radius, metres, in [0.001, 100].
  double robot_radius = kDefaultRobotRadius;
  /// Robot mass, kg, in [1e-6, 1e6]. Only matters in contacts: the base is velocity-controlled.
  double robot_mass = 10.0;
  /// Distance of one Forward action, metres, in [0.0001, 100]. A macro-action: docs/notes.md §8.
  double forward_step = 0.50;
  /// Heading change of one turn, radians, in (0, pi]. The paper: 90 degrees.
  double turn_angle = 1.57079632679489661923;
  /// Speed of a forward move, metres per second, in [0.001, 1000]; sets Box2D's time step.
  double forward_speed = 0.5;
  /// Box2D steps per forward move, in [1, 10000]. forward_step / substeps must not exceed 2 m
  /// (Box2D's b2_maxTranslation per step). The default 2 moves 0.25 m per Box2D step: more than the
  /// robot's radius, which Box2D's continuous collision (time of impact against static walls)
  /// handles; each extra sub-step costs ~0.7 us, and the goal test runs after each one.
  int substeps = 2;
  /// Box2D velocity-constraint iterations per step, in [1, 1000].
  int velocity_iterations = 8;
  /// Box2D position-constraint iterations per step, in [1, 1000].
  int position_iterations = 3;

  // ---- range sensors
  /// Number of rays (>= 1, <= 4096).
  int n_rays = 16;
  /// Field of view of the rays, radians, in (0, 2 pi]; centred on the heading.
  double fov = 6.28318530717958647692;
  /// Sensor range, metres, in [0.001, 10000]. A ray with no echo reads exactly this.
  double range_max = 4.0;
  /// Standard deviation of the Gaussian range noise, metres, in [0, 10000].
  double range_noise_sigma = 0.01;

  // ---- odometry noise (standard odometry motion model, docs/notes/core.md §4; variances).
  // The defaults give ~2% (1 sigma) on distance and on turn angle, and 0.01 rad of heading per
  // 0.5 m move: docs/notes.md §8 found ~2% drift learnable and ~5% not.
  /// Rotation noise from rotation, rad² per rad² (>= 0).
  double odom_alpha1 = 0.0004;
  /// Rotation noise from translation, rad² per m² (>= 0).
  double odom_alpha2 = 0.0004;
  /// Translation noise from translation, m² per m² (>= 0): 0.0004 is 2% (1 sigma).
  double odom_alpha3 = 0.0004;
  /// Translation noise from rotation, m² per rad² (>= 0).
  double odom_alpha4 = 0.0001;

  // ---- task (docs/design.md §6). Terminal rewards replace the step's move or turn reward.
  /// Reward of a Forward action that neither collides nor reaches the goal (finite).
  double move_reward = -1.0;
  /// Reward of a turn (finite). docs/notes.md §8: free turns made the agent spin in place.
  double turn_reward = -1.0;
  /// Reward of the step that collides (finite).
  double collision_reward = -100.0;
  /// Reward of the step that reaches the goal (finite).
  double goal_reward = 100.0;
  /// Goal recognition radius, metres, in [0, 10000]; 0 uses the maze's goal radius (0.3 m for
  /// every built-in).
  double goal_radius = 0.0;
  /// Steps per episode (>= 1); the step that reaches it ends the episode as Timeout.
  int max_steps = 500;

  /// Throws std::invalid_argument naming the first bad field and its value.
  void validate() const;

  /// The struct's name, for messages ("WorldParams.<field> must be ...").
  static constexpr const char* kName = "WorldParams";
  /// Calls f(name, &WorldParams::field) for every field, in one order: the checkpoint's layout,
  /// validate()'s messages and the Python properties follow it (every field listed: checked
  /// at compile time where the list is used).
  template <class F>
  static constexpr void for_each_field(F&& f) {
    f("robot_radius", &WorldParams::robot_radius);
    f("robot_mass", &WorldParams::robot_mass);
    f("forward_step", &WorldParams::forward_step);
    f("turn_angle", &WorldParams::turn_angle);
    f("forward_speed", &WorldParams::forward_speed);
    f("substeps", &WorldParams::substeps);
    f("velocity_iterations", &WorldParams::velocity_iterations);
    f("position_iterations", &WorldParams::position_iterations);
    f("n_rays", &WorldParams::n_rays);
    f("fov", &WorldParams::fov);
    f("range_max", &WorldParams::range_max);
    f("range_noise_sigma", &WorldParams::range_noise_sigma);
    f("odom_alpha1", &WorldParams::odom_alpha1);
    f("odom_alpha2", &WorldParams::odom_alpha2);
    f("odom_alpha3", &WorldParams::odom_alpha3);
    f("odom_alpha4", &WorldParams::odom_alpha4);
    f("move_reward", &WorldParams::move_reward);
    f("turn_reward", &WorldParams::turn_reward);
    f("collision_reward", &WorldParams::collision_reward);
    f("goal_reward", &WorldParams::goal_reward);
    f("goal_radius", &WorldParams::goal_radius);
    f("max_steps", &WorldParams::max_steps);
  }
};

/// What one reset or step observed.
struct WorldStep {
  RangeScan scan;                      ///< ranges at the pose after the step, metres
  Odometry odometry;                   ///< noisy increment since the previous step (0 at reset)
  double reward = 0.0;                 ///< reward of this step (0 at reset)
  Outcome outcome = Outcome::running;  ///< Running, or how the episode ended
  Pose2D true_pose;                    ///< ground truth after the step, for evaluation only
  int episode_step = 0;                ///< steps since the reset (0 at reset, 1 after one step)
};

/// Where the rays of a sensor point, relative to the heading.
struct RayLayout {
  double angle_min = 0.0;        ///< radians, relative to the heading
  double angle_increment = 0.0;  ///< radians
};
/// The ray layout of WorldParams: ray i points at angle_min + i * angle_increment from the
/// heading. Over a full circle (fov = 2 pi) angle_min = -pi and angle_increment = 2 pi / n (16
/// rays: ray 8 straight ahead, ray 0 straight back, ray 12 left); over a smaller fov, angle_min
/// = -fov / 2 and angle_increment = fov / (n - 1) (both ends included).
RayLayout ray_layout(int n_rays, double fov);

/// The maze world. Not copyable (it owns a b2World); movable (a moved-from World may only be
/// destroyed or assigned to). Not thread-safe, cast_rays included: use one World per thread.
class World {
 public:
  /// Builds the Box2D world and leaves it as reset(seed) does: the robot at a start drawn
  /// from the generator, ready to step. Throws std::invalid_argument when the params are bad,
  /// or when the maze is not navigable for params.robot_radius (a start too close to a wall,
  /// a start already within the goal radius, a goal unreachable from some start).
  World(Maze maze, WorldParams params = {}, std::uint64_t seed = kDefaultSeed);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Start a new episode at a start chosen uniformly at random by the world's generator.
  /// Returns the scan at the start, a zero odometry, reward 0 and Outcome::running.
  /// The returned reference is last_step(): valid, and overwritten, until the next reset or
  /// step (copy it to keep it; returning a reference spares an allocation per step).
  const WorldStep& reset();
  /// Reseed the generator with seed and restart the episode counter, then reset().
  const WorldStep& reset(std::uint64_t seed);
  /// Start a new episode at maze().starts()[start_index] instead of a random start: no draw
  /// from the generator for the start (the noise of the episode still comes from it). For
  /// evaluation episodes that cover every start in turn (evaluation.hpp). Throws
  /// std::out_of_range for an index outside [0, starts().size()). Returns as reset().
  const WorldStep& reset_at(int start_index);
  /// Reseed the generator (range and odometry noise, start draws) with seed, and nothing else:
  /// the robot, the episode and the episode counter stay. Evaluation episodes take their noise
  /// from a seed of their own this way (evaluation.hpp).
  void reseed(std::uint64_t seed);
  /// Apply one action; returns last_step() (see reset()). Throws std::logic_error when the
  /// episode is over (call reset()), and std::invalid_argument for an action outside the enum.
  const WorldStep& step(Action action);

  /// Ground-truth pose of the robot (metres, radians in (-pi, pi]); for evaluation only.
  Pose2D true_pose() const;
  /// The latest observation (of the last reset or step).
  const WorldStep& last_step() const;
  /// True once the episode has ended (Goal, Collision, Timeout) until the next reset.
  bool episode_over() const;
  /// Noise-free scan from an arbitrary pose (no random draw, nothing moves): for tests and for
  /// building reference maps. Throws std::invalid_argument for a non-finite pose or one beyond
  /// kMaxCoordinate.
  RangeScan cast_rays(const Pose2D& pose) const;
  /// The goal radius in force, metres: params().goal_radius, or the maze's when that is 0.
  double goal_radius() const;
  /// Episodes begun (resets) since construction or the last reset(seed), counting that one.
  std::int64_t episodes() const;
  /// The index into maze().starts() the current episode began at (the last one, between
  /// episodes): the one reset() drew, or reset_at()'s. Reading it draws nothing. After
  /// load_state, the saved world's (which Agent::set_maze takes from another maze's world,
  /// until the next reset).
  int start_index() const;

  /// The maze the world was built from.
  const Maze& maze() const;
  /// The (validated) parameters in force.
  const WorldParams& params() const;

  /// Write the world's state (generator, episode counter, start index, latest observation)
  /// exactly, in a versioned binary format. Only between episodes or at an episode's start: throws
  /// std::logic_error mid-episode. The maze and params are not written (the owner has them).
  void save(std::ostream& os) const;
  /// Restore a state written by save() into this world (same maze and params): it then
  /// continues bit for bit like the saved one. Throws std::runtime_error on a wrong or
  /// corrupt stream, and then changes nothing.
  void load_state(std::istream& is);

 private:
  struct Impl;
  struct State;             // what a checkpoint holds (cpp/src/world_state.hpp)
  State state() const;      // a copy of it
  void set_state(State s);  // puts it back, the robot where it says
  static void save_payload(const State& s, std::ostream& os);  // the checkpoint's payload
  std::unique_ptr<Impl> impl_;
};

}  // namespace gtsom_nav
