#pragma once
// The balance controller: a settle phase, then the report's three steps every tick.
//
//   settle   joint PD to the standing keyframe (report Fig. 3), then capture the targets
//   step 1   desired COM wrench F_d (eq. 3-5)
//   step 2   contact wrenches F_c with G F_c ~ F_d (eq. 9-13)
//   step 3   joint torques tau = -sum J_i^T F_i (eq. 14), or by whole-body inverse
//            dynamics with the feet held; clamped to the actuator limits

#include <memory>
#include <utility>

#include <Eigen/Core>

#include "poise/control/capture_point.h"
#include "poise/control/distributor.h"
#include "poise/control/inverse_dynamics.h"
#include "poise/control/push_observer.h"
#include "poise/control/preset.h"
#include "poise/control/robot_state.h"
#include "poise/control/wrench_law.h"
#include "poise/math/types.h"

namespace poise::control {

struct SettleConfig {
  double duration = 0.2;  // s of joint PD before balancing starts (report: 200 steps)
  // capped per joint by StableStiffness / StableDamping (robot_state.h)
  double kp = 50.0;       // N m/rad
  double kd = 1.0;        // N m s/rad
};

enum class Phase { kSettle, kBalance };
const char* ToString(Phase p);

enum class ControlStatus {
  kOk,
  kInvalidState,   // a non-finite state: zero torques were commanded
  kSolverFailed,   // the distribution failed; last tick's contact wrenches were reused
  kNoContact,      // no active contact
};
const char* ToString(ControlStatus s);

// The controller's output for one tick, sized by BalanceController::MakeCommand().
struct Command {
  Phase phase = Phase::kSettle;
  ControlStatus status = ControlStatus::kOk;
  Eigen::VectorXd ctrl;             // (nu) actuator controls, within their ranges
  Eigen::VectorXd ctrl_unclamped;   // (nu) before clamping
  int saturated = 0;                // actuators clamped this tick
  Eigen::VectorXd tau;              // (nv) generalized forces of step 3 (base rows unused)
  Vector6d wrench_desired = Vector6d::Zero();  // F_d of step 1, about the COM, in W
  Eigen::Vector2d cop_command = Eigen::Vector2d::Zero();  // capture-point law's CoP, W (x, y)
  Eigen::Vector2d push_estimate = Eigen::Vector2d::Zero();  // push observer's force, W (x, y)
  DistributionResult distribution;  // step 2 result
  // the largest violation of a sole's physical contact wrench cone (the model's friction,
  // the whole sole; wrench_cone.h rows) by a planned wrench: 0 when every plan is one the
  // feet can transmit
  double cone_violation = 0;
  double compute_us = 0;            // wall time of Compute(), microseconds
};

class BalanceController {
 public:
  // Validates the preset and the settle gains; throws std::invalid_argument naming the
  // bad field.
  BalanceController(RobotInfo info, Preset preset, SettleConfig settle = {});

  // One control tick. Never throws; torques are always finite.
  void Compute(const RobotState& state, Command* cmd);

  // Sizes a Command for this robot.
  Command MakeCommand() const;
  // Back to the settle phase (targets are captured again).
  void Reset();
  // Switches the preset live (validated as in the constructor); keeps the targets.
  void SetPreset(const Preset& preset);
  // Hands every QP the distribution solves to observer, across preset switches (distributor.h,
  // QpRecord); an empty function stops it. Not for the real-time loop: it is for recording.
  void SetQpObserver(QpObserver observer) {
    qp_observer_ = std::move(observer);
    distributor_->SetQpObserver(qp_observer_);
  }

  // A contact schedule's references (sim/stance_schedule.h): the COM target moves by
  // com_offset (W, m) from the captured one; a foot goes to its captured pose plus its
  // reference's offset (inverse-dynamics torque mapping only). Which feet carry load, and
  // how much, the schedule says through ContactState::active and max_normal_force.
  // A moving offset's velocity (m/s) and acceleration (m/s^2) are fed forward in step 1
  // (wrench_law.h); zero for a held one.
  void SetComOffset(const Eigen::Vector3d& com_offset,
                    const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero(),
                    const Eigen::Vector3d& acceleration = Eigen::Vector3d::Zero()) {
    com_offset_ = com_offset;
    com_offset_velocity_ = velocity;
    com_offset_acceleration_ = acceleration;
  }
  void SetFootReference(int contact, const FootReference& reference) {
    inverse_dynamics_.SetFootReference(contact, reference);
  }
  // A foot that has stepped holds the pose it landed in (inverse-dynamics torque mapping).
  void CaptureFoot(int contact, const RobotState& state) {
    inverse_dynamics_.CaptureFoot(contact, state);
  }
  // The position foot `contact` holds (captured when balancing began, or when it landed), W.
  const Eigen::Vector3d& foot_hold_position(int contact) const {
    return inverse_dynamics_.hold_position(contact);
  }
  // Its held orientation (captured when balancing began), W.
  const Eigen::Matrix3d& foot_hold_orientation(int contact) const {
    return inverse_dynamics_.hold_orientation(contact);
  }
  // Where the contact schedule sends it, relative to the held position.
  const FootReference& foot_reference(int contact) const {
    return inverse_dynamics_.foot_reference(contact);
  }
  // A horizontal external force the loop knows of (W, N: a commanded or measured push, a
  // tether), used by the capture-point law instead of the push observer's estimate until
  // cleared (the observer keeps running, so clearing it is smooth). nullptr clears it.
  void SetKnownPush(const Eigen::Vector2d* force) {
    has_known_push_ = force != nullptr;
    if (force != nullptr) known_push_ = *force;
  }
  const Eigen::Vector3d& com_offset() const { return com_offset_; }
  const Eigen::Vector3d& com_offset_velocity() const { return com_offset_velocity_; }
  const Eigen::Vector3d& com_offset_acceleration() const { return com_offset_acceleration_; }
  // The COM target of this tick: the captured one plus the schedule's offset, W.
  Eigen::Vector3d com_target() const { return targets_.p_WCom + com_offset_; }

  const RobotInfo& info() const { return info_; }
  const Preset& preset() const { return preset_; }
  // as captured, without the schedule's COM offset
  const BalanceTargets& targets() const { return targets_; }
  bool balancing() const { return balancing_; }

 private:
  void Settle(const RobotState& state, Command* cmd) const;

  RobotInfo info_;
  Preset preset_;
  SettleConfig settle_;
  std::unique_ptr<WrenchDistributor> distributor_;
  QpObserver qp_observer_;
  CapturePointLaw capture_point_;
  InverseDynamics inverse_dynamics_;
  PushObserver push_observer_;
  Eigen::Vector3d last_ground_force_ = Eigen::Vector3d::Zero();  // planned at the last tick
  bool has_known_push_ = false;
  Eigen::Vector2d known_push_ = Eigen::Vector2d::Zero();
  BalanceTargets targets_;
  Eigen::Vector3d com_offset_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_offset_velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_offset_acceleration_ = Eigen::Vector3d::Zero();
  bool balancing_ = false;
  // workspace
  Matrix6Xd G_;
  Eigen::Matrix3Xd levers_;
};

}  // namespace poise::control
