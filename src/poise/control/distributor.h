#pragma once
// Step 2: distribution of the desired COM wrench over the contacts (report eq. 8-13).

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "poise/control/preset.h"
#include "poise/control/robot_state.h"
#include "poise/math/types.h"
#include "poise/qp/dense_qp.h"

namespace poise::control {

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
};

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
};

std::unique_ptr<WrenchDistributor> MakeDistributor(const Preset& preset, const RobotInfo& info);

}  // namespace poise::control
