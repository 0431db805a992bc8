// Python bindings of the Q-learner (q_learner.hpp).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.hpp"
#include "busy.hpp"
#include "checkpoint_pickle.hpp"
#include "gtsom_nav/q_learner.hpp"
#include "hints.hpp"
#include "numpy_util.hpp"
#include "params_util.hpp"

namespace py = pybind11;

namespace gtsom_nav::bindings {

namespace {

py::array_t<double> to_array(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

}  // namespace

void bind_q_learner(py::module_& m) {
  bind_enum<PlanningOrder>(
      m, "PlanningOrder",
      {{"random", PlanningOrder::random}, {"prioritized", PlanningOrder::prioritized}});
  bind_enum<RewardMode>(m, "RewardMode",
                        {{"sum", RewardMode::sum}, {"semi_markov", RewardMode::semi_markov}});

  py::class_<QLearnerParams> params(
      m, "QLearnerParams",
      "Parameters of the Q-learner; defaults are the paper's "
      "values (docs/design.md §3). Keyword-constructible and validated.");
  params.def(py::init<>());
  bind_fields(params);
  add_params_protocol(params);

  py::class_<QLearner>(m, "QLearner", R"doc(
Epsilon-greedy tabular Q-learning with held decisions over a state set that grows and shrinks.

Drive it once per primitive step: ``a = q.act(observation)`` (adds a new state, keeps the held
action while the state stays the same, else updates the state the decision was made in and
decides anew), then ``q.observe_reward(r)``; at a goal or collision ``q.end_episode(True)``
(bootstrap 0), at a time-out ``q.end_episode(False, state)``. ``q.remove_states(ids)`` when the
state identifier drops states. Random draws come from the learner's own seeded generator.

Every array returned is a copy. No call releases the GIL; like every native object, a learner
raises RuntimeError ("QLearner: busy in <call> on another thread") rather than wait if a call
finds it inside a GIL-free call on another thread.
)doc")
      .def(py::init<QLearnerParams, std::uint64_t>(), py::arg("params") = QLearnerParams{},
           py::arg("seed") = kDefaultSeed)
      .def("add_state", guarded(&QLearner::add_state), py::arg("state"),
           py::arg("inherit_from") = kNoState, py::arg("shifted") = false,
           "Create a state's Q-values: a copy of inherit_from's (shifted=True: shifted so that "
           "its best action is at initial_value), or initial_value. ValueError for a negative "
           "or existing id, IndexError for an unknown inherit_from.")
      .def("remove_state", guarded(&QLearner::remove_state), py::arg("state"),
           "Drop a state and its per-state data; False if unknown. A decision held in it is "
           "dropped without an update.")
      .def("remove_states", guarded(&QLearner::remove_states), py::arg("states"),
           "Drop several states (e.g. StateSpace.remove_unit's result); returns how many. "
           "All or nothing: ValueError for an id listed twice, IndexError for an unknown one, "
           "and then no state is removed.")
      .def("has_state", guarded(&QLearner::has_state), py::arg("state"))
      .def("__contains__", guarded(&QLearner::has_state), py::arg("state"))
      .def("__len__", guarded(&QLearner::n_states))
      .def_property_readonly("n_states", guarded(&QLearner::n_states))
      .def(
          "states",
          [](const QLearner& q) {
            const auto ids = idle(q).states();
            py::array_t<std::int64_t> out(static_cast<py::ssize_t>(ids.size()));
            std::copy(ids.begin(), ids.end(), out.mutable_data());
            return out;
          },
          "ids of every state with Q-values, sorted; a copy")
      .def("act", guarded(py::overload_cast<const StateObservation&>(&QLearner::act)),
           py::arg("observation"),
           "add_state(obs.state, obs.inherit_from, obs.frontier) if obs.is_new, then "
           "act(obs.state)")
      .def("act", guarded(py::overload_cast<StateId>(&QLearner::act)), py::arg("state"),
           "The action for the current state (held while the state stays the same; on a "
           "change the held decision is updated first). IndexError for an unknown state.")
      .def("observe_reward", guarded(&QLearner::observe_reward), py::arg("reward"),
           "The reward of the primitive step just taken (finite). RuntimeError before the "
           "first act() of an episode.")
      .def("end_episode", guarded(&QLearner::end_episode), py::arg("terminal"),
           py::arg("next_state") = kNoState,
           "terminal=True (goal, collision): update the held decision with bootstrap 0. "
           "terminal=False (time-out): bootstrap from next_state, or drop it if next_state is "
           "-1. Then clear the held decision.")
      .def("learn_outcome", guarded(&QLearner::learn_outcome), py::arg("state"), py::arg("action"),
           py::arg("return_value"),
           "What an action would give, learnt without taking it: a terminal one-step update of "
           "(state, action) toward return_value, counted as an update of the pair; a decision "
           "held in state with this action ends first (the next act decides anew). IndexError "
           "for an unknown state or action, ValueError for a return not finite or beyond 1e100")
      .def("reset_episode", guarded(&QLearner::reset_episode),
           "Forget the held decision without an update; Q-values stay.")
      .def(
          "q_values", [](const QLearner& q, StateId s) { return to_array(idle(q).q_values(s)); },
          py::arg("state"), "Q-values of one state (a copy); IndexError for an unknown state")
      .def(
          "set_q_values",
          [](QLearner& q, StateId s, const ArrayLike& values) {
            auto arr = as_real_array(values, "values", 1);
            require_finite(arr.data(), arr.shape(0), "values");
            idle(q).set_q_values(s, std::vector<double>(arr.data(), arr.data() + arr.shape(0)));
          },
          py::arg("state"), py::arg("values"),
          "Overwrite one state's Q-values (n_actions finite values).")
      .def_property_readonly_static(
          "TRACE_CUTOFF", [](const py::object&) { return QLearner::kTraceCutoff; },
          "a trace below this (absolute; traces are in [0, 1]) is dropped as 0")
      .def(
          "traces", [](const QLearner& q, StateId s) { return to_array(idle(q).traces(s)); },
          py::arg("state"),
          "eligibility traces of one state, n_actions values in [0, 1] (a copy); IndexError "
          "for an unknown state")
      .def_property_readonly("n_active_traces", guarded(&QLearner::n_active_traces),
                             "number of states with a live (nonzero) trace")
      .def(
          "update_counts",
          [](const QLearner& q, StateId s) {
            const auto c = idle(q).update_counts(s);
            py::array_t<std::int64_t> out(static_cast<py::ssize_t>(c.size()));
            std::copy(c.begin(), c.end(), out.mutable_data());
            return out;
          },
          py::arg("state"),
          "updates made of each action of one state (the n of the count bonus; a copy)")
      .def(
          "model",
          [](const QLearner& q, StateId s, int action) -> py::object {
            const auto t = idle(q).model(s, action);
            if (!t) return py::none();
            return py::make_tuple(t->return_value, t->bootstrap, t->next_state);
          },
          py::arg("state"), py::arg("action"),
          "the planning model of (state, action): (return, bootstrap, next_state), the last "
          "real outcome of that decision (bootstrap = discount^m, 0 and next_state -1 when "
          "terminal), or None when there is none (planning off, never updated, or dropped "
          "since its next state was removed); IndexError for an unknown state or action")
      .def_property_readonly("n_modelled", guarded(&QLearner::n_modelled),
                             "number of (state, action) pairs with a planning model")
      .def_property_readonly("n_planning_updates", guarded(&QLearner::n_planning_updates),
                             "Dyna-Q planning updates made so far")
      .def("value", guarded(&QLearner::value), py::arg("state"), "max_a Q(state, a)")
      .def("greedy_action", guarded(&QLearner::greedy_action), py::arg("state"),
           "argmax_a Q(state, a), the lowest index on ties (no random draw)")
      .def("sample_greedy_action", guarded(&QLearner::sample_greedy_action), py::arg("state"),
           "argmax_a Q(state, a), ties broken at random by the learner's generator (one draw; "
           "what greedy evaluation uses)")
      .def(
          "q_table",
          [](const QLearner& q) {
            const auto ids = idle(q).states();
            const auto n = static_cast<py::ssize_t>(ids.size());
            const auto k = static_cast<py::ssize_t>(q.params().n_actions);
            py::array_t<std::int64_t> id(n);
            py::array_t<double> values({n, k});
            auto w = values.mutable_unchecked<2>();
            for (py::ssize_t r = 0; r < n; ++r) {
              id.mutable_at(r) = ids[static_cast<std::size_t>(r)];
              const auto row = q.q_values(ids[static_cast<std::size_t>(r)]);
              for (py::ssize_t a = 0; a < k; ++a) w(r, a) = row[static_cast<std::size_t>(a)];
            }
            return py::make_tuple(id, values);
          },
          "(ids, values): the sorted state ids and their (n_states, n_actions) Q-values; copies")
      .def_property_readonly(
          "params", [](const QLearner& q) { return QLearnerParams(idle(q).params()); },
          "the parameters (a copy)")
      .def_property_readonly("seed", guarded(&QLearner::seed), "the generator's seed")
      .def_property_readonly("current_state", guarded(&QLearner::current_state),
                             "state of the held decision, or -1")
      .def_property_readonly("current_action", guarded(&QLearner::current_action),
                             "the held action, or -1")
      .def_property_readonly("pending_steps", guarded(&QLearner::pending_steps),
                             "primitive steps since the held decision was made")
      .def_property_readonly("pending_return", guarded(&QLearner::pending_return),
                             "return accumulated so far for the held decision")
      .def_property_readonly("n_updates", guarded(&QLearner::n_updates), "Q-updates made so far")
      .def_property_readonly("n_decisions", guarded(&QLearner::n_decisions),
                             "decisions made so far")
      .def_property_readonly("n_explorations", guarded(&QLearner::n_explorations),
                             "decisions that took the random branch")
      .def("to_bytes", &save_bytes<QLearner>,
           "the whole learner (generator state included), versioned")
      .def_static("from_bytes", &load_bytes_of<&QLearner::load>, py::arg("data"),
                  "a learner from to_bytes(); RuntimeError on a wrong or corrupt buffer")
      .def("__getstate__", &save_bytes<QLearner>)
      .def("__repr__", [](const QLearner& q) {
        std::ostringstream os;
        os << "QLearner(n_states=" << idle(q).n_states() << ", n_actions=" << q.params().n_actions
           << ", n_updates=" << q.n_updates() << ", seed=" << q.seed() << ")";
        return os.str();
      });
  def_checkpoint_setstate<QLearner>(m.attr("QLearner"), &load_bytes_of<&QLearner::load>);
}

}  // namespace gtsom_nav::bindings
