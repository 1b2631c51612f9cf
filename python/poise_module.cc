// The Python module `poise` (pybind11): the library facade (poise/api/controller.h), poise's
// own simulation (poise/api/simulation.h) and its experiments (poise/api/studies.h) on numpy
// arrays. State and torques are float64 vectors in the facade's conventions (the model's
// joint order, MuJoCo's free joint first: position, quaternion w x y z; velocities with the
// base's angular velocity in its own frame). docs/library.md has the whole of it.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/api/controller.h"
#include "poise/api/simulation.h"
#include "poise/api/studies.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

// A float64, C-contiguous view of a numpy array (a copy only when it is not one already).
using Vector = py::array_t<double, py::array::c_style | py::array::forcecast>;

Eigen::Map<const Eigen::VectorXd> View(const Vector& a, const char* name) {
  if (a.ndim() != 1) throw py::value_error(std::string(name) + " must be a 1-D array");
  return {a.data(), static_cast<Eigen::Index>(a.shape(0))};
}

py::array_t<double> ToArray(const Eigen::Ref<const Eigen::VectorXd>& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

// A study's JSON answer (studies.h), computed with the GIL released, as a dict.
template <typename Study>
py::object StudyDict(const Study& study) {
  std::string json;
  {
    py::gil_scoped_release release;
    json = study();
  }
  return py::module_::import("json").attr("loads")(json);
}

// A controller with its last status, as Python sees it.
struct PyController {
  PyController(const poise::Robot& robot, const std::string& preset, const std::string& one_foot)
      : controller(robot, Options(preset, one_foot)), nu(robot.nu()) {}
  static poise::ControllerOptions Options(const std::string& preset, const std::string& one_foot) {
    poise::ControllerOptions o;
    o.preset = preset;
    o.one_foot = one_foot;
    return o;
  }
  poise::Status Compute(double t, const Vector& q, const Vector& v,
                        const std::optional<Vector>& ground_force, double* tau, Eigen::Index n) {
    const auto qm = View(q, "q");
    const auto vm = View(v, "v");
    Eigen::Vector3d ground;
    const Eigen::Vector3d* ground_ptr = nullptr;
    if (ground_force) {
      const auto g = View(*ground_force, "ground_force");
      if (g.size() != 3) throw py::value_error("ground_force must have 3 entries (W, N)");
      ground = g;
      ground_ptr = &ground;
    }
    Eigen::Map<Eigen::VectorXd> out(tau, n);
    py::gil_scoped_release release;  // the arrays stay alive in the caller's frame
    status = controller.Compute(t, qm, vm, out, ground_ptr);
    return status;
  }
  poise::Status Compute(poise::Simulation& sim, double* tau, Eigen::Index n) {
    Eigen::Map<Eigen::VectorXd> out(tau, n);
    py::gil_scoped_release release;
    status = controller.Compute(sim, out);
    return status;
  }
  poise::Controller controller;
  int nu;
  poise::Status status = poise::Status::kOk;
};

// A Simulation step taking one actuator vector (named `what` in errors), read in place and
// stepped with the GIL released.
template <void (poise::Simulation::*step)(const Eigen::Ref<const Eigen::VectorXd>&)>
auto StepWith(const char* what) {
  return [what](poise::Simulation& s, const Vector& x) {
    const auto view = View(x, what);
    py::gil_scoped_release release;
    (s.*step)(view);
  };
}

}  // namespace

