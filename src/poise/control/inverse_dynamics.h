#pragma once
// Step 3 as whole-body inverse dynamics: the joint torques that, with every active foot held
// in place, make the ground push back with exactly the planned contact wrenches, on the
// rigid-body model
//     M(q) vdot + h(q, v) = S^T tau + sum_i J_i^T F_i
// (the report's eq. 14 instead maps wrenches to torques statically, tau = -sum J_i^T F_i,
// which neglects the legs' and the body's inertia: during a push the ground then does not
// push back as planned, and a foot planned at its sole's edge rocks).
//
// Per tick, with F the planned ground reactions:
//   unactuated rows (the floating base, any passive joint):  M_U vdot = J_U^T F - h_U
//   each active contact i, held at its captured pose:        J_i vdot = a_i - Jdot_i v
//     a_i = kp (pose error) - kd (frame velocity)             (the foot hold)
// solved for the accelerations vdot nearest to a joint posture reference
//     vdot_ref = posture_kp (q_home - q) - posture_kd v      (the null space of the above)
// in least squares; then tau = M vdot + h - sum_i J_i^T F_i on the actuated rows. When a
// robot with two 6-D feet has exactly 12 actuated joints the equations fix vdot, and the
// posture term has no effect in double support; on one foot it moves the free leg.
// A foot a contact schedule has lifted (inactive, with swing set) keeps its 6 rows, driven to
// its captured pose plus the schedule's offset, with the offset's velocity and acceleration
// fed forward:
//     a_i = offset acceleration + kp (pose + offset - p) + kd (offset velocity - frame velocity)
// and carries no wrench. Any other inactive foot has no rows (the posture term moves it).
// Jdot_i v comes from differencing J_i between ticks (zero on the first tick).
// Only the unactuated rows' right-hand side depends on F, so vdot = vdot0 + P F and
// tau = M vdot + h - J^T F = t0 + T F with P = A^T S^-1 E_U J_U^T, T = M P - J^T (formed
// as (M A^T S^-1 E_U) J_U^T, the cheaper order).
//
// What the wrenches cost in accelerations. Written as one QP over (vdot, F), the contact
// rows and the unactuated rows are equalities A vdot = b(F) = b0 + E_U J_U^T F and the
// accelerations a cost |vdot|^2. Eliminating vdot leaves a QP over F alone (6m variables
// instead of nv + 6m) whose cost holds, besides the wrench task, the least cost any vdot
// meeting the equations has:
//     min_vdot |vdot|^2 + |A vdot - b(F)|^2 / eps  =  b(F)^T (A A^T + eps I)^-1 b(F)
// (eps: the regularisation of S, kInverseDynamicsRegularisation). Where A has full row rank
// this is |vdot(F)|^2: a wrench that light links would have to spin fast to supply costs
// much, so the arms are not flailed to make up for a leg's missing joint. Where its rows
// are dependent (a leg with fewer than six joints, a passive joint) the part of b(F)
// outside A's range cannot be met by any acceleration and costs 1/eps: the QP plans only
// wrenches the joints can deliver. For the cost a loaded foot is held by the ground
// (J_i vdot = -Jdot_i v, not the hold's correction) and the posture reference is left out
// (it would bias the wrenches at rest). The cost is
//     1/2 F^T K F + k^T F + const,  K = J_U (S^-1)_UU J_U^T,  k = J_U (S^-1 b0)_U
// (x 2, the convention of the QP's 1/2 x^T H x + g^T x).

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "poise/control/robot_state.h"
#include "poise/math/small_lu.h"
#include "poise/math/types.h"

