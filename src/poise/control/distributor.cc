#include "poise/control/distributor.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "poise/math/wrench_cone.h"

namespace poise::control {


const char* ToString(DistributionStatus s) {
  switch (s) {
    case DistributionStatus::kOk: return "ok";
    case DistributionStatus::kNoContact: return "no-contact";
    case DistributionStatus::kSolverFailed: return "solver-failed";
  }
  return "?";
}

namespace {

void FinishResult(const Vector6d& F_d, const Matrix6Xd& G, DistributionResult* out) {
  out->achieved.noalias() = G * out->wrenches;
  out->force_residual = (F_d.head<3>() - out->achieved.head<3>()).norm();
  out->moment_residual = (F_d.tail<3>() - out->achieved.tail<3>()).norm();
}

int CountActive(const RobotState& state) {
  int k = 0;
  for (const ContactState& c : state.contacts) k += c.active ? 1 : 0;
  return k;
}

// F_c = G^T (G G^T)^-1 F_d   (report eq. 10), over the active contacts only: columns of
// inactive contacts are zeroed, which gives them zero wrench.
class PseudoInverseDistributor final : public WrenchDistributor {
 public:
  explicit PseudoInverseDistributor(int m) : G_active_(6, 6 * m) {}

  void Distribute(const Vector6d& F_d, const Matrix6Xd& G, const RobotState& state,
                  const TorqueMap* /*torques: the pseudo-inverse has no limits*/,
                  DistributionResult* out) override {
    out->qp_status = qp::Status::kSolved;
    out->qp_iterations = 0;
    out->torque_limited = false;
    if (CountActive(state) == 0) {
      out->wrenches.setZero();
      out->status = DistributionStatus::kNoContact;
      FinishResult(F_d, G, out);
      return;
    }
    G_active_ = G;
    for (size_t i = 0; i < state.contacts.size(); ++i) {
      if (!state.contacts[i].active) G_active_.middleCols<6>(6 * i).setZero();
    }
    // one contact's Ad^T is invertible, so G G^T is positive definite with any contact
    const Matrix6d GGt = G_active_ * G_active_.transpose();
    llt_.compute(GGt);
    const Vector6d y = llt_.solve(F_d);
    out->wrenches.noalias() = G_active_.transpose() * y;
    out->status = DistributionStatus::kOk;
    FinishResult(F_d, G, out);
  }

 private:
  Matrix6Xd G_active_;
  Eigen::LLT<Matrix6d> llt_;
};

// min (F_d - G F)^T Q (F_d - G F) + alpha F^T F  subject to per-contact rows C_i F_i >= d_i
// (report eq. 11), written as  min 1/2 x^T H x + g^T x  with  H = G^T Q G + alpha I,
// g = -G^T Q F_d, over the wrenches of the active contacts.
class QpDistributor final : public WrenchDistributor {
  struct Workspace;

 public:
  QpDistributor(const DistributionParams& params, const RobotInfo& info)
      : params_(params), m_(static_cast<int>(info.contacts.size())), nu_(info.nu) {
    creep_share_ = params.method == Distribution::kSoleQp && params.creep_rows &&
                           info.friction_softness >= kMinCreepShare
                       ? info.friction_softness
                       : 0.0;
    rows_ = (params.method == Distribution::kReportQp ? kReportRows : math::kSoleConeRows) +
            (creep_share_ > 0 ? math::kSoleCreepRows : 0) + kLoadRows;
    for (const ContactInfo& c : info.contacts) {
      math::SoleLimits sole = c.sole;
      sole.mu = params.fixed_mu ? *params.fixed_mu : c.sole.mu * params.friction_margin;
      sole.half_length *= params.sole_margin;
      sole.half_width *= params.sole_margin;
      soles_.push_back(sole);
    }
    // one workspace per number of active contacts, so nothing is allocated per tick: with
    // the actuators' torque rows, and without them (when no torque map is given, or the
    // torque limits leave no feasible wrench)
    const int torque_rows = params.torque_limits ? 2 * nu_ : 0;
    const int max_iterations = params.max_iterations.value_or(0);  // 0: the solver's default
    for (int k = 1; k <= m_; ++k) {
      work_.emplace_back(k, rows_, torque_rows, max_iterations);
      // the fallback without torque rows; without torque limits work_ is that already
      if (torque_rows > 0) plain_.emplace_back(k, rows_, 0, max_iterations);
    }
    previous_.setZero(6 * m_);
    // torque limits (N m) from the control ranges: tau = gear x ctrl
    dof_ = info.actuated_dof;
    tau_lo_.resize(nu_);
    tau_hi_.resize(nu_);
    for (int a = 0; a < nu_; ++a) {
      const auto [lo, hi] = info.TorqueRange(a);
      tau_lo_(a) = lo + kTorqueSlack;
      tau_hi_(a) = hi - kTorqueSlack;
    }
  }

