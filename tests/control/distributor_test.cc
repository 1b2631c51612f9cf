// Step 2: the wrench distributors of every built-in preset on the hand-built biped.

#include "poise/control/distributor.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "control/fictitious_biped.h"
#include "poise/control/preset.h"
#include "poise/math/wrench_cone.h"
#include "poise/qp/dense_qp.h"

namespace poise::control {
namespace {

using ConeRows = Eigen::Matrix<double, math::kSoleConeRows, 6>;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// pinv: G G^+ F = F through a 6 x 6 Cholesky solve of a well-conditioned G G^T (levers of
// ~0.4 m): the brief's 1e-9 relative, far above the ~1e-14 rounding.
constexpr double kPinvRelTol = 1e-9;
// the QP's own acceptance of an inequality (absolute, on C x - d).
const double kSolverFeasTol = qp::SolverOptions{}.feasibility_tol;
// rows re-evaluated here differ from the solver's by the rounding of a 6-term dot product,
// and active rows are met as equalities up to the rounding of the active-set solve (set by
// the active normals' conditioning, not H's): a few thousand eps times |x| covers both.
constexpr double kConeRoundingRel = 1e4 * kEps;
// a closed-form solution compared with the solver's: cond(H) eps |x| up to a small factor
// for the Cholesky factorization and the products around it.
constexpr double kClosedFormSafety = 10.0;
// "comfortably feasible": the closed-form optimum keeps every cone row at least this share
// of its foot's normal force inside, so no inequality can be active at the optimum.
constexpr double kComfortShare = 0.02;
// a saturated contact has a row at zero up to the solver's tolerance and rounding.
constexpr double kOnBoundaryRel = 1e-7;

struct Trial {
  RobotState state;
  Vector6d F_d;
};

class DistributorTest : public ::testing::Test {
 protected:
  DistributorTest() : state_(testing::MakeBipedState(info_, rng_)) {}

  DistributionResult MakeResult() const {
    DistributionResult r;
    r.wrenches = Eigen::VectorXd::Constant(6 * 2, 777.0);  // stale values must be overwritten
    return r;
  }
  double Weight() const { return info_.mass * info_.gravity; }

  // The sole-qp's cone of contact i: the model's mu times friction_margin, the sole shrunk
  // by sole_margin, on world components for the frame R_WC.
  ConeRows SoleQpCone(const Preset& p, int i, const Eigen::Matrix3d& R_WC) const {
    math::SoleLimits sole = info_.contacts[i].sole;
    sole.mu *= p.distribution.friction_margin;
    sole.half_length *= p.distribution.sole_margin;
    sole.half_width *= p.distribution.sole_margin;
    return math::SoleConeRowsWorld(sole, R_WC);
  }

  // A random stance: feet shifted, tilted up to 0.2 rad, COM offset, and a random desired
  // wrench; "wild" ones ask for large lateral forces, pulling and large moments.
  Trial RandomTrial(bool wild) {
    Trial t{state_, Vector6d::Zero()};
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (ContactState& c : t.state.contacts) {
      c.p_WC += Eigen::Vector3d(0.05 * u(rng_), 0.03 * u(rng_), 0.02 * u(rng_));
      const Eigen::Vector3d tilt(0.2 * u(rng_), 0.2 * u(rng_), 1.0 * u(rng_));
      c.R_WC = Eigen::AngleAxisd(tilt.norm(), tilt.normalized()).toRotationMatrix();
    }
    t.state.p_WCom += Eigen::Vector3d(0.05 * u(rng_), 0.05 * u(rng_), 0.05 * u(rng_));
    const double W = Weight();
    if (wild) {
      t.F_d << 3 * W * u(rng_), 3 * W * u(rng_), W * (0.5 + 1.5 * u(rng_)), 200 * u(rng_),
          200 * u(rng_), 100 * u(rng_);
    } else {
      t.F_d << 0.05 * W * u(rng_), 0.05 * W * u(rng_), W * (1.0 + 0.2 * u(rng_)), 2.0 * u(rng_),
          2.0 * u(rng_), 1.0 * u(rng_);
    }
    return t;
  }

