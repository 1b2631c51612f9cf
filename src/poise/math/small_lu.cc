#include "poise/math/small_lu.h"

#include <cmath>

#include <Eigen/Core>

namespace poise::math {

SmallLu::SmallLu(int n) : lu_(Eigen::MatrixXd::Zero(n, n)), swap_(n, 0) {}

bool SmallLu::Compute(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.rows());
  if (a.cols() != n || n != lu_.rows()) return false;
  lu_ = a;
  for (int k = 0; k < n; ++k) {
    Eigen::Index p = 0;
    const double pivot = lu_.col(k).tail(n - k).cwiseAbs().maxCoeff(&p);
    p += k;
    swap_[k] = static_cast<int>(p);
    if (!(pivot > 0) || !std::isfinite(pivot)) return false;
    if (p != k) lu_.row(k).swap(lu_.row(p));
    const int r = n - k - 1;
    lu_.col(k).tail(r) /= lu_(k, k);
    // rank-1 update of the trailing block, column by column (contiguous in memory)
    for (int j = k + 1; j < n; ++j) lu_.col(j).tail(r) -= lu_(k, j) * lu_.col(k).tail(r);
  }
  return true;
}

void SmallLu::SolveInPlace(Eigen::MatrixXd* b) const {
  const int n = size();
  for (int k = 0; k < n; ++k) {
    if (swap_[k] != k) b->row(k).swap(b->row(swap_[k]));
  }
  lu_.triangularView<Eigen::UnitLower>().solveInPlace(*b);
  lu_.triangularView<Eigen::Upper>().solveInPlace(*b);
}

}  // namespace poise::math
