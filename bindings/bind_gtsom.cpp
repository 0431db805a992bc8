// Python bindings of the GTSOM network (gtsom.hpp).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.hpp"
#include "busy.hpp"
#include "checkpoint_pickle.hpp"
#include "gtsom_nav/gtsom.hpp"
#include "hints.hpp"
#include "numpy_util.hpp"
#include "params_util.hpp"

namespace py = pybind11;

namespace gtsom_nav::bindings {

namespace {

py::array_t<std::int64_t> to_array(const std::vector<UnitId>& v) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

// Raises ValueError naming the first element the network refuses (NaN, infinite, or beyond
// Gtsom::kMaxAbsInput), as name[i] for one input or name[row, column] for a batch.
void require_network_input(const double* data, py::ssize_t n, int input_dim, const char* name,
                           bool batch) {
  const auto bad = Gtsom::first_bad_input(data, n);
  if (bad < 0) return;
  std::ostringstream msg;
  msg << name << "[";
  if (batch) msg << bad / input_dim << ", ";
  msg << bad % input_dim << "] is " << Gtsom::why_refused(data[bad]);
  throw py::value_error(msg.str());
}

}  // namespace

void bind_gtsom(py::module_& m) {
  bind_enum<StimulusMode>(m, "StimulusMode",
                          {{"all_units", StimulusMode::all_units},
                           {"winner_and_neighbours", StimulusMode::winner_and_neighbours},
                           {"winner_only", StimulusMode::winner_only}});

  bind_enum<RemovalGuard>(m, "RemovalGuard",
                          {{"none", RemovalGuard::none},
                           {"once_habituated", RemovalGuard::once_habituated},
                           {"min_age", RemovalGuard::min_age}});

  bind_enum<EdgeAging>(m, "EdgeAging",
                       {{"every_win", EdgeAging::every_win}, {"novel_win", EdgeAging::novel_win}});

  py::class_<GtsomParams> params(
      m, "GtsomParams",
      "Parameters of the GTSOM network; the defaults are this library's reading of eqs. 1-6 "
      "(docs/design.md §2.3), GtsomParams.paper() the paper's, literally (docs/design.md §3). "
      "Keyword-constructible and validated.");
  params.def(py::init<>());
  params.def_static("paper", &GtsomParams::paper,
                    "The paper's reading, literally: every value of docs/design.md §3, eq. 3 "
                    "stimulating every unit, no cap on e_v, removal guarded by once_habituated.");
  bind_fields(params);
  add_params_protocol(params);

  py::class_<GtsomStep>(m, "GtsomStep", "What one call of Gtsom.step did.")
      .def_readonly("winner", &GtsomStep::winner, "id of the best-matching unit v")
      .def_readonly("second", &GtsomStep::second, "id of the second-best unit s, or -1")
      .def_readonly("distance", &GtsomStep::distance,
                    "quantisation error ||z - w_v|| before adaptation")
      .def_readonly("inserted", &GtsomStep::inserted, "id of the unit created now, or -1")
      .def_readonly("removed", &GtsomStep::removed, "ids of the units removed now (a list)")
      .def("__repr__", [](const GtsomStep& s) {
        std::ostringstream os;
        os << "GtsomStep(winner=" << s.winner << ", second=" << s.second
           << ", distance=" << s.distance << ", inserted=" << s.inserted << ", removed=[";
        for (std::size_t i = 0; i < s.removed.size(); ++i) os << (i ? ", " : "") << s.removed[i];
        os << "])";
        return os.str();
      });

  py::class_<Gtsom>(m, "Gtsom", R"doc(
A growing temporal self-organizing map (GTSOM).

Each step takes one raw input vector x (length ``input_dim``), passes it through the
differentiator-integrator memory, and lets the units compete for z = [x, y]. The network
inserts units where the input is new, adapts the winner and its neighbours, habituates, and
removes old edges and unused units. Unit ids are stable and never reused.

Every array property returns a new array (a copy): it does not change as the network learns.
One network may be shared between Python threads: while ``step_many`` runs (GIL released),
any other call on the network from another thread raises RuntimeError ("Gtsom: busy in
step_many() on another thread"); it does not wait.
)doc")
      .def(py::init<int, GtsomParams>(), py::arg("input_dim"), py::arg("params") = GtsomParams{},
           "Create an empty network for inputs of ``input_dim`` components.")
      .def(
          "step",
          [](Gtsom& g, const ArrayLike& x) {
            auto arr = as_real_array(x, "x", 1);  // may run Python code: check idle after it
            idle(g);
            if (arr.shape(0) != g.input_dim()) {
              throw py::value_error("x: expected " + std::to_string(g.input_dim()) +
                                    " components (input_dim), got " + std::to_string(arr.shape(0)));
            }
            require_network_input(arr.data(), arr.shape(0), g.input_dim(), "x", false);
            return g.step(arr.data());
          },
          py::arg("x"),
          "One step on a 1-D input of any real dtype (contiguous or not). Returns a GtsomStep. "
          "Raises (and changes nothing) on a wrong length, NaN/inf or a non-numeric array.")
      .def(
          "step_many",
          [](Gtsom& g, const ArrayLike& xs) {
            auto arr = as_real_array(xs, "X", 2);
            // Busy from here (raises if it already is) to the end, GIL-free part included.
            BusyGuard busy(&g, "Gtsom", "step_many()");
            if (arr.shape(1) != g.input_dim()) {
              throw py::value_error("X: expected shape (T, " + std::to_string(g.input_dim()) +
                                    "), got (" + std::to_string(arr.shape(0)) + ", " +
                                    std::to_string(arr.shape(1)) + ")");
            }
            require_network_input(arr.data(), arr.size(), g.input_dim(), "X", true);
            const py::ssize_t t_max = arr.shape(0);
            py::array_t<std::int64_t> winners(t_max);
            std::int64_t* out = winners.mutable_data();
            const double* data = arr.data();
            {
              py::gil_scoped_release release;
              for (py::ssize_t t = 0; t < t_max; ++t) {
                out[t] = g.step(data + t * g.input_dim()).winner;
              }
            }
            return winners;
          },
          py::arg("X"),
          "Run one step per row of a (T, input_dim) array in C++ (the GIL released); returns "
          "the T winner ids. The whole array is checked before the first step. While it runs, "
          "any other call on this network (from another thread) raises RuntimeError.")
      .def("reset_memory", guarded(&Gtsom::reset_memory),
           "Clear the temporal memory (e.g. at an episode start); units and edges stay.")
      .def_property_readonly("input_dim", guarded(&Gtsom::input_dim))
      .def_property_readonly("weight_dim", guarded(&Gtsom::weight_dim),
                             "dimension of z: 2*input_dim with temporal memory, else input_dim")
      .def_property_readonly("n_units", guarded(&Gtsom::n_units))
      .def_property_readonly("n_edges", guarded(&Gtsom::n_edges))
      .def_property_readonly("steps", guarded(&Gtsom::steps), "steps taken so far")
      .def_property_readonly(
          "params", [](const Gtsom& g) { return GtsomParams(idle(g).params()); },
          "the parameters (a copy)")
      .def_property_readonly("max_distance_seen", guarded(&Gtsom::max_distance_seen),
                             "the running maximum p(t) of eq. 5")
      .def_property_readonly(
          "ids", [](const Gtsom& g) { return to_array(idle(g).ids()); },
          "unit ids in storage order (the row order of weights and habituation); a copy")
      .def_property_readonly("weights", guarded(&Gtsom::weights),
                             "weights, (n_units, weight_dim), rows in ids order; a copy")
      .def_property_readonly("habituation", guarded(&Gtsom::habituation),
                             "habituation of each unit, in ids order; a copy")
      .def_property_readonly(
          "edges",
          [](const Gtsom& g) {
            const auto el = idle(g).edges();
            py::array_t<std::int64_t> out(
                {static_cast<py::ssize_t>(el.endpoints.size()), static_cast<py::ssize_t>(2)});
            auto w = out.mutable_unchecked<2>();
            for (std::size_t k = 0; k < el.endpoints.size(); ++k) {
              w(k, 0) = el.endpoints[k].first;
              w(k, 1) = el.endpoints[k].second;
            }
            return out;
          },
          "edges as (n_edges, 2) unit ids, each row (a, b) with a < b, rows sorted; a copy")
      .def_property_readonly(
          "edge_ages",
          [](const Gtsom& g) {
            const auto el = idle(g).edges();
            py::array_t<std::int64_t> out(static_cast<py::ssize_t>(el.ages.size()));
            std::copy(el.ages.begin(), el.ages.end(), out.mutable_data());
            return out;
          },
          "age of each edge, in the row order of edges; a copy")
      .def_property_readonly(
          "memory",
          [](const Gtsom& g) {
            idle(g);
            return py::make_tuple(Eigen::VectorXd(g.memory_integrator()),
                                  Eigen::VectorXd(g.memory_output()));
          },
          "the temporal memory (x_bar, y) of eq. 1; copies")
      .def_property_readonly(
          "last_input", [](const Gtsom& g) { return Eigen::VectorXd(idle(g).last_input()); },
          "the latest z = [x, y] the units saw; a copy")
      .def("weight", guarded(&Gtsom::weight), py::arg("unit_id"),
           "weight vector of one unit (a copy); IndexError for an unknown id")
      .def(
          "neighbours", [](const Gtsom& g, UnitId id) { return to_array(idle(g).neighbours(id)); },
          py::arg("unit_id"), "graph neighbours of one unit, sorted; IndexError for an unknown id")
      .def("__contains__", guarded(&Gtsom::has_unit), py::arg("unit_id"))
      .def("__len__", guarded(&Gtsom::n_units))
      .def(
          "groups",
          [](const Gtsom& g) {
            py::list out;
            for (const auto& grp : idle(g).groups()) out.append(to_array(grp));
            return out;
          },
          "connected components of the unit graph (the paper's groups): a list of id arrays, "
          "each sorted, ordered by smallest id")
      .def(
          "group_of",
          [](const Gtsom& g, UnitId id) {
            const std::vector<UnitId> grp = idle(g).group_of(id);
            return to_array(grp);
          },
          py::arg("unit_id"),
          "the group (connected component) of one unit, sorted; IndexError for an unknown id")
      .def(
          "group_labels",
          [](const Gtsom& g) {
            const auto labels = idle(g).group_labels();
            py::array_t<std::int64_t> out(static_cast<py::ssize_t>(labels.size()));
            std::copy(labels.begin(), labels.end(), out.mutable_data());
            return out;
          },
          "index into groups() of every unit, in ids order")
      .def("to_bytes", &save_bytes<Gtsom>, "the whole network in the versioned binary format")
      .def_static("from_bytes", &load_bytes_of<&Gtsom::load>, py::arg("data"),
                  "a network from to_bytes(); RuntimeError on a wrong or corrupt buffer")
      .def("__getstate__", &save_bytes<Gtsom>)
      .def("__repr__", [](const Gtsom& g) {
        std::ostringstream os;
        os << "Gtsom(input_dim=" << idle(g).input_dim() << ", n_units=" << g.n_units()
           << ", n_edges=" << g.n_edges() << ", n_groups=" << g.groups().size()
           << ", steps=" << g.steps() << ")";
        return os.str();
      });
  def_checkpoint_setstate<Gtsom>(m.attr("Gtsom"), &load_bytes_of<&Gtsom::load>);
}

}  // namespace gtsom_nav::bindings