  std::mt19937 rng_{61};
  RobotInfo info_ = testing::MakeBipedInfo();
  RobotState state_;
};

double Cond(const Eigen::MatrixXd& S) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  return eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
}

TEST_F(DistributorTest, PseudoInverseDeliversDesiredWrench) {
  const Preset p = FindBuiltinPreset("report-pinv");
  auto distributor = MakeDistributor(p.distribution, info_);
  DistributionResult r = MakeResult();
  for (int trial = 0; trial < 100; ++trial) {
    const Trial t = RandomTrial(trial % 2 == 1);
    const Matrix6Xd G = testing::ContactMapOf(t.state);
    distributor->Distribute(t.F_d, G, t.state, &r);
    ASSERT_EQ(r.status, DistributionStatus::kOk);
    const Vector6d GF = G * r.wrenches;
    EXPECT_LT((GF - t.F_d).norm(), kPinvRelTol * t.F_d.norm()) << "trial " << trial;
    EXPECT_LT((r.achieved - GF).norm(), kPinvRelTol * t.F_d.norm());
    EXPECT_LT(r.force_residual + r.moment_residual, kPinvRelTol * t.F_d.norm());
    // the minimum-norm solution lies in the row space of G: F_c = G^T y
    const Eigen::VectorXd y = (G * G.transpose()).llt().solve(G * r.wrenches);
    EXPECT_LT((G.transpose() * y - r.wrenches).norm(), kPinvRelTol * r.wrenches.norm());
  }
}

// Every planned wrench is inside its (shrunk) sole cone, feasible request or not.
TEST_F(DistributorTest, SoleQpWrenchesStayInsideCones) {
  const Preset p = FindBuiltinPreset("qp");
  ASSERT_EQ(p.distribution.method, Distribution::kSoleQp);
  auto distributor = MakeDistributor(p.distribution, info_);
  DistributionResult r = MakeResult();
  int saturated = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const bool wild = trial % 4 != 0;
    const Trial t = RandomTrial(wild);
    distributor->Distribute(t.F_d, testing::ContactMapOf(t.state), t.state, &r);
    // x = 0 is always feasible, so the QP must solve
    ASSERT_EQ(r.status, DistributionStatus::kOk) << "trial " << trial;
    ASSERT_EQ(r.qp_status, qp::Status::kSolved);
    const double tol = kSolverFeasTol + kConeRoundingRel * r.wrenches.norm();
    double min_row = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 2; ++i) {
      const Eigen::Matrix<double, math::kSoleConeRows, 1> rows =
          SoleQpCone(p, i, t.state.contacts[i].R_WC) * r.wrenches.segment<6>(6 * i);
      EXPECT_GE(rows.minCoeff(), -tol)
          << "trial " << trial << " contact " << i << ": " << rows.transpose();
      min_row = std::min(min_row, rows.minCoeff());
    }
    if (wild && min_row < kOnBoundaryRel * r.wrenches.norm()) ++saturated;
  }
  // the wild requests must really have pushed solutions onto the cone boundary
  EXPECT_GT(saturated, 100);
}

// When the regularized optimum is strictly inside every cone, no inequality is active and
// the QP returns F = G^T (G G^T + (alpha/q) I)^-1 F_d (Q = q I), whose error
//   F_d - G F = (alpha/q) (G G^T + (alpha/q) I)^-1 F_d
// lies between (alpha/q) / (lambda_max + alpha/q) |F_d| and (alpha/q) / lambda_min |F_d|
// (eigenvalues of G G^T): the regularizer's bias, no more and no less.
TEST_F(DistributorTest, SoleQpDeliversComfortablyFeasibleWrench) {
  // the closed form below is eq. 11's cost and the sole's cone; the load-aware tangential
  // term and the creep rows (which the biped's soft friction would add) are tested apart
  Preset p = FindBuiltinPreset("qp");
  p.distribution.tangential_weight.reset();
  p.distribution.creep_rows = false;
  ASSERT_EQ(p.distribution.Q, Vector6d::Constant(p.distribution.Q(0)));
  const double q = p.distribution.Q(0);
  const double bias = p.distribution.alpha / q;
  auto distributor = MakeDistributor(p.distribution, info_);
  DistributionResult r = MakeResult();
  int comfortable = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Trial t = RandomTrial(false);
    const Matrix6Xd G = testing::ContactMapOf(t.state);
    const Matrix6d GGt = G * G.transpose();
    const Eigen::VectorXd F_star =
        G.transpose() * (GGt + bias * Matrix6d::Identity()).llt().solve(t.F_d);
    bool inside = true;
    for (int i = 0; i < 2; ++i) {
      const Eigen::Matrix<double, math::kSoleConeRows, 1> rows =
          SoleQpCone(p, i, t.state.contacts[i].R_WC) * F_star.segment<6>(6 * i);
      inside = inside && rows.minCoeff() > kComfortShare * F_star(6 * i + 2);
    }
    if (!inside) continue;
    ++comfortable;
    distributor->Distribute(t.F_d, G, t.state, &r);
    ASSERT_EQ(r.status, DistributionStatus::kOk);
    const Eigen::MatrixXd H = q * G.transpose() * G + p.distribution.alpha * Eigen::MatrixXd::Identity(12, 12);
    EXPECT_LT((r.wrenches - F_star).norm(), kClosedFormSafety * Cond(H) * kEps * F_star.norm())
        << "trial " << trial;
    const double lambda_min = Eigen::SelfAdjointEigenSolver<Matrix6d>(GGt).eigenvalues()(0);
    const double lambda_max = Eigen::SelfAdjointEigenSolver<Matrix6d>(GGt).eigenvalues()(5);
    const double error = (G * r.wrenches - t.F_d).norm();
    EXPECT_LE(error, bias / lambda_min * t.F_d.norm()) << "trial " << trial;
    // and the bias is there: at least (alpha/q) / (lambda_max + alpha/q) |F_d|
    EXPECT_GE(error, bias / (lambda_max + bias) * t.F_d.norm()) << "trial " << trial;
  }
  EXPECT_GE(comfortable, 50);
}

