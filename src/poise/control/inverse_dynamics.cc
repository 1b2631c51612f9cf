#include "poise/control/inverse_dynamics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "poise/math/finite.h"

namespace poise::control {

namespace {
// Jacobians older than this are not differenced (a reset, or a paused simulation).
constexpr double kMaxDifferencingStep = 0.01;  // s
}  // namespace

InverseDynamics::InverseDynamics(const RobotInfo& info)
    : nv_(info.nv), q_home_(info.q_home), friction_(info.joint_friction) {
  damping_cap_.resize(info.nu);
  for (int k = 0; k < info.nu; ++k) {
    damping_cap_(k) = StableDamping(info, k, std::numeric_limits<double>::infinity());
  }
  // the feed-forward's slope at rest, f / v_s, is a negative damping: kept within the same
  // per-joint cap as the joint damping, so a light joint with friction stays stable
  friction_velocity_.setConstant(info.nu, kFrictionSmoothingVelocity);
  for (int k = 0; k < friction_.size(); ++k) {
    friction_velocity_(k) = std::max(kFrictionSmoothingVelocity, friction_(k) / damping_cap_(k));
  }
  joint_of_dof_.assign(nv_, -1);
  for (int k = 0; k < info.nu; ++k) joint_of_dof_[info.actuated_dof[k]] = k;
  actuated_.assign(info.actuated_dof.begin(), info.actuated_dof.end());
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
  Ma_.setZero(info.nu, nv_);
  MAtX_.setZero(info.nu, nU);
  ta_.setZero(info.nu);
  Ta_.setZero(info.nu, 6 * m);
  uF_.setZero(nU);
  AtX_ = &work_[0].AtX;
  T_.setZero(nv_, 6 * m);
  t0_.setZero(nv_);
  XU_.setZero(nU, nU);
  XJ_.setZero(nU, 6 * m);
  K_.setZero(6 * m, 6 * m);
  k_.setZero(6 * m);
  lambdaU_.setZero(nU);
  leg_dofs_.reserve(nv_);
}

void InverseDynamics::Capture(const RobotState& state) {
  for (size_t i = 0; i < state.contacts.size(); ++i) {
    p_hold_[i] = state.contacts[i].p_WC;
    R_hold_[i] = state.contacts[i].R_WC;
  }
  have_previous_ = false;
}

void InverseDynamics::CaptureFoot(int contact, const RobotState& state) {
  // the orientation stays the one captured flat on the ground: a foot that lands tilted is
  // turned flat, not held on its edge
  p_hold_[contact] = state.contacts[contact].p_WC;
}

void InverseDynamics::SetFootReference(int contact, const FootReference& reference) {
  feet_[contact] = reference;
}

void InverseDynamics::Prepare(const InverseDynamicsGains& gains, double joint_damping,
                              const RobotState& state) {
  const int m = static_cast<int>(state.contacts.size());
  const int nU = static_cast<int>(unactuated_.size());
  const int nu = static_cast<int>(actuated_.size());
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
    w.b_held(r) = w.b(r);
    for (int c = 0; c < m; ++c) {
      if (state.contacts[c].active) {
        JU_.block<1, 6>(r, 6 * c) = state.contacts[c].J_WC.col(i).transpose();
      } else {
        JU_.block<1, 6>(r, 6 * c).setZero();
      }
    }
  }
  // foot rows: J_i vdot = a_i - Jdot_i v, a_i from the pose hold (or the swing reference)
  swing_momentum_rate_.setZero();
  int row = nU;
  for (int c = 0; c < m; ++c) {
    const ContactState& cs = state.contacts[c];
    const FootReference& f = feet_[c];
    if (cs.active || f.swing) {
      const Vector6d velocity = cs.J_WC * state.v;
      const Eigen::AngleAxisd rotation(R_hold_[c] * cs.R_WC.transpose());
      a_.head<3>() = f.acceleration + gains.foot_hold_kp * (p_hold_[c] + f.offset - cs.p_WC) +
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
      if (!cs.active) AddSwingMomentumRate(c, state, a_ - jdot_v_);
      // the accelerations' cost reads a loaded foot as held by the ground (J_i vdot =
      // -Jdot_i v), not as the hold asks: a hold correction that the joints cannot make (a
      // foot rolled on a leg without ankle roll) is no reason for any wrench
      w.b_held.segment<6>(row) = cs.active ? Vector6d(-jdot_v_) : w.b.segment<6>(row);
      row += 6;
    }
    J_previous_[c] = cs.J_WC;
  }
  t_previous_ = state.time;
  have_previous_ = true;

