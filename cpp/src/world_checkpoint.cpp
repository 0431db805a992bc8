// World::save / load_state: the world's checkpoint (the dynamics: world.cpp).
#include <cmath>
#include <cstdint>
#include <istream>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "detail/binary_io.hpp"
#include "gtsom_nav/world.hpp"
#include "world_state.hpp"

namespace gtsom_nav {

namespace io = detail::io;

namespace {
constexpr const char* kWorldTag = "WORLD";
// 2: one frame (tag, version, length, payload, checksum over the whole frame).
// 3: the start index of the latest episode after the episode counter.
constexpr std::uint32_t kWorldVersion = 3;
}  // namespace

void World::save(std::ostream& os) const {
  if (!episode_over() && last_step().episode_step != 0) {
    throw std::logic_error(
        "World.save: only between episodes or at an episode's start (the Box2D state within an "
        "episode is not part of the checkpoint)");
  }
  std::ostringstream out(std::ios::binary);
  save_payload(state(), out);
  io::write_frame(os, kWorldTag, kWorldVersion, out.str());
  if (!os) throw std::runtime_error("World.save: write failed");
}

void World::save_payload(const State& m, std::ostream& os) {
  std::ostringstream gen;  // the standard library's exact text form of the engine state
  gen << m.rng << ' ' << m.normal;
  io::write_string(os, gen.str());
  io::write_pod<std::int64_t>(os, m.episodes);
  io::write_pod<std::int32_t>(os, m.start_index);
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
  const WorldStep& now = last_step();
  std::istringstream is(io::read_frame(stream, kWorldTag, kWorldVersion), std::ios::binary);
  std::mt19937_64 rng;
  std::normal_distribution<double> normal{0.0, 1.0};
  io::read_text_state(is, "WORLD generator", rng, normal);
  const auto episodes = io::read_pod<std::int64_t>(is, "episodes");
  // An index into the starts of the maze the state was saved in: Agent::set_maze moves a
  // world's state into another maze's world, so it is not checked against this maze's.
  const auto start_index = io::read_pod<std::int32_t>(is, "start index");
  if (start_index < 0) {
    throw std::runtime_error("WORLD checkpoint corrupt: start index " +
                             std::to_string(start_index));
  }
  const bool over = io::read_bool(is, "over");
  WorldStep last;
  last.true_pose = io::read_pose<Pose2D>(is, "pose");
  last.scan = now.scan;
  last.scan.ranges = io::read_vector<double>(is, "scan", 1u << 16);
  if (last.scan.ranges.size() != now.scan.ranges.size()) {
    throw std::runtime_error("WORLD checkpoint has " + std::to_string(last.scan.ranges.size()) +
                             " rays; this world has " + std::to_string(now.scan.ranges.size()));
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
  set_state({rng, normal, episodes, start_index, over, std::move(last)});
} catch (const std::logic_error& e) {
  io::corrupt(std::string(kWorldTag) + ": " + e.what());
}

}  // namespace gtsom_nav
