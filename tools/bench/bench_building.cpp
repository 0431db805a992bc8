// The agent on a real building: the `faculty` preset (181 rays over 180 deg to 20 m, 0.1 m
// cells, the "working" agent) at steps per second, and what each stage of a step costs.
//
// Usage: bench_building MAZE_FILE [episodes] [seed] [mode] [every] [icp_decimation]
//   MAZE_FILE: written by tools/bench/export_maze.py (the C++ side cannot read a ROS map):
//     python tools/bench/export_maze.py faculty /tmp/faculty.maze
//   mode: a mapper mode (default scan_to_map, the preset's); every: print the per-step cost of
//   every this many episodes (default 10).
//
// Two runs of the same agent, same seed:
//  1. Agent::run, timed whole (thread CPU time, and wall time): the steps/s a user gets.
//  2. The same loop written out here from the Agent's parts (World, Gtsom, GridMapper,
//     StateSpace, QLearner, in the order of Agent::step), each call timed. It must take the
//     same steps as run 1 (checked: the benchmark says so, and fails if not), so its stage
//     costs are the Agent's. The mapper's update is split into map insertion and the rest
//     (scan matching and its reference) by a second mapper in ground_truth mode fed the same
//     scans at the true poses: its update is an insertion and nothing else.
// The params are the `faculty` preset's, written out below: the fields where it differs from
// the structs' defaults (python: Config.preset("faculty") against Config.builtin()).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gtsom_nav/agent.hpp"
#include "gtsom_nav/scan_reduction.hpp"

namespace {

using namespace gtsom_nav;
using Clock = std::chrono::steady_clock;

double read_hex(std::istream& is) {
  std::string s;
  is >> s;
  return std::strtod(s.c_str(), nullptr);
}

Maze read_maze(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::string key, name, hash;
  f >> key >> name >> key >> hash;
  Goal goal;
  f >> key;
  goal.x = read_hex(f);
  goal.y = read_hex(f);
  goal.radius = read_hex(f);
  std::size_t n = 0;
  f >> key >> n;
  std::vector<Pose2D> starts(n);
  for (auto& s : starts) {
    s.x = read_hex(f);
    s.y = read_hex(f);
    s.theta = read_hex(f);
  }
  f >> key >> n;
  std::vector<Segment> walls(n);
  for (auto& w : walls) {
    w.a.x() = read_hex(f);
    w.a.y() = read_hex(f);
    w.b.x() = read_hex(f);
    w.b.y() = read_hex(f);
  }
  if (!f) throw std::runtime_error(path + ": truncated");
  Maze maze(std::move(walls), std::move(starts), goal, name);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(maze.content_hash()));
  if (hash != buf) throw std::runtime_error(path + ": content hash differs from the exporter's");
  return maze;
}

AgentParams faculty_params(std::uint64_t seed, LocalizationMode mode) {
  AgentParams p;
  p.seed = seed;
  p.world.n_rays = 181;
  p.world.fov = 3.141592653589793;
  p.world.range_max = 20.0;
  p.world.max_steps = 1500;
  p.mapper.resolution = 0.10;
  p.mapper.icp_decimation = 3;
  p.mapper.mode = mode;
  p.state_space.anchor = AnchorMode::position_heading;
  p.state_space.inherit_values = true;
  p.state_space.inherit_radius = 0.6;
  p.state_space.inherit_scope = InheritScope::same_group;
  p.state_space.unit_prior = true;
  p.state_space.share_in_group = true;
  p.q_learning.random_action_margin = 50.0;
  p.exploration.frontier_bonus = 30.0;
  p.gtsom_input.sectors = 16;
  p.gtsom_input.clip_range = 8.0;
  return p;
}

enum Stage { kAct, kWorld, kGtsom, kMatch, kInsert, kFrontier, kGroup, kIdentify, kLearn, kStages };
const char* kStageNames[kStages] = {"action choice",  "world (rays)",         "GTSOM",
                                    "scan matching",  "map insertion",        "frontier bonus",
                                    "winner's group", "state identification", "learning"};

