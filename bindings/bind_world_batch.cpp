// Python bindings of WorldBatch (world_batch.hpp): N worlds stepped in one call, GIL released.
#include <pybind11/numpy.h>

#include <limits>
#include <sstream>
#include <string>

#include "bindings.hpp"
#include "busy.hpp"
#include "gtsom_nav/world_batch.hpp"

namespace py = pybind11;

namespace gtsom_nav::bindings {

namespace {

// One call's fresh result arrays (the caller keeps them: no buffer is reused between calls).
struct BatchArrays {
  py::array_t<float> observation;
  py::array_t<double> reward;
  py::array_t<bool> terminated, truncated;
  py::array_t<std::int32_t> outcome;
  py::array_t<std::int64_t> episode_step;
  py::array_t<double> true_pose, odometry, ranges;
  BatchOutput out;

  BatchArrays(py::ssize_t n, py::ssize_t rays)
      : observation({n, rays}),
        reward(n),
        terminated(n),
        truncated(n),
        outcome(n),
        episode_step(n),
        true_pose({n, py::ssize_t(3)}),
        odometry({n, py::ssize_t(3)}),
        ranges({n, rays}) {
    out.observation = observation.mutable_data();
    out.reward = reward.mutable_data();
    out.terminated = terminated.mutable_data();
    out.truncated = truncated.mutable_data();
    out.outcome = outcome.mutable_data();
    out.episode_step = episode_step.mutable_data();
    out.true_pose = true_pose.mutable_data();
    out.odometry = odometry.mutable_data();
    out.ranges = ranges.mutable_data();
  }