namespace poise::control {

// Regularisation of the least-squares system S = A A^T, its rows equilibrated by kind (the
// largest row of each has unit norm): keeps the factorisation defined where rows are
// dependent (a leg with fewer than six joints, two contacts on one foot), bends an exactly
// determined solution by about eps / sigma_min^2 of A (relative), and 1/eps is the weight
// of the equations a plan leaves unmet, relative to its accelerations', in the
// accelerations' cost. 1e-5: plans stay within ~1e-3 of the equations on the shared robots,
// and the QP's Hessian stays well conditioned.
inline constexpr double kInverseDynamicsRegularisation = 1e-5;

// Regularisation of a swing leg's J J^T, relative to its largest diagonal entry, when its
// accelerations for the swing's momentum are solved: keeps a leg near a singular pose (a
// straight knee) from asking for large joint accelerations along the direction it cannot
// move. 1e-6: the solution bends by about 1e-6 / (sigma_min / sigma_max)^2, nothing on a
// bent leg.
inline constexpr double kSwingLegRegularisation = 1e-6;

// The inverse dynamics' gains: the hold on each active foot's pose (1/s^2, 1/s), the joint
// posture reference in the null space of the contacts (1/s^2, 1/s), and the share of each
// joint's dry friction fed forward (RobotInfo::joint_friction; 0: none).
struct InverseDynamicsGains {
  double foot_hold_kp = 0;
  double foot_hold_kd = 0;
  double posture_kp = 0;
  double posture_kd = 0;
  double friction_compensation = 0;
};

// Below this joint speed the dry-friction feed-forward fades (tanh(v / v_s)): a joint at rest
// gets none, so the model's friction holds it as it would, and velocity noise of a few
// mrad/s does not flip its sign every tick. 0.05 rad/s: Berkeley Humanoid's knees, 1 N m of
// friction, get 76% of it at 0.05 rad/s, the speed of a recovery's slowest phase. A joint
// whose f / v_s would exceed its damping cap (StableDamping) gets a larger v_s.
inline constexpr double kFrictionSmoothingVelocity = 0.05;  // rad/s

// Where a contact schedule wants a foot, relative to the pose captured by Capture(), in W.
struct FootReference {
  bool swing = false;                                 // track it even while inactive
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();   // m, added to the captured position
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); // m/s, the offset's rate
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero(); // m/s^2, fed forward (a swing)
};

// The joint torques are affine in the planned wrenches F: tau = t0 + T F. Prepare() builds
// t0 and T for this tick (so the distribution can keep the torques inside the actuators'
// limits), Torques() evaluates them for the wrenches it chose.
class InverseDynamics {
 public:
  explicit InverseDynamics(const RobotInfo& info);

  // Captures every contact frame's pose as the pose its foot holds, and forgets the
  // Jacobian history.
  void Capture(const RobotState& state);
  // Captures one contact frame's position again (a foot that has stepped holds where it
  // landed); its orientation stays the captured one.
  void CaptureFoot(int contact, const RobotState& state);
  // The position foot `contact` holds, W (its reference's offset not included).
  const Eigen::Vector3d& hold_position(int contact) const { return p_hold_[contact]; }
  // The orientation foot `contact` holds (captured), W.
  const Eigen::Matrix3d& hold_orientation(int contact) const { return R_hold_[contact]; }

  // Where foot `contact` goes (kept until changed; Capture() does not reset it).
  void SetFootReference(int contact, const FootReference& reference);
  const FootReference& foot_reference(int contact) const { return feet_[contact]; }

  // This tick's equations and the map tau = t0 + T F (nv; the joint damping, N m s/rad,
  // and the dry-friction feed-forward, f_j tanh(v_j / v_s) x gains.friction_compensation,
  // are included in t0). Does not allocate.
  void Prepare(const InverseDynamicsGains& gains, double joint_damping, const RobotState& state);
  // (nv) and (nv x 6m); the columns of inactive contacts and the unactuated rows are zero.
  const Eigen::VectorXd& t0() const { return t0_; }
  const Eigen::MatrixXd& T() const { return T_; }
  // The accelerations' cost of the wrenches, 1/2 F^T K F + k^T F: (6m x 6m) and (6m);
  // zero on inactive contacts.
  const Eigen::MatrixXd& K() const { return K_; }
  const Eigen::VectorXd& k() const { return k_; }

  // Writes tau = t0 + T F (nv): joint torques on the actuated rows, zero on the unactuated
  // ones (whose equations the accelerations meet, exactly or in least squares). wrenches: (6m) ground
  // reactions in W about each contact frame origin; inactive contacts must have zero
  // wrench. Also sets accelerations(). Does not allocate.
  void Torques(const Eigen::VectorXd& wrenches, Eigen::VectorXd* tau);

  // Prepare() then Torques().
  void Compute(const InverseDynamicsGains& gains, double joint_damping, const RobotState& state,
               const Eigen::VectorXd& wrenches, Eigen::VectorXd* tau);

  // The accelerations of the last Torques(), (nv).
  const Eigen::VectorXd& accelerations() const { return vdot_; }

  // The rate of the centroidal angular momentum (W, N m) that the swinging feet's legs take
  // to follow their references with the base at rest (Prepare()'s; zero without a swing).
  // The ground's moment about the COM sets the whole robot's angular momentum: a leg swung
  // forward takes its share from the trunk, which turns the other way unless the moment
  // the ground is asked for includes it (Dodo's trunk pitched 25 deg in a 0.2 s step).
  const Eigen::Vector3d& swing_momentum_rate() const { return swing_momentum_rate_; }

