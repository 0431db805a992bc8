// N Worlds stepped together on a persistent pool of threads: see world_batch.hpp.
#include "gtsom_nav/world_batch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__)
#include <immintrin.h>
#define GTSOM_NAV_PAUSE() _mm_pause()
#else
#define GTSOM_NAV_PAUSE() std::this_thread::yield()
#endif

namespace gtsom_nav {

namespace {

using Clock = std::chrono::steady_clock;

// How long a thread spins for the next piece of work before it sleeps. A step of 16 worlds
// comes every ~30 us; waking a sleeping thread through the kernel costs ~5-20 us here, a
// spinning one ~0.1 us. Spinning longer than the gap between steps only burns a shared core.
constexpr auto kSpin = std::chrono::microseconds(50);

// run(f) calls f(i) for every item i in [0, items) on the calling thread and threads - 1
// persistent workers, and returns when all are done. Items are claimed one at a time from a
// shared ticket, so a worker the kernel has not scheduled yet (the machine is shared) leaves its
// items to the others instead of stalling the call. One run at a time.
class WorkPool {
 public:
  WorkPool(int threads, int items) : threads_(threads), items_(std::uint32_t(items)) {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { work(); });
  }
  ~WorkPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_.store(true);
      ticket_.store(ticket_.load() + (std::uint64_t(1) << 32));  // a new generation wakes them
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
  }
  WorkPool(const WorkPool&) = delete;
  WorkPool& operator=(const WorkPool&) = delete;

  int threads() const { return threads_; }

  void run(const std::function<void(int)>& f) {
    if (threads_ == 1) {
      for (std::uint32_t i = 0; i < items_; ++i) f(int(i));
      return;
    }
    job_ = &f;
    done_.store(0);
    // The ticket: generation in the high 32 bits, next unclaimed item in the low 32 bits.
    const std::uint64_t gen = (ticket_.load() >> 32) + 1;
    ticket_.store(gen << 32);  // seq_cst: ordered against a worker's sleeping_ increment
    if (sleeping_.load() > 0) {
      // Taking the lock first: a worker between its check and its wait holds it.
      std::lock_guard<std::mutex> lock(mutex_);
      wake_.notify_all();
    }
    claim(gen);
    // Wait for the items the workers hold: spin first (they end with us), then sleep.
    const Clock::time_point t0 = Clock::now();
    for (int k = 0; done_.load() != items_; ++k) {
      if ((k & 63) == 63 && Clock::now() - t0 > kSpin) {
        std::unique_lock<std::mutex> lock(mutex_);
        caller_sleeping_.store(true);
        done_cv_.wait(lock, [this] { return done_.load() == items_; });
        caller_sleeping_.store(false);
        break;
      }
      GTSOM_NAV_PAUSE();
    }
  }

 private:
  // Claim and run items of generation gen until none is left.
  void claim(std::uint64_t gen) {
    std::uint64_t t = ticket_.load();
    while ((t >> 32) == gen && std::uint32_t(t) < items_) {
      if (!ticket_.compare_exchange_weak(t, t + 1)) continue;  // t reloaded
      // Claimed: the caller waits for this item, so job_ is this generation's.
      (*job_)(int(std::uint32_t(t)));
      if (done_.fetch_add(1) + 1 == items_ && caller_sleeping_.load()) {
        std::lock_guard<std::mutex> lock(mutex_);
        done_cv_.notify_one();
      }
      t = ticket_.load();
    }
  }

  void work() {
    std::uint64_t seen = 0;
    for (;;) {
      std::uint64_t gen = ticket_.load() >> 32;
      const Clock::time_point t0 = Clock::now();
      for (int k = 0; gen == seen; ++k, gen = ticket_.load() >> 32) {
        if ((k & 63) == 63 && Clock::now() - t0 > kSpin) {
          std::unique_lock<std::mutex> lock(mutex_);
          sleeping_.fetch_add(1);
          wake_.wait(lock, [&] { return (ticket_.load() >> 32) != seen; });
          sleeping_.fetch_sub(1);
          gen = ticket_.load() >> 32;
          break;
        }
        GTSOM_NAV_PAUSE();
      }
      if (stop_.load()) return;
      seen = gen;
      claim(gen);
    }
  }

  int threads_;
  std::uint32_t items_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_cv_;
  std::atomic<std::uint64_t> ticket_{0};
  std::atomic<std::uint32_t> done_{0};
  std::atomic<int> sleeping_{0};
  std::atomic<bool> caller_sleeping_{false};
  std::atomic<bool> stop_{false};
  const std::function<void(int)>* job_ = nullptr;
};

}  // namespace

struct WorldBatch::Impl {
  std::vector<World> worlds;
  WorldParams params;
  Maze maze;
  WorkPool pool;

  Impl(std::vector<World> w, int threads)
      : worlds(std::move(w)),
        params(worlds.front().params()),
        maze(worlds.front().maze()),
        pool(threads, int(worlds.size())) {}