// Time on this thread's CPU clock: on a machine shared with other work, wall time counts the
// waits for a core too (the machine here often runs several times more jobs than cores).
double cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

struct Timer {
  double t = cpu_us();
  double lap() {
    const double now = cpu_us();
    const double us = now - t;
    t = now;
    return us;
  }
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(
        stderr,
        "usage: bench_building MAZE_FILE [episodes] [seed] [mode] [every] [icp_decimation]\n");
    return 2;
  }
  const Maze maze = read_maze(argv[1]);
  const int episodes = argc > 2 ? std::atoi(argv[2]) : 8;
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 5;
  const LocalizationMode mode =
      argc > 4 ? localization_mode_from_string(argv[4]) : LocalizationMode::scan_to_map;
  const int every = argc > 5 ? std::max(1, std::atoi(argv[5])) : 10;
  AgentParams params = faculty_params(seed, mode);
  if (argc > 6) params.mapper.icp_decimation = static_cast<unsigned>(std::atoi(argv[6]));

  // ---- 1. the Agent, timed whole -----------------------------------------------------------
  std::vector<EpisodeRecord> records;
  double agent_s = 0.0, agent_cpu_s = 0.0, build_cpu_s = 0.0;
  std::int64_t agent_steps = 0;
  {
    const auto t0 = Clock::now();
    const double c0 = cpu_us();
    Agent agent(maze, params);
    const double c1 = cpu_us();
    records = agent.run(episodes);
    agent_cpu_s = 1e-6 * (cpu_us() - c1);
    build_cpu_s = 1e-6 * (c1 - c0);
    agent_s = std::chrono::duration<double>(Clock::now() - t0).count();
    agent_steps = agent.total_steps();
  }
  std::vector<double> ates;
  int goals = 0;
  for (const auto& r : records) {
    if (std::isfinite(r.ate)) ates.push_back(r.ate);
    goals += r.outcome == Outcome::goal;
  }
  std::printf(
      "faculty, mapper %s (icp_decimation %u), seed %llu, %d episodes, %lld steps, %d goals\n",
      to_string(mode).c_str(), params.mapper.icp_decimation, static_cast<unsigned long long>(seed),
      episodes, static_cast<long long>(agent_steps), goals);
  std::printf(
      "Agent::run, CPU time: %.0f steps/s, %.1f us/step (the Agent's construction: %.3f s)\n",
      static_cast<double>(agent_steps) / agent_cpu_s,
      1e6 * agent_cpu_s / static_cast<double>(agent_steps), build_cpu_s);
  std::printf("Agent::run, wall time with construction: %.2f s, %.0f steps/s\n", agent_s,
              static_cast<double>(agent_steps) / agent_s);
  std::printf("episode ATE: median %.4f m, 95th percentile %.4f m, max %.4f m\n",
              quantile(ates, 0.5), quantile(ates, 0.95), quantile(ates, 1.0));

  // ---- 2. the same loop from the parts, each stage timed --------------------------------------
  World world(maze, params.world, component_seed(seed, 1));
  Gtsom gtsom(params.gtsom_input.input_dim(params.world.n_rays), params.gtsom);
  GridMapper mapper(params.mapper, component_seed(seed, 2));
  GridMapperParams gt_params = params.mapper;
  gt_params.mode = LocalizationMode::ground_truth;
  const bool split = mode != LocalizationMode::ground_truth;
  GridMapper shadow(gt_params, 0);  // insertion only, at the true poses
  std::unique_ptr<StateSpace> space = make_state_space(params.state_space);
  QLearner learner(params.q_learning, component_seed(seed, 3));
  std::vector<double> inputs(static_cast<std::size_t>(params.gtsom_input.input_dim(181)));
  const double clip = params.gtsom_input.clip_range;
  const bool want_group = needs_winner_group(params.state_space);
  StateQuery query;
  StateObservation obs;
  double total[kStages] = {};
  std::int64_t steps = 0;
  // Per episode: the winner's group size and the echoes (rays shorter than range_max), summed.
  double group_sum = 0.0, range_sum = 0.0;
  std::int64_t echoes = 0;
  // Windows of episodes around the first and the last printed one (single episodes are short
  // and noisy): their steps and CPU time.
  const int window = std::max(1, std::min(10, episodes / 4));
  double win_us[2] = {}, win_steps[2] = {}, win_acc[2][kStages] = {};
  bool same = true;

  // observe(): GTSOM, mapper, the frontier bonus, state identification (Agent::Impl::observe
  // without unit priors, which act only after a move).
  double bonus = 0.0;
  auto observe = [&](const WorldStep& ws, bool start, double* acc) {
    for (double r : ws.scan.ranges) {
      if (r < ws.scan.range_max) {
        range_sum += r;
        ++echoes;
      }
    }
    Timer t;
    reduce_ranges(ws.scan.ranges.data(), static_cast<int>(ws.scan.ranges.size()),
                  params.gtsom_input.sectors, clip, inputs.data());
    const GtsomStep g = gtsom.step(inputs.data());
    acc[kGtsom] += t.lap();
    for (UnitId unit : g.removed) learner.remove_states(space->remove_unit(unit));
    acc[kIdentify] += t.lap();
    if (start) {
      mapper.reset_episode(ws.true_pose, &ws.scan);
      acc[kMatch] += t.lap();
      if (split) shadow.reset_episode(ws.true_pose, &ws.scan);
      acc[kInsert] += t.lap();
    } else {
      const double r = params.exploration.frontier_radius;
      const Pose2D before = mapper.pose();
      const bool paid = params.exploration.frontier_bonus > 0.0;
      const CellCount c0 = paid ? mapper.count_cells(before.x, before.y, r) : CellCount{};
      acc[kFrontier] += t.lap();
      mapper.update(ws.scan, ws.odometry, &ws.true_pose);
      acc[kMatch] += t.lap();
      if (paid) {
        const CellCount c1 = mapper.count_cells(before.x, before.y, r);
        const double gained = c0.unknown > c1.unknown ? double(c0.unknown - c1.unknown) : 0.0;
        const double res = mapper.params().resolution;
        bonus = params.exploration.frontier_bonus * gained * res * res;
      }
      acc[kFrontier] += t.lap();
      if (split) shadow.update(ws.scan, ws.odometry, &ws.true_pose);
      acc[kInsert] += t.lap();
    }
    query.winner = g.winner;
    query.pose = mapper.pose();
    acc[kIdentify] += t.lap();
    if (want_group) gtsom.group_of(g.winner, query.winner_group);
    acc[kGroup] += t.lap();
    group_sum += static_cast<double>(query.winner_group.size());
    obs = space->identify(query);
    if (obs.is_new) learner.add_state(obs.state, obs.inherit_from, obs.frontier);
    acc[kIdentify] += t.lap();
  };

  std::printf("\n%8s %7s %9s %8s %6s %6s %6s %6s", "episode", "steps", "us/step", "states", "units",
              "group", "echoes", "range");
  for (int s = 0; s < kStages; ++s) std::printf(" %9.9s", kStageNames[s]);
  std::printf("\n");
  const double t_all = cpu_us();
  for (int e = 0; e < episodes; ++e) {
    double acc[kStages] = {};
    group_sum = range_sum = 0.0;
    echoes = 0;
    const double t_ep = cpu_us();
    {
      const WorldStep& ws = world.reset();
      gtsom.reset_memory();
      learner.reset_episode();
      observe(ws, true, acc);
    }
    int ep_steps = 0;
    for (;;) {
      Timer t;
      const int action = learner.act(obs.state);
      acc[kAct] += t.lap();
      const WorldStep& ws = world.step(static_cast<Action>(action));
      acc[kWorld] += t.lap();
      ++ep_steps;
      observe(ws, false, acc);
      t.lap();
      learner.observe_reward(bonus > 0.0 ? ws.reward + bonus : ws.reward);
      bonus = 0.0;
      if (ws.outcome == Outcome::goal || ws.outcome == Outcome::collision) {
        learner.end_episode(true);
      } else if (ws.outcome == Outcome::timeout) {
        learner.end_episode(false, obs.state);
      }
      acc[kLearn] += t.lap();
      if (ws.outcome != Outcome::running) break;
    }
    learner.remove_states(space->forget_idle());
    const double ep_us = cpu_us() - t_ep;
    if (ep_steps != records[static_cast<std::size_t>(e)].steps) same = false;
    steps += ep_steps;
    // The shadow's insertion is not part of the agent's step: take it out of the total.
    const double agent_us = ep_us - acc[kInsert];
    // The agent's own mapper update holds the insertion too: kMatch is the rest.
    if (split) acc[kMatch] = std::max(0.0, acc[kMatch] - acc[kInsert]);
    for (int s = 0; s < kStages; ++s) total[s] += acc[s];
    // The first window: the `window` episodes ending at the first multiple of `every` (episode
    // 10 by default: 6-15 would reach past it, so it ends there); the last: the final ones.
    const int first_end = std::min(every, episodes);
    for (int w = 0; w < 2; ++w) {
      const int end = w == 0 ? first_end : episodes;
      if (e + 1 > end - window && e + 1 <= end) {
        win_us[w] += agent_us;
        win_steps[w] += ep_steps;
        for (int s = 0; s < kStages; ++s) win_acc[w][s] += acc[s];
      }
    }
    if ((e + 1) % every == 0 || e == 0 || e + 1 == episodes) {
      std::printf("%8d %7d %9.1f %8d %6d %6.1f %6.1f %6.2f", e + 1, ep_steps, agent_us / ep_steps,
                  space->n_states(), gtsom.n_units(), group_sum / (ep_steps + 1),
                  static_cast<double>(echoes) / (ep_steps + 1),
                  echoes > 0 ? range_sum / static_cast<double>(echoes) : 0.0);
      for (int s = 0; s < kStages; ++s) std::printf(" %9.1f", acc[s] / ep_steps);
      std::printf("\n");
    }
  }
  const double all_s = 1e-6 * (cpu_us() - t_all);
  double stage_sum = 0.0;
  for (double v : total) stage_sum += v;
  std::printf("\nper step over the run (us), the parts' loop (%lld steps, %s the Agent's):\n",
              static_cast<long long>(steps), same ? "the same as" : "NOT the same as");
  for (int s = 0; s < kStages; ++s) {
    if (!split && s == kInsert) continue;
    std::printf("  %-22s %9.1f\n", s == kMatch && !split ? "mapper update" : kStageNames[s],
                total[s] / static_cast<double>(steps));
  }
  // After the split the stages add up to the agent's step (the shadow's insertion counted
  // once, as the agent's own insertion); the wall time holds the shadow's on top.
  const double shadow_us = split ? total[kInsert] : 0.0;
  std::printf("  %-22s %9.1f  (CPU time less the shadow mapper: %.1f)\n", "step, sum of stages",
              stage_sum / static_cast<double>(steps),
              (1e6 * all_s - shadow_us) / static_cast<double>(steps));
  const int first_end = std::min(every, episodes);
  std::printf(
      "over the run: episodes %d-%d %.1f us/step (%.0f steps), episodes %d-%d %.1f us/step "
      "(%.0f steps): %.2fx\n",
      std::max(1, first_end - window + 1), first_end, win_us[0] / win_steps[0], win_steps[0],
      episodes - window + 1, episodes, win_us[1] / win_steps[1], win_steps[1],
      (win_us[1] / win_steps[1]) / (win_us[0] / win_steps[0]));
  for (int s = 0; s < kStages; ++s) {
    if (!split && s == kInsert) continue;
    std::printf("  %-22s %9.1f -> %9.1f\n",
                s == kMatch && !split ? "mapper update" : kStageNames[s],
                win_acc[0][s] / win_steps[0], win_acc[1][s] / win_steps[1]);
  }
  return same ? 0 : 1;
}
