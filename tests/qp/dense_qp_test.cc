// Tests of DenseQpSolver: KKT conditions on seeded random problems, closed forms, degenerate
// and infeasible problems, invalid input, the iteration limit and heap allocation in Solve.
//
// This target compiles the solver sources itself with EIGEN_RUNTIME_NO_MALLOC and without
// NDEBUG (see CMakeLists.txt), so Eigen's own allocation check is live inside Solve.

#include "poise/qp/dense_qp.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>

#include "poise/qp/kkt.h"
#include "qp/qp_test_problems.h"

// counts every heap allocation made while g_counting is set (malloc and operator new)
#include "support/allocation_counter.h"

constexpr bool kCountsMalloc = poise::testing::kCountingAllocations;

namespace poise::qp {
namespace {

using testing::Gaussian;
using testing::KnownQp;
using testing::MakeKnownQp;
using testing::MakeRandomQp;
using testing::Qp;

// KKT residuals relative to the size of the terms they sum; the solver reaches ~1e-14.
constexpr double kKktTol = 1e-10;
// distance to the known optimum, relative to |x*|; H and the active normals are mildly
// conditioned (cond(H) <= 1e2), so rounding amplified by them stays far below this.
constexpr double kSolutionTol = 1e-8;
// distance to the known multipliers, relative to |mu*| (they are unique in those tests).
constexpr double kMultiplierTol = 1e-7;
// closed-form problems are tiny and well conditioned: agreement to rounding.
constexpr double kClosedFormTol = 1e-12;
// the solver's default absolute feasibility tolerance: an inequality violated by less than
// this may be left out of the active set.
constexpr double kFeasTol = SolverOptions{}.feasibility_tol;

double NormInf(const Eigen::MatrixXd& m) {
  return m.size() == 0 ? 0.0 : m.cwiseAbs().rowwise().sum().maxCoeff();
}
double VecInf(const Eigen::VectorXd& v) {
  return v.size() == 0 ? 0.0 : v.lpNorm<Eigen::Infinity>();
}

Result SolveQp(DenseQpSolver& solver, const Qp& p, Eigen::VectorXd* x) {
  return solver.Solve(p.H, p.g, p.A, p.b, p.C, p.d, x);
}

// checks all KKT conditions of the solver's last solution, each relative to its scale.
void ExpectKkt(const Qp& p, const DenseQpSolver& solver, const Eigen::VectorXd& x) {
  const Eigen::VectorXd& lambda = solver.eq_multipliers();
  const Eigen::VectorXd& mu = solver.ineq_multipliers();
  const KktResiduals k = ComputeKkt(p.H, p.g, p.A, p.b, p.C, p.d, x, lambda, mu);
  const double stat_scale = 1.0 + NormInf(p.H) * VecInf(x) + VecInf(p.g) +
                            NormInf(p.A.transpose()) * VecInf(lambda) +
                            NormInf(p.C.transpose()) * VecInf(mu);
  const double eq_scale = 1.0 + NormInf(p.A) * VecInf(x) + VecInf(p.b);
  const double ineq_scale = 1.0 + NormInf(p.C) * VecInf(x) + VecInf(p.d);
  EXPECT_LE(k.stationarity, kKktTol * stat_scale);
  EXPECT_LE(k.primal_eq, kKktTol * eq_scale);
  EXPECT_LE(k.primal_ineq, std::max(kFeasTol, kKktTol * ineq_scale));
  EXPECT_EQ(k.dual, 0.0);
  EXPECT_LE(k.complementarity, kKktTol * ineq_scale * (1.0 + VecInf(mu)));

  // the reported active set carries the nonzero multipliers.
  const auto active = solver.active_set();
  int nonzero = 0;
  for (int i = 0; i < p.n_ineq(); ++i) nonzero += mu[i] != 0.0;
  EXPECT_LE(nonzero, active.size());
  for (Eigen::Index j = 0; j < active.size(); ++j) {
    ASSERT_GE(active[j], 0);
    ASSERT_LT(active[j], p.n_ineq());
    EXPECT_LE(std::abs(p.C.row(active[j]).dot(x) - p.d[active[j]]), kKktTol * ineq_scale);
  }
}

void ExpectObjective(const Qp& p, const Eigen::VectorXd& x, const Result& r) {
  const double f = 0.5 * x.dot(p.H * x) + p.g.dot(x);
  EXPECT_NEAR(r.objective, f, kKktTol * (1.0 + std::abs(f) + VecInf(p.g) * VecInf(x)));
}

void ExpectKnownOptimum(const KnownQp& k, const DenseQpSolver& solver, const Eigen::VectorXd& x,
                        bool unique_multipliers) {
  EXPECT_LE(VecInf(x - k.x), kSolutionTol * (1.0 + VecInf(k.x)));
  if (unique_multipliers) {
    EXPECT_LE(VecInf(solver.eq_multipliers() - k.lambda),
              kMultiplierTol * (1.0 + VecInf(k.lambda)));
    EXPECT_LE(VecInf(solver.ineq_multipliers() - k.mu), kMultiplierTol * (1.0 + VecInf(k.mu)));
  }
}

TEST(DenseQpTest, ToStringNamesEveryStatus) {
  EXPECT_STREQ(ToString(Status::kSolved), "solved");
  EXPECT_STREQ(ToString(Status::kInfeasible), "infeasible");
  EXPECT_STREQ(ToString(Status::kIterationLimit), "iteration limit");
  EXPECT_STREQ(ToString(Status::kInvalidInput), "invalid input");
}

TEST(DenseQpTest, UnconstrainedIsTheNewtonStep) {
  std::mt19937 rng(1);
  for (int n : {1, 2, 7, 40}) {
    Qp p = MakeRandomQp(n, 0, 0, rng);
    DenseQpSolver solver(n, 0, 0);
    Eigen::VectorXd x(n);
    const Result r = SolveQp(solver, p, &x);
    ASSERT_EQ(r.status, Status::kSolved);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.active_count, 0);
    const Eigen::VectorXd x_newton = -p.H.llt().solve(p.g);
    EXPECT_LE(VecInf(x - x_newton), kSolutionTol * (1.0 + VecInf(x_newton)));
    ExpectObjective(p, x, r);
  }
}

TEST(DenseQpTest, BoxConstrainedDiagonalHasClosedForm) {
  // min sum 0.5 h_i x_i^2 + g_i x_i, lo <= x <= hi: x_i = clamp(-g_i / h_i, lo_i, hi_i).
  std::mt19937 rng(2);
  const int n = 9;
  Qp p;
  p.H = Eigen::MatrixXd::Zero(n, n);
  p.g.resize(n);
  p.C = Eigen::MatrixXd::Zero(2 * n, n);
  p.d.resize(2 * n);
  Eigen::VectorXd expected(n);
  Eigen::VectorXd expected_mu = Eigen::VectorXd::Zero(2 * n);
  for (int i = 0; i < n; ++i) {
    const double h = testing::Uniform(0.5, 4.0, rng);
    const double lo = -1.0 - i % 3;
    const double hi = 1.0 + i % 2;
    p.H(i, i) = h;
    p.g[i] = testing::Uniform(-12.0, 12.0, rng);
    p.C(2 * i, i) = 1.0;
    p.d[2 * i] = lo;
    p.C(2 * i + 1, i) = -1.0;
    p.d[2 * i + 1] = -hi;
    const double free = -p.g[i] / h;
    expected[i] = std::clamp(free, lo, hi);
    // h x + g - mu_lo + mu_hi = 0.
    if (free < lo) expected_mu[2 * i] = h * lo + p.g[i];
    if (free > hi) expected_mu[2 * i + 1] = -(h * hi + p.g[i]);
  }
  DenseQpSolver solver(n, 0, 2 * n);
  Eigen::VectorXd x(n);
  const Result r = SolveQp(solver, p, &x);
  ASSERT_EQ(r.status, Status::kSolved);
  EXPECT_LE(VecInf(x - expected), kClosedFormTol * (1.0 + VecInf(expected)));
  EXPECT_LE(VecInf(solver.ineq_multipliers() - expected_mu), kClosedFormTol * 100.0);
  EXPECT_EQ(r.active_count, (expected_mu.array() > 0.0).count());
  ExpectObjective(p, x, r);
}

TEST(DenseQpTest, SingleEqualityHasClosedForm) {
  // min 0.5 x'Hx + g'x, a'x = b: x = H^-1 (a lambda - g), lambda = (b + a'H^-1 g) / a'H^-1 a.
  std::mt19937 rng(3);
  for (int n : {1, 3, 12}) {
    Qp p = MakeRandomQp(n, 1, 0, rng);
    const Eigen::VectorXd a = p.A.row(0).transpose();
    const Eigen::VectorXd hinv_a = p.H.llt().solve(a);
    const Eigen::VectorXd hinv_g = p.H.llt().solve(p.g);
    const double lambda = (p.b[0] + a.dot(hinv_g)) / a.dot(hinv_a);
    const Eigen::VectorXd expected = hinv_a * lambda - hinv_g;
    DenseQpSolver solver(n, 1, 0);
    Eigen::VectorXd x(n);
    const Result r = SolveQp(solver, p, &x);
    ASSERT_EQ(r.status, Status::kSolved);
    EXPECT_LE(VecInf(x - expected), kClosedFormTol * 10.0 * (1.0 + VecInf(expected)));
    EXPECT_NEAR(solver.eq_multipliers()[0], lambda,
                kClosedFormTol * 10.0 * (1.0 + std::abs(lambda)));
    ExpectObjective(p, x, r);
  }
}

TEST(DenseQpTest, KnownOptimumOnRandomProblems) {
  // n 2..40, with and without equalities, every active count from 0 to n - n_eq.
  std::mt19937 rng(4);
  int cases = 0;
  for (int n : {2, 3, 5, 8, 12, 17, 24, 31, 40}) {
    for (int n_eq : {0, 1, 3}) {
      if (n_eq >= n) continue;
      const int max_active = n - n_eq;
      for (int n_active = 0; n_active <= max_active; n_active += std::max(1, max_active / 5)) {
        for (int n_ineq : {n_active, n_active + 3, 2 * n + 1}) {
          if (n_ineq < n_active) continue;
          const KnownQp k = MakeKnownQp(n, n_eq, n_ineq, n_active, rng);
          DenseQpSolver solver(n, n_eq, n_ineq);
          Eigen::VectorXd x(n);
          const Result r = SolveQp(solver, k.qp, &x);
          SCOPED_TRACE(::testing::Message() << "n " << n << " n_eq " << n_eq << " n_ineq " << n_ineq
                                            << " active " << n_active);
          ASSERT_EQ(r.status, Status::kSolved);
          EXPECT_EQ(r.active_count, n_active);
          ExpectKkt(k.qp, solver, x);
          ExpectKnownOptimum(k, solver, x, true);
          ExpectObjective(k.qp, x, r);
          ++cases;
        }
      }
    }
  }
  EXPECT_GT(cases, 150);
}

TEST(DenseQpTest, KktOnRandomFeasibleProblems) {
  // many random inequality sets per size; the optimum is whatever it is.
  std::mt19937 rng(5);
  for (int n : {2, 4, 6, 10, 16, 25, 40}) {
    for (int n_eq : {0, 2}) {
      if (n_eq >= n) continue;
      for (int trial = 0; trial < 12; ++trial) {
        const int n_ineq = 1 + trial * n / 3;
        const Qp p = MakeRandomQp(n, n_eq, n_ineq, rng);
        DenseQpSolver solver(n, n_eq, n_ineq);
        Eigen::VectorXd x(n);
        const Result r = SolveQp(solver, p, &x);
        SCOPED_TRACE(::testing::Message() << "n " << n << " n_eq " << n_eq << " n_ineq " << n_ineq);
        ASSERT_EQ(r.status, Status::kSolved);
        ExpectKkt(p, solver, x);
        ExpectObjective(p, x, r);
      }
    }
  }
}

TEST(DenseQpTest, WeaklyActiveConstraints) {
  // active constraints whose multiplier is zero: x* is still the optimum.
  std::mt19937 rng(6);
  for (int n : {4, 10, 24}) {
    for (int n_weak : {1, 3}) {
      const KnownQp k = MakeKnownQp(n, 1, 2 * n, n / 2, rng, n_weak);
      DenseQpSolver solver(n, 1, 2 * n);
      Eigen::VectorXd x(n);
      const Result r = SolveQp(solver, k.qp, &x);
      ASSERT_EQ(r.status, Status::kSolved);
      ExpectKkt(k.qp, solver, x);
      ExpectKnownOptimum(k, solver, x, false);
    }
  }
}

TEST(DenseQpTest, DuplicatedConstraints) {
  // every active inequality appears three times, inactive ones twice.
  std::mt19937 rng(7);
  for (int n : {3, 8, 20}) {
    KnownQp k = MakeKnownQp(n, 0, n + 2, n - 1, rng);
    Qp& p = k.qp;
    const int m = p.n_ineq();
    Eigen::MatrixXd C(3 * m, n);
    Eigen::VectorXd d(3 * m);
    C << p.C, p.C, p.C;
    d << p.d, p.d, p.d;
    p.C = C;
    p.d = d;
    DenseQpSolver solver(n, 0, 3 * m);
    Eigen::VectorXd x(n);
    const Result r = SolveQp(solver, p, &x);
    ASSERT_EQ(r.status, Status::kSolved);
    EXPECT_EQ(r.active_count, n - 1);
    ExpectKkt(p, solver, x);
    ExpectKnownOptimum(k, solver, x, false);
  }
}

TEST(DenseQpTest, LinearlyDependentActiveSet) {
  // add constraints that are combinations of active ones and tight at x*: positive
  // combinations (implied) and differences (not implied, but through x*).
  std::mt19937 rng(8);
  for (int n : {3, 6, 15, 30}) {
    for (int n_eq : {0, 1}) {
      KnownQp k = MakeKnownQp(n, n_eq, n, n - n_eq, rng);
      Qp& p = k.qp;
      const int m = p.n_ineq();
      std::vector<int> active;
      for (int i = 0; i < m; ++i) {
        if (k.mu[i] > 0.0) active.push_back(i);
      }
      ASSERT_GE(active.size(), 2u);
      const int extra = 2 * static_cast<int>(active.size()) - 2;
      Eigen::MatrixXd C(m + extra, n);
      Eigen::VectorXd d(m + extra);
      C.topRows(m) = p.C;
      d.head(m) = p.d;
      for (int j = 0; j + 1 < static_cast<int>(active.size()); ++j) {
        const int a = active[j];
        const int b = active[j + 1];
        C.row(m + 2 * j) = 0.7 * p.C.row(a) + 1.3 * p.C.row(b);
        d[m + 2 * j] = 0.7 * p.d[a] + 1.3 * p.d[b];
        C.row(m + 2 * j + 1) = p.C.row(a) - p.C.row(b);
        d[m + 2 * j + 1] = p.d[a] - p.d[b];
      }
      p.C = C;
      p.d = d;
      DenseQpSolver solver(n, n_eq, m + extra);
      Eigen::VectorXd x(n);
      const Result r = SolveQp(solver, p, &x);
      SCOPED_TRACE(::testing::Message() << "n " << n << " n_eq " << n_eq);
      ASSERT_EQ(r.status, Status::kSolved);
      ExpectKkt(p, solver, x);
      ExpectKnownOptimum(k, solver, x, false);
    }
  }
}

TEST(DenseQpTest, MoreActiveConstraintsThanVariablesAtAVertex) {
  // n independent active constraints fix the vertex x*; 2n more random ones pass through it.
  std::mt19937 rng(9);
  for (int n : {2, 5, 12, 24}) {
    KnownQp k = MakeKnownQp(n, 0, n, n, rng);
    Qp& p = k.qp;
    const Eigen::MatrixXd extra = Gaussian(2 * n, n, rng);
    Eigen::MatrixXd C(3 * n, n);
    Eigen::VectorXd d(3 * n);
    C << p.C, extra;
    d << p.d, extra * k.x;
    p.C = C;
    p.d = d;
    // x* stays a KKT point (and so the optimum) with mu = 0 on the extra rows.
    DenseQpSolver solver(n, 0, 3 * n);
    Eigen::VectorXd x(n);
    const Result r = SolveQp(solver, p, &x);
    SCOPED_TRACE(::testing::Message() << "n " << n);
    ASSERT_EQ(r.status, Status::kSolved);
    ExpectKkt(p, solver, x);
    ExpectKnownOptimum(k, solver, x, false);
  }
}

TEST(DenseQpTest, RedundantConsistentEqualities) {
  // the equalities repeated and combined: consistent, so the optimum is unchanged.
  std::mt19937 rng(10);
  const int n = 10;
  KnownQp k = MakeKnownQp(n, 3, 12, 4, rng);
  Qp& p = k.qp;
  Eigen::MatrixXd A(6, n);
  Eigen::VectorXd b(6);
  A << p.A, p.A.row(1), p.A.row(0) + 2.0 * p.A.row(2), -p.A.row(1);
  b << p.b, p.b[1], p.b[0] + 2.0 * p.b[2], -p.b[1];
  p.A = A;
  p.b = b;
  DenseQpSolver solver(n, 6, 12);
  Eigen::VectorXd x(n);
  const Result r = SolveQp(solver, p, &x);
  ASSERT_EQ(r.status, Status::kSolved);
  ExpectKkt(p, solver, x);
  ExpectKnownOptimum(k, solver, x, false);
}

TEST(DenseQpTest, BoundsThatMeetAreAnEquality) {
  // 1 <= x_0 <= 1 from two opposite inequalities.
  const int n = 3;
  Qp p;
  p.H = Eigen::MatrixXd::Identity(n, n);
  p.g = Eigen::VectorXd::Constant(n, -5.0);
  p.C = Eigen::MatrixXd::Zero(2, n);
  p.C(0, 0) = 1.0;
  p.C(1, 0) = -1.0;
  p.d = Eigen::Vector2d(1.0, -1.0);
  DenseQpSolver solver(n, 0, 2);
  Eigen::VectorXd x(n);
  const Result r = SolveQp(solver, p, &x);
  ASSERT_EQ(r.status, Status::kSolved);
  EXPECT_NEAR(x[0], 1.0, kClosedFormTol);
  EXPECT_NEAR(x[1], 5.0, kClosedFormTol);
  ExpectKkt(p, solver, x);
}

// infeasible problems: the status says so and x is finite.
void ExpectInfeasible(const Qp& p, SolverOptions opts = {}) {
  DenseQpSolver solver(p.n(), p.n_eq(), p.n_ineq(), opts);
  Eigen::VectorXd x(p.n());
  const Result r = SolveQp(solver, p, &x);
  EXPECT_EQ(r.status, Status::kInfeasible);
  EXPECT_TRUE(x.allFinite());
  EXPECT_TRUE(solver.eq_multipliers().allFinite());
  EXPECT_TRUE(solver.ineq_multipliers().allFinite());
  EXPECT_TRUE(std::isfinite(r.objective));
}

TEST(DenseQpTest, InfeasibleOppositeBounds) {
  // x >= 1 and x <= 0, alone and among other variables and constraints.
  Qp p;
  p.H = Eigen::MatrixXd::Identity(1, 1);
  p.g = Eigen::VectorXd::Zero(1);
  p.C = Eigen::Vector2d(1.0, -1.0);
  p.d = Eigen::Vector2d(1.0, 0.0);
  ExpectInfeasible(p);

  std::mt19937 rng(11);
  Qp q = MakeRandomQp(6, 1, 8, rng);
  Eigen::MatrixXd C(10, 6);
  Eigen::VectorXd d(10);
  Eigen::RowVectorXd e = Eigen::RowVectorXd::Zero(6);
  e[2] = 1.0;
  C << q.C, e, -e;
  d << q.d, 1.0, 0.0;
  q.C = C;
  q.d = d;
  ExpectInfeasible(q);
}

TEST(DenseQpTest, InfeasiblePolytope) {
  // sum x >= 1 with every x_i <= -1: the conflict involves all n + 1 constraints.
  for (int n : {2, 5, 20}) {
    Qp p;
    p.H = Eigen::MatrixXd::Identity(n, n);
    p.g = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
    p.C.resize(n + 1, n);
    p.C.row(0).setOnes();
    p.C.bottomRows(n) = -Eigen::MatrixXd::Identity(n, n);
    p.d.resize(n + 1);
    p.d << 1.0, Eigen::VectorXd::Ones(n);
    ExpectInfeasible(p);
  }
}

TEST(DenseQpTest, InconsistentEqualities) {
  // x_0 + x_1 = 1 and 2 x_0 + 2 x_1 = 3.
  Qp p;
  p.H = Eigen::MatrixXd::Identity(3, 3);
  p.g = Eigen::VectorXd::Zero(3);
  p.A.resize(2, 3);
  p.A << 1.0, 1.0, 0.0, 2.0, 2.0, 0.0;
  p.b = Eigen::Vector2d(1.0, 3.0);
  ExpectInfeasible(p);
}

TEST(DenseQpTest, EqualityConflictsWithInequality) {
  // x_0 = 2 and x_0 <= 1.
  Qp p;
  p.H = Eigen::MatrixXd::Identity(2, 2);
  p.g = Eigen::VectorXd::Zero(2);
  p.A = Eigen::RowVector2d(1.0, 0.0);
  p.b = Eigen::VectorXd::Constant(1, 2.0);
  p.C = Eigen::RowVector2d(-1.0, 0.0);
  p.d = Eigen::VectorXd::Constant(1, -1.0);
  ExpectInfeasible(p);
}

TEST(DenseQpTest, InfeasibleWithWarmStart) {
  // a warm solver whose next problem is infeasible reports it and recovers afterwards.
  std::mt19937 rng(12);
  const int n = 6;
  const KnownQp k = MakeKnownQp(n, 0, 8, 3, rng);
  SolverOptions opts;
  opts.warm_start = true;
  DenseQpSolver solver(n, 0, 10, opts);
  Eigen::VectorXd x(n);
  Qp p = k.qp;
  Eigen::MatrixXd C(10, n);
  Eigen::VectorXd d(10);
  Eigen::RowVectorXd e = Eigen::RowVectorXd::Zero(n);
  e[0] = 1.0;
  C << p.C, e, -e;
  d << p.d, -1e3, -1e3;  // |x_0| <= 1e3: inactive
  p.C = C;
  p.d = d;
  ASSERT_EQ(SolveQp(solver, p, &x).status, Status::kSolved);
  Qp bad = p;
  bad.d[8] = 1.0;
  bad.d[9] = 0.0;
  EXPECT_EQ(SolveQp(solver, bad, &x).status, Status::kInfeasible);
  EXPECT_TRUE(x.allFinite());
  ASSERT_EQ(SolveQp(solver, p, &x).status, Status::kSolved);
  ExpectKnownOptimum(k, solver, x, false);
}

// H's strict upper triangle is never read: filled with NaN it gives bit for bit the
// solution of the symmetric H, on a success and on a failure (whose objective uses H x).
TEST(DenseQpTest, OnlyTheLowerTriangleOfHIsRead) {
  std::mt19937 rng(17);
  const KnownQp k = MakeKnownQp(6, 1, 8, 3, rng);
  Qp upper_nan = k.qp;
  for (int j = 1; j < 6; ++j) {
    for (int i = 0; i < j; ++i) upper_nan.H(i, j) = std::numeric_limits<double>::quiet_NaN();
  }
  DenseQpSolver a(6, 1, 8);
  DenseQpSolver b(6, 1, 8);
  Eigen::VectorXd xa(6);
  Eigen::VectorXd xb(6);
  const Result ra = SolveQp(a, k.qp, &xa);
  const Result rb = SolveQp(b, upper_nan, &xb);
  ASSERT_EQ(ra.status, Status::kSolved);
  EXPECT_EQ(rb.status, Status::kSolved);
  EXPECT_EQ(VecInf(xa - xb), 0.0);
  EXPECT_EQ(ra.objective, rb.objective);
  SolverOptions one_step;
  one_step.max_iterations = 1;
  DenseQpSolver c(6, 1, 8, one_step);
  DenseQpSolver e(6, 1, 8, one_step);
  const Result rc = SolveQp(c, k.qp, &xa);
  const Result re = SolveQp(e, upper_nan, &xb);
  ASSERT_EQ(rc.status, Status::kIterationLimit);
  EXPECT_EQ(re.status, Status::kIterationLimit);
  EXPECT_TRUE(std::isfinite(re.objective));
  EXPECT_EQ(rc.objective, re.objective);
}

// A solver moved into another object (as into a growing std::vector) keeps its workspace,
// its warm-start set and its answers.
TEST(DenseQpTest, AMovedSolverSolvesAsBefore) {
  std::mt19937 rng(19);
  const KnownQp k = MakeKnownQp(7, 1, 9, 3, rng);
  SolverOptions opts;
  opts.warm_start = true;
  DenseQpSolver original(7, 1, 9, opts);
  Eigen::VectorXd x(7);
  ASSERT_EQ(SolveQp(original, k.qp, &x).status, Status::kSolved);
  DenseQpSolver moved(std::move(original));
  Eigen::VectorXd y(7);
  const Result r = SolveQp(moved, k.qp, &y);
  ASSERT_EQ(r.status, Status::kSolved);
  EXPECT_EQ(r.iterations, 0);  // warm from the set the original found
  ExpectKnownOptimum(k, moved, y, true);
}

TEST(DenseQpTest, NonFiniteInputIsInvalid) {
  std::mt19937 rng(13);
  const KnownQp k = MakeKnownQp(5, 2, 6, 2, rng);
  DenseQpSolver solver(5, 2, 6);
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    for (int which = 0; which < 6; ++which) {
      Qp p = k.qp;
      switch (which) {
        case 0:
          p.H(3, 1) = bad;  // the lower triangle, which the factorization reads
          break;
        case 1:
          p.g[4] = bad;
          break;
        case 2:
          p.A(1, 0) = bad;
          break;
        case 3:
          p.b[0] = bad;
          break;
        case 4:
          p.C(5, 2) = bad;
          break;
        default:
          p.d[3] = bad;
          break;
      }
      Eigen::VectorXd x = Eigen::VectorXd::Constant(5, 7.0);
      const Result r = SolveQp(solver, p, &x);
      SCOPED_TRACE(::testing::Message() << "input " << which << " value " << bad);
      EXPECT_EQ(r.status, Status::kInvalidInput);
      EXPECT_TRUE(x.allFinite());
      EXPECT_EQ(VecInf(x), 0.0);
      EXPECT_EQ(VecInf(solver.eq_multipliers()), 0.0);
      EXPECT_EQ(VecInf(solver.ineq_multipliers()), 0.0);
    }
  }
  // the solver is still usable.
  Eigen::VectorXd x(5);
  ASSERT_EQ(SolveQp(solver, k.qp, &x).status, Status::kSolved);
  ExpectKnownOptimum(k, solver, x, true);
}

