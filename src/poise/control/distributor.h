#pragma once
// Step 2: distribution of the desired COM wrench over the contacts (report eq. 8-13).

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "poise/control/robot_state.h"
#include "poise/math/types.h"
#include "poise/qp/dense_qp.h"

namespace poise::control {

// How step 2 distributes the desired COM wrench over the contacts.
enum class Distribution {
  kPseudoInverse,  // F_c = G^+ F_COM   (report eq. 10)
  kReportQp,       // report eq. 11 with the constraint matrix exactly as in its Fig. 13
  kSoleQp,         // eq. 11 with a per-contact friction pyramid and the CoP inside each sole
};
inline const char* ToString(Distribution d) {
  switch (d) {
    case Distribution::kPseudoInverse: return "pinv";
    case Distribution::kReportQp: return "report-qp";
    case Distribution::kSoleQp: return "sole-qp";
  }
  return "?";
}

// Step 2's method, weights and margins.
struct DistributionParams {
  Distribution method = Distribution::kSoleQp;
  // report eq. 11: Q diagonal on the wrench error, alpha on |F_c|^2
  Vector6d Q = Vector6d::Ones();
  double alpha = 0;
  // the QP solver's limit on active-set changes per solve (none: the solver's default); a
  // solve that reaches it keeps the last tick's wrenches and reports solver-failed
  std::optional<int> max_iterations;
  // sole-qp: weight of each foot's tangential force over its normal force of the last tick,
  // w |f_t|^2 / f_z (1/N): the free split of the horizontal force between the feet goes to
  // the loaded one instead of sliding the light one (none: the plain alpha regulariser)
  std::optional<double> tangential_weight;
  // QP distributions with inverse dynamics: keep every planned joint torque inside its
  // actuator's range (rows of the QP), rather than clamping downstream
  bool torque_limits = false;
  // QP distributions with inverse dynamics: weight w of the accelerations the wrenches
  // imply, w/2 |vdot(F)|^2 with the loaded feet held by the ground, and of the equations of
  // motion they would leave unmet (inverse_dynamics.h, TorqueMap::K and k): the QP then
  // plans only wrenches the robot's joints can deliver, at the smallest cost in
  // accelerations (N^2 s^4; none: the plan ignores the accelerations)
  std::optional<double> acceleration_weight;
  // friction: a fixed coefficient (the report's mu = 0.1), or, when none, the model's
  // coefficient times friction_margin
  std::optional<double> fixed_mu;
  double friction_margin = 0.8;
  // share of each sole's half length and half width the centre of pressure may use
  // (sole-qp and the capture-point law's polygon), so planned wrenches stay clear of the
  // edge the foot would tip about
  double sole_margin = 0.9;
  // sole-qp: keep each foot's inner edge loaded enough to carry its share of the foot's
  // horizontal force (math::SoleCreepRowsWorld), scaled by the ground's friction softness
  // (RobotInfo::friction_softness); left out below kMinCreepShare
  bool creep_rows = false;
};

// Below this friction softness the creep rows move the centre-of-pressure limit by at most
// a tenth of the sole's half width at half the friction limit, which sole_margin's tenth
// already leaves, and they are left out (Dodo's elliptic cones with impratio 10: 0.1).
inline constexpr double kMinCreepShare = 0.2;

enum class DistributionStatus {
  kOk,             // wrenches computed this tick
  kNoContact,      // no active contact: all wrenches zero
  kSolverFailed,   // the QP did not solve; the previous tick's wrenches are kept
};
const char* ToString(DistributionStatus s);

struct DistributionResult {
  Eigen::VectorXd wrenches;        // (6m) ground reactions at each contact frame, in W;
                                   // zero for inactive contacts
  Vector6d achieved = Vector6d::Zero();  // G F_c, the net wrench about the COM it delivers
  double force_residual = 0;       // |f_d - f_achieved|, N
  double moment_residual = 0;      // |m_d - m_achieved|, N m
  DistributionStatus status = DistributionStatus::kOk;
  qp::Status qp_status = qp::Status::kSolved;  // kSolved for the pseudo-inverse
  int qp_iterations = 0;
  bool torque_limited = false;     // the torque rows were part of the QP that solved
};

// The generalized forces as an affine function of the contact wrenches, tau = t0 + T F
// (inverse_dynamics.h): with it the QP keeps every actuated joint's torque inside its
// actuator's range.
struct TorqueMap {
  const Eigen::MatrixXd* T = nullptr;   // (nv x 6m)
  const Eigen::VectorXd* t0 = nullptr;  // (nv)
  // the accelerations' cost, 1/2 F^T K F + k^T F (+ a constant), or null
  const Eigen::MatrixXd* K = nullptr;   // (6m x 6m)
  const Eigen::VectorXd* k = nullptr;   // (6m)
};

// One QP a QP distribution handed to its solver, and the answer: minimize 0.5 x'Hx + g'x
// subject to C x >= d (no equalities). For recording the controller's own QPs as benchmark
// instances (bench/qp/record_controller_qps.cc); the references live until the callback
// returns.
struct QpRecord {
  const Eigen::MatrixXd& H;
  const Eigen::VectorXd& g;
  const Eigen::MatrixXd& C;
  const Eigen::VectorXd& d;
  const Eigen::VectorXd& x;  // the solver's solution (meaningful when status is kSolved)
  qp::Status status;
  int contacts;      // active contacts (6 variables each)
  bool torque_rows;  // the actuators' torque-limit rows are part of C
  double mu;         // the smallest friction coefficient of the active contacts' rows
};
using QpObserver = std::function<void(const QpRecord&)>;

// One interface, one implementation per Distribution. Distribute() does not allocate
// or throw; everything is sized at construction for the robot's contacts.
class WrenchDistributor {
 public:
  virtual ~WrenchDistributor() = default;
  // F_d: desired wrench about the COM (6), G: contact map (6 x 6m) of all contacts, active
  // or not; state: contact frames and activity; torques: the torque map, or null (no
  // torque limits in the distribution; only the QP distributions use it).
  virtual void Distribute(const Vector6d& F_d, const Matrix6Xd& G, const RobotState& state,
                          const TorqueMap* torques, DistributionResult* out) = 0;
  void Distribute(const Vector6d& F_d, const Matrix6Xd& G, const RobotState& state,
                  DistributionResult* out) {
    Distribute(F_d, G, state, nullptr, out);
  }
  // Called with every QP solved from now on (an empty function: none). The pseudo-inverse
  // solves none.
  virtual void SetQpObserver(QpObserver observer) { static_cast<void>(observer); }
};

std::unique_ptr<WrenchDistributor> MakeDistributor(const DistributionParams& params,
                                                   const RobotInfo& info);

}  // namespace poise::control