// report-qp as printed: per foot f_z >= 0 and |f_x + f_y| <= mu f_z on world components.
TEST_F(DistributorTest, ReportQpSatisfiesPrintedConstraints) {
  const Preset p = FindBuiltinPreset("report-qp");
  ASSERT_EQ(p.distribution.method, Distribution::kReportQp);
  auto distributor = MakeDistributor(p.distribution, info_);
  DistributionResult r = MakeResult();
  int friction_bound = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Trial t = RandomTrial(trial % 2 == 1);
    distributor->Distribute(t.F_d, testing::ContactMapOf(t.state), t.state, &r);
    ASSERT_EQ(r.status, DistributionStatus::kOk) << "trial " << trial;
    const double tol = kSolverFeasTol + kConeRoundingRel * r.wrenches.norm();
    for (int i = 0; i < 2; ++i) {
      const auto F = r.wrenches.segment<6>(6 * i);
      EXPECT_GE(F(2), -tol) << "trial " << trial << " contact " << i;
      EXPECT_LE(std::abs(F(0) + F(1)), *p.distribution.fixed_mu * F(2) + tol) << "trial " << trial;
      if (std::abs(F(0) + F(1)) > *p.distribution.fixed_mu * F(2) - kOnBoundaryRel * F.norm()) ++friction_bound;
    }
  }
  EXPECT_GT(friction_bound, 20);
}

// At rest the request is the weight W e_z. With equal feet symmetric about the COM,
// (e_z; 0) is an eigenvector of G G^T with eigenvalue 2 (the levers sum to a vertical vector),
// and with Q = q I the optimum F = q G^T (q G G^T + alpha I)^-1 F_d gives each foot
//   f = q W / (2 q + alpha) e_z,  no moment,
// which is strictly inside the printed constraints, so the QP returns it.
TEST_F(DistributorTest, ReportQpShrinksVerticalForceByRegularizer) {
  const Preset p = FindBuiltinPreset("report-qp");
  const double q = p.distribution.Q(0);
  ASSERT_EQ(p.distribution.Q, Vector6d::Constant(q));
  auto distributor = MakeDistributor(p.distribution, info_);
  DistributionResult r = MakeResult();
  Vector6d F_d;
  F_d << 0, 0, Weight(), 0, 0, 0;
  const Matrix6Xd G = testing::ContactMapOf(state_);
  distributor->Distribute(F_d, G, state_, &r);
  ASSERT_EQ(r.status, DistributionStatus::kOk);
  const double per_foot = q * Weight() / (2 * q + p.distribution.alpha);  // 38 W / 161
  const Eigen::MatrixXd H = q * G.transpose() * G + p.distribution.alpha * Eigen::MatrixXd::Identity(12, 12);
  const double tol = kClosedFormSafety * Cond(H) * kEps * Weight();
  for (int i = 0; i < 2; ++i) {
    Vector6d expected;
    expected << 0, 0, per_foot, 0, 0, 0;
    EXPECT_LT((r.wrenches.segment<6>(6 * i) - expected).norm(), tol) << "contact " << i;
  }
  EXPECT_NEAR(r.achieved(2) / Weight(), 2 * q / (2 * q + p.distribution.alpha), tol / Weight());
  EXPECT_NEAR(r.force_residual, Weight() * p.distribution.alpha / (2 * q + p.distribution.alpha), tol);
}

