#include "poise/control/balance_controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "poise/control/torque_mapper.h"
#include "poise/math/contact_map.h"
#include "poise/math/wrench_cone.h"

namespace poise::control {

const char* ToString(Phase p) { return p == Phase::kSettle ? "settle" : "balance"; }

const char* ToString(ControlStatus s) {
  switch (s) {
    case ControlStatus::kOk: return "ok";
    case ControlStatus::kInvalidState: return "invalid-state";
    case ControlStatus::kSolverFailed: return "solver-failed";
    case ControlStatus::kNoContact: return "no-contact";
  }
  return "?";
}

namespace {

void ValidateInfo(const RobotInfo& info) {
  if (!(info.mass > 0) || !std::isfinite(info.mass)) {
    throw std::invalid_argument("robot mass must be finite and > 0");
  }
  const auto nu = static_cast<size_t>(info.nu);
  if (info.joint_inertia.size() != 0 && info.joint_inertia.size() != info.nu) {
    throw std::invalid_argument("robot description: joint_inertia must have nu entries");
  }
  if (!std::isfinite(info.timestep) || info.timestep < 0) {
    throw std::invalid_argument("robot description: timestep must be finite and >= 0");
  }
  if (info.nu <= 0 || info.actuated_dof.size() != nu || info.gear.size() != info.nu ||
      info.ctrl_min.size() != info.nu || info.ctrl_max.size() != info.nu ||
      info.q_home.size() != info.nu) {
    throw std::invalid_argument("robot description: actuator arrays must all have nu entries");
  }
  if (info.contacts.empty()) {
    throw std::invalid_argument("robot description: at least one contact is needed");
  }
  for (int k = 0; k < info.nu; ++k) {
    const std::string name = k < static_cast<int>(info.actuator_names.size())
                                 ? info.actuator_names[k]
                                 : "#" + std::to_string(k);
    if (!std::isfinite(info.gear(k)) || info.gear(k) == 0) {
      throw std::invalid_argument("actuator '" + name + "': gear must be finite and non-zero");
    }
    if (std::isnan(info.ctrl_min(k)) || std::isnan(info.ctrl_max(k)) ||
        info.ctrl_min(k) > info.ctrl_max(k)) {
      throw std::invalid_argument("actuator '" + name + "': control range is empty or NaN");
    }
    if (info.actuated_dof[k] < 6 || info.actuated_dof[k] >= info.nv) {
      throw std::invalid_argument("actuator '" + name +
                                  "': its joint must be a velocity index in [6, nv)");
    }
    if (info.joint_inertia.size() != 0 &&
        (!std::isfinite(info.joint_inertia(k)) || !(info.joint_inertia(k) > 0))) {
      throw std::invalid_argument("actuator '" + name +
                                  "': joint inertia must be finite and > 0");
    }
    if (!std::isfinite(info.q_home(k))) {
      throw std::invalid_argument("actuator '" + name + "': home position is not finite");
    }
  }
  for (const ContactInfo& c : info.contacts) {
    if (!(c.sole.mu > 0) || !(c.sole.half_length > 0) || !(c.sole.half_width > 0)) {
      throw std::invalid_argument("contact '" + c.name +
                                  "': friction and sole half sizes must be > 0");
    }
  }
}

void ValidateSettle(const SettleConfig& s) {
  if (!std::isfinite(s.duration) || s.duration < 0) {
    throw std::invalid_argument("settle.duration must be finite and >= 0");
  }
  if (!std::isfinite(s.kp) || s.kp < 0 || !std::isfinite(s.kd) || s.kd < 0) {
    throw std::invalid_argument("settle.kp and settle.kd must be finite and >= 0");
  }
}

}  // namespace

BalanceController::BalanceController(RobotInfo info, Preset preset, SettleConfig settle)
    : info_(std::move(info)),
      preset_(std::move(preset)),
      settle_(settle),
      capture_point_(info_),
      inverse_dynamics_(info_) {
  ValidateInfo(info_);
  ValidatePreset(preset_);
  ValidateSettle(settle_);
  ValidatePresetForTimestep(preset_, info_.timestep);
  distributor_ = MakeDistributor(preset_.distribution, info_);
  const int m = static_cast<int>(info_.contacts.size());
  G_.setZero(6, 6 * m);
  levers_.setZero(3, m);
}

Command BalanceController::MakeCommand() const {
  Command cmd;
  cmd.ctrl.setZero(info_.nu);
  cmd.ctrl_unclamped.setZero(info_.nu);
  cmd.tau.setZero(info_.nv);
  cmd.distribution.wrenches.setZero(6 * static_cast<Eigen::Index>(info_.contacts.size()));
  return cmd;
}

void BalanceController::Reset() {
  balancing_ = false;
  capture_point_.Reset();
}

void BalanceController::SetPreset(const Preset& preset) {
  ValidatePreset(preset);
  distributor_ = MakeDistributor(preset.distribution, info_);
  distributor_->SetQpObserver(qp_observer_);
  preset_ = preset;
}

void BalanceController::Settle(const RobotState& state, Command* cmd) const {
  // tau = kp (q_home - q) - kd v   (report Fig. 3), within what a light joint tolerates
  cmd->tau.setZero();
  for (int k = 0; k < info_.nu; ++k) {
    const double tau_k =
        StableStiffness(info_, k, settle_.kp) * (info_.q_home(k) - state.q_joint(k)) -
        StableDamping(info_, k, settle_.kd) * state.v_joint(k);
    cmd->tau(info_.actuated_dof[k]) = tau_k;
  }
  cmd->saturated = TorquesToControls(info_, cmd->tau, &cmd->ctrl_unclamped, &cmd->ctrl);
}

void BalanceController::Compute(const RobotState& state, Command* cmd) {
  const auto start = std::chrono::steady_clock::now();
  cmd->status = ControlStatus::kOk;
  cmd->distribution.status = DistributionStatus::kOk;
  cmd->distribution.qp_status = qp::Status::kSolved;
  cmd->distribution.qp_iterations = 0;
  cmd->cone_violation = 0;

  if (!state.IsValid()) {
    // refuse to act on a broken state (non-finite, or no orientation): zero torques
    cmd->status = ControlStatus::kInvalidState;
    cmd->tau.setZero();
    cmd->ctrl.setZero();
    cmd->ctrl_unclamped.setZero();
    cmd->saturated = 0;
  } else if (!balancing_ && state.time < settle_.duration) {
    cmd->phase = Phase::kSettle;
    cmd->wrench_desired.setZero();
    cmd->distribution.wrenches.setZero();
    Settle(state, cmd);
  } else {
    if (!balancing_) {
      // capture the targets at the end of the settle phase (report Fig. 8)
      targets_.p_WCom = state.p_WCom;
      targets_.q_WB = state.q_WB.normalized();
      targets_.w_WB.setZero();
      inverse_dynamics_.Capture(state);
      push_observer_.Reset();
      last_ground_force_.setZero();
      balancing_ = true;
    }
    cmd->phase = Phase::kBalance;
    BalanceTargets targets = targets_;
    targets.p_WCom = com_target();
    targets.v_WCom = com_offset_velocity_;
    targets.a_WCom = com_offset_acceleration_;
    // this tick's inverse dynamics first: a swinging leg's momentum enters step 1
    const bool inverse_dynamics = preset_.torques.method == TorqueMapping::kInverseDynamics;
    if (inverse_dynamics) {
      inverse_dynamics_.Prepare(preset_.torques.inverse_dynamics, preset_.torques.joint_damping,
                                state);
    }
    // step 1: desired COM wrench (with the moment a swinging leg's motion takes from the
    // robot's momentum, so the base is not turned by the swing's reaction)
    cmd->wrench_desired = DesiredComWrench(info_, preset_.wrench, targets, state);
    if (inverse_dynamics) cmd->wrench_desired.tail<3>() += inverse_dynamics_.swing_momentum_rate();
    cmd->push_estimate =
        push_observer_.Update(info_, preset_.push_observer_gain.value_or(0.0), state,
                              state.has_measured_ground_force ? state.measured_ground_force
                                                              : last_ground_force_);
    if (has_known_push_) cmd->push_estimate = known_push_;
    if (preset_.capture_point) {
      // horizontal force from capture-point feedback, CoP kept in the polygon
      Eigen::Vector2d hip_moment;
      cmd->wrench_desired.head<2>() = capture_point_.HorizontalForce(
          info_, *preset_.capture_point, preset_.distribution.sole_margin, targets, state,
          cmd->push_estimate, &cmd->cop_command, &hip_moment);
      cmd->wrench_desired.segment<2>(3) += hip_moment;
    }
    // step 2: contact map (eq. 9) from the COM-to-contact lever arms, then distribution
    for (size_t i = 0; i < state.contacts.size(); ++i) {
      levers_.col(static_cast<Eigen::Index>(i)) = state.contacts[i].p_WC - state.p_WCom;
    }
    math::FillContactMap(levers_, &G_);
    TorqueMap map;
    if (inverse_dynamics) {
      map.T = &inverse_dynamics_.T();
      map.t0 = &inverse_dynamics_.t0();
      map.K = &inverse_dynamics_.K();
      map.k = &inverse_dynamics_.k();
    }
    distributor_->Distribute(cmd->wrench_desired, G_, state, inverse_dynamics ? &map : nullptr,
                             &cmd->distribution);
    last_ground_force_.setZero();
    cmd->cone_violation = 0;
    for (size_t i = 0; i < info_.contacts.size(); ++i) {
      const auto F = cmd->distribution.wrenches.segment<6>(6 * static_cast<Eigen::Index>(i));
      last_ground_force_ += F.head<3>();
      if (!state.contacts[i].active) continue;
      const double worst =
          (math::SoleConeRowsWorld(info_.contacts[i].sole, state.contacts[i].R_WC) * F).minCoeff();
      cmd->cone_violation = std::max(cmd->cone_violation, -worst);
    }
    if (cmd->distribution.status == DistributionStatus::kSolverFailed) {
      cmd->status = ControlStatus::kSolverFailed;
    } else if (cmd->distribution.status == DistributionStatus::kNoContact) {
      cmd->status = ControlStatus::kNoContact;
    }
    // step 3: torques, plus optional joint damping (inside the inverse dynamics' t0)
    if (inverse_dynamics) {
      inverse_dynamics_.Torques(cmd->distribution.wrenches, &cmd->tau);
    } else {
      ContactWrenchesToTorques(state, cmd->distribution.wrenches, &cmd->tau);
      for (int k = 0; k < info_.nu; ++k) {
        cmd->tau(info_.actuated_dof[k]) -=
            StableDamping(info_, k, preset_.torques.joint_damping) * state.v_joint(k);
      }
    }
    cmd->saturated = TorquesToControls(info_, cmd->tau, &cmd->ctrl_unclamped, &cmd->ctrl);
    if (!cmd->ctrl.allFinite()) {
      cmd->status = ControlStatus::kInvalidState;
      cmd->ctrl.setZero();
    }
  }
  cmd->compute_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
          .count();
}

}  // namespace poise::control
