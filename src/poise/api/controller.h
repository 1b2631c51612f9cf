#pragma once
// poise as a library: the balance controller for any control loop, with no MuJoCo type in
// sight. A Robot is loaded once from a robot config (docs/robots.md); a Controller built
// on it turns the robot's state at one tick into joint torques:
//
//   poise::Robot robot("models/dodo/dodo.yaml");
//   poise::Controller controller(robot);                   // the config's default preset
//   Eigen::VectorXd tau(robot.nu());
//   poise::Status s = controller.Compute(t, q, v, tau);   // each tick, t in s
//
// poise uses the config's MuJoCo model only as the robot's dynamics model (mass matrix,
// Jacobians, contact frames); the loop may be another simulator, another MuJoCo version or
// the robot itself.
//
// The state, in the model's conventions (MuJoCo's):
//   q (nq): generalized positions, in the model's joint order (Robot::position_names()).
//           The floating base's free joint first: position (m, world frame W, z up) then
//           orientation as a unit quaternion (w, x, y, z) from the base frame to W.
//   v (nv): generalized velocities (Robot::velocity_names()): the base's linear velocity
//           (m/s, in W), its angular velocity (rad/s, in the base frame), then one rate per
//           joint dof (rad/s or m/s).
// The torques: tau (nu), one per actuator of the config, in Robot::actuator_names() order,
// N m (or N), within the actuators' ranges; ctrl() holds the same as MuJoCo controls
// (tau / gear).
//
// Time: t (s) must increase by about the model's timestep (Robot::timestep()) from tick
// to tick. The controller first settles for the config's settle duration (holding the
// standing posture), then balances: its targets are captured at the end of the settle
// phase. Reset() starts again with a settle phase.
//
// Compute() does not allocate and never throws: a q or v of the wrong size, a non-finite
// number in them or a time that does not advance is a status, with zero torques.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace poise {

class Robot;
class Simulation;
namespace detail {
struct RobotModel;
struct ControllerState;
// the loaded robot a Robot handle shares (internal: poise/api/robot_model.h)
std::shared_ptr<const RobotModel> ModelOf(const Robot& robot);
}  // namespace detail

// What Compute() made of a tick.
enum class Status {
  kOk,             // torques computed
  kWrongSize,      // q, v or tau has the wrong size: zero torques
  kNotFinite,      // t, q or v holds a NaN or an infinity: zero torques
  kTimeNotAdvancing,  // t is not after the last tick's (nor the first tick): zero torques
  kSolverFailed,   // the wrench distribution failed; the last tick's contact wrenches were reused
  kNoContact,      // no foot carries load
  kOtherRobot,     // Compute(Simulation&): the simulation is of another Robot: zero torques
};
const char* ToString(Status s);

// A robot: its config and MuJoCo model, loaded once; shared by the controllers built on it.
class Robot {
 public:
  // Loads the robot config at config_path (YAML, docs/robots.md) and its model. Throws a
  // std::runtime_error (or std::invalid_argument) naming the file, key or element that is
  // missing or bad.
  explicit Robot(const std::string& config_path);
  ~Robot();
  Robot(const Robot&);
  Robot& operator=(const Robot&);

  const std::string& name() const;
  int nq() const;
  int nv() const;
  int nu() const;
  // s, the model's physics step: the control period poise's gains are derived for
  double timestep() const;
  double mass() const;  // kg
  const std::vector<std::string>& position_names() const;  // (nq), e.g. "base:qw", "knee"
  const std::vector<std::string>& velocity_names() const;  // (nv)
  const std::vector<std::string>& actuator_names() const;  // (nu)
  const std::vector<std::string>& contact_names() const;   // the feet, e.g. "left", "right"
  // The standing keyframe the controller settles to (nq).
  const Eigen::VectorXd& standing_q() const;
  // The controller presets this robot has (`poise presets`), and the config's default.
  std::vector<std::string> preset_names() const;
  const std::string& default_preset() const;


 private:
  friend std::shared_ptr<const detail::RobotModel> detail::ModelOf(const Robot& robot);
  std::shared_ptr<const detail::RobotModel> model_;
};

struct ControllerOptions {
  std::string preset;    // a preset name (Robot::preset_names()); empty: the config's default
  // Stand on one foot and back, as `poise run --one-foot` (FOOT[,start=S][,shift=S]...,
  // times in s of the loop's time); empty: both feet
  std::string one_foot;
};

// One controller: its targets, its contact schedule and its workspace.
class Controller {
 public:
  // Throws std::invalid_argument (or config errors, std::runtime_error) naming an unknown
  // preset or a bad one-foot schedule. The robot's model is shared (the robot may go).
  explicit Controller(const Robot& robot, const ControllerOptions& options = {});
  ~Controller();
  Controller(Controller&&) noexcept;
  Controller& operator=(Controller&&) noexcept;

  // One control tick at time t (s) for the state (q, v); writes tau (nu). ground_force:
  // the sum of the ground's forces on the feet over the last tick (W, N), when the loop
  // measures it (force sensors, a simulator), for the push observer; null: the forces the
  // controller planned stand in for it.
  Status Compute(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> tau,
                 const Eigen::Vector3d* ground_force = nullptr);
  // The same for poise's own simulation of this robot (poise/api/simulation.h), at its time,
  // with its ground force: the state is read where the simulation's step left it, with the
  // kinematics and dynamics that step already made for it, as inside `poise run` (what
  // Compute(t, q, v) spends on them is spared). A diverged simulation is kNotFinite; one of
  // another Robot (another handle, even of the same config) kOtherRobot.
  Status Compute(Simulation& sim, Eigen::Ref<Eigen::VectorXd> tau);

  // Back to the settle phase at the next Compute(); the one-foot schedule starts over.
  void Reset();

  // A push the loop knows of: a horizontal external force on the robot (W, N; a commanded
  // push, a measured tether force), used from the next Compute() instead of the push
  // observer's estimate (which the controller otherwise infers from the robot's momentum and
  // the ground forces), until ClearPushEstimate(). A non-finite force is ignored (false).
  bool SetPushEstimate(const Eigen::Vector2d& force);
  void ClearPushEstimate();
  // the push estimate the last Compute() used (W, N): the known one, or the observer's
  const Eigen::Vector2d& push_estimate() const;

  // Of the last Compute():
  const Eigen::VectorXd& ctrl() const;  // (nu) the torques as MuJoCo controls (tau / gear)
  // (6 x number of feet) each foot's planned ground wrench (force; moment about its contact
  // frame origin, W), in Robot::contact_names() order; zero for a foot not in contact
  const Eigen::VectorXd& planned_wrenches() const;
  // (6) the desired wrench at the COM (step 1: force; moment, W)
  const Eigen::Matrix<double, 6, 1>& desired_wrench() const;
  bool balancing() const;                  // past the settle phase
  const Eigen::Vector3d& com() const;      // the COM (W, m)
  Eigen::Vector3d com_target() const;      // where the controller holds it (W, m)
  // the capture point x + v / w, w = sqrt(g / z) with z the COM's height above the feet's
  // contact frames (their mean), W (m)
  Eigen::Vector2d capture_point() const;
  // whether each foot carries load this tick (the one-foot schedule or a step lifts one)
  const std::vector<bool>& feet_in_contact() const;
  double compute_us() const;               // wall time of the last Compute(), microseconds

  const std::string& preset() const;

 private:
  std::unique_ptr<detail::ControllerState> state_;
};

}  // namespace poise