  // The tuple, with is_success (outcome == goal) appended: cheaper here than in numpy.
  py::tuple result() const {
    const py::ssize_t n = reward.size();
    py::array_t<bool> success(n);
    for (py::ssize_t i = 0; i < n; ++i)
      success.mutable_data()[i] = outcome.data()[i] == static_cast<std::int32_t>(Outcome::goal);
    return py::make_tuple(observation, reward, terminated, truncated, outcome, episode_step,
                          true_pose, odometry, ranges, success);
  }
};

// A 1-D integer array of n entries as int64 (a copy only when it is not one already).
py::array_t<std::int64_t, py::array::c_style> int_vector(const py::handle& obj, py::ssize_t n,
                                                         const char* name) {
  py::array arr = py::array::ensure(obj);
  if (!arr) throw py::value_error(std::string(name) + ": expected an integer array");
  const char kind = arr.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw py::value_error(std::string(name) + ": expected integers, got dtype " +
                          std::string(py::str(arr.dtype())));
  if (arr.ndim() != 1 || arr.shape(0) != n)
    throw py::value_error(std::string(name) + ": expected shape (" + std::to_string(n) +
                          ",), got " + std::string(py::str(py::tuple(arr.attr("shape")))));
  if (kind == 'u' && arr.dtype().itemsize() == 8) {
    // The cast to int64 wraps values above its range (2^64 - 1 became -1 in the message).
    auto u = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>::ensure(arr);
    for (py::ssize_t i = 0; i < n; ++i)
      if (u.data()[i] > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        throw py::value_error(std::string(name) + "[" + std::to_string(i) + "]: got " +
                              std::to_string(u.data()[i]) + ", out of range");
  }
  return py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(arr);
}

const char* const kResultDoc =
    "(observation float32 (n, n_rays), reward float64 (n,), terminated bool (n,), truncated bool "
    "(n,), outcome int32 (n,) as Outcome values, episode_step int64 (n,), true_pose float64 (n, "
    "3), odometry float64 (n, 3), ranges float64 (n, n_rays) in metres, is_success bool (n,)): "
    "fresh "
    "arrays";

}  // namespace

void bind_world_batch(py::module_& m) {
  py::class_<WorldBatch>(m, "WorldBatch", R"doc(
N independent Worlds of one maze, stepped together in one C++ call with the GIL released, on a
small persistent pool of threads: the engine of gtsom_nav.envs.vector.MazeVectorEnv.

``WorldBatch(maze, num_worlds, params=WorldParams(), threads=0, seed=0)``: threads 0 picks
min(cores, ceil(num_worlds / 4)). ``step(actions)`` steps world i with actions[i], except that a
world whose episode ended on the previous step is reset instead (Gymnasium's NEXT_STEP autoreset;
its action is ignored, its row reports the reset). ``reset(kinds, seeds)`` resets worlds by kind
(0 keep, 1 reset, 2 reseed with seeds[i]). The results do not depend on the number of threads,
bit for bit. While a call runs, any other call on the batch from another thread raises
RuntimeError ("WorldBatch: busy in step() on another thread").
)doc")
      .def(py::init([](const Maze& maze, int num_worlds, const WorldParams& params, int threads,
                       std::uint64_t seed) {
             return WorldBatch(maze, params, num_worlds, threads, seed);
           }),
           py::arg("maze"), py::arg("num_worlds"), py::arg("params") = WorldParams{},
           py::arg("threads") = 0, py::arg("seed") = kDefaultSeed)
      .def_property_readonly("num_worlds", guarded(&WorldBatch::size), "number of worlds")
      .def_property_readonly("num_threads", guarded(&WorldBatch::num_threads),
                             "threads a call runs on, the caller's included")
      // Copies: through a reference Python could change n_rays under the batch's feet.
      .def_property_readonly(
          "params", [](const WorldBatch& b) { return idle(b).params(); },
          "the WorldParams of every world (a copy)")
      .def_property_readonly(
          "maze", [](const WorldBatch& b) { return idle(b).maze(); }, "the Maze (a copy)")
      .def("__len__", guarded(&WorldBatch::size))
      .def(
          "reset",
          [](WorldBatch& b, const py::handle& kinds_obj, const py::handle& seeds_obj) {
            const py::ssize_t n = b.size();
            auto kinds = int_vector(kinds_obj, n, "kinds");
            auto seeds = py::array_t<std::uint64_t, py::array::c_style>();
            if (!seeds_obj.is_none()) {
              py::array s = py::array::ensure(seeds_obj);
              if (!s || s.dtype().kind() != 'u' || s.ndim() != 1 || s.shape(0) != n)
                throw py::value_error("seeds: expected an unsigned integer array of shape (" +
                                      std::to_string(n) + ",)");
              seeds =
                  py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>::ensure(s);
            }
            std::vector<BatchReset> k(static_cast<std::size_t>(n));
            for (py::ssize_t i = 0; i < n; ++i) {
              const std::int64_t v = kinds.data()[i];
              if (v < 0 || v > 2)
                throw py::value_error("kinds[" + std::to_string(i) +
                                      "]: must be 0 (keep), 1 (reset) or 2 (reseed), got " +
                                      std::to_string(v));
              k[std::size_t(i)] = static_cast<BatchReset>(v);
            }
            BatchArrays a(n, b.params().n_rays);
            const std::uint64_t* sp = seeds_obj.is_none() ? nullptr : seeds.data();
            // Busy from here (raises if it already is) to the end, GIL-free part included.
            BusyGuard busy(&b, "WorldBatch", "reset()");
            {
              py::gil_scoped_release release;
              b.reset(k.data(), sp, a.out);
            }
            return a.result();
          },
          py::arg("kinds"), py::arg("seeds") = py::none(),
          (std::string("Reset world i as kinds[i] says: 0 keep, 1 reset (World.reset()), 2 "
                       "reseed (World.reset(seeds[i])); seeds: uint64 (n,) or None. Returns ") +
           kResultDoc + ", a kept world's row its latest observation.")
              .c_str())
      .def(
          "step",
          [](WorldBatch& b, const py::handle& actions_obj) {
            const py::ssize_t n = b.size();
            auto actions = int_vector(actions_obj, n, "actions");
            BatchArrays a(n, b.params().n_rays);
            BusyGuard busy(&b, "WorldBatch", "step()");
            {
              py::gil_scoped_release release;
              b.step(actions.data(), a.out);  // validates every action before any world moves
            }
            return a.result();
          },
          py::arg("actions"),
          (std::string("One step of every world (NEXT_STEP autoreset: a world whose episode "
                       "ended on the previous step is reset instead). actions: integers (n,) in "
                       "{0, 1, 2}; ValueError names the first bad one. Returns ") +
           kResultDoc + ".")
              .c_str())
      .def("__repr__", [](const WorldBatch& b) {
        std::ostringstream os;
        idle(b);
        os << "WorldBatch(maze='" << b.maze().name() << "', num_worlds=" << b.size()
           << ", n_rays=" << b.params().n_rays << ", num_threads=" << b.num_threads() << ")";
        return os.str();
      });
}

}  // namespace gtsom_nav::bindings
