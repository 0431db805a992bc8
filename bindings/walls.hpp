#pragma once
// The one reader of walls from Python (Maze and GridMapper.map_accuracy): a list of Segment,
// or an array of shape (N, 4) (x0, y0, x1, y1) or (N, 2, 2), metres.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "gtsom_nav/types.hpp"
#include "numpy_util.hpp"

namespace gtsom_nav::bindings {

// Walls from a list of Segment or an array of shape (N, 4) or (N, 2, 2).
inline std::vector<Segment> to_walls(const py::handle& obj) {
  if (py::isinstance<py::sequence>(obj) && !py::isinstance<py::str>(obj)) {
    auto seq = py::reinterpret_borrow<py::sequence>(obj);
    if (seq.size() > 0 && py::isinstance<Segment>(seq[0])) {
      std::vector<Segment> out;
      std::size_t i = 0;
      for (auto item : seq) {
        if (!py::isinstance<Segment>(item))
          throw py::type_error("walls[" + std::to_string(i) + "]: expected a Segment");
        out.push_back(item.cast<Segment>());
        ++i;
      }
      return out;
    }
  }
  py::array arr = py::array::ensure(obj);
  if (!arr) throw py::type_error("walls: expected Segments or an array of shape (N, 4)");
  const int nd = static_cast<int>(arr.ndim());
  auto a = as_real_array(obj, "walls", nd == 3 ? 3 : 2);
  const bool ok = (nd == 2 && a.shape(1) == 4) || (nd == 3 && a.shape(1) == 2 && a.shape(2) == 2);
  if (!ok && a.size() != 0) throw py::value_error("walls: expected shape (N, 4) or (N, 2, 2)");
  const double* d = a.data();
  std::vector<Segment> out;
  for (py::ssize_t i = 0; i < (a.size() / 4); ++i)
    out.push_back({{d[4 * i], d[4 * i + 1]}, {d[4 * i + 2], d[4 * i + 3]}});
  return out;
}

}  // namespace gtsom_nav::bindings
