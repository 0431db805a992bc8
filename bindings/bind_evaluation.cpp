// Python bindings of the greedy evaluation (evaluation.hpp): EvaluationParams,
// EvaluationEpisode, evaluation_seed, evaluate.
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.hpp"
#include "busy_agent.hpp"
#include "gtsom_nav/evaluation.hpp"
#include "params_util.hpp"

namespace py = pybind11;

namespace gtsom_nav::bindings {

namespace {

py::dict episode_to_dict(const EvaluationEpisode& e) {
  py::dict d;
  d["eval_episode"] = e.eval_episode;
  d["start_index"] = e.start_index;
  d["total_reward"] = e.total_reward;
  d["steps"] = e.steps;
  d["outcome"] = e.outcome;
  d["new_states"] = e.new_states;
  d["final_position_error"] = e.final_position_error;
  d["noise_seed"] = e.noise_seed;
  return d;
}

}  // namespace

void bind_evaluation(py::module_& m) {
  py::class_<EvaluationParams> params(m, "EvaluationParams", "How a greedy evaluation runs.");
  params.def(py::init<>());
  bind_fields(params);
  add_params_protocol(params);

  py::class_<EvaluationEpisode>(m, "EvaluationEpisode",
                                "One greedy evaluation episode (a row of evaluation.csv).")
      .def_readonly("eval_episode", &EvaluationEpisode::eval_episode,
                    "0-based within the evaluation")
      .def_readonly("start_index", &EvaluationEpisode::start_index, "which start pose")
      .def_readonly("total_reward", &EvaluationEpisode::total_reward, "sum of the step rewards")
      .def_readonly("steps", &EvaluationEpisode::steps, "primitive steps taken")
      .def_readonly("outcome", &EvaluationEpisode::outcome, "Outcome.goal, collision or timeout")
      .def_readonly("new_states", &EvaluationEpisode::new_states,
                    "states the evaluation copy created")
      .def_readonly("final_position_error", &EvaluationEpisode::final_position_error,
                    "mapper's position error at the last step, metres")
      .def_readonly("noise_seed", &EvaluationEpisode::noise_seed,
                    "the seed of the copy's world generator")
      .def("to_dict", &episode_to_dict)
      .def("__repr__", [](const EvaluationEpisode& e) {
        std::ostringstream os;
        os << "EvaluationEpisode(eval_episode=" << e.eval_episode
           << ", start_index=" << e.start_index << ", total_reward=" << e.total_reward
           << ", steps=" << e.steps << ", outcome=" << static_cast<int>(e.outcome) << ")";
        return os.str();
      });

  m.def("evaluation_seed", &evaluation_seed, py::arg("run_seed"), py::arg("index"),
        py::arg("eval_episode"),
        "The noise seed of evaluation episode eval_episode of evaluation index of a run "
        "(SplitMix64 mixes of the run seed, a fixed tag, the index and the episode).");
  m.def(
      "evaluate",
      [](const Agent& agent, const EvaluationParams& params) {
        const BusyGuard busy = busy_agent(agent, "evaluate()");
        py::gil_scoped_release release;
        return evaluate(agent, params);
      },
      py::arg("agent"), py::arg("params") = EvaluationParams{},
      R"doc(Greedy evaluation of the agent's current policy on copies of it: every start pose
in turn, params.episodes_per_start rounds, epsilon 0 (ties broken at random: QLearner.sample_greedy_action), no Q-update; each
episode on a fresh copy whose world noise comes from evaluation_seed(run seed, params.index,
episode). The agent is not changed. RuntimeError mid-episode, ValueError for bad params.
Runs with the GIL released; meanwhile any other call on the agent from another thread raises
RuntimeError ("Agent: busy in evaluate() on another thread"), and so does this one while the
agent is busy. Returns a list of EvaluationEpisode.)doc");
}

}  // namespace gtsom_nav::bindings
