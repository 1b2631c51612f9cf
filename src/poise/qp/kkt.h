#pragma once

#include <Eigen/Core>

namespace poise::qp {

// Max-abs violations of the KKT conditions of
//   minimize 0.5 x'Hx + g'x   subject to   A x = b,   C x >= d
// with multipliers lambda (equalities) and mu (inequalities), in the sign convention
//   H x + g - A'lambda - C'mu = 0,   mu >= 0,   mu_i (C_i x - d_i) = 0.
struct KktResiduals {
  double stationarity = 0.0;     // |H x + g - A'lambda - C'mu|_inf
  double primal_eq = 0.0;        // |A x - b|_inf
  double primal_ineq = 0.0;      // max(0, max_i d_i - C_i x)
  double dual = 0.0;             // max(0, max_i -mu_i)
  double complementarity = 0.0;  // max_i |mu_i (C_i x - d_i)|
};

// Evaluates the residuals above. Shapes as in DenseQpSolver (zero-row A or C may have 0
// columns); lambda has A.rows() entries and mu C.rows(). Allocates: not for real-time use.
KktResiduals ComputeKkt(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                        const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                        const Eigen::MatrixXd& C, const Eigen::VectorXd& d,
                        const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                        const Eigen::VectorXd& mu);

}  // namespace poise::qp