  // rows equilibrated by kind: the unactuated rows are forces (N), the foot rows
  // accelerations (m/s^2, rad/s^2); each kind is scaled so that its largest row has unit
  // norm, and the regularisation weighs both kinds alike whatever the robot's mass (within
  // a kind, rows keep their proportions: a light passive finger's row stays light). E
  // carries the unactuated rows' scale (b(F) scales with them), so the solution of the
  // square case is unchanged.
  const int nC = static_cast<int>(w.A.rows()) - nU;
  const double largest_u = nU > 0 ? w.A.topRows(nU).rowwise().norm().maxCoeff() : 0.0;
  const double largest_c = nC > 0 ? w.A.bottomRows(nC).rowwise().norm().maxCoeff() : 0.0;
  const double scale_u = largest_u > 0 ? 1.0 / largest_u : 1.0;
  const double scale_c = largest_c > 0 ? 1.0 / largest_c : 1.0;
  w.A.topRows(nU) *= scale_u;
  w.b.head(nU) *= scale_u;
  w.b_held.head(nU) *= scale_u;
  w.E.diagonal().head(nU).setConstant(scale_u);
  w.A.bottomRows(nC) *= scale_c;
  w.b.tail(nC) *= scale_c;
  w.b_held.tail(nC) *= scale_c;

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
    // one solve for every right-hand side: [E_U | b | b_held]
    w.rhs.leftCols(nU) = w.E;
    w.rhs.col(nU) = w.b;
    w.rhs.col(nU + 1) = w.b_held;
    // a singular A (a straight knee, a foot on a singular leg) gives no finite solution
    solved = w.lu.Compute(w.A);
    if (solved) {
      w.sol = w.rhs;
      w.lu.SolveInPlace(&w.sol);
      solved = math::AllFinite(w.sol);
    }
    if (solved) {
      // A square and regular: S^-1 = A^-T A^-1, so (S^-1)_UU = AtX^T AtX and
      // (S^-1 b0)_U = AtX^T A^-1 b0, with b0 the held feet's right-hand side
      w.AtX = w.sol.leftCols(nU);
      vdot0_ = w.sol.col(nU);
      XU_.noalias() = w.AtX.transpose() * w.AtX;
      lambdaU_.noalias() = w.AtX.transpose() * w.sol.col(nU + 1);
    }
  }
  if (!solved) {
    w.S.noalias() = w.A * w.A.transpose();
    const double eps = kInverseDynamicsRegularisation;
    w.S.diagonal().array() += eps;
    w.llt.compute(w.S);
    w.b.noalias() -= w.A * vdot_ref_;
    w.lambda = w.llt.solve(w.b);
    vdot0_ = vdot_ref_;
    vdot0_.noalias() += w.A.transpose() * w.lambda;
    w.X = w.llt.solve(w.E);
    w.AtX.noalias() = w.A.transpose() * w.X;
    // the cost, in the unscaled rows: (S^-1)_UU -> E^T S^-1 E, (S^-1 b0)_U -> E^T S^-1 b0
    w.lambda_held = w.llt.solve(w.b_held);
    lambdaU_ = w.lambda_held.head(nU).cwiseProduct(w.E.diagonal());
    for (int r = 0; r < nU; ++r) XU_.row(r) = w.E(r, r) * w.X.row(r);
  }
  AtX_ = &w.AtX;

  // Only the actuated rows of t0 and T are formed: on the unactuated rows tau is zero (the
  // equations there are met by the accelerations, or in least squares).
  //   t0_a = M_a vdot0 + h_a - joint damping + dry friction;  T_a = (M_a AtX) J_U^T - J_a^T
  for (int a = 0; a < nu; ++a) Ma_.row(a) = state.M.row(actuated_[a]);
  MAtX_.noalias() = Ma_ * w.AtX;
  ta_.noalias() = Ma_ * vdot0_;
  Ta_.noalias() = MAtX_ * JU_;
  for (int a = 0; a < nu; ++a) {
    const int i = actuated_[a];
    t0_(i) = ta_(a) + state.h(i) - std::min(joint_damping, damping_cap_(a)) * state.v_joint(a);
    if (friction_.size() > 0 && gains.friction_compensation > 0) {
      // the motor supplies what the joint's dry friction takes while it moves
      t0_(i) += gains.friction_compensation * friction_(a) *
                std::tanh(state.v_joint(a) / friction_velocity_(a));
    }
    for (int c = 0; c < m; ++c) {
      if (state.contacts[c].active) {
        Ta_.block<1, 6>(a, 6 * c) -= state.contacts[c].J_WC.col(i).transpose();
      }
    }
    T_.row(i) = Ta_.row(a);
  }
  // the accelerations' cost: K = J_U (S^-1)_UU J_U^T, k = J_U (S^-1 b0)_U
  XJ_.noalias() = XU_ * JU_;
  K_.noalias() = JU_.transpose() * XJ_;
  k_.noalias() = JU_.transpose() * lambdaU_;
}