  void Distribute(const Vector6d& F_d, const Matrix6Xd& G, const RobotState& state,
                  const TorqueMap* torques, DistributionResult* out) override {
    const int k = CountActive(state);
    out->wrenches.setZero();
    out->torque_limited = false;
    if (k == 0) {
      out->status = DistributionStatus::kNoContact;
      out->qp_status = qp::Status::kSolved;
      out->qp_iterations = 0;
      FinishResult(F_d, G, out);
      return;
    }
    const bool limit_torques = torques != nullptr && torques->T != nullptr && params_.torque_limits;
    qp::Result r = Solve(F_d, G, state, torques, limit_torques, &work_[k - 1]);
    Workspace* solved = &work_[k - 1];
    out->torque_limited = limit_torques && r.status == qp::Status::kSolved;
    if (limit_torques && r.status != qp::Status::kSolved) {
      // no wrench inside the cones keeps every torque in range: drop the torque rows (the
      // actuators will clamp) rather than the contact limits; the accelerations' cost stays
      const int first_iterations = r.iterations;
      r = Solve(F_d, G, state, torques, false, &plain_[k - 1]);
      r.iterations += first_iterations;
      solved = &plain_[k - 1];
    }
    Workspace& w = *solved;
    out->qp_status = r.status;
    out->qp_iterations = r.iterations;
    if (r.status == qp::Status::kSolved) {
      int j = 0;
      for (int i = 0; i < m_; ++i) {
        if (!state.contacts[i].active) continue;
        out->wrenches.segment<6>(6 * i) = w.x.segment<6>(6 * j);
        ++j;
      }
      previous_ = out->wrenches;
      out->status = DistributionStatus::kOk;
    } else {
      // keep last tick's wrenches on contacts that are still active
      for (int i = 0; i < m_; ++i) {
        if (state.contacts[i].active) out->wrenches.segment<6>(6 * i) = previous_.segment<6>(6 * i);
      }
      out->status = DistributionStatus::kSolverFailed;
    }
    FinishResult(F_d, G, out);
  }