TEST_F(DistributorTest, InactiveContactGetsZeroWrench) {
  for (const Preset& p : BuiltinPresets()) {
    for (int off = 0; off < 2; ++off) {
      SCOPED_TRACE(p.name + ", contact " + std::to_string(off) + " inactive");
      auto distributor = MakeDistributor(p.distribution, info_);
      DistributionResult r = MakeResult();
      const int on = 1 - off;
      for (int trial = 0; trial < 20; ++trial) {
        Trial t = RandomTrial(trial % 2 == 1);
        t.state.contacts[off].active = false;
        const Matrix6Xd G = testing::ContactMapOf(t.state);
        distributor->Distribute(t.F_d, G, t.state, &r);
        ASSERT_EQ(r.status, DistributionStatus::kOk);
        EXPECT_EQ(r.wrenches.segment<6>(6 * off), Vector6d::Zero()) << "trial " << trial;
        EXPECT_LT((r.achieved - G * r.wrenches).norm(), kPinvRelTol * t.F_d.norm());
        const auto F_on = r.wrenches.segment<6>(6 * on);
        if (p.distribution.method == Distribution::kPseudoInverse) {
          // one contact's Ad^T is invertible: the remaining foot delivers F_d alone
          EXPECT_LT((G * r.wrenches - t.F_d).norm(), kPinvRelTol * t.F_d.norm());
        } else if (p.distribution.method == Distribution::kSoleQp) {
          // the active foot is held to its own cone, not the other foot's
          const double tol = kSolverFeasTol + kConeRoundingRel * F_on.norm();
          const Eigen::Matrix<double, math::kSoleConeRows, 1> rows =
              SoleQpCone(p, on, t.state.contacts[on].R_WC) * F_on;
          EXPECT_GE(rows.minCoeff(), -tol) << "trial " << trial << ": " << rows.transpose();
        } else {
          EXPECT_LE(std::abs(F_on(0) + F_on(1)),
                    *p.distribution.fixed_mu * F_on(2) + kSolverFeasTol + kConeRoundingRel * F_on.norm());
        }
      }
    }
  }
}

// A contact schedule's load limit: the normal force of a foot being unloaded stays at or
// below max_normal_force, and while the other foot can carry the rest the delivered
// wrench is unchanged (the quiet-stance request is feasible on one sole under the COM).
TEST_F(DistributorTest, LoadLimitCapsTheNormalForce) {
  for (const Preset& p : BuiltinPresets()) {
    if (p.distribution.method == Distribution::kPseudoInverse) continue;  // no limits: documented
    SCOPED_TRACE(p.name);
    auto distributor = MakeDistributor(p.distribution, info_);
    DistributionResult r = MakeResult();
    RobotState s = state_;
    // the COM over the left sole's centre, asking for the weight only
    s.p_WCom.head<2>() = s.contacts[0].p_WC.head<2>();
    Vector6d F_d = Vector6d::Zero();
    F_d(2) = Weight();
    for (double share : {1.0, 0.5, 0.1, 0.0}) {
      s.contacts[1].max_normal_force = share * Weight();
      const Matrix6Xd G = testing::ContactMapOf(s);
      distributor->Distribute(F_d, G, s, &r);
      ASSERT_EQ(r.status, DistributionStatus::kOk) << share;
      const Eigen::Vector3d n = s.contacts[1].R_WC.col(2);
      const double fn = n.dot(r.wrenches.segment<3>(6));
      const double tol = kSolverFeasTol + kConeRoundingRel * Weight();
      EXPECT_LE(fn, share * Weight() + tol) << share;
      if (p.distribution.method == Distribution::kSoleQp) {
        // a feasible request is still met: the residual is alpha's shrinkage only
        // (alpha / (alpha + Q) of the weight, 1e-5 for the qp preset)
        EXPECT_LT(r.force_residual, 1e-4 * Weight()) << share;
      }
    }
  }
}

