#pragma once
/// \file world_batch.hpp
/// N independent Worlds of one maze, stepped together in one call on a small persistent pool of
/// threads: the engine of the batched Gymnasium environment (python/gtsom_nav/envs/vector.py).
/// A world whose episode ended is reset by the next step() (Gymnasium's NEXT_STEP autoreset);
/// every row is the same bit for bit whatever the number of threads. Autoreset, determinism
/// and the pool: docs/notes/core.md §5.

#include <cstdint>
#include <memory>
#include <vector>

#include "gtsom_nav/maze.hpp"
#include "gtsom_nav/world.hpp"

namespace gtsom_nav {

/// Where a WorldBatch call writes its results: caller-owned C-contiguous arrays of size() rows,
/// any of them nullptr when not wanted.
struct BatchOutput {
  float* observation = nullptr;          ///< [n, n_rays]: float(range / range_max), in [0, 1]
  double* ranges = nullptr;              ///< [n, n_rays]: ranges, metres
  double* reward = nullptr;              ///< [n]: the step's reward (0 for a reset row)
  bool* terminated = nullptr;            ///< [n]: goal or collision
  bool* truncated = nullptr;             ///< [n]: timeout
  std::int32_t* outcome = nullptr;       ///< [n]: Outcome values
  std::int64_t* episode_step = nullptr;  ///< [n]: steps since the world's reset
  double* true_pose = nullptr;           ///< [n, 3]: x, y (metres), theta (radians), ground truth
  double* odometry = nullptr;            ///< [n, 3]: noisy dx, dy (metres), dtheta (radians)
};

/// What reset() does to one world.
enum class BatchReset : std::uint8_t {
  keep = 0,    ///< nothing: the row reports the world's latest observation
  reset = 1,   ///< World::reset(): a new episode, the generator goes on
  reseed = 2,  ///< World::reset(seed): reseed, then a new episode
};

/// N Worlds (docs/notes/core.md §5). Not copyable, movable. A WorldBatch is not thread-safe: one
/// call at a time (the Python binding raises when a second thread calls while one runs).
class WorldBatch {
 public:
  /// Most worlds one batch holds: each World keeps a b2World (~120 KB with Box2D's stack
  /// allocator), so 4096 of them is already half a gigabyte.
  static constexpr int kMaxWorlds = 4096;
  /// Most threads one batch uses.
  static constexpr int kMaxThreads = 64;

  /// num_worlds Worlds of maze and params, each seeded with seed (reset() reseeds them); threads
  /// in [0, kMaxThreads], 0 choosing min(hardware threads, ceil(num_worlds / 4)). Throws
  /// std::invalid_argument for num_worlds outside [1, kMaxWorlds], a bad thread count, or what
  /// World's constructor throws for (bad params, a maze not navigable).
  WorldBatch(const Maze& maze, const WorldParams& params, int num_worlds, int threads = 0,
             std::uint64_t seed = kDefaultSeed);
  ~WorldBatch();
  WorldBatch(WorldBatch&&) noexcept;
  WorldBatch& operator=(WorldBatch&&) noexcept;
  WorldBatch(const WorldBatch&) = delete;
  WorldBatch& operator=(const WorldBatch&) = delete;

  /// Number of worlds.
  int size() const;
  /// Number of threads a call runs on (the caller's included).
  int num_threads() const;
  /// The (validated) parameters every world runs with.
  const WorldParams& params() const;
  /// The maze every world runs in.
  const Maze& maze() const;
  /// World i, for inspection (its pose, params); throws std::out_of_range outside [0, size()).
  const World& world(int i) const;

  /// Reset the worlds as kinds[i] says (size() entries), seeds[i] the seed of a reseed (may be
  /// nullptr when no entry is reseed); then write every row of out (a kept world's row is its
  /// latest observation, with terminated/truncated as its episode ended). Throws
  /// std::invalid_argument, changing nothing, for a kind outside the enum.
  void reset(const BatchReset* kinds, const std::uint64_t* seeds, const BatchOutput& out);
  /// One step of every world: actions[i] (size() entries, each 0, 1 or 2 as Action) for world
  /// i, or its autoreset when its episode ended on the previous step (Gymnasium's NEXT_STEP
  /// autoreset). Throws std::invalid_argument naming the first bad action, before any world moves.
  void step(const std::int64_t* actions, const BatchOutput& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gtsom_nav
