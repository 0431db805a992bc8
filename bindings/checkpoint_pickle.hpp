#pragma once
// The byte checkpoints of the bound classes (to_bytes / from_bytes: save_bytes, load_bytes) and
// the pickling of those whose state is one (Gtsom, QLearner, GridMapper, the state spaces).
//
// py::pickle's __setstate__ is a pybind11 constructor, and pybind11 silently skips a
// constructor called on an instance that is already constructed: Gtsom().__setstate__(data)
// would return None and change nothing, whatever the data. This __setstate__ is
// a plain method instead: on the new, unconstructed instance that unpickling makes it
// constructs the object (what py::pickle did); on a live one it replaces the object's state.
// Either way it first loads the bytes whole, so a wrong or corrupt state raises what
// from_bytes raises (RuntimeError) and leaves the object as it was.
#include <pybind11/pybind11.h>

#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "busy.hpp"

namespace gtsom_nav::bindings {

/// The checkpoint of `object` (object.save(stream, args...)) as bytes, after checking that no
/// GIL-free call is using it: every bound class's to_bytes and __getstate__.
template <class T, class... Args>
pybind11::bytes save_bytes(const T& object, const Args&... args) {
  std::ostringstream os(std::ios::binary);
  idle(object).save(os, args...);
  return pybind11::bytes(os.str());
}

/// What `load(stream, args...)` reads from the bytes `data` (a T, or a std::unique_ptr to
/// one): every bound class's from_bytes and __setstate__.
template <class Load, class... Args>
auto load_bytes(Load&& load, const pybind11::bytes& data, Args&&... args) {
  std::istringstream is(std::string(data), std::ios::binary);
  return load(is, std::forward<Args>(args)...);
}

/// load_bytes of one load function, as a function of the bytes alone (for .def).
template <auto Load>
auto load_bytes_of(const pybind11::bytes& data) {
  return load_bytes(Load, data);
}

/// Defines `cls.__setstate__` for class T (bound as pybind11::class_<T, ...>) from `load`
/// (bytes -> T or std::unique_ptr<T>), beside `.def("__getstate__", save)`. Its function is
/// named "set_state": pybind11 makes any function named __setstate__ a constructor, skipped on
/// a live object (see the top of this file).
template <class T, class Load>
void def_checkpoint_setstate(const pybind11::object& cls, Load load) {
  namespace py = pybind11;
  auto set_state = [load](const py::handle& self, const py::bytes& state) {
    const py::detail::type_info* type = py::detail::get_type_info(typeid(T));
    if (!py::isinstance<T>(self))
      throw py::type_error(std::string("__setstate__: expected a ") + type->type->tp_name);
    auto loaded = load(state);  // first: a refused state changes nothing
    auto* inst = reinterpret_cast<py::detail::instance*>(self.ptr());
    py::detail::value_and_holder v_h = inst->get_value_and_holder(type);
    if (!v_h.holder_constructed()) {  // unpickling: a new instance, constructed here
      py::detail::initimpl::setstate<py::class_<T>>(v_h, std::move(loaded),
                                                    Py_TYPE(self.ptr()) != type->type);
    } else {
      T& live = *v_h.value_ptr<T>();
      BusyParts<T>::require_idle(live);  // never replace a state under a GIL-free call
      if constexpr (std::is_same_v<decltype(loaded), T>) {
        live = std::move(loaded);
      } else {
        live = std::move(*loaded);
      }
    }
  };
  // The signature line pybind11 would write names the function "set_state": written here
  // instead, under its Python name, for the stubs.
  const std::string signature =
      "__setstate__(self: " + py::str(cls.attr("__module__")).cast<std::string>() + "." +
      py::str(cls.attr("__qualname__")).cast<std::string>() + ", state: bytes) -> None\n\n";
  py::options options;
  options.disable_function_signatures();
  cls.attr("__setstate__") = py::cpp_function(
      set_state, py::name("set_state"), py::is_method(cls), py::arg("state"),
      py::doc((signature +
               "Load a to_bytes() checkpoint into this object (unpickling calls it); "
               "RuntimeError on a wrong or corrupt state, which leaves the object unchanged.")
                  .c_str()));
}

}  // namespace gtsom_nav::bindings
