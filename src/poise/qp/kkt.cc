#include "poise/qp/kkt.h"

#include <algorithm>

namespace poise::qp {

KktResiduals ComputeKkt(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                        const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                        const Eigen::MatrixXd& C, const Eigen::VectorXd& d,
                        const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                        const Eigen::VectorXd& mu) {
  KktResiduals k;

  // stationarity: H x + g - A'lambda - C'mu.
  Eigen::VectorXd grad = H * x + g;
  if (A.rows() > 0) grad -= A.transpose() * lambda;
  if (C.rows() > 0) grad -= C.transpose() * mu;
  k.stationarity = grad.size() > 0 ? grad.lpNorm<Eigen::Infinity>() : 0.0;

  // primal feasibility: A x - b and d - C x.
  if (A.rows() > 0) k.primal_eq = (A * x - b).lpNorm<Eigen::Infinity>();
  if (C.rows() > 0) {
    const Eigen::VectorXd slack = C * x - d;
    k.primal_ineq = std::max(0.0, -slack.minCoeff());
    k.dual = std::max(0.0, -mu.minCoeff());
    k.complementarity = mu.cwiseProduct(slack).lpNorm<Eigen::Infinity>();
  }
  return k;
}

}  // namespace poise::qp
