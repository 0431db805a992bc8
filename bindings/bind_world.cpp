// Python bindings of the maze world (world.hpp): WorldParams, Action, Outcome, WorldStep,
// RangeScan, World.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "busy.hpp"
#include "gtsom_nav/world.hpp"
#include "hints.hpp"
#include "numpy_util.hpp"
#include "params_util.hpp"

namespace py = pybind11;

namespace gtsom_nav::bindings {

namespace {

// An Action or its int value.
using ActionLike = Hinted<hint::Or<hint::Of<Action>, hint::Of<int>>>;
// A Pose2D or (x, y, theta).
using PoseLike = Hinted<hint::Or<hint::Of<Pose2D>, hint::ArrayLike>>;

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::running:
      return "RUNNING";
    case Outcome::goal:
      return "GOAL";
    case Outcome::collision:
      return "COLLISION";
    case Outcome::timeout:
      return "TIMEOUT";
  }
  return "?";
}

py::array_t<double> ranges_array(const std::vector<double>& r) {
  py::array_t<double> out(static_cast<py::ssize_t>(r.size()));
  std::copy(r.begin(), r.end(), out.mutable_data());
  return out;
}

// One flag per ray (bool or 0/1 numbers) for a scan of n rays; ValueError naming `valid`.
std::vector<std::uint8_t> valid_flags(const py::handle& obj, std::size_t n) {
  py::array arr = py::array::ensure(obj);
  if (!arr || arr.ndim() != 1) throw py::value_error("valid: expected a 1-D array of flags");
  const char kind = arr.dtype().kind();
  if (kind != 'b' && kind != 'i' && kind != 'u')
    throw py::type_error("valid: expected bools or 0/1 integers, got " +
                         std::string(py::str(arr.dtype())));
  if (static_cast<std::size_t>(arr.size()) != n)
    throw py::value_error("valid: " + std::to_string(arr.size()) + " flags for " +
                          std::to_string(n) + " rays (one per ray)");
  auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(arr);
  std::vector<std::uint8_t> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t v = a.data()[i];
    if (v != 0 && v != 1)
      throw py::value_error("valid[" + std::to_string(i) + "] = " + std::to_string(v) +
                            ": each flag must be 0 or 1");
    out[i] = static_cast<std::uint8_t>(v);
  }
  return out;
}

// A Pose2D or (x, y, theta).
Pose2D pose_of(const py::handle& obj, const char* name) {
  if (py::isinstance<Pose2D>(obj)) return obj.cast<Pose2D>();
  auto a = as_real_array(obj, name, 1);
  if (a.size() != 3)
    throw py::value_error(std::string(name) + ": expected a Pose2D or (x, y, theta)");
  return {a.data()[0], a.data()[1], a.data()[2]};
}

Action to_action(const py::handle& a) {
  if (py::isinstance<Action>(a)) return a.cast<Action>();
  if (py::isinstance<py::bool_>(a) || py::isinstance<py::float_>(a))
    throw py::type_error("action: expected an Action or an int in {0, 1, 2}, got " +
                         std::string(py::repr(a)));
  int v;
  try {
    v = py::int_(py::reinterpret_borrow<py::object>(a).attr("__index__")()).cast<int>();
  } catch (const py::error_already_set&) {
    throw py::type_error("action: expected an Action or an int in {0, 1, 2}, got " +
                         std::string(py::repr(a)));
  } catch (const py::cast_error&) {
    throw py::value_error("action: must be 0 (turn_left), 1 (turn_right) or 2 (forward)");
  }
  if (v < 0 || v > 2)
    throw py::value_error("action: must be 0 (turn_left), 1 (turn_right) or 2 (forward), got " +
                          std::to_string(v));
  return static_cast<Action>(v);
}

}  // namespace