void InverseDynamics::AddSwingMomentumRate(int contact, const RobotState& state,
                                           const Vector6d& foot_acceleration) {
  const int m = static_cast<int>(state.contacts.size());
  const ContactState& cs = state.contacts[contact];
  // the swing leg's dofs: those that move this foot and no loaded one
  Eigen::Matrix<double, 6, 6> JJt = Eigen::Matrix<double, 6, 6>::Zero();
  leg_dofs_.clear();
  for (int i = 6; i < nv_; ++i) {
    if (cs.J_WC.col(i).squaredNorm() == 0) continue;
    bool loaded = false;
    for (int o = 0; o < m && !loaded; ++o) {
      loaded = state.contacts[o].active && state.contacts[o].J_WC.col(i).squaredNorm() > 0;
    }
    if (loaded) continue;
    leg_dofs_.push_back(i);
    JJt.noalias() += cs.J_WC.col(i) * cs.J_WC.col(i).transpose();
  }
  if (leg_dofs_.empty()) return;
  // the leg's accelerations that give the foot its acceleration with the base at rest, in
  // least squares: vdot_leg = J_leg^T (J_leg J_leg^T + eps)^-1 a (a leg with fewer than six
  // joints: the nearest it can do)
  JJt.diagonal().array() += kSwingLegRegularisation * JJt.diagonal().maxCoeff();
  const Vector6d y = JJt.ldlt().solve(foot_acceleration);
  // the angular momentum about the COM each dof's acceleration carries: its column of the
  // Schur complement of M's linear base block, M_w,i - M_wv M_vv^-1 M_v,i (base frame)
  const Eigen::Matrix3d Mvv_inv = state.M.block<3, 3>(0, 0).inverse();
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();
  for (int i : leg_dofs_) {
    rate += (state.M.block<3, 1>(3, i) -
             state.M.block<3, 3>(3, 0) * (Mvv_inv * state.M.block<3, 1>(0, i))) *
            cs.J_WC.col(i).dot(y);
  }
  swing_momentum_rate_ += state.q_WB.normalized().toRotationMatrix() * rate;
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