  // Row i of out from world i's step s.
  void write(int i, const WorldStep& s, const BatchOutput& out) const {
    const std::size_t n = s.scan.ranges.size();
    const std::size_t row = std::size_t(i) * n;
    if (out.observation != nullptr) {
      // As numpy's (ranges / range_max).astype(float32): a double quotient, rounded once.
      for (std::size_t k = 0; k < n; ++k)
        out.observation[row + k] = static_cast<float>(s.scan.ranges[k] / params.range_max);
    }
    if (out.ranges != nullptr)
      std::copy(s.scan.ranges.begin(), s.scan.ranges.end(), out.ranges + row);
    if (out.reward != nullptr) out.reward[i] = s.reward;
    if (out.terminated != nullptr)
      out.terminated[i] = s.outcome == Outcome::goal || s.outcome == Outcome::collision;
    if (out.truncated != nullptr) out.truncated[i] = s.outcome == Outcome::timeout;
    if (out.outcome != nullptr) out.outcome[i] = static_cast<std::int32_t>(s.outcome);
    if (out.episode_step != nullptr) out.episode_step[i] = s.episode_step;
    if (out.true_pose != nullptr) {
      out.true_pose[3 * i] = s.true_pose.x;
      out.true_pose[3 * i + 1] = s.true_pose.y;
      out.true_pose[3 * i + 2] = s.true_pose.theta;
    }
    if (out.odometry != nullptr) {
      out.odometry[3 * i] = s.odometry.dx;
      out.odometry[3 * i + 1] = s.odometry.dy;
      out.odometry[3 * i + 2] = s.odometry.dtheta;
    }
  }

  // f(i) for every world, spread over the pool; the first world's exception is rethrown here.
  template <class F>
  void for_each_world(F&& f) {
    std::vector<std::exception_ptr> errors(worlds.size());
    const std::function<void(int)> job = [&](int i) {
      try {
        f(i);
      } catch (...) {
        errors[std::size_t(i)] = std::current_exception();
      }
    };
    pool.run(job);
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
  }
};

namespace {

int default_threads(int num_worlds) {
  const int hw = std::max(1, int(std::thread::hardware_concurrency()));
  return std::clamp((num_worlds + 3) / 4, 1, std::min(hw, WorldBatch::kMaxThreads));
}

std::vector<World> make_worlds(const Maze& maze, const WorldParams& params, int num_worlds,
                               std::uint64_t seed) {
  if (num_worlds < 1 || num_worlds > WorldBatch::kMaxWorlds)
    throw std::invalid_argument("WorldBatch: num_worlds must be in [1, " +
                                std::to_string(WorldBatch::kMaxWorlds) + "], got " +
                                std::to_string(num_worlds));
  std::vector<World> worlds;
  worlds.reserve(std::size_t(num_worlds));
  for (int i = 0; i < num_worlds; ++i) worlds.emplace_back(maze, params, seed);
  return worlds;
}

}  // namespace

WorldBatch::WorldBatch(const Maze& maze, const WorldParams& params, int num_worlds, int threads,
                       std::uint64_t seed) {
  if (threads < 0 || threads > kMaxThreads)
    throw std::invalid_argument("WorldBatch: threads must be in [0, " +
                                std::to_string(kMaxThreads) + "] (0: automatic), got " +
                                std::to_string(threads));
  std::vector<World> worlds = make_worlds(maze, params, num_worlds, seed);
  // More threads than worlds would leave some without work.
  const int t = std::min(threads == 0 ? default_threads(num_worlds) : threads, num_worlds);
  impl_ = std::make_unique<Impl>(std::move(worlds), t);
}

WorldBatch::~WorldBatch() = default;
WorldBatch::WorldBatch(WorldBatch&&) noexcept = default;
WorldBatch& WorldBatch::operator=(WorldBatch&&) noexcept = default;

int WorldBatch::size() const { return int(impl_->worlds.size()); }
int WorldBatch::num_threads() const { return impl_->pool.threads(); }
const WorldParams& WorldBatch::params() const { return impl_->params; }
const Maze& WorldBatch::maze() const { return impl_->maze; }

const World& WorldBatch::world(int i) const {
  if (i < 0 || i >= size())
    throw std::out_of_range("WorldBatch.world: index must be in [0, " + std::to_string(size()) +
                            "), got " + std::to_string(i));
  return impl_->worlds[std::size_t(i)];
}

void WorldBatch::reset(const BatchReset* kinds, const std::uint64_t* seeds,
                       const BatchOutput& out) {
  const int n = size();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::uint8_t>(kinds[i]);
    if (k > 2)
      throw std::invalid_argument("WorldBatch.reset: kinds[" + std::to_string(i) +
                                  "] must be 0 (keep), 1 (reset) or 2 (reseed), got " +
                                  std::to_string(int(k)));
    if (kinds[i] == BatchReset::reseed && seeds == nullptr)
      throw std::invalid_argument("WorldBatch.reset: kinds[" + std::to_string(i) +
                                  "] is reseed but no seeds were given");
  }
  Impl& m = *impl_;
  m.for_each_world([&](int i) {
    World& w = m.worlds[std::size_t(i)];
    switch (kinds[i]) {
      case BatchReset::keep:
        m.write(i, w.last_step(), out);
        break;
      case BatchReset::reset:
        m.write(i, w.reset(), out);
        break;
      case BatchReset::reseed:
        m.write(i, w.reset(seeds[i]), out);
        break;
    }
  });
}

void WorldBatch::step(const std::int64_t* actions, const BatchOutput& out) {
  const int n = size();
  for (int i = 0; i < n; ++i) {
    // The message is built only for a bad action (building it is a step's cost).
    if (actions[i] < 0 || actions[i] > 2)
      throw std::invalid_argument("WorldBatch.step: actions[" + std::to_string(i) +
                                  "] must be 0 (turn_left), 1 (turn_right) or 2 (forward), got " +
                                  std::to_string(actions[i]));
  }
  Impl& m = *impl_;
  m.for_each_world([&](int i) {
    World& w = m.worlds[std::size_t(i)];
    // NEXT_STEP autoreset: an episode that ended on the previous step begins again now.
    m.write(i, w.episode_over() ? w.reset() : w.step(static_cast<Action>(actions[i])), out);
  });
}

}  // namespace gtsom_nav
