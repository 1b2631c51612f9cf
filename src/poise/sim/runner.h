#pragma once
// The simulation loop shared by the CLI, the tests, the experiments and the viewer:
// sense -> schedule the contacts -> control -> actuate -> push -> step physics -> measure.
// Its parts: the sensors and the control delay (sensor_model.h), the pushes and the
// perturbation (disturbances.h), the one-foot contact schedule (contact_scheduler.h) and
// the metrics of the true state (metrics.h).

#include <vector>

#include <Eigen/Core>

#include "poise/control/balance_controller.h"
#include "poise/mujoco/model.h"
#include "poise/mujoco/robot.h"
#include "poise/sim/contact_scheduler.h"
#include "poise/sim/disturbances.h"
#include "poise/sim/faults.h"
#include "poise/sim/metrics.h"
#include "poise/sim/limits.h"
#include "poise/sim/push.h"
#include "poise/sim/sensor_model.h"
#include "poise/sim/stance_schedule.h"

namespace poise::sim {

struct RunOptions {
  // s of simulated time: at least one physics step, at most kMaxRunDuration
  double duration = 5.0;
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
  const Eigen::Vector3d& push_force() const { return disturbances_.force_W(); }
  const Eigen::Vector3d& push_torque() const { return disturbances_.torque_W(); }
  // The one-foot schedule's stance contact index, or -1.
  int stance_contact() const { return scheduler_.stance_contact(); }
  // The contact schedule and, with a stepping preset, its steps (for pictures of them).
  const ContactScheduler& scheduler() const { return scheduler_; }
  const MetricsTracker& metrics() const { return metrics_; }

 private:
  // The options with their duration and faults checked (throws std::invalid_argument).
  static RunOptions Validated(RunOptions options);
  // This tick's state of the simulation (not the controller's estimate) for the metrics;
  // captures the true targets when balancing starts.
  MetricsTracker::Tick TrueTick();

  // built in this order, which is the order of the constructor's checks: the preset, the
  // duration and the faults, the pushes, the one-foot schedule
  const mujoco::Robot& robot_;
  control::BalanceController controller_;
  RunOptions options_;          // pushes: the scenario's and AddPush's, as disturbances_'
  mujoco::ModelPtr sim_model_;  // the faulty copy, or null
  mujoco::DataPtr data_;
  SensorModel sensors_;
  Disturbances disturbances_;
  ContactScheduler scheduler_;
  control::RobotState state_;
  control::Command command_;
  Eigen::VectorXd measured_;
  Eigen::VectorXi contact_points_;
  bool targets_captured_ = false;
  Eigen::Vector3d true_com_target_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond true_base_target_ = Eigen::Quaterniond::Identity();
  // the base's orientation in the standing keyframe: the tilt of the fall test is from it
  Eigen::Quaterniond keyframe_base_ = Eigen::Quaterniond::Identity();
  std::vector<Eigen::Vector3d> contact_positions_;  // (m) for the metrics
  std::vector<bool> touching_;                      // (m) for the metrics (kTouchShare)
  double reset_time_ = -1;  // RunSummary::simulation_reset_time
  int leg_contact_ticks_ = 0;  // RunSummary::leg_contact_ticks
  int swing_scuff_ticks_ = 0;  // RunSummary::swing_scuff_ticks
  MetricsTracker metrics_;
};

}  // namespace poise::sim