 private:
  // The equations of k tracked feet (active, or swinging): nU + 6k rows.
  struct Workspace {
    Workspace(int rows, int nv, int nU)
        : A(Eigen::MatrixXd::Zero(rows, nv)),
          lu(rows == nv ? rows : 0),
          b(Eigen::VectorXd::Zero(rows)),
          b_held(Eigen::VectorXd::Zero(rows)),
          lambda_held(Eigen::VectorXd::Zero(rows)),
          S(Eigen::MatrixXd::Zero(rows, rows)),
          lambda(Eigen::VectorXd::Zero(rows)),
          E(Eigen::MatrixXd::Identity(rows, nU)),
          X(Eigen::MatrixXd::Zero(rows, nU)),
          AtX(Eigen::MatrixXd::Zero(nv, nU)),
          llt(rows),
          rhs(Eigen::MatrixXd::Zero(rows == nv ? rows : 0, nU + 2)),
          sol(Eigen::MatrixXd::Zero(rows == nv ? rows : 0, nU + 2)) {}
    Eigen::MatrixXd A;
    math::SmallLu lu;  // used when A is square
    Eigen::VectorXd b;
    Eigen::VectorXd b_held;       // b with each loaded foot held by the ground
    Eigen::VectorXd lambda_held;  // S^-1 (b_held - A vdot_ref)
    Eigen::MatrixXd S;
    Eigen::VectorXd lambda;
    Eigen::MatrixXd E;    // the first nU columns of the identity
    Eigen::MatrixXd X;    // S^-1 E
    Eigen::MatrixXd AtX;  // A^T X: how the unactuated rows' right-hand side moves vdot
    Eigen::LLT<Eigen::MatrixXd> llt;
    Eigen::MatrixXd rhs;  // [E | b | b_held] when A is square
    Eigen::MatrixXd sol;  // A^-1 rhs
  };

  int nv_;
  Eigen::VectorXd q_home_;            // (nu)
  Eigen::VectorXd damping_cap_;       // (nu) StableDamping's cap per joint (inf: none)
  Eigen::VectorXd friction_;          // (nu) RobotInfo::joint_friction, or empty
  Eigen::VectorXd friction_velocity_; // (nu) v_s per joint: kFrictionSmoothingVelocity, or
                                      // more where f / v_s would exceed damping_cap_
  std::vector<int> unactuated_;        // velocity indices without an actuator
  std::vector<int> joint_of_dof_;      // (nv) actuator index of each dof, or -1
  std::vector<Eigen::Vector3d> p_hold_;
  std::vector<Eigen::Matrix3d> R_hold_;
  std::vector<FootReference> feet_;   // (m)
  std::vector<MatrixXdR> J_previous_;  // (m) contact Jacobians of the last tick
  double t_previous_ = 0;
  bool have_previous_ = false;
  std::vector<Workspace> work_;        // by number of active contacts, 0..m
  Eigen::VectorXd vdot_ref_, vdot0_, vdot_;
  Eigen::MatrixXd JU_;                 // (nU x 6m) J_U^T: unactuated columns of the Jacobians
  std::vector<int> actuated_;          // (nu) velocity index of each actuator
  Eigen::MatrixXd Ma_;                 // (nu x nv) the actuated rows of M
  Eigen::MatrixXd MAtX_;               // (nu x nU) M_a A^T X
  Eigen::VectorXd ta_;                 // (nu) M_a vdot0
  Eigen::MatrixXd Ta_;                 // (nu x 6m) the actuated rows of T
  const Eigen::MatrixXd* AtX_;         // this tick's workspace's A^T X
  Eigen::VectorXd uF_;                 // (nU) J_U^T F
  Eigen::MatrixXd T_;                  // (nv x 6m)
  Eigen::MatrixXd XU_;                 // (nU x nU) (S^-1)_UU
  Eigen::MatrixXd XJ_;                 // (nU x 6m) (S^-1)_UU J_U^T
  Eigen::MatrixXd K_;                  // (6m x 6m)
  Eigen::VectorXd k_, lambdaU_;        // (6m), (nU)
  Eigen::VectorXd t0_;                 // (nv)
  Vector6d a_, jdot_v_;
  // adds foot `contact`'s leg's share to swing_momentum_rate_ for that foot acceleration
  void AddSwingMomentumRate(int contact, const RobotState& state, const Vector6d& foot_acceleration);
  Eigen::Vector3d swing_momentum_rate_ = Eigen::Vector3d::Zero();
  std::vector<int> leg_dofs_;
};

}  // namespace poise::control
