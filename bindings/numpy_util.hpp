#pragma once
// Checked conversions from numpy arrays, shared by every bind_<topic>.cpp. Each check raises
// a Python exception that names the argument and what was wrong, before any C++ state changes.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>

namespace gtsom_nav::bindings {

namespace py = pybind11;

/// A C-contiguous float64 array converted from any real numeric array (float, int, uint).
/// Raises TypeError for other dtypes (bool, complex, str, object), ValueError for a wrong ndim.
inline py::array_t<double, py::array::c_style> as_real_array(const py::handle& obj,
                                                             const char* name, int ndim) {
  py::array arr = py::array::ensure(obj);
  if (!arr) {
    throw py::type_error(std::string(name) + ": expected a numeric array, got " +
                         std::string(py::str(py::type::handle_of(obj).attr("__name__"))));
  }
  const char kind = arr.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::type_error(std::string(name) + ": expected a real numeric dtype, got " +
                         std::string(py::str(arr.dtype())));
  }
  if (arr.ndim() != ndim) {
    throw py::value_error(std::string(name) + ": expected a " + std::to_string(ndim) +
                          "-D array, got " + std::to_string(arr.ndim()) + "-D");
  }
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(arr);
}

/// Raises ValueError naming the first non-finite element of a contiguous float64 buffer.
inline void require_finite(const double* data, py::ssize_t n, const char* name) {
  for (py::ssize_t i = 0; i < n; ++i) {
    if (!std::isfinite(data[i])) {
      throw py::value_error(std::string(name) + ": element " + std::to_string(i) + " is " +
                            (std::isnan(data[i]) ? "NaN" : "infinite") +
                            "; every value must be finite");
    }
  }
}

}  // namespace gtsom_nav::bindings
