// The checkpoint frame (detail/binary_io.hpp) of every component: a single flipped bit
// anywhere in a blob (tag, version, length, payload or checksum) is refused with a
// std::runtime_error, and an intact blob loads.
#include <gtest/gtest.h>

#include <functional>
#include <sstream>
#include <string>

#include "gtsom_nav/agent.hpp"
#include "gtsom_nav/grid_mapper.hpp"
#include "gtsom_nav/gtsom.hpp"
#include "gtsom_nav/q_learner.hpp"
#include "gtsom_nav/state_space.hpp"
#include "gtsom_nav/world.hpp"

namespace gtsom_nav {
namespace {

using Loader = std::function<void(std::istream&)>;

// Flips one bit of every byte among the first 96 and the last 16 (the framing and the
// checksum), and of every `stride`-th byte between; each altered blob must be refused.
void expect_every_flip_refused(const std::string& blob, const Loader& load,
                               std::size_t stride = 1) {
  {
    std::istringstream ok(blob);
    ASSERT_NO_THROW(load(ok));
  }
  for (std::size_t i = 0; i < blob.size(); ++i) {
    const bool edge = i < 96 || i + 16 >= blob.size();
    if (!edge && i % stride != 0) continue;
    std::string bad = blob;
    bad[i] = static_cast<char>(bad[i] ^ (1 << (i % 8)));
    std::istringstream is(bad);
    EXPECT_THROW(load(is), std::runtime_error) << "byte " << i << " of " << blob.size();
  }
}

template <class T>
std::string bytes_of(const T& x) {
  std::ostringstream os;
  x.save(os);
  return os.str();
}

TEST(CheckpointFrames, GtsomRefusesEveryFlippedBit) {
  Gtsom g(4);
  for (int i = 0; i < 50; ++i) {
    Eigen::VectorXd x(4);
    x << 0.1 * (i % 7), 0.2, 0.05 * (i % 3), 0.9;
    g.step(x);
  }
  expect_every_flip_refused(bytes_of(g), [](std::istream& is) { (void)Gtsom::load(is); });
}

TEST(CheckpointFrames, QLearnerRefusesEveryFlippedBit) {
  QLearner q({}, 5);
  for (StateId s = 0; s < 6; ++s) q.add_state(s);
  for (StateId s = 0; s < 6; ++s) {
    q.act(s);
    q.observe_reward(-1.0);
  }
  expect_every_flip_refused(bytes_of(q), [](std::istream& is) { (void)QLearner::load(is); });
}

TEST(CheckpointFrames, StateSpacesRefuseEveryFlippedBit) {
  for (StateSpaceKind kind : {StateSpaceKind::gtsom, StateSpaceKind::grid}) {
    StateSpaceParams p;
    p.kind = kind;
    auto space = make_state_space(p);
    for (int i = 0; i < 20; ++i) space->identify({i % 3, Pose2D{0.3 * i, 0.1 * i, 0.2 * i}, {}});
    expect_every_flip_refused(bytes_of(*space),
                              [](std::istream& is) { (void)load_state_space(is); });
  }
}

TEST(CheckpointFrames, WorldRefusesEveryFlippedBit) {
  World w(Maze::builtin("cross"), WorldParams{}, 3);
  w.reset();
  for (int i = 0; i < 5; ++i) w.step(Action::turn_left);
  w.reset();
  const std::string blob = bytes_of(w);
  World target(Maze::builtin("cross"), WorldParams{}, 4);  // a refused load changes nothing
  expect_every_flip_refused(blob, [&](std::istream& is) { target.load_state(is); });
}

TEST(CheckpointFrames, GridMapperRefusesEveryFlippedBit) {
  GridMapperParams p;
  p.mode = LocalizationMode::icp_slam;
  p.initial_half_extent = 1.0;
  GridMapper m(p, 1);
  RangeScan s;
  s.angle_min = -3.14159265358979323846;
  s.angle_increment = 2.0 * 3.14159265358979323846 / 16;
  s.ranges.assign(16, 0.8);
  m.reset_episode(Pose2D{}, &s);
  for (int i = 0; i < 10; ++i) m.update(s, Odometry{0.01, 0.0, 0.0});
  expect_every_flip_refused(bytes_of(m), [](std::istream& is) { (void)GridMapper::load(is); }, 7);
}

TEST(CheckpointFrames, AgentRefusesEveryFlippedBit) {
  AgentParams p;
  p.seed = 2;
  p.mapper.mode = LocalizationMode::odometry;
  p.mapper.initial_half_extent = 1.0;
  p.world.max_steps = 20;
  Agent a(Maze::builtin("cross"), p);
  a.run(2);
  std::ostringstream os;
  a.save(os, "tag");
  expect_every_flip_refused(
      os.str(), [&](std::istream& is) { (void)Agent::load(Maze::builtin("cross"), p, is, "tag"); },
      997);
}

// Regression: Agent::load checked the maze by name only, so a maze whose goal moved under the
// same name was accepted.
TEST(CheckpointFrames, AgentRefusesAMazeWhoseContentDiffersUnderTheSameName) {
  AgentParams p;
  p.seed = 2;
  p.mapper.mode = LocalizationMode::odometry;
  p.world.max_steps = 20;
  const Maze cross = Maze::builtin("cross");
  Agent a(cross, p);
  a.run(1);
  std::ostringstream os;
  a.save(os, "tag");
  Goal moved = cross.goal();
  moved.y -= 0.25;
  const Maze same_name(cross.walls(), cross.starts(), moved, cross.name());
  std::istringstream is(os.str());
  try {
    (void)Agent::load(same_name, p, is, "tag");
    ADD_FAILURE() << "a moved goal was accepted";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("walls, starts or goal differ"), std::string::npos) << msg;
  }
  const Maze renamed(cross.walls(), cross.starts(), cross.goal(), "renamed");
  std::istringstream again(os.str());
  EXPECT_NO_THROW((void)Agent::load(renamed, p, again, "tag"));
}

}  // namespace
}  // namespace gtsom_nav