TEST_F(DistributorTest, NoActiveContactGivesNoContactAndZeroWrenches) {
  for (const Preset& p : BuiltinPresets()) {
    SCOPED_TRACE(p.name);
    auto distributor = MakeDistributor(p.distribution, info_);
    DistributionResult r = MakeResult();
    // a solved tick first, so that nothing from it may leak into the no-contact tick
    Trial t = RandomTrial(false);
    distributor->Distribute(t.F_d, testing::ContactMapOf(t.state), t.state, &r);
    ASSERT_EQ(r.status, DistributionStatus::kOk);
    ASSERT_GT(r.wrenches.norm(), 0.0);
    for (ContactState& c : t.state.contacts) c.active = false;
    distributor->Distribute(t.F_d, testing::ContactMapOf(t.state), t.state, &r);
    EXPECT_EQ(r.status, DistributionStatus::kNoContact);
    EXPECT_EQ(r.wrenches, Eigen::VectorXd::Zero(12));
    EXPECT_EQ(r.achieved, Vector6d::Zero());
    EXPECT_EQ(r.force_residual, t.F_d.head<3>().norm());
    EXPECT_EQ(r.moment_residual, t.F_d.tail<3>().norm());
  }
}

// With a torque map tau = t0 + T F the sole QP keeps every actuated joint's torque inside
// its actuator's range (gear x control range), on top of the cones; large T entries make
// the torque rows bind for the biped's 30-120 N m limits and its 294 N weight.
TEST_F(DistributorTest, TorqueRowsKeepEveryJointInsideItsLimits) {
  const Preset p = FindBuiltinPreset("qp");
  ASSERT_TRUE(p.distribution.torque_limits);
  auto distributor = MakeDistributor(p.distribution, info_);
  int binding = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Trial t = RandomTrial(false);
    const Eigen::MatrixXd T = testing::RandomMatrix(rng_, info_.nv, 12, 1.5);
    const Eigen::VectorXd t0 = testing::RandomMatrix(rng_, info_.nv, 1, 10.0);
    const TorqueMap map{&T, &t0};
    DistributionResult r = MakeResult();
    distributor->Distribute(t.F_d, testing::ContactMapOf(t.state), t.state, &map, &r);
    ASSERT_EQ(r.status, DistributionStatus::kOk) << "trial " << trial;
    EXPECT_TRUE(r.torque_limited);
    const Eigen::VectorXd tau = t0 + T * r.wrenches;
    bool at_limit = false;
    for (int k = 0; k < info_.nu; ++k) {
      const double lo = std::min(info_.gear(k) * info_.ctrl_min(k), info_.gear(k) * info_.ctrl_max(k));
      const double hi = std::max(info_.gear(k) * info_.ctrl_min(k), info_.gear(k) * info_.ctrl_max(k));
      const double t_k = tau(info_.actuated_dof[k]);
      // the solver's tolerance on the row, plus rounding of a 12-term product of O(100)
      EXPECT_GE(t_k, lo - kSolverFeasTol - 1e-9) << "trial " << trial << " joint " << k;
      EXPECT_LE(t_k, hi + kSolverFeasTol + 1e-9) << "trial " << trial << " joint " << k;
      at_limit = at_limit || t_k < lo + 1e-3 || t_k > hi - 1e-3;
    }
    binding += at_limit ? 1 : 0;
    for (int i = 0; i < 2; ++i) {
      const Eigen::Matrix<double, math::kSoleConeRows, 1> rows =
          SoleQpCone(p, i, t.state.contacts[i].R_WC) * r.wrenches.segment<6>(6 * i);
      EXPECT_GE(rows.minCoeff(), -kSolverFeasTol - kConeRoundingRel * r.wrenches.norm());
    }
  }
  EXPECT_GT(binding, 10);  // the rows did constrain the solution, in most trials
}

// Torque limits no wrench can meet (a joint whose torque does not depend on F, held far
// outside its range) do not cost the contact limits: the QP is solved again without the
// torque rows, and says so.
TEST_F(DistributorTest, UnreachableTorqueLimitsFallBackToTheCones) {
  const Preset p = FindBuiltinPreset("qp");
  auto distributor = MakeDistributor(p.distribution, info_);
  const Trial t = RandomTrial(false);
  Eigen::MatrixXd T = testing::RandomMatrix(rng_, info_.nv, 12, 0.1);
  Eigen::VectorXd t0 = Eigen::VectorXd::Zero(info_.nv);
  T.row(info_.actuated_dof[3]).setZero();
  t0(info_.actuated_dof[3]) = 1e4;  // N m, far above every limit
  const TorqueMap map{&T, &t0};
  DistributionResult r = MakeResult();
  distributor->Distribute(t.F_d, testing::ContactMapOf(t.state), t.state, &map, &r);
  EXPECT_EQ(r.status, DistributionStatus::kOk);
  EXPECT_FALSE(r.torque_limited);
  DistributionResult plain = MakeResult();
  auto fresh = MakeDistributor(p.distribution, info_);
  fresh->Distribute(t.F_d, testing::ContactMapOf(t.state), t.state, &plain);
  EXPECT_LT((r.wrenches - plain.wrenches).norm(), 1e-9 * plain.wrenches.norm());
}