TEST(DenseQpTest, NotPositiveDefiniteIsInvalid) {
  std::mt19937 rng(14);
  Qp p = MakeRandomQp(4, 0, 3, rng);
  DenseQpSolver solver(4, 0, 3);
  Eigen::VectorXd x(4);
  for (const Eigen::Vector4d& eig :
       {Eigen::Vector4d(1.0, 2.0, -1.0, 3.0), Eigen::Vector4d(1.0, 0.0, 2.0, 3.0),
        Eigen::Vector4d(0.0, 0.0, 0.0, 0.0)}) {
    p.H = eig.asDiagonal();
    const Result r = SolveQp(solver, p, &x);
    EXPECT_EQ(r.status, Status::kInvalidInput);
    EXPECT_EQ(VecInf(x), 0.0);
  }
  // singular to working precision: M'M with M of rank 2, whose Cholesky pivots are rounding
  // noise rather than exact zeros.
  const Eigen::MatrixXd M = Gaussian(2, 4, rng);
  p.H = M.transpose() * M;
  EXPECT_EQ(SolveQp(solver, p, &x).status, Status::kInvalidInput);
}

TEST(DenseQpTest, WrongSizesAreInvalid) {
  std::mt19937 rng(15);
  const Qp good = MakeRandomQp(4, 1, 3, rng);
  DenseQpSolver solver(4, 1, 3);
  Eigen::VectorXd x(4);
  for (int which = 0; which < 6; ++which) {
    Qp p = good;
    switch (which) {
      case 0:
        p.H = Eigen::MatrixXd::Identity(5, 5);
        break;
      case 1:
        p.g = Eigen::VectorXd::Zero(3);
        break;
      case 2:
        p.A = Eigen::MatrixXd::Zero(2, 4);
        break;
      case 3:
        p.b = Eigen::VectorXd::Zero(2);
        break;
      case 4:
        p.C = Eigen::MatrixXd::Zero(3, 5);
        break;
      default:
        p.d = Eigen::VectorXd::Zero(4);
        break;
    }
    EXPECT_EQ(SolveQp(solver, p, &x).status, Status::kInvalidInput) << "input " << which;
  }
  EXPECT_EQ(solver.Solve(good.H, good.g, good.C, good.d, &x).status, Status::kInvalidInput)
      << "the overload without equalities needs n_eq == 0";
  EXPECT_EQ(SolveQp(solver, good, nullptr).status, Status::kInvalidInput);
}