void bind_world(py::module_& m) {
  // RangeScan is a shared type (types.hpp): register it once, whichever binding comes first.
  if (!py::detail::get_type_info(typeid(RangeScan))) {
    py::class_<RangeScan>(m, "RangeScan",
                          "One sweep of range sensors (ROS LaserScan convention): ray i points "
                          "at angle_min + i * angle_increment from the sensor's heading; a valid "
                          "ray with no echo reads exactly range_max. `valid` (per ray, empty = "
                          "all) flags real scanners' no returns: neither a wall nor free space. "
                          "`sensor_pose` is the sensor on the robot (x forward, y left, theta).")
        .def(py::init([](const ArrayLike& ranges, double angle_min, double angle_increment,
                         double range_max, const Hinted<hint::Optional<hint::ArrayLike>>& valid,
                         const Hinted<hint::Optional<PoseLike::Hint>>& sensor_pose) {
               auto a = as_real_array(ranges, "ranges", 1);
               RangeScan s;
               s.ranges.assign(a.data(), a.data() + a.size());
               s.angle_min = angle_min;
               s.angle_increment = angle_increment;
               s.range_max = range_max;
               if (!valid.is_none()) s.valid = valid_flags(valid, s.ranges.size());
               if (!sensor_pose.is_none()) s.sensor_pose = pose_of(sensor_pose, "sensor_pose");
               return s;
             }),
             py::arg("ranges"), py::arg("angle_min") = RangeScan{}.angle_min,
             py::arg("angle_increment") = RangeScan{}.angle_increment,
             py::arg("range_max") = RangeScan{}.range_max, py::kw_only(),
             py::arg("valid") = py::none(), py::arg("sensor_pose") = py::none())
        .def_property(
            "ranges", [](const RangeScan& s) { return ranges_array(s.ranges); },
            py::cpp_function(
                [](RangeScan& s, const ArrayLike& v) {
                  auto a = as_real_array(v, "ranges", 1);
                  s.ranges.assign(a.data(), a.data() + a.size());
                },
                py::arg("self"), py::arg("value")),
            "distances, metres (a float64 copy)")
        .def_property(
            "valid",
            [](const RangeScan& s) {
              py::array_t<bool> out(static_cast<py::ssize_t>(s.ranges.size()));
              for (std::size_t i = 0; i < s.ranges.size(); ++i)
                out.mutable_data()[i] = s.valid.empty() || s.valid[i] != 0;
              return out;
            },
            py::cpp_function(
                [](RangeScan& s, const Hinted<hint::Optional<hint::ArrayLike>>& v) {
                  s.valid =
                      v.is_none() ? std::vector<std::uint8_t>{} : valid_flags(v, s.ranges.size());
                },
                py::arg("self"), py::arg("value")),
            "per ray, True = a return, False = no return (a bool copy; all True when every "
            "ray is valid). Set None for every ray valid.")
        .def_property(
            "sensor_pose", [](const RangeScan& s) { return s.sensor_pose; },
            py::cpp_function(
                [](RangeScan& s, const PoseLike& p) { s.sensor_pose = pose_of(p, "sensor_pose"); },
                py::arg("self"), py::arg("value")),
            "the sensor on the robot: x forward, y left (metres), theta (radians)")
        .def_property("angle_min", field_getter(&RangeScan::angle_min),
                      field_setter(&RangeScan::angle_min), "radians, relative to the heading")
        .def_property("angle_increment", field_getter(&RangeScan::angle_increment),
                      field_setter(&RangeScan::angle_increment), "radians")
        .def_property("range_max", field_getter(&RangeScan::range_max),
                      field_setter(&RangeScan::range_max), "metres")
        .def(
            "angles",
            [](const RangeScan& s) {
              py::array_t<double> out(static_cast<py::ssize_t>(s.ranges.size()));
              for (std::size_t i = 0; i < s.ranges.size(); ++i)
                out.mutable_data()[i] = s.angle_min + double(i) * s.angle_increment;
              return out;
            },
            "the angle of every ray relative to the heading, radians")
        .def("__len__", [](const RangeScan& s) { return s.ranges.size(); })
        .def("__repr__", [](const RangeScan& s) {
          std::ostringstream os;
          os.precision(6);
          os << "RangeScan(n=" << s.ranges.size() << ", angle_min=" << s.angle_min
             << ", angle_increment=" << s.angle_increment << ", range_max=" << s.range_max << ")";
          return os.str();
        });
  }

  bind_enum<Action>(m, "Action",
                    {{"turn_left", Action::turn_left},
                     {"turn_right", Action::turn_right},
                     {"forward", Action::forward}});

  bind_enum<Outcome>(m, "Outcome",
                     {{"running", Outcome::running},
                      {"goal", Outcome::goal},
                      {"collision", Outcome::collision},
                      {"timeout", Outcome::timeout}});

  py::class_<WorldParams> params(
      m, "WorldParams",
      "Every parameter of the maze world; defaults from docs/design.md §6. "
      "Keyword-constructible, validated (ValueError names the field).");
  params.def(py::init<>());
  bind_fields(params);
  add_params_protocol(params);

  py::class_<WorldStep>(m, "WorldStep", "What one reset or step observed (a copy).")
      .def_property_readonly(
          "ranges", [](const WorldStep& s) { return ranges_array(s.scan.ranges); },
          "range readings, metres (a float64 copy)")
      .def_readonly("scan", &WorldStep::scan, "the full RangeScan")
      .def_readonly("odometry", &WorldStep::odometry,
                    "noisy increment since the previous step, robot frame (0 at reset)")
      .def_readonly("reward", &WorldStep::reward)
      .def_readonly("outcome", &WorldStep::outcome)
      .def_readonly("true_pose", &WorldStep::true_pose, "ground truth, for evaluation only")
      .def_readonly("episode_step", &WorldStep::episode_step, "steps since the reset")
      .def_property_readonly(
          "terminated",
          [](const WorldStep& s) {
            return s.outcome == Outcome::goal || s.outcome == Outcome::collision;
          },
          "goal or collision")
      .def_property_readonly(
          "truncated", [](const WorldStep& s) { return s.outcome == Outcome::timeout; },
          "the step cap ended the episode")
      .def("__repr__", [](const WorldStep& s) {
        std::ostringstream os;
        os.precision(6);
        os << "WorldStep(outcome=" << outcome_name(s.outcome) << ", reward=" << s.reward
           << ", episode_step=" << s.episode_step << ", true_pose=(" << s.true_pose.x << ", "
           << s.true_pose.y << ", " << s.true_pose.theta << "), n_rays=" << s.scan.ranges.size()
           << ")";
        return os.str();
      });

  py::class_<World>(m, "World", R"doc(
The maze world: a circular robot among the walls of a Maze, simulated with Box2D 2.4.

``World(maze, params=WorldParams(), seed=0)`` builds it and leaves it as ``reset(seed)``
does (ready to step). ``reset()`` begins an episode at a start drawn from the world's own
generator; ``reset(seed)`` reseeds and rebuilds, giving the state of a fresh World with that
seed. ``step(action)`` drives the robot and returns a WorldStep (ranges, odometry, reward,
outcome, true pose). After a GOAL, COLLISION or TIMEOUT, ``step`` raises RuntimeError until
the next ``reset``. Same seed and same actions: the same observations, bit for bit.
``rollout`` runs many steps with the GIL released. One world may be shared between Python
threads: while ``rollout`` runs, any other call on the world from another thread raises
RuntimeError ("World: busy in rollout() on another thread"); it does not wait.
)doc")
      .def(py::init<Maze, WorldParams, std::uint64_t>(), py::arg("maze"),
           py::arg("params") = WorldParams{}, py::arg("seed") = kDefaultSeed)
      .def(
          "reset",
          [](World& w, std::optional<std::uint64_t> seed) {
            idle(w);
            return seed ? WorldStep(w.reset(*seed)) : WorldStep(w.reset());
          },
          py::arg("seed") = py::none(),
          "Begin an episode; with a seed, reseed and rebuild first. Returns the WorldStep at "
          "the start (zero odometry, reward 0, RUNNING).")
      .def(
          "reset_at",
          [](World& w, int start_index) { return WorldStep(idle(w).reset_at(start_index)); },
          py::arg("start_index"),
          "Begin an episode at maze.starts[start_index] (no start draw); IndexError for a bad "
          "index. Returns the WorldStep at the start.")
      .def(
          "reseed", [](World& w, std::uint64_t seed) { idle(w).reseed(seed); }, py::arg("seed"),
          "Reseed the generator (noise, start draws) and nothing else.")
      .def(
          "step",
          [](World& w, const ActionLike& a) {
            const Action action = to_action(a);  // may run Python code (__index__): first
            return WorldStep(idle(w).step(action));
          },
          py::arg("action"), "Apply an Action (or 0, 1, 2). RuntimeError once the episode is over.")
      .def(
          "rollout",
          [](World& w, const ArrayLike& actions_obj, bool auto_reset) {
            py::array arr = py::array::ensure(actions_obj);
            if (!arr || arr.ndim() != 1 || (arr.dtype().kind() != 'i' && arr.dtype().kind() != 'u'))
              throw py::type_error("actions: expected a 1-D integer array");
            auto acts =
                py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(arr);
            // Busy from here (raises if it already is) to the end, GIL-free part included.
            BusyGuard busy(&w, "World", "rollout()");
            const py::ssize_t T = acts.size();
            const std::int64_t* a = acts.data();
            for (py::ssize_t t = 0; t < T; ++t)
              if (a[t] < 0 || a[t] > 2)
                throw py::value_error("actions[" + std::to_string(t) +
                                      "]: must be 0, 1 or 2, got " + std::to_string(a[t]));
            const int n = w.params().n_rays;
            py::array_t<double> ranges({T, py::ssize_t(n)}), odom({T, py::ssize_t(3)}),
                pose({T, py::ssize_t(3)});
            py::array_t<double> reward(T);
            py::array_t<std::int32_t> outcome(T);
            double* pr = ranges.mutable_data();
            double* po = odom.mutable_data();
            double* pp = pose.mutable_data();
            double* pw = reward.mutable_data();
            std::int32_t* pc = outcome.mutable_data();
            py::ssize_t done = 0;
            {
              py::gil_scoped_release release;
              for (; done < T; ++done) {
                if (w.episode_over()) {
                  if (!auto_reset) break;
                  w.reset();
                }
                const WorldStep& s = w.step(static_cast<Action>(a[done]));
                std::copy(s.scan.ranges.begin(), s.scan.ranges.end(), pr + done * n);
                po[3 * done] = s.odometry.dx;
                po[3 * done + 1] = s.odometry.dy;
                po[3 * done + 2] = s.odometry.dtheta;
                pp[3 * done] = s.true_pose.x;
                pp[3 * done + 1] = s.true_pose.y;
                pp[3 * done + 2] = s.true_pose.theta;
                pw[done] = s.reward;
                pc[done] = static_cast<std::int32_t>(s.outcome);
              }
            }
            py::dict out;
            py::slice k(0, done, 1);
            out["ranges"] = ranges[k];
            out["odometry"] = odom[k];
            out["true_pose"] = pose[k];
            out["reward"] = reward[k];
            out["outcome"] = outcome[k];
            return out;
          },
          py::arg("actions"), py::arg("auto_reset") = false,
          "Run a 1-D array of actions in C++ with the GIL released. Returns a dict of arrays "
          "with one row per step taken: ranges (T, n_rays), odometry (T, 3), true_pose (T, 3), "
          "reward (T,), outcome (T,) as Outcome values. Stops early when an episode ends, "
          "unless auto_reset (then the next action follows a reset, not recorded). While it "
          "runs, any other call on this world (from another thread) raises RuntimeError.")
      .def_property_readonly(
          "pose", [](const World& w) { return idle(w).true_pose(); },
          "ground-truth pose (Pose2D), for evaluation only")
      .def_property_readonly(
          "true_pose", [](const World& w) { return idle(w).true_pose(); }, "same as pose")
      .def_property_readonly(
          "last_step", [](const World& w) { return WorldStep(idle(w).last_step()); },
          "the latest WorldStep (a copy)")
      .def_property_readonly("episode_over", guarded(&World::episode_over))
      .def_property_readonly("episodes", guarded(&World::episodes),
                             "episodes begun since construction or the last reset(seed)")
      .def_property_readonly("start_index", guarded(&World::start_index),
                             "the index into maze.starts the current episode began at (the "
                             "last one's, between episodes): reset()'s draw or reset_at()'s")
      .def_property_readonly("goal_radius", guarded(&World::goal_radius),
                             "the goal radius in force, metres")
      // Copies: through a reference Python could change n_rays under the world's feet.
      .def_property_readonly(
          "maze", [](const World& w) { return idle(w).maze(); }, "the Maze (a copy)")
      .def_property_readonly(
          "params", [](const World& w) { return idle(w).params(); },
          "the WorldParams (a copy; changing it changes nothing in the world)")
      .def(
          "cast_rays",
          [](const World& w, const PoseLike& pose) {
            Pose2D p;
            if (py::isinstance<Pose2D>(pose)) {
              p = pose.cast<Pose2D>();
            } else {
              auto a = as_real_array(pose, "pose", 1);
              if (a.size() != 3) throw py::value_error("pose: expected (x, y, theta)");
              p = {a.data()[0], a.data()[1], a.data()[2]};
            }
            if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta)))
              throw py::value_error("pose: every value must be finite");
            return idle(w).cast_rays(p);
          },
          py::arg("pose"), "Noise-free RangeScan from any pose (nothing moves, no random draw).")
      .def("__repr__", [](const World& w) {
        std::ostringstream os;
        os.precision(6);
        const Pose2D p = idle(w).true_pose();
        os << "World(maze='" << w.maze().name() << "', n_rays=" << w.params().n_rays
           << ", episode_step=" << w.last_step().episode_step
           << ", outcome=" << outcome_name(w.last_step().outcome) << ", pose=(" << p.x << ", "
           << p.y << ", " << p.theta << "))";
        return os.str();
      });

  m.def(
      "ray_layout",
      [](int n_rays, double fov) {
        const RayLayout l = ray_layout(n_rays, fov);
        return py::make_tuple(l.angle_min, l.angle_increment);
      },
      py::arg("n_rays"), py::arg("fov"),
      "(angle_min, angle_increment) of the rays of a sensor, radians.");
}

}  // namespace gtsom_nav::bindings