// The creep rows (math::SoleCreepRowsWorld) on the sole-qp's sole, scaled by the friction
// softness: wild requests (large lateral forces and moments) are planned inside them when
// the ground's friction is soft, and they bind; on stiff friction (softness below
// kMinCreepShare) they are left out and the plans go past them.
TEST_F(DistributorTest, CreepRowsBindOnSoftFrictionOnly) {
  const Preset p = FindBuiltinPreset("qp");
  ASSERT_TRUE(p.distribution.creep_rows);
  const auto worst_creep_row = [&](double softness, int* binding) {
    RobotInfo info = info_;
    info.friction_softness = softness;
    auto distributor = MakeDistributor(p.distribution, info);
    DistributionResult r = MakeResult();
    double worst = std::numeric_limits<double>::infinity();
    *binding = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const Trial t = RandomTrial(true);
      distributor->Distribute(t.F_d, testing::ContactMapOf(t.state), t.state, &r);
      EXPECT_EQ(r.qp_status, qp::Status::kSolved) << "trial " << trial;
      for (int i = 0; i < 2; ++i) {
        math::SoleLimits sole = info.contacts[i].sole;
        sole.mu *= p.distribution.friction_margin;
        sole.half_width *= p.distribution.sole_margin;
        // the rows at full share, relative to the foot's normal force
        const Eigen::Matrix<double, math::kSoleCreepRows, 1> rows =
            math::SoleCreepRowsWorld(sole, 1.0, t.state.contacts[i].R_WC) *
            r.wrenches.segment<6>(6 * i);
        const double fz = std::max(r.wrenches(6 * i + 2), 1.0);
        worst = std::min(worst, rows.minCoeff() / fz);
        if (rows.minCoeff() < kOnBoundaryRel * r.wrenches.norm()) ++*binding;
      }
    }
    return worst;
  };
  int binding = 0;
  // met to the solver's tolerance (relative to f_z: wrenches of a few hundred N)
  EXPECT_GE(worst_creep_row(1.0, &binding), -1e-8);
  EXPECT_GT(binding, 20);
  // Dodo's elliptic cones with impratio 10: no creep rows, and wild plans use the edge
  EXPECT_LT(worst_creep_row(0.1, &binding), -1e-3);
}

// The load-aware tangential term: after a tick that loaded the left foot more than the
// right, a sideways force (free for the tracking term: both feet are at the same height)
// is split as the minimum of sum_i (w / f_z,i + alpha) f_y,i^2, that is f_y,i proportional
// to 1 / (w / f_z,i + alpha), with f_z,i the previous tick's loads.
TEST_F(DistributorTest, TangentialForceGoesToTheLoadedFoot) {
  Preset p = FindBuiltinPreset("qp");
  p.distribution.tangential_weight = 10.0;  // 1/N: well above alpha for this 294 N biped's loads
  auto distributor = MakeDistributor(p.distribution, info_);
  RobotState s = state_;
  // first tick: a roll moment that loads the left foot
  Vector6d F_d = Vector6d::Zero();
  F_d(2) = Weight();
  F_d(3) = Weight() * (2.0 / 3.0) * testing::kBipedFootY;
  DistributionResult r = MakeResult();
  distributor->Distribute(F_d, testing::ContactMapOf(s), s, &r);
  ASSERT_EQ(r.status, DistributionStatus::kOk);
  const double fz_left = r.wrenches(2), fz_right = r.wrenches(8);
  EXPECT_GT(fz_left, 1.3 * fz_right);
  // second tick: the same, plus 20 N sideways
  F_d(1) = 20.0;
  distributor->Distribute(F_d, testing::ContactMapOf(s), s, &r);
  ASSERT_EQ(r.status, DistributionStatus::kOk);
  const double w = *p.distribution.tangential_weight;
  const double predicted = (w / fz_right + p.distribution.alpha) / (w / fz_left + p.distribution.alpha);
  // 2%: the QP's weights on the moments couple the split weakly through the feet's
  // different soles and frames
  EXPECT_NEAR(r.wrenches(1) / r.wrenches(7), predicted, 0.02 * predicted);
  EXPECT_NEAR(r.wrenches(1) + r.wrenches(7), 20.0, 0.01);
}

}  // namespace
}  // namespace poise::control