  // torques: the inverse dynamics' map, or null; torque_rows: whether its torque limits
  // are rows of this QP (the accelerations' cost is added whenever the map has one).
  qp::Result Solve(const Vector6d& F_d, const Matrix6Xd& G, const RobotState& state,
                   const TorqueMap* torques, bool torque_rows, Workspace* work) {
    Workspace& w = *work;
    // gather the active contacts' blocks of G and their constraint rows
    int j = 0;
    for (int i = 0; i < m_; ++i) {
      if (!state.contacts[i].active) continue;
      w.G.middleCols<6>(6 * j) = G.middleCols<6>(6 * i);
      FillRows(i, state.contacts[i], j, &w);
      if (torque_rows) {
        // tau_a = t0_a + T_a,i F_i + ...:  T_a F >= lo - t0_a,  -T_a F >= t0_a - hi
        for (int a = 0; a < nu_; ++a) {
          const auto row = torques->T->block<1, 6>(dof_[a], 6 * i);
          w.C.block<1, 6>(w.cone_rows + 2 * a, 6 * j) = row;
          w.C.block<1, 6>(w.cone_rows + 2 * a + 1, 6 * j) = -row;
        }
      }
      ++j;
    }
    if (torque_rows) {
      for (int a = 0; a < nu_; ++a) {
        const double t0 = (*torques->t0)(dof_[a]);
        const bool bounded = std::isfinite(tau_lo_(a)) && std::isfinite(tau_hi_(a));
        // an unlimited actuator: a zero row, always satisfied
        if (!bounded) {
          w.C.row(w.cone_rows + 2 * a).setZero();
          w.C.row(w.cone_rows + 2 * a + 1).setZero();
        }
        w.d(w.cone_rows + 2 * a) = bounded ? tau_lo_(a) - t0 : -1.0;
        w.d(w.cone_rows + 2 * a + 1) = bounded ? t0 - tau_hi_(a) : -1.0;
      }
    }
    // H = G^T Q G + alpha I,  g = -G^T Q F_d
    // (products split so that Eigen needs no heap temporaries)
    w.QG.noalias() = params_.Q.asDiagonal() * w.G;
    w.H.noalias() = w.G.transpose() * w.QG;
    w.H.diagonal().array() += params_.alpha;
    if (params_.tangential_weight) {
      // w (I - n n^T) / f_z,last on each foot's force block: load-aware tangential split
      j = 0;
      for (int i = 0; i < m_; ++i) {
        if (!state.contacts[i].active) continue;
        const Eigen::Vector3d n = state.contacts[i].R_WC.col(2);
        const double fz = std::max(n.dot(previous_.segment<3>(6 * i)), kMinTangentialLoad);
        w.H.block<3, 3>(6 * j, 6 * j) +=
            (*params_.tangential_weight / fz) * (Eigen::Matrix3d::Identity() - n * n.transpose());
        ++j;
      }
    }
    w.QF = -params_.Q.cwiseProduct(F_d);
    w.g.noalias() = w.G.transpose() * w.QF;
    if (torques && torques->K && params_.acceleration_weight) {
      // + w (1/2 F^T K F + k^T F) on the active contacts' blocks
      const double weight = *params_.acceleration_weight;
      int a = 0;
      for (int i = 0; i < m_; ++i) {
        if (!state.contacts[i].active) continue;
        int b = 0;
        for (int l = 0; l < m_; ++l) {
          if (!state.contacts[l].active) continue;
          w.H.block<6, 6>(6 * a, 6 * b) += weight * torques->K->block<6, 6>(6 * i, 6 * l);
          ++b;
        }
        w.g.segment<6>(6 * a) += weight * torques->k->segment<6>(6 * i);
        ++a;
      }
    }
    qp::Result result = w.solver.Solve(w.H, w.g, w.A, w.b, w.C, w.d, &w.x);
    if (result.status == qp::Status::kInvalidInput) {
      // H singular to working precision (the solver refuses pivots below 1e-14 of its
      // largest diagonal entry): feet in the air make the accelerations' cost huge along a
      // few directions (a 1e13 diagonal against 2e-2 pivots on Dodo lifted by a 3 g push).
      // Once more with a floor under its eigenvalues; non-finite data fails again.
      w.H.diagonal().array() += kRelativeRidge * w.H.diagonal().maxCoeff();
      const int first_iterations = result.iterations;
      result = w.solver.Solve(w.H, w.g, w.A, w.b, w.C, w.d, &w.x);
      result.iterations += first_iterations;
    }
    if (observer_) {
      double mu = std::numeric_limits<double>::infinity();
      for (int i = 0; i < m_; ++i) {
        if (state.contacts[i].active) mu = std::min(mu, soles_[i].mu);
      }
      observer_(QpRecord{w.H, w.g, w.C, w.d, w.x, result.status, j, torque_rows, mu});
    }
    return result;
  }

  void SetQpObserver(QpObserver observer) override { observer_ = std::move(observer); }

 private:
  // planned torques stay this far inside the actuator ranges, N m: the QP meets its rows to
  // its feasibility tolerance, and a torque on the limit must not count as clamped
  static constexpr double kTorqueSlack = 1e-6;
  // the retry's H += kRelativeRidge max_i H_ii I: its smallest pivot is then >= 1e-12 of
  // the largest diagonal entry, 100 times the solver's limit
  static constexpr double kRelativeRidge = 1e-12;
  // the normal load (N) below which a foot's tangential weight stops growing: an unloaded
  // foot gets a large but finite weight
  static constexpr double kMinTangentialLoad = 1.0;

  // The report's Fig. 13 rows for one foot, on world components (f_x f_y f_z m_x m_y m_z),
  // each two-sided bound l <= a x <= u split into a x >= l and -a x >= -u:
  //   0 <= f_z <= 1e7,  -1e7 <= f_x + f_y - mu f_z <= 0,  0 <= f_x + f_y + mu f_z <= 1e7.
  // This bounds the sum f_x + f_y, not each component, exactly as printed.
  static constexpr int kReportRows = 6;
  static constexpr double kReportBound = 1e7;
  // after each foot's cone rows, its load limit  -n^T f >= -max_normal_force (a zero row
  // when there is no limit)
  static constexpr int kLoadRows = 1;

