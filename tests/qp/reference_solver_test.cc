// Cross-checks DenseQpSolver objectives on seeded random problems, and the certified optima
// of the controller's QP families, against Ipopt, an interior-point solver used only here.

#include <gtest/gtest.h>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "poise/qp/dense_qp.h"
#include "poise/qp/instance_file.h"
#include "qp/controller_families.h"
#include "qp/qp_test_problems.h"

namespace poise::qp {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt is run to tol 1e-12 without bound relaxation and agrees to ~1e-11 relative; this
// leaves room for its interior-point stopping point.
constexpr double kObjectiveRelTol = 1e-9;
// Ipopt's stand-in for an infinite bound.
constexpr double kIpoptInf = 2e19;

// the QP as an Ipopt NLP: g(x) = [A x; C x] with A x = b, C x >= d; dense Jacobian, lower
// triangle of H as the Hessian of the Lagrangian.
class QpNlp : public Ipopt::TNLP {
 public:
  explicit QpNlp(const testing::Qp& qp) : p_(qp) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = p_.n();
    m = p_.n_eq() + p_.n_ineq();
    nnz_jac = n * m;
    nnz_h = n * (n + 1) / 2;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number* g_l,
                       Number* g_u) override {
    std::fill(x_l, x_l + n, -kIpoptInf);
    std::fill(x_u, x_u + n, kIpoptInf);
    for (int i = 0; i < p_.n_eq(); ++i) g_l[i] = g_u[i] = p_.b[i];
    for (int i = 0; i < p_.n_ineq(); ++i) {
      g_l[p_.n_eq() + i] = p_.d[i];
      g_u[p_.n_eq() + i] = kIpoptInf;
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    std::fill(x, x + n, 0.0);
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    const Eigen::Map<const Eigen::VectorXd> X(x, n);
    f = 0.5 * X.dot(p_.H * X) + p_.g.dot(X);
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    const Eigen::Map<const Eigen::VectorXd> X(x, n);
    Eigen::Map<Eigen::VectorXd>(grad, n) = p_.H * X + p_.g;
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const Eigen::Map<const Eigen::VectorXd> X(x, n);
    Eigen::Map<Eigen::VectorXd> G(g, m);
    if (p_.n_eq() > 0) G.head(p_.n_eq()) = p_.A * X;
    if (p_.n_ineq() > 0) G.tail(p_.n_ineq()) = p_.C * X;
    return true;
  }

  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* rows, Index* cols,
                  Number* values) override {
    int k = 0;
    for (Index i = 0; i < m; ++i) {
      for (Index j = 0; j < n; ++j, ++k) {
        if (values == nullptr) {
          rows[k] = i;
          cols[k] = j;
        } else {
          values[k] = i < p_.n_eq() ? p_.A(i, j) : p_.C(i - p_.n_eq(), j);
        }
      }
    }
    return true;
  }

  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    int k = 0;
    for (Index i = 0; i < n; ++i) {
      for (Index j = 0; j <= i; ++j, ++k) {
        if (values == nullptr) {
          rows[k] = i;
          cols[k] = j;
        } else {
          values[k] = obj_factor * p_.H(i, j);
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number*, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    objective_ = obj;
  }

  Ipopt::SolverReturn status() const { return status_; }
  double objective() const { return objective_; }

 private:
  testing::Qp p_;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  double objective_ = 0.0;
};

Ipopt::SmartPtr<Ipopt::IpoptApplication> MakeIpopt() {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-12);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetStringValue("mehrotra_algorithm", "yes");
  return app;
}

TEST(QpReferenceSolverTest, ObjectivesMatchIpopt) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = MakeIpopt();
  ASSERT_EQ(app->Initialize(), Ipopt::Solve_Succeeded);
  std::mt19937 rng(31);
  double max_dev = 0.0;
  int count = 0;
  for (int n : {2, 3, 5, 8, 12, 18, 24, 32, 40}) {
    for (int n_eq : {0, 1, 3}) {
      if (n_eq >= n) continue;
      for (int trial = 0; trial < 6; ++trial) {
        const int n_ineq = 1 + trial * n / 2;
        // plain random problems, then ones built around an optimum with a worse conditioned
        // H (cond 1e5) and some weakly active constraints.
        const testing::Qp p =
            trial % 2 == 0
                ? testing::MakeRandomQp(n, n_eq, n_ineq, rng)
                : testing::MakeKnownQp(n, n_eq, n_ineq, std::min(n_ineq, n - n_eq), rng, 1, 5.0).qp;
        DenseQpSolver solver(n, n_eq, n_ineq);
        Eigen::VectorXd x(n);
        const Result r = solver.Solve(p.H, p.g, p.A, p.b, p.C, p.d, &x);
        Ipopt::SmartPtr<QpNlp> nlp = new QpNlp(p);
        const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
        SCOPED_TRACE(::testing::Message() << "n " << n << " n_eq " << n_eq << " n_ineq " << n_ineq
                                          << " active " << r.active_count);
        ASSERT_EQ(r.status, Status::kSolved);
        ASSERT_EQ(st, Ipopt::Solve_Succeeded);
        const double dev =
            std::abs(r.objective - nlp->objective()) / std::max(1.0, std::abs(r.objective));
        EXPECT_LE(dev, kObjectiveRelTol);
        max_dev = std::max(max_dev, dev);
        ++count;
      }
    }
  }
  std::printf("%d problems, max relative objective deviation from Ipopt %.2e\n", count, max_dev);
}

