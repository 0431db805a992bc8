#pragma once
// Argument types that only name, in signatures and in the stubs (_core.pyi), what an argument
// accepts. Hinted<H> loads any Python object, exactly as py::object does: the binding keeps
// validating it itself and raising the errors that name the argument. H::name is the hint.
#include <pybind11/pybind11.h>

namespace gtsom_nav::bindings {

namespace py = pybind11;

inline int accept_any_object(PyObject* /*obj*/) { return 1; }

template <typename H>
class Hinted : public py::object {
  PYBIND11_OBJECT_DEFAULT(Hinted, py::object, accept_any_object)
  using Hint = H;
};

namespace hint {

using py::detail::const_name;

/// Anything numpy.asarray takes: an array, a list or tuple of numbers.
struct ArrayLike {
  static constexpr auto name = const_name("numpy.typing.ArrayLike");
};
/// A sequence of numbers (a tuple, a list, a 1-D array).
struct Numbers {
  static constexpr auto name = const_name("collections.abc.Sequence[float]");
};
/// A file name.
struct PathLike {
  static constexpr auto name = const_name("str | os.PathLike[str]");
};
struct Float {
  static constexpr auto name = const_name("float");
};
struct Str {
  static constexpr auto name = const_name("str");
};
/// The bound class T.
template <typename T>
struct Of {
  static constexpr auto name = py::detail::make_caster<T>::name;
};
/// A or B.
template <typename A, typename B>
struct Or {
  static constexpr auto name = A::name | B::name;
};
/// A or None.
template <typename A>
struct Optional {
  static constexpr auto name = A::name | const_name("None");
};
/// A sequence of A.
template <typename A>
struct Sequence {
  static constexpr auto name = const_name("collections.abc.Sequence[") + A::name + const_name("]");
};

}  // namespace hint

using ArrayLike = Hinted<hint::ArrayLike>;
using PathLike = Hinted<hint::PathLike>;

}  // namespace gtsom_nav::bindings

namespace pybind11::detail {
template <typename Hint>
struct handle_type_name<gtsom_nav::bindings::Hinted<Hint>> {
  static constexpr auto name = Hint::name;
};
}  // namespace pybind11::detail
