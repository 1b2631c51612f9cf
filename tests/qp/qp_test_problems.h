#pragma once

// Seeded random QPs for the qp tests: problems built around a known optimum (x*, lambda*,
// mu*) and plain random feasible problems.

#include <Eigen/Dense>
#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

namespace poise::qp::testing {

// minimize 0.5 x'Hx + g'x subject to A x = b, C x >= d.
struct Qp {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::MatrixXd C;
  Eigen::VectorXd d;
  int n() const { return static_cast<int>(H.rows()); }
  int n_eq() const { return static_cast<int>(A.rows()); }
  int n_ineq() const { return static_cast<int>(C.rows()); }
};

// a Qp with the optimum it was built around.
struct KnownQp {
  Qp qp;
  Eigen::VectorXd x;
  Eigen::VectorXd lambda;
  Eigen::VectorXd mu;
};

inline Eigen::MatrixXd Gaussian(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
  return m;
}

inline double Uniform(double lo, double hi, std::mt19937& rng) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// symmetric positive definite n x n with eigenvalues log-uniform in [1, 10^log10_cond].
inline Eigen::MatrixXd RandomSpd(int n, double log10_cond, std::mt19937& rng) {
  const Eigen::MatrixXd Q =
      Eigen::HouseholderQR<Eigen::MatrixXd>(Gaussian(n, n, rng)).householderQ() *
      Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd eig(n);
  for (int i = 0; i < n; ++i) eig[i] = std::pow(10.0, Uniform(0.0, log10_cond, rng));
  const Eigen::MatrixXd H = Q * eig.asDiagonal() * Q.transpose();
  return 0.5 * (H + H.transpose());
}

// n variables, n_eq equalities, n_ineq inequalities of which n_active are active at the
// optimum (n_eq + n_active <= n); n_weak of the active ones have a zero multiplier.
inline KnownQp MakeKnownQp(int n, int n_eq, int n_ineq, int n_active, std::mt19937& rng,
                           int n_weak = 0, double log10_cond = 2.0) {
  KnownQp k;
  Qp& p = k.qp;
  p.H = RandomSpd(n, log10_cond, rng);
  k.x = Gaussian(n, 1, rng);
  p.A = Gaussian(n_eq, n, rng);
  p.b = p.A * k.x;
  k.lambda = Gaussian(n_eq, 1, rng);
  p.C = Gaussian(n_ineq, n, rng);
  for (int i = 0; i < n_ineq; ++i) p.C.row(i) *= Uniform(0.5, 2.0, rng);
  std::vector<int> order(n_ineq);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  k.mu = Eigen::VectorXd::Zero(n_ineq);
  p.d = p.C * k.x;
  for (int j = 0; j < n_ineq; ++j) {
    const int i = order[j];
    if (j < n_active) {
      k.mu[i] = j < n_weak ? 0.0 : Uniform(0.5, 2.0, rng);
    } else {
      p.d[i] -= Uniform(0.1, 1.0, rng);
    }
  }
  p.g = -p.H * k.x + p.A.transpose() * k.lambda + p.C.transpose() * k.mu;
  return k;
}

// random strictly convex QP, feasible by construction (x = x_feasible satisfies every
// constraint), with no control over the optimum.
inline Qp MakeRandomQp(int n, int n_eq, int n_ineq, std::mt19937& rng) {
  Qp p;
  p.H = RandomSpd(n, 3.0, rng);
  p.g = 10.0 * Gaussian(n, 1, rng);
  const Eigen::VectorXd x_feasible = Gaussian(n, 1, rng);
  p.A = Gaussian(n_eq, n, rng);
  p.b = p.A * x_feasible;
  p.C = Gaussian(n_ineq, n, rng);
  p.d = p.C * x_feasible;
  for (int i = 0; i < n_ineq; ++i) p.d[i] -= Uniform(0.0, 1.0, rng);
  return p;
}

}  // namespace poise::qp::testing