PYBIND11_MODULE(poise, m) {
  m.doc() = "poise: torque-based whole-body balance control of legged robots on MuJoCo";

  py::enum_<poise::Status>(m, "Status")
      .value("OK", poise::Status::kOk)
      .value("WRONG_SIZE", poise::Status::kWrongSize)
      .value("NOT_FINITE", poise::Status::kNotFinite)
      .value("TIME_NOT_ADVANCING", poise::Status::kTimeNotAdvancing)
      .value("SOLVER_FAILED", poise::Status::kSolverFailed)
      .value("NO_CONTACT", poise::Status::kNoContact)
      .value("OTHER_ROBOT", poise::Status::kOtherRobot)
      .def("__str__", [](poise::Status s) { return std::string(poise::ToString(s)); });

  py::class_<poise::Robot>(m, "Robot", "A robot config and its MuJoCo model, loaded once.")
      .def(py::init<const std::string&>(), "config"_a,
           "Loads the robot config (YAML) and its model; raises naming a missing or bad input.")
      .def_property_readonly("name", &poise::Robot::name)
      .def_property_readonly("nq", &poise::Robot::nq)
      .def_property_readonly("nv", &poise::Robot::nv)
      .def_property_readonly("nu", &poise::Robot::nu)
      .def_property_readonly("timestep", &poise::Robot::timestep)
      .def_property_readonly("mass", &poise::Robot::mass)
      .def_property_readonly("position_names", &poise::Robot::position_names)
      .def_property_readonly("velocity_names", &poise::Robot::velocity_names)
      .def_property_readonly("actuator_names", &poise::Robot::actuator_names)
      .def_property_readonly("contact_names", &poise::Robot::contact_names)
      .def_property_readonly("preset_names", &poise::Robot::preset_names)
      .def_property_readonly("default_preset", &poise::Robot::default_preset)
      .def_property_readonly("standing_q", [](const poise::Robot& r) { return ToArray(r.standing_q()); })
      .def("__repr__", [](const poise::Robot& r) {
        return "<poise.Robot " + r.name() + ": nq " + std::to_string(r.nq()) + ", nv " +
               std::to_string(r.nv()) + ", nu " + std::to_string(r.nu()) + ">";
      });

  py::class_<PyController>(m, "Controller", "The balance controller, one tick per compute().")
      .def(py::init<const poise::Robot&, const std::string&, const std::string&>(), "robot"_a,
           "preset"_a = "", "one_foot"_a = "",
           "A controller with this preset (empty: the config's default) and an optional "
           "one-foot schedule (as `poise run --one-foot`).")
      .def(
          "compute",
          [](PyController& c, double t, const Vector& q, const Vector& v,
             const std::optional<Vector>& ground_force) {
            py::array_t<double> tau(c.nu);
            c.Compute(t, q, v, ground_force, tau.mutable_data(), c.nu);
            return tau;
          },
          "t"_a, "q"_a, "v"_a, "ground_force"_a = py::none(),
          "The actuator torques (nu) for the state (q, v) at time t; a bad state gives zeros "
          "and sets status.")
      .def(
          "compute",
          [](PyController& c, poise::Simulation& sim) {
            py::array_t<double> tau(c.nu);
            c.Compute(sim, tau.mutable_data(), c.nu);
            return tau;
          },
          "sim"_a,
          "The torques for poise's own Simulation of this robot at its time and ground force, "
          "read where its step left them (the kinematics that step made are not redone).")
      .def(
          "compute_into",
          [](PyController& c, double t, const Vector& q, const Vector& v,
             py::array_t<double, py::array::c_style> tau, const std::optional<Vector>& ground_force) {
            if (tau.ndim() != 1) throw py::value_error("tau must be a 1-D float64 array");
            return c.Compute(t, q, v, ground_force, tau.mutable_data(), tau.shape(0));
          },
          "t"_a, "q"_a, "v"_a, "tau"_a, "ground_force"_a = py::none(),
          "compute() writing into tau (a float64 array of nu); returns the status.")
      .def(
          "compute_into",
          [](PyController& c, poise::Simulation& sim, py::array_t<double, py::array::c_style> tau) {
            if (tau.ndim() != 1) throw py::value_error("tau must be a 1-D float64 array");
            return c.Compute(sim, tau.mutable_data(), tau.shape(0));
          },
          "sim"_a, "tau"_a, "compute(sim) writing into tau; returns the status.")
      .def("reset", [](PyController& c) { c.controller.Reset(); })
      .def(
          "set_push_estimate",
          [](PyController& c, const Vector& force) {
            const auto f = View(force, "force");
            if (f.size() != 2) throw py::value_error("the push estimate is horizontal: 2 entries (W, N)");
            if (!c.controller.SetPushEstimate(Eigen::Vector2d(f(0), f(1)))) {
              throw py::value_error("the push estimate is not finite");
            }
          },
          "force"_a,
          "A push the loop knows of (horizontal force, W, N), used instead of the push "
          "observer's estimate until clear_push_estimate().")
      .def("clear_push_estimate", [](PyController& c) { c.controller.ClearPushEstimate(); })
      .def_property_readonly("push_estimate",
                             [](const PyController& c) { return ToArray(c.controller.push_estimate()); })
      .def_property_readonly("status", [](const PyController& c) { return c.status; })
      .def_property_readonly("ctrl", [](const PyController& c) { return ToArray(c.controller.ctrl()); })
      .def_property_readonly("planned_wrenches",
                             [](const PyController& c) { return ToArray(c.controller.planned_wrenches()); })
      .def_property_readonly("desired_wrench",
                             [](const PyController& c) { return ToArray(c.controller.desired_wrench()); })
      .def_property_readonly("balancing", [](const PyController& c) { return c.controller.balancing(); })
      .def_property_readonly("com", [](const PyController& c) { return ToArray(c.controller.com()); })
      .def_property_readonly("com_target",
                             [](const PyController& c) { return ToArray(c.controller.com_target()); })
      .def_property_readonly("capture_point",
                             [](const PyController& c) { return ToArray(c.controller.capture_point()); })
      .def_property_readonly("feet_in_contact",
                             [](const PyController& c) { return c.controller.feet_in_contact(); })
      .def_property_readonly("compute_us", [](const PyController& c) { return c.controller.compute_us(); })
      .def_property_readonly("preset", [](const PyController& c) { return c.controller.preset(); });

  py::class_<poise::Simulation>(m, "Simulation",
                                "poise's own MuJoCo simulation of the robot, one step at a time.")
      .def(py::init<const poise::Robot&, const std::vector<std::string>&>(), "robot"_a,
           "pushes"_a = std::vector<std::string>{},
           "At the standing keyframe on the floor, t = 0; pushes as `poise run --push`.")
      .def("reset", &poise::Simulation::Reset)
      .def("step", StepWith<&poise::Simulation::Step>("tau"), "tau"_a,
           "One physics step with these actuator torques (nu).")
      .def("step_controls", StepWith<&poise::Simulation::StepControls>("ctrl"), "ctrl"_a,
           "One physics step with these MuJoCo controls (Controller.ctrl).")
      .def_property_readonly("t", &poise::Simulation::time)
      .def_property_readonly("q", [](const poise::Simulation& s) { return ToArray(s.q()); })
      .def_property_readonly("v", [](const poise::Simulation& s) { return ToArray(s.v()); })
      .def_property_readonly("ground_force", [](const poise::Simulation& s) { return ToArray(s.ground_force()); })
      .def_property_readonly("push_force", [](const poise::Simulation& s) { return ToArray(s.push_force()); })
      .def_property_readonly("diverged", &poise::Simulation::diverged);

  m.def(
      "run",
      [](const poise::Robot& robot, const std::string& preset, double duration,
         const std::vector<std::string>& pushes, const std::string& one_foot,
         const std::vector<std::string>& faults) {
        poise::RunRequest r;
        r.preset = preset;
        r.duration = duration;
        r.pushes = pushes;
        r.one_foot = one_foot;
        r.faults = faults;
        return StudyDict([&] { return poise::RunSummaryJson(robot, r); });
      },
      "robot"_a, "preset"_a = "", "duration"_a = 5.0, "pushes"_a = std::vector<std::string>{},
      "one_foot"_a = "", "faults"_a = std::vector<std::string>{},
      "`poise run`: simulates and returns its summary (the --summary JSON) as a dict.");
  m.def(
      "push_limit",
      [](const poise::Robot& robot, const std::string& preset, const std::string& kind,
         const std::string& direction, const std::string& duration,
         const std::vector<std::string>& faults) {
        poise::PushLimitRequest r;
        r.preset = preset;
        r.kind = kind;
        r.direction = direction;
        r.duration = duration;
        r.faults = faults;
        return StudyDict([&] { return poise::PushLimitJson(robot, r); });
      },
      "robot"_a, "preset"_a = "", "kind"_a = "force", "direction"_a = "x", "duration"_a = "0.1",
      "faults"_a = std::vector<std::string>{},
      "`poise push-limit`: the capacity search's result (the --json output) as a dict.");
}