TEST(DenseQpTest, OverloadWithoutEqualitiesMatches) {
  std::mt19937 rng(16);
  const KnownQp k = MakeKnownQp(7, 0, 9, 4, rng);
  DenseQpSolver solver(7, 0, 9);
  Eigen::VectorXd x1(7);
  Eigen::VectorXd x2(7);
  const Result r1 = SolveQp(solver, k.qp, &x1);
  const Result r2 = solver.Solve(k.qp.H, k.qp.g, k.qp.C, k.qp.d, &x2);
  ASSERT_EQ(r1.status, Status::kSolved);
  ASSERT_EQ(r2.status, Status::kSolved);
  EXPECT_EQ(x1, x2);
  EXPECT_EQ(r1.objective, r2.objective);
}

TEST(DenseQpTest, IterationLimit) {
  std::mt19937 rng(17);
  const KnownQp k = MakeKnownQp(8, 1, 12, 5, rng);
  DenseQpSolver reference(8, 1, 12);
  Eigen::VectorXd x(8);
  const Result full = SolveQp(reference, k.qp, &x);
  ASSERT_EQ(full.status, Status::kSolved);
  ASSERT_GE(full.iterations, 2);

  for (const bool warm : {false, true}) {
    SolverOptions opts;
    opts.max_iterations = 1;
    opts.warm_start = warm;
    DenseQpSolver limited(8, 1, 12, opts);
    const Result r = SolveQp(limited, k.qp, &x);
    EXPECT_EQ(r.status, Status::kIterationLimit);
    EXPECT_EQ(r.iterations, 1);
    EXPECT_TRUE(x.allFinite());
    EXPECT_TRUE(std::isfinite(r.objective));
    // the equalities hold at every iterate.
    EXPECT_LE(VecInf(k.qp.A * x - k.qp.b), kKktTol * (1.0 + VecInf(k.qp.b)));
  }

  // exactly the iterations it needs are enough.
  SolverOptions opts;
  opts.max_iterations = full.iterations;
  DenseQpSolver enough(8, 1, 12, opts);
  EXPECT_EQ(SolveQp(enough, k.qp, &x).status, Status::kSolved);
}

