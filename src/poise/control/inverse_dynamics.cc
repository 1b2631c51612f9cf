#include "poise/control/inverse_dynamics.h"

#include <Eigen/Geometry>

namespace poise::control {

namespace {
// Regularisation of the least-squares system A A^T, relative to its mean diagonal: keeps
// the factorisation defined if contact rows are dependent (two contacts on one foot), far
// below anything that would bend an exactly determined solution.
constexpr double kRelativeRegularisation = 1e-10;
// Jacobians older than this are not differenced (a reset, or a paused simulation).
constexpr double kMaxDifferencingStep = 0.01;  // s
}  // namespace

InverseDynamics::InverseDynamics(const RobotInfo& info) : nv_(info.nv), q_home_(info.q_home) {
  joint_of_dof_.assign(nv_, -1);
  for (int k = 0; k < info.nu; ++k) joint_of_dof_[info.actuated_dof[k]] = k;
  for (int i = 0; i < nv_; ++i) {
    if (joint_of_dof_[i] < 0) unactuated_.push_back(i);
  }
  const int m = static_cast<int>(info.contacts.size());
  const int nU = static_cast<int>(unactuated_.size());
  p_hold_.assign(m, Eigen::Vector3d::Zero());
  R_hold_.assign(m, Eigen::Matrix3d::Identity());
  feet_.assign(m, FootReference{});
  J_previous_.assign(m, MatrixXdR::Zero(6, nv_));
  for (int k = 0; k <= m; ++k) work_.emplace_back(nU + 6 * k, nv_, nU);
  vdot_ref_.setZero(nv_);
  vdot0_.setZero(nv_);
  vdot_.setZero(nv_);
  JU_.setZero(nU, 6 * m);
  MAtX_.setZero(nv_, nU);
  uF_.setZero(nU);
  AtX_ = &work_[0].AtX;
  T_.setZero(nv_, 6 * m);
  t0_.setZero(nv_);
}

void InverseDynamics::Capture(const RobotState& state) {
  for (size_t i = 0; i < state.contacts.size(); ++i) {
    p_hold_[i] = state.contacts[i].p_WC;
    R_hold_[i] = state.contacts[i].R_WC;
  }
  have_previous_ = false;
}

void InverseDynamics::SetFootReference(int contact, const FootReference& reference) {
  feet_[contact] = reference;
}

void InverseDynamics::Prepare(const InverseDynamicsGains& gains, double joint_damping,
                              const RobotState& state) {
  const int m = static_cast<int>(state.contacts.size());
  const int nU = static_cast<int>(unactuated_.size());
  int k = 0;
  for (int c = 0; c < m; ++c) k += (state.contacts[c].active || feet_[c].swing) ? 1 : 0;
  Workspace& w = work_[k];
  const double dt = state.time - t_previous_;
  const bool difference = have_previous_ && dt > 0 && dt < kMaxDifferencingStep;

  // unactuated rows: M_U vdot = J_U^T F - h_U  (the F part is in P_ below)
  for (int r = 0; r < nU; ++r) {
    const int i = unactuated_[r];
    w.A.row(r) = state.M.row(i);
    w.b(r) = -state.h(i);
    for (int c = 0; c < m; ++c) {
      if (state.contacts[c].active) {
        JU_.block<1, 6>(r, 6 * c) = state.contacts[c].J_WC.col(i).transpose();
      } else {
        JU_.block<1, 6>(r, 6 * c).setZero();
      }
    }
  }
  // foot rows: J_i vdot = a_i - Jdot_i v, a_i from the pose hold (or the swing reference)
  int row = nU;
  for (int c = 0; c < m; ++c) {
    const ContactState& cs = state.contacts[c];
    const FootReference& f = feet_[c];
    if (cs.active || f.swing) {
      const Vector6d velocity = cs.J_WC * state.v;
      const Eigen::AngleAxisd rotation(R_hold_[c] * cs.R_WC.transpose());
      a_.head<3>() = gains.foot_hold_kp * (p_hold_[c] + f.offset - cs.p_WC) +
                     gains.foot_hold_kd * (f.velocity - velocity.head<3>());
      a_.tail<3>() = gains.foot_hold_kp * rotation.angle() * rotation.axis() -
                     gains.foot_hold_kd * velocity.tail<3>();
      if (difference) {
        // row by row: as one product of the difference, Eigen would hold the result in
        // a heap temporary (the difference has no fixed row count)
        const auto dJ = cs.J_WC - J_previous_[c];
        for (int i = 0; i < 6; ++i) {
          jdot_v_(i) = dJ.row(i).cwiseProduct(state.v.transpose()).sum() / dt;
        }
      } else {
        jdot_v_.setZero();
      }
      w.A.middleRows<6>(row) = cs.J_WC;
      w.b.segment<6>(row) = a_ - jdot_v_;
      row += 6;
    }
    J_previous_[c] = cs.J_WC;
  }
  t_previous_ = state.time;
  have_previous_ = true;

  // posture reference on the joints, none on the unactuated dofs
  for (int i = 0; i < nv_; ++i) {
    const int j = joint_of_dof_[i];
    vdot_ref_(i) = j < 0 ? 0.0
                         : gains.posture_kp * (q_home_(j) - state.q_joint(j)) -
                               gains.posture_kd * state.v_joint(j);
  }
  // As many equations as unknowns (a biped with two 6-D feet and one actuator per joint,
  // in double support): vdot = A^-1 b, and d vdot / d(unactuated rows' rhs) = A^-1 E_U.
  // Otherwise the least-squares correction of the posture reference,
  //   vdot0 = vdot_ref + A^T S^-1 (b0 - A vdot_ref),  S = A A^T,  and A^T S^-1 E_U.
  bool solved = false;
  if (w.A.rows() == nv_) {
    w.lu.compute(w.A);
    vdot0_ = w.lu.solve(w.b);
    w.AtX = w.lu.solve(w.E);
    // a singular A (a straight knee, a foot on a singular leg) gives no finite solution
    solved = vdot0_.allFinite() && w.AtX.allFinite();
  }
  if (!solved) {
    w.S.noalias() = w.A * w.A.transpose();
    const double eps = kRelativeRegularisation * w.S.diagonal().mean();
    w.S.diagonal().array() += eps;
    w.llt.compute(w.S);
    w.b.noalias() -= w.A * vdot_ref_;
    w.lambda = w.llt.solve(w.b);
    vdot0_ = vdot_ref_;
    vdot0_.noalias() += w.A.transpose() * w.lambda;
    w.X = w.llt.solve(w.E);
    w.AtX.noalias() = w.A.transpose() * w.X;
  }
  MAtX_.noalias() = state.M * w.AtX;
  AtX_ = &w.AtX;

  // t0 = M vdot0 + h - joint damping;  T = (M AtX) J_U^T - J^T
  t0_.noalias() = state.M * vdot0_;
  t0_ += state.h;
  for (int i = 0; i < nv_; ++i) {
    const int j = joint_of_dof_[i];
    if (j >= 0) t0_(i) -= joint_damping * state.v_joint(j);
  }
  T_.noalias() = MAtX_ * JU_;
  for (int c = 0; c < m; ++c) {
    T_.middleCols<6>(6 * c) -= state.contacts[c].J_WC.transpose();
    if (!state.contacts[c].active) T_.middleCols<6>(6 * c).setZero();
  }
}

void InverseDynamics::Torques(const Eigen::VectorXd& wrenches, Eigen::VectorXd* tau) {
  uF_.noalias() = JU_ * wrenches;
  vdot_ = vdot0_;
  vdot_.noalias() += *AtX_ * uF_;
  *tau = t0_;
  tau->noalias() += T_ * wrenches;
}

void InverseDynamics::Compute(const InverseDynamicsGains& gains, double joint_damping,
                              const RobotState& state, const Eigen::VectorXd& wrenches,
                              Eigen::VectorXd* tau) {
  Prepare(gains, joint_damping, state);
  Torques(wrenches, tau);
}

}  // namespace poise::control
