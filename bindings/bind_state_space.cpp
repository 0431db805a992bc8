// Python bindings of state identification (state_space.hpp).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <sstream>

#include "bindings.hpp"
#include "busy.hpp"
#include "checkpoint_pickle.hpp"
#include "gtsom_nav/state_space.hpp"
#include "params_util.hpp"
#include "repr.hpp"

namespace py = pybind11;

namespace gtsom_nav::bindings {

// A state space is marked busy by its StateSpace address (what an Agent registers): the
// subclasses check that one.
template <>
struct BusyParts<GtsomStateSpace> {
  static void require_idle(const GtsomStateSpace& s) {
    bindings::require_idle({static_cast<const StateSpace*>(&s)});
  }
};
template <>
struct BusyParts<GridStateSpace> {
  static void require_idle(const GridStateSpace& s) {
    bindings::require_idle({static_cast<const StateSpace*>(&s)});
  }
};

namespace {

/// Loads and checks that the checkpoint holds the expected kind (for pickling one class).
template <class T>
std::unique_ptr<T> load_as(const py::bytes& data, const char* name) {
  std::unique_ptr<StateSpace> any = load_bytes(&load_state_space, data);
  if (dynamic_cast<T*>(any.get()) == nullptr) {
    throw std::runtime_error(std::string("checkpoint does not hold a ") + name);
  }
  return std::unique_ptr<T>(static_cast<T*>(any.release()));
}

py::array_t<std::int64_t> to_array(const std::vector<StateId>& v) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

}  // namespace

void bind_state_space(py::module_& m) {
  bind_enum<StateSpaceKind>(m, "StateSpaceKind",
                            {{"gtsom", StateSpaceKind::gtsom}, {"grid", StateSpaceKind::grid}});

  bind_enum<AnchorMode>(
      m, "AnchorMode",
      {{"position", AnchorMode::position}, {"position_heading", AnchorMode::position_heading}});

  bind_enum<InheritScope>(m, "InheritScope",
                          {{"any_unit", InheritScope::any_unit},
                           {"same_group", InheritScope::same_group},
                           {"same_unit", InheritScope::same_unit},
                           {"same_unit_first", InheritScope::same_unit_first}});

  py::class_<StateSpaceParams> params(
      m, "StateSpaceParams",
      "Parameters of state identification, for both kinds (each reads its own fields). "
      "Defaults are the paper's reading. Keyword-constructible and validated.");
  params.def(py::init<>());
  bind_fields(params);
  add_params_protocol(params);

  py::class_<StateQuery>(m, "StateQuery",
                         "What the identifier is asked: winner unit, pose, winner's group.")
      .def(py::init([](UnitId winner, const Pose2D& pose, std::vector<UnitId> winner_group) {
             std::sort(winner_group.begin(), winner_group.end());
             return StateQuery{winner, pose, std::move(winner_group)};
           }),
           py::arg("winner") = StateQuery{}.winner, py::arg("pose") = StateQuery{}.pose,
           py::arg("winner_group") = std::vector<UnitId>{})
      .def_property("winner", field_getter(&StateQuery::winner), field_setter(&StateQuery::winner),
                    "winning GTSOM unit id (grid: ignored)")
      .def_property("pose", field_getter(&StateQuery::pose), field_setter(&StateQuery::pose),
                    "estimated pose (metres, radians)")
      .def_property(
          "winner_group", field_getter(&StateQuery::winner_group),
          field_setter(&StateQuery::winner_group),
          "units of the winner's group, sorted (Gtsom.group_of); read only with "
          "inherit_scope same_group or share_in_group (a list copy: assign, don't append)")
      .def("__repr__", [](const StateQuery& q) {
        return "StateQuery(winner=" + std::to_string(q.winner) + ", pose=" + repr_pose(q.pose) +
               ")";
      });

  py::class_<StateObservation>(m, "StateObservation",
                               "Which state, whether it is new, and what it inherits (or -1).")
      .def(py::init([](StateId state, bool is_new, StateId inherit_from, bool frontier) {
             return StateObservation{state, is_new, inherit_from, frontier};
           }),
           py::arg("state") = StateObservation{}.state,
           py::arg("is_new") = StateObservation{}.is_new,
           py::arg("inherit_from") = StateObservation{}.inherit_from,
           py::arg("frontier") = StateObservation{}.frontier)
      .def_property("state", field_getter(&StateObservation::state),
                    field_setter(&StateObservation::state), "the current state id")
      .def_property("is_new", field_getter(&StateObservation::is_new),
                    field_setter(&StateObservation::is_new), "True when this call created it")
      .def_property("inherit_from", field_getter(&StateObservation::inherit_from),
                    field_setter(&StateObservation::inherit_from),
                    "for a new state: the state whose Q-values it should copy, or -1")
      .def_property("frontier", field_getter(&StateObservation::frontier),
                    field_setter(&StateObservation::frontier),
                    "for a new state, with frontier_optimism: no state covered the pose (its "
                    "inherited values start shifted, their best at the initial value)")
      .def(
          "__eq__",
          [](const StateObservation& a, const StateObservation& b) {
            return a.state == b.state && a.is_new == b.is_new && a.inherit_from == b.inherit_from &&
                   a.frontier == b.frontier;
          },
          py::arg("other"))
      .def("__repr__", [](const StateObservation& o) {
        return "StateObservation(state=" + std::to_string(o.state) +
               ", is_new=" + (o.is_new ? "True" : "False") +
               ", inherit_from=" + std::to_string(o.inherit_from) +
               (o.frontier ? ", frontier=True)" : ")");
      });
  m.attr("NO_STATE") = kNoState;

  py::class_<StateInfo>(m, "StateInfo", "A stored state: id, owning unit (-1: grid), anchor.")
      .def_readonly("id", &StateInfo::id, "state id")
      .def_readonly("unit", &StateInfo::unit, "owning GTSOM unit, or -1 for a grid state")
      .def_readonly("anchor", &StateInfo::anchor,
                    "the pose that created it (GTSOM) or the cell and heading-bin centre (grid)")
      .def("__repr__", [](const StateInfo& s) {
        return "StateInfo(id=" + std::to_string(s.id) + ", unit=" + std::to_string(s.unit) +
               ", anchor=" + repr_pose(s.anchor) + ")";
      });

  py::class_<StateSpace>(m, "StateSpace", R"doc(
Turns (winner unit, estimated pose) into a discrete state id. Build one with
``make_state_space(params)`` or as GtsomStateSpace / GridStateSpace.

State ids are stable and never reused. Every list or array returned is a copy. No call releases
the GIL; like every native object, an identifier raises RuntimeError ("GtsomStateSpace: busy
in <call> on another thread") rather than wait if a call finds it inside a GIL-free call on
another thread.
)doc")
      .def("identify", guarded(&StateSpace::identify), py::arg("query"),
           "The state for a StateQuery; creates one when none matches. ValueError (nothing "
           "changed) on a non-finite pose or, for GTSOM states, a winner < 0.")
      .def(
          "identify",
          [](StateSpace& s, UnitId winner, const Pose2D& pose, std::vector<UnitId> winner_group) {
            std::sort(winner_group.begin(), winner_group.end());
            return idle(s).identify(StateQuery{winner, pose, std::move(winner_group)});
          },
          py::arg("winner"), py::arg("pose"), py::arg("winner_group") = std::vector<UnitId>{},
          "identify(StateQuery(winner, pose, winner_group))")
      .def(
          "remove_unit",
          [](StateSpace& s, UnitId unit) {
            // From Python a unit that owns no state is a caller's mistake (a wrong id): refused,
            // nothing changed. (The Agent calls the C++ method for every pruned unit, owning
            // states or not.)
            if (auto* g = dynamic_cast<GtsomStateSpace*>(&idle(s));
                g != nullptr && g->states_of_unit(unit).empty())
              throw py::index_error("GtsomStateSpace.remove_unit: unit " + std::to_string(unit) +
                                    " owns no state (unknown here, or removed already); nothing "
                                    "was removed");
            return idle(s).remove_unit(unit);
          },
          py::arg("unit"),
          "Drop the states a removed GTSOM unit owned; returns their ids (a list), to drop "
          "their Q-values too. IndexError (nothing changed) for a unit that owns no state; "
          "always empty for the grid.")
      .def("forget_idle", guarded(&StateSpace::forget_idle),
           "Drop the states identify() has not returned for more than params.forget_after "
           "calls; returns their ids, sorted (the Agent calls it at each episode's end). Empty "
           "when forget_after is 0, and always for the grid.")
      .def_property_readonly("n_states", guarded(&StateSpace::n_states), "live states")
      .def_property_readonly("n_created", guarded(&StateSpace::n_created),
                             "states ever created (ids are never reused)")
      .def("has_state", guarded(&StateSpace::has_state), py::arg("state"))
      .def("__contains__", guarded(&StateSpace::has_state), py::arg("state"))
      .def("__len__", guarded(&StateSpace::n_states))
      .def("state_info", guarded(&StateSpace::state_info), py::arg("state"),
           "one live state; IndexError for an unknown id")
      .def("states", guarded(&StateSpace::states), "every live state, sorted by id (a list)")
      .def(
          "state_table",
          [](const StateSpace& s) {
            const auto all = idle(s).states();
            const auto n = static_cast<py::ssize_t>(all.size());
            py::array_t<std::int64_t> id(n), unit(n);
            py::array_t<double> x(n), y(n), theta(n);
            for (py::ssize_t k = 0; k < n; ++k) {
              const auto& st = all[static_cast<std::size_t>(k)];
              id.mutable_at(k) = st.id;
              unit.mutable_at(k) = st.unit;
              x.mutable_at(k) = st.anchor.x;
              y.mutable_at(k) = st.anchor.y;
              theta.mutable_at(k) = st.anchor.theta;
            }
            py::dict out;
            out["id"] = id;
            out["unit"] = unit;
            out["x"] = x;
            out["y"] = y;
            out["theta"] = theta;
            return out;
          },
          "every live state as columns of numpy arrays (id, unit, x, y, theta), sorted by id; "
          "copies, for figures")
      .def_property_readonly(
          "params", [](const StateSpace& s) { return StateSpaceParams(idle(s).params()); },
          "the parameters (a copy)")
      .def("to_bytes", &save_bytes<StateSpace>,
           "the whole identifier in the versioned binary format")
      .def_static("from_bytes", &load_bytes_of<&load_state_space>, py::arg("data"),
                  "an identifier (of either kind) from to_bytes(); RuntimeError on a wrong or "
                  "corrupt buffer");

  py::class_<GtsomStateSpace, StateSpace>(m, "GtsomStateSpace", R"doc(
GTSOM unit x anchored location (docs/design.md §4). The winner's nearest state within R (and, with
AnchorMode.position_heading, within heading_tolerance) is the state, else a new one is
anchored at the pose. Different units never share a state.
)doc")
      .def(py::init<StateSpaceParams>(), py::arg("params") = StateSpaceParams{})
      .def_property_readonly("n_units", guarded(&GtsomStateSpace::n_units),
                             "units that own a state")
      .def(
          "states_of_unit",
          [](const GtsomStateSpace& s, UnitId unit) {
            return to_array(idle(s).states_of_unit(unit));
          },
          py::arg("unit"), "ids of a unit's states in creation order (empty if none); a copy")
      .def("__getstate__", &save_bytes<StateSpace>)
      .def("__repr__", [](const GtsomStateSpace& s) {
        const auto& p = idle(s).params();
        std::ostringstream os;
        os << "GtsomStateSpace(n_states=" << s.n_states() << ", n_units=" << s.n_units()
           << ", radius=" << p.radius
           << ", anchor=" << (p.anchor == AnchorMode::position ? "POSITION" : "position_heading")
           << ", inherit_values=" << (p.inherit_values ? "True" : "False") << ")";
        return os.str();
      });
  def_checkpoint_setstate<GtsomStateSpace>(m.attr("GtsomStateSpace"), [](const py::bytes& d) {
    return load_as<GtsomStateSpace>(d, "GtsomStateSpace");
  });

  py::class_<GridStateSpace, StateSpace>(m, "GridStateSpace", R"doc(
Fixed (x, y, heading) grid cells from the pose estimate alone; the winner is ignored. Cells are
numbered in the order first visited. The baseline that tests the planning level alone.
)doc")
      .def(py::init<StateSpaceParams>(), py::arg("params") = StateSpaceParams{})
      .def(
          "cell_of",
          [](const GridStateSpace& s, const Pose2D& pose) {
            const auto c = idle(s).cell_of(pose);
            return py::make_tuple(c.i, c.j, c.heading);
          },
          py::arg("pose"), "the cell (i, j, heading_bin) of a pose")
      .def("__getstate__", &save_bytes<StateSpace>)
      .def("__repr__", [](const GridStateSpace& s) {
        const auto& p = idle(s).params();
        std::ostringstream os;
        os << "GridStateSpace(n_states=" << s.n_states() << ", cell_size=" << p.cell_size
           << ", heading_bins=" << p.heading_bins << ")";
        return os.str();
      });
  def_checkpoint_setstate<GridStateSpace>(m.attr("GridStateSpace"), [](const py::bytes& d) {
    return load_as<GridStateSpace>(d, "GridStateSpace");
  });

  m.def("make_state_space", &make_state_space, py::arg("params"),
        "Build the identifier params.kind names (GtsomStateSpace or GridStateSpace).");
}

}  // namespace gtsom_nav::bindings
