#pragma once
// Shared binding helpers for the plain parameter structs (GtsomParams, WorldParams, ...).
// Fields are bound once with def_readwrite, so defaults live in the C++ struct alone; these
// helpers add a keyword constructor that refuses unknown keys and validates, a __repr__ and
// __eq__ that list every field, to_dict(), and pickling, all derived from those properties.
#include <pybind11/pybind11.h>

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "field_docs.hpp"

namespace gtsom_nav::bindings {

namespace py = pybind11;

/// Binds enum E as `name`, with the header's `///` comments (field_docs.hpp) as the enum's and
/// each member's docstring: every name is written once, the doc keys "E" and "E.member" follow.
template <class E>
py::enum_<E> bind_enum(py::module_& m, const char* name,
                       std::initializer_list<std::pair<const char*, E>> members) {
  py::enum_<E> e(m, name, enum_doc(name));
  for (const auto& [member, value] : members) {
    e.value(member, value, enum_doc((std::string(name) + "." + member).c_str()));
  }
  return e;
}

/// The getter and setter of a plain data member, for def_property: what def_readwrite binds,
/// but with the setter's argument named ("value") in signatures and stubs.
template <class C, class T>
py::cpp_function field_getter(T C::* member) {
  return py::cpp_function([member](const C& c) -> const T& { return c.*member; }, py::arg("self"));
}
template <class C, class T>
py::cpp_function field_setter(T C::* member) {
  return py::cpp_function([member](C& c, const T& value) { c.*member = value; }, py::arg("self"),
                          py::arg("value"));
}

/// Binds every field of P's list (P::for_each_field, beside P in its header) as a read-write
/// property, in list order, documented by the field's own header comment (field_docs.hpp,
/// generated from the headers), except the fields named in `skip` (bound by hand before, e.g.
/// one that also takes a name).
template <class P, class... Extra>
void bind_fields(py::class_<P, Extra...>& cls, std::initializer_list<const char*> skip = {}) {
  P::for_each_field([&](const char* name, auto member) {
    for (const char* skipped : skip) {
      if (std::string(skipped) == name) return;
    }
    using T = std::decay_t<decltype(std::declval<P&>().*member)>;
    const std::string key = std::string(P::kName) + "." + name;
    const char* doc = field_doc(key.c_str());
    if (doc == nullptr) throw std::logic_error("no header comment for " + key);
    cls.def_property(
        name, [member](const P& p) -> T { return p.*member; },
        py::cpp_function([member](P& p, T value) { p.*member = value; }, py::is_method(cls),
                         py::arg("value")),
        doc);
  });
}

/// Binds a plain result struct R (EpisodeRecord, EvaluationEpisode) from its field list
/// (R::for_each_field): a read-only property per field, documented by its header comment,
/// to_dict() and a __repr__ listing every field (enums by name).
template <class R>
void bind_record(py::class_<R>& cls) {
  R::for_each_field([&](const char* name, auto member) {
    const std::string key = std::string(R::kName) + "." + name;
    const char* doc = field_doc(key.c_str());
    if (doc == nullptr) throw std::logic_error("no header comment for " + key);
    cls.def_readonly(name, member, doc);
  });
  cls.def(
      "to_dict",
      [](const R& r) {
        py::dict d;
        R::for_each_field([&](const char* name, auto member) { d[name] = r.*member; });
        return d;
      },
      "The fields as a dict (name -> value).");
  cls.def("__repr__", [](const R& r) {
    std::string s = std::string(R::kName) + "(";
    bool first = true;
    R::for_each_field([&](const char* name, auto member) {
      using T = std::decay_t<decltype(r.*member)>;
      const py::object value = py::cast(r.*member);
      s += std::string(first ? "" : ", ") + name + "=" +
           std::string(std::is_enum_v<T> ? py::str(value) : py::repr(value));
      first = false;
    });
    return s + ")";
  });
}

/// Names of the data fields of a bound params class: its properties, in definition order.
inline py::list param_fields(const py::handle& cls) {
  py::list names;
  py::object property = py::module_::import("builtins").attr("property");
  for (auto item : cls.attr("__dict__").attr("items")()) {
    auto kv = item.cast<py::tuple>();
    if (py::isinstance(kv[1], property)) names.append(kv[0]);
  }
  return names;
}

inline py::dict params_to_dict(const py::object& self) {
  py::dict out;
  for (auto name : param_fields(py::type::handle_of(self))) out[name] = self.attr(name);
  return out;
}

/// Adds __init__(**kwargs), __repr__, __eq__, to_dict, copy and pickle support to a params
/// class whose fields are already bound. T must have `void validate() const`.
template <class T, class... Extra>
void add_params_protocol(py::class_<T, Extra...>& cls) {
  cls.def(py::init([](const py::kwargs& kwargs) {
            py::object cls = py::type::of<T>();
            py::object obj = cls();  // default-constructed instance (py::init<>() bound first)
            py::list fields = param_fields(cls);
            for (auto item : kwargs) {
              if (!fields.contains(item.first)) {
                throw py::type_error(
                    std::string(py::str(cls.attr("__name__"))) + ": unknown parameter '" +
                    std::string(py::str(item.first)) +
                    "'; known: " + std::string(py::str(py::str(", ").attr("join")(fields))));
              }
              try {
                obj.attr(item.first) = item.second;
              } catch (py::error_already_set& e) {
                throw py::type_error(
                    std::string(py::str(cls.attr("__name__"))) + "." +
                    std::string(py::str(item.first)) + ": cannot take " +
                    std::string(py::repr(item.second)) + " (" +
                    std::string(
                        py::str(py::type::handle_of(obj.attr(item.first)).attr("__name__"))) +
                    " expected)");
              }
            }
            T value = obj.cast<T>();
            value.validate();
            return value;
          }),
          "Keyword constructor: every field has a default; unknown keys and bad values raise.")
      .def("validate", &T::validate, "Raise ValueError naming the first bad field.")
      .def(
          "to_dict", [](const py::object& self) { return params_to_dict(self); },
          "The fields as a dict (name -> value).")
      .def("copy", [](const T& self) { return T(self); })
      .def("__copy__", [](const T& self) { return T(self); })
      .def(
          "__deepcopy__", [](const T& self, const py::dict&) { return T(self); }, py::arg("memo"))
      .def(
          "__eq__",
          [](const py::object& self, const py::object& other) {
            if (!py::isinstance(other, py::type::handle_of(self))) return false;
            return params_to_dict(self).equal(params_to_dict(other));
          },
          py::arg("other"))
      .def("__repr__",
           [](const py::object& self) {
             std::string s = std::string(py::str(py::type::handle_of(self).attr("__name__"))) + "(";
             bool first = true;
             for (auto item : params_to_dict(self)) {
               if (!first) s += ", ";
               first = false;
               s += std::string(py::str(item.first)) + "=" + std::string(py::repr(item.second));
             }
             return s + ")";
           })
      .def(py::pickle([](const py::object& self) { return params_to_dict(self); },
                      [](const py::dict& state) {
                        py::object obj = py::type::of<T>()();
                        for (auto item : state) obj.attr(item.first) = item.second;
                        return obj.cast<T>();
                      }),
           py::arg("state"));
  cls.attr("__hash__") = py::none();
}

}  // namespace gtsom_nav::bindings
