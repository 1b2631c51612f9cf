#pragma once
// LU factorisation with partial pivoting, P A = L U, for the small square systems of the
// control tick (Dodo's inverse dynamics: 18 rows), written out instead of Eigen's PartialPivLU: above 16
// rows Eigen switches to its blocked algorithm, whose panel and GEMM calls cost more than
// they save at these sizes (18 rows: 0.76 us against 1.21 us per factorisation, measured
// on the machine of bench/control). Same pivoting rule (largest magnitude in the column),
// so the factors agree with Eigen's to rounding. Does not allocate after construction.

#include <vector>

#include <Eigen/Core>

namespace poise::math {

class SmallLu {
 public:
  explicit SmallLu(int n = 0);

  // Factorises `a` (n x n). False when a pivot is exactly zero or not finite (a singular
  // or non-finite matrix): Solve() must then not be called.
  bool Compute(const Eigen::MatrixXd& a);

  // Overwrites b (n x k) with A^-1 b.
  void SolveInPlace(Eigen::MatrixXd* b) const;

  int size() const { return static_cast<int>(lu_.rows()); }

 private:
  Eigen::MatrixXd lu_;      // L below the diagonal (unit diagonal implied), U on and above
  std::vector<int> swap_;   // row k was swapped with row swap_[k] at step k
};

}  // namespace poise::math
