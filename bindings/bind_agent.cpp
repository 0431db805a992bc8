// Python bindings of the Agent (agent.hpp): the whole system, one step or many episodes.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>
#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "busy_agent.hpp"
#include "checkpoint_pickle.hpp"
#include "gtsom_nav/agent.hpp"
#include "gtsom_nav/collision_check.hpp"
#include "gtsom_nav/scan_reduction.hpp"
#include "params_util.hpp"

namespace py = pybind11;

namespace gtsom_nav::bindings {

void bind_agent(py::module_& m) {
  py::class_<ExplorationParams> exploration(
      m, "ExplorationParams",
      "Learning-only exploration bonuses that need the map (the count bonus is "
      "QLearnerParams.count_bonus). Never part of a recorded reward.");
  exploration.def(py::init<>());
  bind_fields(exploration);
  add_params_protocol(exploration);

  py::class_<GtsomInputParams> gtsom_input(
      m, "GtsomInputParams",
      "What the GTSOM is fed: the raw scan (sectors = 0, the paper's) or the scan reduced to "
      "sectors (reduce_scans).");
  gtsom_input.def(py::init<>());
  bind_fields(gtsom_input);
  add_params_protocol(gtsom_input);

  m.def(
      "reduce_scans",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& ranges, int sectors,
         double clip) {
        check_reduction(sectors, clip);
        if (ranges.ndim() != 2) {
          throw py::value_error("reduce_scans: ranges must be 2-D (scans, rays), got " +
                                std::to_string(ranges.ndim()) + "-D");
        }
        const auto n = ranges.shape(0);
        const auto rays = ranges.shape(1);
        if (rays > std::numeric_limits<int>::max()) {
          throw py::value_error("reduce_scans: too many rays");
        }
        py::array_t<double> out({n, static_cast<py::ssize_t>(sectors)});
        const double* in = ranges.data();
        double* o = out.mutable_data();
        {
          py::gil_scoped_release release;
          for (py::ssize_t i = 0; i < n; ++i) {
            reduce_ranges(in + i * rays, static_cast<int>(rays), sectors, clip, o + i * sectors);
          }
        }
        return out;
      },
      py::arg("ranges"), py::arg("sectors"), py::arg("clip"),
      "(N, sectors) GTSOM inputs in [0, 1] from (N, rays) ranges in metres (NaN: no return): "
      "ray i of R in sector floor(i * sectors / R), a sector's shortest valid range clipped at "
      "clip and divided by it, 1 for a sector without a valid return (scan_reduction.hpp). The "
      "agent's reduction (GtsomInputParams) and replay's. ValueError for sectors outside [1, "
      "4096] or clip not a distance > 0.");

  m.def("forward_blocked", &forward_blocked, py::arg("scan"), py::arg("radius"),
        py::arg("distance"),
        "whether a straight forward move of distance metres would bring the robot's disc of "
        "radius metres into a valid return of scan, the scan taken at the robot's pose "
        "(ExplorationParams.predict_collisions' test, collision_check.hpp). ValueError for a "
        "negative or non-finite radius or distance");

  py::class_<AgentParams> params(m, "AgentParams",
                                 "Every parameter of every level, and the run's seed. Each "
                                 "section is the bound params struct of its level.");
  params.def(py::init<>())
      .def_property("world", field_getter(&AgentParams::world), field_setter(&AgentParams::world),
                    "WorldParams: robot, sensors, noise, task")
      .def_property("gtsom", field_getter(&AgentParams::gtsom), field_setter(&AgentParams::gtsom),
                    "GtsomParams: the network")
      .def_property("mapper", field_getter(&AgentParams::mapper),
                    field_setter(&AgentParams::mapper), "GridMapperParams: map and localization")
      .def_property("state_space", field_getter(&AgentParams::state_space),
                    field_setter(&AgentParams::state_space),
                    "StateSpaceParams: state identification")
      .def_property("q_learning", field_getter(&AgentParams::q_learning),
                    field_setter(&AgentParams::q_learning), "QLearnerParams: planning")
      .def_property("exploration", field_getter(&AgentParams::exploration),
                    field_setter(&AgentParams::exploration),
                    "ExplorationParams: learning-only bonuses from the map")
      .def_property("gtsom_input", field_getter(&AgentParams::gtsom_input),
                    field_setter(&AgentParams::gtsom_input),
                    "GtsomInputParams: the raw or a reduced scan into the network")
      .def_property("seed", field_getter(&AgentParams::seed), field_setter(&AgentParams::seed),
                    "the run's seed (every component's generator is derived from it)");
  add_params_protocol(params);

