// Python bindings of the small structs that cross level boundaries (types.hpp).
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.hpp"
#include "gtsom_nav/types.hpp"
#include "params_util.hpp"
#include "repr.hpp"

namespace py = pybind11;

namespace gtsom_nav::bindings {

void bind_types(py::module_& m) {
  py::class_<Pose2D>(m, "Pose2D", "A pose in the plane: x, y in metres, theta in radians.")
      .def(py::init([](double x, double y, double theta) { return Pose2D{x, y, theta}; }),
           py::arg("x") = Pose2D{}.x, py::arg("y") = Pose2D{}.y, py::arg("theta") = Pose2D{}.theta)
      .def_property("x", field_getter(&Pose2D::x), field_setter(&Pose2D::x), "metres")
      .def_property("y", field_getter(&Pose2D::y), field_setter(&Pose2D::y), "metres")
      .def_property("theta", field_getter(&Pose2D::theta), field_setter(&Pose2D::theta),
                    "radians, counter-clockwise from +x")
      .def("__iter__", [](const Pose2D& p) { return py::iter(py::make_tuple(p.x, p.y, p.theta)); })
      .def(
          "__eq__",
          [](const Pose2D& a, const Pose2D& b) {
            return a.x == b.x && a.y == b.y && a.theta == b.theta;
          },
          py::arg("other"))
      .def("__repr__", &repr_pose);

  py::class_<Odometry>(m, "Odometry",
                       "An odometry increment in the robot frame of the previous pose.")
      .def(py::init([](double dx, double dy, double dtheta) { return Odometry{dx, dy, dtheta}; }),
           py::arg("dx") = Odometry{}.dx, py::arg("dy") = Odometry{}.dy,
           py::arg("dtheta") = Odometry{}.dtheta)
      .def_property("dx", field_getter(&Odometry::dx), field_setter(&Odometry::dx),
                    "forward displacement, metres")
      .def_property("dy", field_getter(&Odometry::dy), field_setter(&Odometry::dy),
                    "leftward displacement, metres")
      .def_property("dtheta", field_getter(&Odometry::dtheta), field_setter(&Odometry::dtheta),
                    "heading change, radians")
      .def("__iter__",
           [](const Odometry& o) { return py::iter(py::make_tuple(o.dx, o.dy, o.dtheta)); })
      .def("__repr__", [](const Odometry& o) {
        std::ostringstream s;
        s.precision(6);
        s << "Odometry(dx=" << o.dx << ", dy=" << o.dy << ", dtheta=" << o.dtheta << ")";
        return s.str();
      });
}

}  // namespace gtsom_nav::bindings
