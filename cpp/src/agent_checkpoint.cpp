// Agent::save / checkpoint_tag / load: the agent's checkpoint, its components' frames inside
// its own (the dynamics: agent.cpp).
#include <istream>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "agent_parts.hpp"
#include "detail/binary_io.hpp"
#include "gtsom_nav/agent.hpp"

namespace gtsom_nav {

namespace {
constexpr const char* kAgentTag = "AGENT";
namespace io = detail::io;
// 2: one frame (tag, version, length, payload, checksum over the whole frame); the payload
// holds the components' own frames.
// 3: the maze's content hash after its name (a maze is identified by its walls, starts and
// goal, not its name).
// 4: the units' priors from set_maze(new_place) after the learner.
// 5: each episode record's start index after its episode index.
constexpr std::uint32_t kAgentVersion = 5;

void write_record(std::ostream& os, const EpisodeRecord& r) {
  io::write_pod<std::int64_t>(os, r.episode);
  io::write_pod<std::int32_t>(os, r.start_index);
  io::write_pod(os, r.total_reward);
  io::write_pod<std::int32_t>(os, r.steps);
  io::write_pod<std::int32_t>(os, static_cast<std::int32_t>(r.outcome));
  io::write_pod<std::int32_t>(os, r.n_units);
  io::write_pod<std::int32_t>(os, r.n_groups);
  io::write_pod<std::int32_t>(os, r.n_states);
  io::write_pod(os, r.ate);
  io::write_pod(os, r.final_position_error);
}

EpisodeRecord read_record(std::istream& is) {
  EpisodeRecord r;
  r.episode = io::read_pod<std::int64_t>(is, "episode record");
  // An index into the starts of the maze the episode ran in (set_maze may have changed it
  // since), or -1 (begun from outside).
  r.start_index = io::read_pod<std::int32_t>(is, "episode record");
  if (r.start_index < -1)
    throw std::runtime_error("AGENT checkpoint corrupt: start index " +
                             std::to_string(r.start_index));
  r.total_reward = io::read_pod<double>(is, "episode record");
  r.steps = io::read_pod<std::int32_t>(is, "episode record");
  const auto outcome = io::read_pod<std::int32_t>(is, "episode record");
  if (outcome < 1 || outcome > 3) throw std::runtime_error("AGENT checkpoint corrupt: outcome");
  r.outcome = static_cast<Outcome>(outcome);
  r.n_units = io::read_pod<std::int32_t>(is, "episode record");
  r.n_groups = io::read_pod<std::int32_t>(is, "episode record");
  r.n_states = io::read_pod<std::int32_t>(is, "episode record");
  r.ate = io::read_pod<double>(is, "episode record");
  r.final_position_error = io::read_pod<double>(is, "episode record");
  return r;
}
}  // namespace

void Agent::save(std::ostream& stream, const std::string& tag) const {
  const Parts m = parts();
  if (m.in_episode) throw std::logic_error("Agent.save: only between episodes");
  std::ostringstream os(std::ios::binary);
  io::write_string(os, tag);
  io::write_string(os, m.world.maze().name());
  io::write_pod<std::uint64_t>(os, m.world.maze().content_hash());
  io::write_pod<std::uint64_t>(os, m.params.seed);
  io::write_pod<std::int64_t>(os, m.total_steps);
  io::write_pod<std::uint64_t>(os, m.history.size());
  for (const EpisodeRecord& r : m.history) write_record(os, r);
  m.world.save(os);
  m.gtsom.save(os);
  m.mapper.save(os);
  m.space->save(os);
  m.learner.save(os);
  io::write_pod<std::uint64_t>(os, m.moved_priors.size());
  for (const auto& [unit, values] : m.moved_priors) {
    io::write_pod<std::int64_t>(os, unit);
    io::write_vector(os, values);
  }
  io::write_frame(stream, kAgentTag, kAgentVersion, os.str());
  if (!stream) throw std::runtime_error("Agent.save: write failed");
}

std::string Agent::checkpoint_tag(std::istream& stream) {
  std::istringstream is(io::read_frame(stream, kAgentTag, kAgentVersion), std::ios::binary);
  return io::read_string(is, "tag");
}

Agent Agent::load(Maze maze, AgentParams params, std::istream& stream,
                  const std::string& expected_tag) {
  std::istringstream is(io::read_frame(stream, kAgentTag, kAgentVersion), std::ios::binary);
  const std::string tag = io::read_string(is, "tag");
  if (tag != expected_tag) {
    throw std::runtime_error("checkpoint was written for another configuration (tag '" +
                             io::quoted(tag) + "', expected '" + io::quoted(expected_tag) + "')");
  }
  const std::string maze_name = io::read_string(is, "maze name");
  const auto maze_hash = io::read_pod<std::uint64_t>(is, "maze content hash");
  if (maze_hash != maze.content_hash()) {
    const bool same_name = maze_name == maze.name();
    throw std::runtime_error(
        "checkpoint is of maze '" + io::quoted(maze_name) + "' (content hash " +
        io::hex(maze_hash) + "), not of this maze '" + io::quoted(maze.name()) + "' (" +
        io::hex(maze.content_hash()) + ")" +
        (same_name ? ": same name, but its walls, starts or goal differ" : ""));
  }
  const auto seed = io::read_pod<std::uint64_t>(is, "seed");
  if (seed != params.seed) {
    throw std::runtime_error("checkpoint has seed " + std::to_string(seed) + ", not " +
                             std::to_string(params.seed));
  }
  Agent agent(std::move(maze), std::move(params));
  const Parts m = agent.parts();
  m.total_steps = io::read_pod<std::int64_t>(is, "total steps");
  const auto n_records = io::read_pod<std::uint64_t>(is, "episode count");
  if (n_records > (std::uint64_t{1} << 32)) throw std::runtime_error("AGENT checkpoint corrupt");
  m.history.clear();
  for (std::uint64_t e = 0; e < n_records; ++e) m.history.push_back(read_record(is));
  m.world.load_state(is);
  Gtsom gtsom = Gtsom::load(is);
  const int want = m.params.gtsom_input.input_dim(m.params.world.n_rays);
  if (gtsom.input_dim() != want) {
    throw std::runtime_error("checkpoint network has " + std::to_string(gtsom.input_dim()) +
                             " inputs; these params feed it " + std::to_string(want) + " (" +
                             std::to_string(m.params.world.n_rays) + " rays, gtsom_input.sectors " +
                             std::to_string(m.params.gtsom_input.sectors) + ")");
  }
  m.gtsom = std::move(gtsom);
  m.mapper = GridMapper::load(is);
  m.space = load_state_space(is);
  m.learner = QLearner::load(is);
  const auto n_priors = io::read_pod<std::uint64_t>(is, "unit priors");
  if (n_priors > (std::uint64_t{1} << 32)) throw std::runtime_error("AGENT checkpoint corrupt");
  for (std::uint64_t k = 0; k < n_priors; ++k) {
    const auto unit = io::read_pod<std::int64_t>(is, "unit prior");
    std::vector<double> values = io::read_vector<double>(is, "unit prior", 1u << 10);
    if (unit < 0 || values.size() != static_cast<std::size_t>(m.params.q_learning.n_actions) ||
        !m.moved_priors.emplace(static_cast<UnitId>(unit), std::move(values)).second) {
      throw std::runtime_error("AGENT checkpoint corrupt: unit prior " + std::to_string(k));
    }
  }
  io::expect_end(is, kAgentTag);
  return agent;
}

}  // namespace gtsom_nav