// The controller's own QP families (bench/qp/controller): their certified optima, which
// poise's solver produced and the KKT conditions checked, agree with Ipopt's, an
// independent method, on every 40th instance of each.
TEST(QpReferenceSolverTest, ControllerFamiliesOptimaMatchIpopt) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = MakeIpopt();
  ASSERT_EQ(app->Initialize(), Ipopt::Solve_Succeeded);
  int count = 0;
  double max_dev = 0.0;
  for (const QpInstanceSet& set : testing::ReadControllerFamilies()) {
    for (size_t k = 0; k < set.instances.size(); k += 40) {
      const QpInstance& inst = set.instances[k];
      testing::Qp p;
      p.H = inst.H;
      p.g = inst.g;
      p.A.resize(0, set.n);
      p.b.resize(0);
      p.C = inst.C;
      p.d = inst.d;
      Ipopt::SmartPtr<QpNlp> nlp = new QpNlp(p);
      SCOPED_TRACE(::testing::Message() << set.name << " instance " << inst.index);
      ASSERT_EQ(app->OptimizeTNLP(nlp), Ipopt::Solve_Succeeded);
      const double dev =
          std::abs(inst.j_ref - nlp->objective()) / std::max(1.0, std::abs(inst.j_ref));
      EXPECT_LE(dev, kObjectiveRelTol);
      max_dev = std::max(max_dev, dev);
      ++count;
    }
  }
  EXPECT_EQ(count, 48);
  std::printf("%d controller QPs, max relative deviation of Jref from Ipopt's optimum %.2e\n",
              count, max_dev);
}

TEST(QpReferenceSolverTest, NeitherSolvesAnInfeasibleProblem) {
  // x_0 >= 1 and x_0 <= 0: DenseQpSolver reports infeasibility; Ipopt's exit for it varies
  // (infeasibility detected, diverging iterates), but it must not claim a solution.
  testing::Qp p;
  p.H = Eigen::MatrixXd::Identity(2, 2);
  p.g = Eigen::VectorXd::Zero(2);
  p.A.resize(0, 2);
  p.b.resize(0);
  p.C.resize(2, 2);
  p.C << 1.0, 0.0, -1.0, 0.0;
  p.d = Eigen::Vector2d(1.0, 0.0);
  DenseQpSolver solver(2, 0, 2);
  Eigen::VectorXd x(2);
  EXPECT_EQ(solver.Solve(p.H, p.g, p.A, p.b, p.C, p.d, &x).status, Status::kInfeasible);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = MakeIpopt();
  ASSERT_EQ(app->Initialize(), Ipopt::Solve_Succeeded);
  Ipopt::SmartPtr<QpNlp> nlp = new QpNlp(p);
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
  EXPECT_NE(st, Ipopt::Solve_Succeeded);
  EXPECT_NE(st, Ipopt::Solved_To_Acceptable_Level);
}

}  // namespace
}  // namespace poise::qp
