#pragma once
// The simulation loop shared by the CLI, the tests, the experiments and the viewer:
// extract state -> control -> apply -> push -> step physics -> measure.

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poise/control/balance_controller.h"
#include "poise/mujoco/model.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/faults.h"
#include "poise/sim/metrics.h"
#include "poise/sim/push.h"
#include "poise/sim/stance_schedule.h"

namespace poise::sim {

struct RunOptions {
  double duration = 5.0;          // s of simulated time
  std::vector<Push> pushes;
  FallCriteria fall;
  RecoveryCriteria recovery;
  bool stop_on_fall = true;       // end the run at the tick the fall is detected
  Faults faults;                  // none by default
  // stand on one foot and back (its start resolved by the runner); none when its foot is
  // empty (the default)
  OneFootStance one_foot;
};

class Runner {
 public:
  // Validates the options (pushes, bodies named by pushes, durations); throws
  // std::invalid_argument naming the bad input. The robot must outlive the runner.
  Runner(const mujoco::Robot& robot, const control::Preset& preset, RunOptions options);

  // Back to the keyframe at t = 0, controller in its settle phase; drops the pushes added
  // by AddPush and the perturbation.
  void Reset();
  // One control tick and one physics step.
  void Step();
  // Steps until the duration is reached (or a fall, if stop_on_fall), calling
  // on_tick(*this) after every step when given. Returns the summary.
  template <typename OnTick>
  RunSummary Run(OnTick&& on_tick) {
    while (!Finished()) {
      Step();
      on_tick(*this);
    }
    return Summary();
  }
  RunSummary Run() {
    return Run([](const Runner&) {});
  }

  bool Finished() const;
  RunSummary Summary() const;

  // An extra wrench on a body (W; force at the body's COM), added to the pushes' every
  // step until changed: how an interactive viewer's mouse drag reaches the simulation.
  // body 0 (the world) or a zero wrench clears it. Throws std::invalid_argument for a
  // body id out of range. Not a push: the metrics do not know of it.
  void SetPerturbation(int body, const Eigen::Vector3d& force_W, const Eigen::Vector3d& torque_W);
  // Adds a push to the scenario while it runs (validated as in the constructor; throws
  // std::invalid_argument). The metrics judge recovery by the pushes given at construction.
  void AddPush(const Push& push);

  const mujoco::Robot& robot() const { return robot_; }
  // The simulated model: the robot's, or its faulty copy.
  const mjModel* model() const { return sim_model_ ? sim_model_.get() : robot_.model(); }
  const mjData* data() const { return data_.get(); }
  mjData* mutable_data() { return data_.get(); }
  control::BalanceController& controller() { return controller_; }
  const control::BalanceController& controller() const { return controller_; }
  const RunOptions& options() const { return options_; }
  // Of the last step: the state the controller saw (with faults: from its own model and
  // noisy sensors), its command, the contact wrenches
  // MuJoCo produced (6m, W, about each contact frame origin), and the push applied (W).
  const control::RobotState& state() const { return state_; }
  const control::Command& command() const { return command_; }
  const Eigen::VectorXd& measured_wrenches() const { return measured_; }
  const Eigen::VectorXi& contact_points() const { return contact_points_; }
  const Eigen::Vector3d& push_force() const { return push_force_; }
  const Eigen::Vector3d& push_torque() const { return push_torque_; }
  // The one-foot schedule's stance contact index, or -1.
  int stance_contact() const { return stance_contact_; }
  const MetricsTracker& metrics() const { return metrics_; }

 private:
  void ApplyPushes();
  // The body id a push acts on (-1 = the whole-body COM); throws naming `what`.
  int PushBody(const Push& push, const std::string& what) const;
  // The controller's view of data_: noisy sensors on the robot's own (nominal) model.
  void Estimate();
  // The contact schedule's part of this tick: which feet carry load, and the references.
  void ApplySchedule();
  // The control to apply this tick: the command's, or the one of control_delay ticks ago.
  const Eigen::VectorXd& DelayedControl();
  MetricsTracker::Tick TrueTick();

  const mujoco::Robot& robot_;
  RunOptions options_;
  mujoco::ModelPtr sim_model_;  // the faulty copy, or null
  mujoco::DataPtr data_;
  mujoco::DataPtr estimate_;    // the controller's data when faults change what it sees
  std::mt19937 rng_;
  std::vector<Eigen::VectorXd> delay_line_;
  int delay_next_ = 0;
  int delay_filled_ = 0;
  bool targets_captured_ = false;
  Eigen::Vector3d true_com_target_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond true_base_target_ = Eigen::Quaterniond::Identity();
  control::BalanceController controller_;
  control::RobotState state_;
  control::Command command_;
  Eigen::VectorXd measured_;
  Eigen::VectorXi contact_points_;
  Eigen::Vector3d push_force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d push_torque_ = Eigen::Vector3d::Zero();
  std::vector<int> push_bodies_;  // body id per push (-1 = whole-body COM)
  size_t scenario_pushes_ = 0;    // pushes given at construction (AddPush adds after them)
  int perturbation_body_ = 0;     // SetPerturbation's body (0: none)
  Eigen::Matrix<double, 6, 1> perturbation_ = Eigen::Matrix<double, 6, 1>::Zero();
  std::vector<Eigen::Vector3d> contact_positions_;  // (m) for the metrics
  std::vector<bool> planted_;     // (m) feet the schedule keeps on the ground
  int stance_contact_ = -1;       // the one-foot schedule's stance foot, or -1
  bool stance_captured_ = false;
  Eigen::Vector2d stance_shift_ = Eigen::Vector2d::Zero();  // COM target to stance sole, W
  MetricsTracker metrics_;
};

}  // namespace poise::sim