TEST(DenseQpTest, WarmStartMatchesColdStart) {
  // sequences of slowly changing problems, as in a control loop, plus abrupt changes that
  // make the previous active set wrong.
  std::mt19937 rng(18);
  SolverOptions warm_opts;
  warm_opts.warm_start = true;
  for (int n : {6, 12, 24}) {
    for (int n_eq : {0, 2}) {
      const int m = 2 * n;
      DenseQpSolver cold(n, n_eq, m);
      DenseQpSolver warm(n, n_eq, m, warm_opts);
      Eigen::VectorXd x_cold(n);
      Eigen::VectorXd x_warm(n);
      KnownQp k = MakeKnownQp(n, n_eq, m, (n - n_eq) / 2, rng);
      long warm_iterations = 0;
      long cold_iterations = 0;
      for (int step = 0; step < 40; ++step) {
        Qp p = k.qp;
        if (step % 10 == 9) {
          k = MakeKnownQp(n, n_eq, m, (n - n_eq) * (step % 3) / 3, rng);
          p = k.qp;
        } else {
          p.g += 0.05 * step * Gaussian(n, 1, rng);
        }
        const Result rc = SolveQp(cold, p, &x_cold);
        const Result rw = SolveQp(warm, p, &x_warm);
        SCOPED_TRACE(::testing::Message() << "n " << n << " n_eq " << n_eq << " step " << step);
        ASSERT_EQ(rc.status, Status::kSolved);
        ASSERT_EQ(rw.status, Status::kSolved);
        EXPECT_LE(VecInf(x_warm - x_cold), kSolutionTol * (1.0 + VecInf(x_cold)));
        EXPECT_NEAR(rw.objective, rc.objective, kKktTol * (1.0 + std::abs(rc.objective)));
        ExpectKkt(p, warm, x_warm);
        warm_iterations += rw.iterations;
        cold_iterations += rc.iterations;
      }
      EXPECT_LT(warm_iterations, cold_iterations);
    }
  }
}

