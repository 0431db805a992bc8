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

void bind_evaluation(py::module_& m) {
  py::class_<EvaluationParams> params(m, "EvaluationParams", "How a greedy evaluation runs.");
  params.def(py::init<>());
  bind_fields(params);
  add_params_protocol(params);

  py::class_<EvaluationEpisode> episode(m, "EvaluationEpisode",
                                        "One greedy evaluation episode (a row of evaluation.csv).");
  bind_record(episode);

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