  m.def("component_seed", &component_seed, py::arg("run_seed"), py::arg("component"),
        "The seed of one component's generator, derived from the run seed (SplitMix64).");

  py::class_<EpisodeRecord> record(m, "EpisodeRecord",
                                   "What one episode did (a row of episodes.csv).");
  bind_record(record);

  py::class_<AgentStep>(m, "AgentStep", "What one Agent.step did.")
      .def_readonly("episode", &AgentStep::episode, "0-based episode index")
      .def_readonly("action", &AgentStep::action,
                    "action taken (0 left, 1 right, 2 forward); -1 at an episode start")
      .def_readonly("reward", &AgentStep::reward)
      .def_readonly("outcome", &AgentStep::outcome)
      .def_readonly("winner", &AgentStep::winner, "GTSOM winner after the step")
      .def_readonly("state", &AgentStep::state, "Markov state after the step")
      .def_readonly("new_state", &AgentStep::new_state, "whether that state was created now")
      .def_readonly("true_pose", &AgentStep::true_pose, "simulator's pose (evaluation only)")
      .def_readonly("estimated_pose", &AgentStep::estimated_pose, "mapper's estimate")
      .def_readonly("episode_step", &AgentStep::episode_step)
      .def_readonly("exploration_bonus", &AgentStep::exploration_bonus,
                    "learning-only bonus the learner got on top of reward (frontier bonus); "
                    "in no recorded reward")
      .def("__repr__", [](const AgentStep& s) {
        std::ostringstream os;
        os << "AgentStep(action=" << s.action << ", reward=" << s.reward
           << ", outcome=" << static_cast<int>(s.outcome) << ", winner=" << s.winner
           << ", state=" << s.state << ", episode_step=" << s.episode_step << ")";
        return os.str();
      });