TEST(DenseQpTest, WarmStartResetAndFallback) {
  // a reset warm solver behaves like a cold one; a warm start from a stale active set of a
  // different problem still gives the optimum.
  std::mt19937 rng(19);
  SolverOptions opts;
  opts.warm_start = true;
  const int n = 10;
  DenseQpSolver warm(n, 0, 20, opts);
  DenseQpSolver cold(n, 0, 20);
  Eigen::VectorXd x(n);
  Eigen::VectorXd x_cold(n);
  const KnownQp a = MakeKnownQp(n, 0, 20, 9, rng);
  const KnownQp b = MakeKnownQp(n, 0, 20, 2, rng);
  ASSERT_EQ(SolveQp(warm, a.qp, &x).status, Status::kSolved);
  ASSERT_EQ(SolveQp(warm, b.qp, &x).status, Status::kSolved);
  ExpectKnownOptimum(b, warm, x, true);
  warm.ResetWarmStart();
  const Result r = SolveQp(warm, a.qp, &x);
  const Result rc = SolveQp(cold, a.qp, &x_cold);
  ASSERT_EQ(r.status, Status::kSolved);
  EXPECT_EQ(r.iterations, rc.iterations);
  EXPECT_EQ(x, x_cold);
}

TEST(DenseQpTest, BadlyScaledConstraints) {
  // constraint rows scaled by 1e-3..1e3 (with their right-hand sides).
  std::mt19937 rng(20);
  for (int n : {5, 15}) {
    KnownQp k = MakeKnownQp(n, 1, 3 * n, n / 2, rng);
    for (int i = 0; i < 3 * n; ++i) {
      const double s = std::pow(10.0, testing::Uniform(-3.0, 3.0, rng));
      k.qp.C.row(i) *= s;
      k.qp.d[i] *= s;
      k.mu[i] /= s;
    }
    DenseQpSolver solver(n, 1, 3 * n);
    Eigen::VectorXd x(n);
    ASSERT_EQ(SolveQp(solver, k.qp, &x).status, Status::kSolved);
    ExpectKkt(k.qp, solver, x);
    EXPECT_LE(VecInf(x - k.x), kSolutionTol * (1.0 + VecInf(k.x)));
  }
}

