// taskframe._core: the C++ library's robot model and dynamics for Python (issue 18). The
// package taskframe (python/taskframe/__init__.py) re-exports it; numbers cross as float64
// NumPy arrays, copied, so Python's results are the C++ API's bit for bit.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "taskframe/dynamics/crba.hpp"
#include "taskframe/dynamics/dynamics.hpp"
#include "taskframe/kinematics/forward_kinematics.hpp"
#include "taskframe/kinematics/jacobian.hpp"
#include "taskframe/model/robot_reader.hpp"
#include "taskframe/model/workspace.hpp"
#include "taskframe/version.hpp"
#include "taskframe/yaml/spec_error.hpp"

namespace py = pybind11;
using namespace taskframe;

namespace {

/// A robot file's model with its own workspace. Not for concurrent use from several threads.
class Robot {
 public:
  explicit Robot(const std::filesystem::path& file) : model_(model::readRobot(file)), ws_(model_) {}

  int dof() const { return model_.dof(); }
  const std::string& name() const { return model_.name; }

  Eigen::MatrixXd massMatrix(const Eigen::VectorXd& q) {
    checkSize(q, "q");
    return dynamics::crba(model_, ws_, q);
  }
  Eigen::VectorXd coriolis(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    checkSize(q, "q");
    checkSize(qd, "qd");
    return dynamics::coriolis(model_, ws_, q, qd);
  }
  Eigen::VectorXd gravity(const Eigen::VectorXd& q) {
    checkSize(q, "q");
    return dynamics::gravity(model_, ws_, q);
  }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) {
    checkSize(q, "q");
    return kinematics::toolJacobian(model_, ws_, q);
  }
  Eigen::Matrix4d forwardKinematics(const Eigen::VectorXd& q) {
    checkSize(q, "q");
    kinematics::forwardKinematics(model_, ws_, q);
    return kinematics::toolPose(model_, ws_).matrix();
  }

 private:
  void checkSize(const Eigen::VectorXd& v, const char* what) const {
    if (v.size() != model_.dof()) {
      throw py::value_error(std::string(what) + " must have " + std::to_string(model_.dof()) +
                            " entries (one per joint), got " + std::to_string(v.size()));
    }
  }

  model::RobotModel model_;
  model::Workspace ws_;
};

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "taskframe's C++ library (use the package taskframe, which re-exports it).";
  m.attr("__version__") = kVersion;

  // yaml::SpecError becomes taskframe.SpecError(file, line, column, message), the class defined
  // in taskframe/__init__.py (imported lazily: it imports this module).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const yaml::SpecError& e) {
      const py::object type = py::module_::import("taskframe").attr("SpecError");
      const py::object error = type(e.mark().file, e.mark().line, e.mark().column, e.message());
      PyErr_SetObject(type.ptr(), error.ptr());
    }
  });

  py::class_<Robot>(m, "Robot",
                    R"(A robot file (docs/design.md, "Robot files") read into the C++ model.

All quantities are in the robot's generalized coordinates (joint, or absolute planar angles
for `coordinates: absolute`) and SI units; vectors and matrices are float64 NumPy arrays.
Raises taskframe.SpecError for a bad file. Not for concurrent use from several threads.)")
      .def(py::init<std::filesystem::path>(), py::arg("path"),
           "Reads and validates the robot file at `path`.")
      .def_property_readonly("dof", &Robot::dof, "Number of joints.")
      .def_property_readonly("name", &Robot::name, "The file's `name:`.")
      .def("mass_matrix", &Robot::massMatrix, py::arg("q"),
           "M(q), the n×n joint-space inertia matrix (CRBA), kg·m² / kg.")
      .def("coriolis", &Robot::coriolis, py::arg("q"), py::arg("qd"),
           "c(q, q̇), Coriolis and centrifugal torques (N·m, N).")
      .def("gravity", &Robot::gravity, py::arg("q"), "g(q), gravity torques (N·m, N).")
      .def("jacobian", &Robot::jacobian, py::arg("q"),
           "The 6×n geometric Jacobian of the tool frame: [v; ω] of the tool origin in base "
           "axes = J q̇ (m/s, rad/s).")
      .def("forward_kinematics", &Robot::forwardKinematics, py::arg("q"),
           "The tool frame's pose in the base frame, a 4×4 homogeneous transform (m).");
}