  py::class_<Agent>(m, "Agent", R"doc(
The agent of the paper: a World, a Gtsom and a GridMapper, a state identifier and a QLearner,
stepped together (World -> Gtsom + GridMapper -> StateSpace -> QLearner -> action).

``run(n)`` and ``run_episode()`` run in C++ with the GIL released. ``gtsom``, ``learner`` and
``state_space`` are snapshots (copies); ``world`` and ``mapper`` are live views that keep the
agent alive, for inspection only.

One agent may be shared between Python threads: while ``run``, ``run_episode`` or
``evaluate(agent)`` runs (GIL released), any other call on the agent, or on its live ``world``
or ``mapper``, from another thread raises RuntimeError ("Agent: busy in run() on another
thread", "World: busy in Agent.run() on another thread"); it does not wait. A call on the
agent also raises while its world or mapper is busy in a call of its own.
)doc")
      .def(py::init<Maze, AgentParams>(), py::arg("maze"), py::arg("params") = AgentParams{})
      .def("begin_episode", guarded(py::overload_cast<>(&Agent::begin_episode)),
           "start an episode at a random start")
      .def("begin_episode", guarded(py::overload_cast<int>(&Agent::begin_episode)),
           py::arg("start_index"),
           "start an episode at maze.starts[start_index] (IndexError for a bad index)")
      .def("step", guarded(&Agent::step), "one primitive step of the running episode")
      .def(
          "begin_episode",
          [](Agent& a, const RangeScan& scan, const Pose2D& start_pose) {
            WorldStep first;
            first.scan = scan;
            first.true_pose = start_pose;
            idle(a).begin_episode(first);
          },
          py::arg("scan"), py::arg("start_pose"),
          "start an episode on an observation made outside the agent (a live robot): the scan "
          "at the start and the start pose the mapper is told; the agent's world is not "
          "touched. ValueError for a scan of another ray count than world.n_rays")
      .def("choose_action", guarded(&Agent::choose_action),
           "the action of the current state (0 left, 1 right, 2 forward), chosen as step() "
           "chooses it; once per step, then observe() what it did")
      .def(
          "observe",
          [](Agent& a, const RangeScan& scan, const Odometry& odometry, double reward,
             Outcome outcome, int episode_step, const std::optional<Pose2D>& true_pose) {
            WorldStep ws;
            ws.scan = scan;
            ws.odometry = odometry;
            ws.reward = reward;
            ws.outcome = outcome;
            ws.episode_step = episode_step;
            if (true_pose) {
              ws.true_pose = *true_pose;
            } else {
              const double nan = std::numeric_limits<double>::quiet_NaN();
              ws.true_pose = Pose2D{nan, nan, nan};
            }
            return idle(a).observe(ws);
          },
          py::arg("scan"), py::arg("odometry"), py::arg("reward"), py::arg("outcome"),
          py::arg("episode_step"), py::arg("true_pose") = py::none(),
          "what the chosen action did, observed outside the agent: the scan and odometry "
          "increment after it, the task's reward and outcome (RUNNING, or how the episode "
          "ends), the episode's step count, and the true pose when known (the mapper's error "
          "figures). Returns the AgentStep, as step() does")
      .def_property_readonly("in_episode", guarded(&Agent::in_episode))
      .def(
          "run_episode",
          [](Agent& a) {
            const BusyGuard busy = busy_agent(a, "run_episode()");
            py::gil_scoped_release release;
            return a.run_episode();
          },
          "a whole episode, GIL released; returns its EpisodeRecord")
      .def(
          "run",
          [](Agent& a, int n_episodes) {
            const BusyGuard busy = busy_agent(a, "run()");
            py::gil_scoped_release release;
            return a.run(n_episodes);
          },
          py::arg("n_episodes"), "n episodes, GIL released; returns their EpisodeRecords")
      .def_property_readonly("history", guarded(&Agent::history),
                             "records of every finished episode")
      .def_property_readonly("total_steps", guarded(&Agent::total_steps))
      .def_property(
          "recording", guarded(&Agent::recording),
          py::cpp_function(guarded(&Agent::set_recording), py::arg("self"), py::arg("value")),
          "keep a trace of every observation from now on (off by default)")
      .def("clear_trace", guarded(&Agent::clear_trace))
      .def_property(
          "learning", guarded(&Agent::learning),
          py::cpp_function(guarded(&Agent::set_learning), py::arg("self"), py::arg("value")),
          "True (default): epsilon-greedy with Q-updates. False: greedy actions "
          "(ties broken at random by the learner's generator, "
          "QLearner.sample_greedy_action), no reward reaches the learner; the network and "
          "mapper still adapt. Not saved. Switch between episodes only")
      .def("set_maze", guarded(&Agent::set_maze), py::arg("maze"), py::arg("new_place") = false,
           "keep what was learnt and change the world, between episodes. new_place False (a "
           "moved goal, a closed door): the map, states and Q-values stay. True (another "
           "building): the map starts empty and the states go with their Q-values; the network "
           "stays, and with state_space.unit_prior each unit's mean Q-values seed its new "
           "states. ValueError for a maze the robot does not fit (nothing changes)")
      .def("reseed_world", guarded(&Agent::reseed_world), py::arg("seed"),
           "reseed the world's generator (noise, start draws), between episodes")
      .def("set_q_values", guarded(&Agent::set_q_values), py::arg("state"), py::arg("values"),
           "overwrite one state's Q-values in the agent's learner (a hand-made policy)")
      .def(
          "trace",
          [](const Agent& a) {
            // Busy while the columns are made: allocating them may run Python code (a garbage
            // collection) that lets another thread in, and `t` refers into the agent.
            const BusyGuard busy = busy_agent(a, "trace()");
            const auto& t = a.trace();
            const auto n = static_cast<py::ssize_t>(t.size());
            py::array_t<std::int64_t> episode(n), step(n), action(n), outcome(n), winner(n),
                state(n);
            py::array_t<double> reward(n), bonus(n), tx(n), ty(n), tt(n), ex(n), ey(n), et(n);
            for (py::ssize_t i = 0; i < n; ++i) {
              const AgentStep& s = t[static_cast<std::size_t>(i)];
              episode.mutable_at(i) = s.episode;
              step.mutable_at(i) = s.episode_step;
              action.mutable_at(i) = s.action;
              outcome.mutable_at(i) = static_cast<std::int64_t>(s.outcome);
              winner.mutable_at(i) = s.winner;
              state.mutable_at(i) = s.state;
              reward.mutable_at(i) = s.reward;
              bonus.mutable_at(i) = s.exploration_bonus;
              tx.mutable_at(i) = s.true_pose.x;
              ty.mutable_at(i) = s.true_pose.y;
              tt.mutable_at(i) = s.true_pose.theta;
              ex.mutable_at(i) = s.estimated_pose.x;
              ey.mutable_at(i) = s.estimated_pose.y;
              et.mutable_at(i) = s.estimated_pose.theta;
            }
            py::dict d;
            d["episode"] = episode;
            d["episode_step"] = step;
            d["action"] = action;
            d["reward"] = reward;
            d["exploration_bonus"] = bonus;
            d["outcome"] = outcome;
            d["winner"] = winner;
            d["state"] = state;
            d["true_x"] = tx;
            d["true_y"] = ty;
            d["true_theta"] = tt;
            d["est_x"] = ex;
            d["est_y"] = ey;
            d["est_theta"] = et;
            return d;
          },
          "the trace kept so far as columns: a dict of numpy arrays (copies), one row per "
          "observation (action -1 marks an episode start)")
      .def_property_readonly(
          "params", [](const Agent& a) { return AgentParams(idle(a).params()); },
          "the parameters (a copy)")
      .def_property_readonly(
          "maze", [](const Agent& a) { return Maze(idle(a).maze()); }, "the maze (a copy)")
      .def_property_readonly(
          "gtsom", [](const Agent& a) { return Gtsom(idle(a).gtsom()); },
          "the network (a snapshot: a copy that does not follow the agent)")
      .def_property_readonly(
          "learner", [](const Agent& a) { return QLearner(idle(a).learner()); },
          "the Q-learner (a snapshot: a copy)")
      .def_property_readonly(
          "state_space",
          [](const Agent& a) {
            std::stringstream buf;
            idle(a).state_space().save(buf);
            return load_state_space(buf);
          },
          "the state identifier (a snapshot: a copy)")
      .def_property_readonly("world", guarded(&Agent::world),
                             py::return_value_policy::reference_internal,
                             "the world, live (keeps the agent alive); inspect it, do not step "
                             "it: stepping it behind the agent's back desynchronises the agent")
      .def_property_readonly("mapper", guarded(&Agent::mapper),
                             py::return_value_policy::reference_internal,
                             "the mapper, live (keeps the agent alive); inspect it, do not "
                             "update it")
      .def(
          "to_bytes", [](const Agent& a, const std::string& tag) { return save_bytes(a, tag); },
          py::arg("tag") = kDefaultCheckpointTag,
          "the whole agent as a versioned checkpoint (between episodes only); `tag` is stored "
          "and must match on load")
      .def_static(
          "from_bytes",
          [](Maze maze, AgentParams params, const py::bytes& data, const std::string& tag) {
            return load_bytes(
                [&](std::istream& is) {
                  return Agent::load(std::move(maze), std::move(params), is, tag);
                },
                data);
          },
          py::arg("maze"), py::arg("params"), py::arg("data"),
          py::arg("tag") = kDefaultCheckpointTag,
          "an agent from to_bytes() for the same maze and params; RuntimeError on a wrong, "
          "corrupt or mismatched checkpoint")
      .def_static("checkpoint_tag", &load_bytes_of<&Agent::checkpoint_tag>, py::arg("data"),
                  "the tag stored in a checkpoint")
      .def("__repr__", [](const Agent& a) {
        std::ostringstream os;
        os << "Agent(maze=" << idle(a).maze().name() << ", episodes=" << a.history().size()
           << ", steps=" << a.total_steps() << ", units=" << a.gtsom().n_units()
           << ", states=" << a.state_space().n_states() << ")";
        return os.str();
      });
}

}  // namespace gtsom_nav::bindings