TEST(DenseQpTest, ResizesOutputOfTheWrongSize) {
  std::mt19937 rng(21);
  const KnownQp k = MakeKnownQp(4, 0, 5, 2, rng);
  DenseQpSolver solver(4, 0, 5);
  Eigen::VectorXd x;
  ASSERT_EQ(SolveQp(solver, k.qp, &x).status, Status::kSolved);
  ASSERT_EQ(x.size(), 4);
  ExpectKnownOptimum(k, solver, x, true);
}

// heap allocations (malloc and operator new) during one Solve; Eigen's runtime check is
// armed too and aborts on any Eigen allocation.
long AllocationsInSolve(DenseQpSolver& solver, const Qp& p, Eigen::VectorXd* x, Status* s) {
  g_allocations = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  g_counting = true;
  const Result r = SolveQp(solver, p, x);
  g_counting = false;
  Eigen::internal::set_is_malloc_allowed(true);
  *s = r.status;
  return g_allocations;
}

TEST(DenseQpTest, SolveDoesNotAllocate) {
  if (!kCountsMalloc) GTEST_SKIP() << poise::testing::kNotCounted;
  // the counter works: a std::vector (operator new) and, when malloc is interposed, an Eigen
  // vector (std::malloc) allocated inside the window are seen.
  g_allocations = 0;
  g_counting = true;
  {
    std::vector<double> probe(100, 1.0);
    Eigen::VectorXd eigen_probe = Eigen::VectorXd::Zero(100);
    ASSERT_EQ(probe.size(), static_cast<size_t>(eigen_probe.size()));
  }
  g_counting = false;
  ASSERT_GE(g_allocations, 2);

  std::mt19937 rng(22);
  struct Size {
    int n, n_eq, n_ineq, n_active;
  };
  for (const Size sz :
       {Size{12, 0, 10, 2}, Size{24, 0, 48, 20}, Size{60, 4, 100, 40}, Size{40, 3, 80, 37}}) {
    for (const bool warm : {false, true}) {
      SolverOptions opts;
      opts.warm_start = warm;
      DenseQpSolver solver(sz.n, sz.n_eq, sz.n_ineq, opts);
      Eigen::VectorXd x(sz.n);
      Status status;
      SCOPED_TRACE(::testing::Message() << "n " << sz.n << " warm " << warm);
      for (int rep = 0; rep < 3; ++rep) {
        const KnownQp k = MakeKnownQp(sz.n, sz.n_eq, sz.n_ineq, sz.n_active, rng);
        EXPECT_EQ(AllocationsInSolve(solver, k.qp, &x, &status), 0);
        EXPECT_EQ(status, Status::kSolved);
      }
      // failure paths: infeasible, non-finite input, iteration limit.
      KnownQp k = MakeKnownQp(sz.n, sz.n_eq, sz.n_ineq, sz.n_active, rng);
      Qp infeasible = k.qp;
      infeasible.C.row(1) = -infeasible.C.row(0);
      infeasible.d[1] = -infeasible.d[0] + 1.0;
      EXPECT_EQ(AllocationsInSolve(solver, infeasible, &x, &status), 0);
      EXPECT_EQ(status, Status::kInfeasible);
      Qp nan = k.qp;
      nan.g[0] = std::numeric_limits<double>::quiet_NaN();
      EXPECT_EQ(AllocationsInSolve(solver, nan, &x, &status), 0);
      EXPECT_EQ(status, Status::kInvalidInput);
      SolverOptions limited_opts = opts;
      limited_opts.max_iterations = 1;
      DenseQpSolver limited(sz.n, sz.n_eq, sz.n_ineq, limited_opts);
      EXPECT_EQ(AllocationsInSolve(limited, k.qp, &x, &status), 0);
      EXPECT_EQ(status, Status::kIterationLimit);
    }
  }
}

}  // namespace
}  // namespace poise::qp