  // successive ticks solve nearly the same QP: start from the last active set
  static qp::SolverOptions WarmStart(int max_iterations) {
    qp::SolverOptions o;
    o.warm_start = true;
    if (max_iterations > 0) o.max_iterations = max_iterations;
    return o;
  }

  // the QP of k active contacts, each with `rows` constraint rows
  struct Workspace {
    Workspace(int k, int rows, int torque_rows, int max_iterations)
        : cone_rows(rows * k),
          solver(6 * k, 0, rows * k + torque_rows, WarmStart(max_iterations)),
          G(Matrix6Xd::Zero(6, 6 * k)),
          QG(Matrix6Xd::Zero(6, 6 * k)),
          H(Eigen::MatrixXd::Zero(6 * k, 6 * k)),
          A(Eigen::MatrixXd::Zero(0, 6 * k)),
          C(Eigen::MatrixXd::Zero(rows * k + torque_rows, 6 * k)),
          g(Eigen::VectorXd::Zero(6 * k)),
          b(Eigen::VectorXd::Zero(0)),
          d(Eigen::VectorXd::Zero(rows * k + torque_rows)),
          x(Eigen::VectorXd::Zero(6 * k)) {}
    int cone_rows;
    qp::DenseQpSolver solver;
    Matrix6Xd G, QG;
    Vector6d QF = Vector6d::Zero();
    Eigen::MatrixXd H, A, C;
    Eigen::VectorXd g, b, d, x;
  };

  void FillRows(int contact, const ContactState& c, int slot, Workspace* w) const {
    const int cone = rows_ - kLoadRows;
    auto C = w->C.block(rows_ * slot, 6 * slot, cone, 6);
    auto d = w->d.segment(rows_ * slot, cone);
    Eigen::Vector3d n = c.R_WC.col(2);
    if (params_.method == Distribution::kReportQp) {
      const double mu = soles_[contact].mu;
      C.setZero();
      C.row(0) << 0, 0, 1, 0, 0, 0;
      C.row(1) << 0, 0, -1, 0, 0, 0;
      C.row(2) << 1, 1, -mu, 0, 0, 0;
      C.row(3) << -1, -1, mu, 0, 0, 0;
      C.row(4) << 1, 1, mu, 0, 0, 0;
      C.row(5) << -1, -1, -mu, 0, 0, 0;
      d << 0, -kReportBound, -kReportBound, 0, 0, -kReportBound;
      n = Eigen::Vector3d::UnitZ();  // the report's rows bound the world f_z
    } else {
      C.topRows<math::kSoleConeRows>() = math::SoleConeRowsWorld(soles_[contact], c.R_WC);
      if (creep_share_ > 0) {
        C.bottomRows<math::kSoleCreepRows>() =
            math::SoleCreepRowsWorld(soles_[contact], creep_share_, c.R_WC);
      }
      d.setZero();
    }
    // the load limit of a foot that is being unloaded or loaded
    auto load = w->C.block<1, 6>(rows_ * slot + cone, 6 * slot);
    load.setZero();
    if (std::isfinite(c.max_normal_force)) {
      load.head<3>() = -n.transpose();
      w->d(rows_ * slot + cone) = -c.max_normal_force;
    } else {
      w->d(rows_ * slot + cone) = -1.0;  // 0 >= -1: always met
    }
  }

  DistributionParams params_;
  double creep_share_ = 0;  // the creep rows' share, or 0 without them
  int m_;
  int nu_;
  int rows_;
  std::vector<math::SoleLimits> soles_;
  QpObserver observer_;  // empty: none
  std::vector<Workspace> work_, plain_;
  std::vector<int> dof_;
  Eigen::VectorXd tau_lo_, tau_hi_;
  Eigen::VectorXd previous_;
};

}  // namespace

std::unique_ptr<WrenchDistributor> MakeDistributor(const DistributionParams& params,
                                                   const RobotInfo& info) {
  const int m = static_cast<int>(info.contacts.size());
  if (params.method == Distribution::kPseudoInverse) {
    return std::make_unique<PseudoInverseDistributor>(m);
  }
  return std::make_unique<QpDistributor>(params, info);
}

}  // namespace poise::control
