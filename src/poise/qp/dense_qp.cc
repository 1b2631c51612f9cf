// Dual active-set method of Goldfarb and Idnani (1983), written from the paper's math.
//
// With H = L L' and the active normals N (q columns), the solver keeps J = L^-T Q and the
// upper triangular R of  L^-1 N = Q [R; 0].  Then J1 R = H^-1 N, J2 spans the directions
// that keep the active constraints unchanged (in the H metric), and for a new normal n_p
// with d = J' n_p the primal step direction is z = J2 d2 and the dual one r = R^-1 d1.
// Starting from the unconstrained minimizer, each step adds the most violated inequality,
// dropping active ones whose multiplier would turn negative on the way, so the iterate is
// always the minimizer on its active set with multipliers >= 0. A normal in the span of the
// active ones (d2 = 0) allows only dual steps; if none is possible the QP is infeasible.
// Adding rotates d2 onto one entry with Givens rotations (applied to J's columns); dropping
// restores R's triangle with Givens rotations on its rows (applied to J and d).

#include "poise/qp/dense_qp.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>

#include "poise/math/finite.h"

namespace poise::qp {
namespace {

// a new normal whose component outside the span of the active normals (in the H^-1 metric)
// is below this fraction of its length is treated as linearly dependent on them.
constexpr double kDependenceTol = 1e-12;

// a normal with at most n / kSparseRatio nonzeros is multiplied by gathering them.
constexpr int kSparseRatio = 4;

// H counts as positive definite when every Cholesky pivot L_ii^2 exceeds this fraction of
// the largest diagonal entry of H; below it H is singular to working precision.
constexpr double kMinPivotRatio = 1e-14;

// a redundant equality is consistent when its residual is below feasibility_tol times this
// scale-aware bound, since rounding in a'x grows with |a| |x|.
double EqualityTolerance(double feasibility_tol, double row_l1, double x_inf, double rhs) {
  return feasibility_tol * (1.0 + std::abs(rhs) + row_l1 * x_inf);
}

using math::AllFinite;

// a Givens rotation [c s; -s c] mapping (a, b) to (rho, 0).
struct Givens {
  double c;
  double s;
  double rho;
};

Givens MakeGivens(double a, double b) {
  const double rho = std::sqrt(a * a + b * b);
  return {a / rho, b / rho, rho};
}

// columns (ca, cb) <- (c ca + s cb, -s ca + c cb), i.e. J <- J G'.
void RotateColumns(double* ca, double* cb, int len, const Givens& G) {
  for (int i = 0; i < len; ++i) {
    const double a = ca[i];
    const double b = cb[i];
    ca[i] = G.c * a + G.s * b;
    cb[i] = G.c * b - G.s * a;
  }
}

}  // namespace

const char* ToString(Status status) {
  switch (status) {
    case Status::kSolved:
      return "solved";
    case Status::kInfeasible:
      return "infeasible";
    case Status::kIterationLimit:
      return "iteration limit";
    case Status::kInvalidInput:
      return "invalid input";
    case Status::kNumericalFailure:
      return "numerical failure";
  }
  return "unknown";
}

DenseQpSolver::DenseQpSolver(int n, int n_eq, int n_ineq, SolverOptions opts)
    : n_(std::max(n, 0)),
      n_eq_(std::max(n_eq, 0)),
      n_ineq_(std::max(n_ineq, 0)),
      opts_(opts),
      doubles_(new double[DoubleCount(n_, n_eq_, n_ineq_)]),
      ints_(new int[IntCount(n_, n_eq_, n_ineq_)]),
      next_double_(doubles_.get()),
      next_int_(ints_.get()),
      L_(TakeDoubles(n_ * n_), n_, n_),
      J_(TakeDoubles(n_ * n_), n_, n_),
      R_(TakeDoubles(n_ * n_), n_, n_),
      inv_diagonal_(TakeDoubles(n_), n_),
      x0_(TakeDoubles(n_), n_),
      x_(TakeDoubles(n_), n_),
      np_(TakeDoubles(n_), n_),
      d_(TakeDoubles(n_), n_),
      z_(TakeDoubles(n_), n_),
      r_(TakeDoubles(n_), n_),
      u_(TakeDoubles(n_ + 1), n_ + 1),
      w_(TakeDoubles(n_), n_),
      s_(TakeDoubles(n_ineq_), n_ineq_),
      hx_(TakeDoubles(n_), n_),
      suffix_(TakeDoubles(n_), n_),
      rot_c_(TakeDoubles(n_), n_),
      rot_s_(TakeDoubles(n_), n_),
      eq_multipliers_(TakeDoubles(n_eq_), n_eq_),
      ineq_multipliers_(TakeDoubles(n_ineq_), n_ineq_),
      active_(TakeInts(n_ + 1), n_ + 1),
      nonzeros_(TakeInts(n_), n_),
      active_ineq_(TakeInts(n_ineq_), n_ineq_),
      warm_set_(TakeInts(n_ineq_), n_ineq_),
      is_active_(TakeInts(n_ineq_), n_ineq_),
      eq_skipped_(TakeInts(n_eq_), n_eq_),
      empty_A_(0, n_),
      empty_b_(0) {
  // the views took exactly the blocks' sizes
  assert(next_double_ == doubles_.get() + DoubleCount(n_, n_eq_, n_ineq_));
  assert(next_int_ == ints_.get() + IntCount(n_, n_eq_, n_ineq_));
  eq_multipliers_.setZero();
  ineq_multipliers_.setZero();
}

// L, J, R: n x n each; 1/L_jj, x0, x, np, d, z, r, w, hx, suffix, rot_c, rot_s: n each (12);
// u: n + 1; s and the inequality multipliers: n_ineq; the equality multipliers: n_eq.
int DenseQpSolver::DoubleCount(int n, int n_eq, int n_ineq) {
  return 3 * n * n + 13 * n + 1 + 2 * n_ineq + n_eq;
}

// active: n + 1; nonzeros: n; active_ineq, warm_set, is_active: n_ineq; eq_skipped: n_eq.
int DenseQpSolver::IntCount(int n, int n_eq, int n_ineq) { return 2 * n + 1 + 3 * n_ineq + n_eq; }

double* DenseQpSolver::TakeDoubles(int count) {
  double* p = next_double_;
  next_double_ += count;
  return p;
}

int* DenseQpSolver::TakeInts(int count) {
  int* p = next_int_;
  next_int_ += count;
  return p;
}

Result DenseQpSolver::Solve(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                            const Eigen::MatrixXd& C, const Eigen::VectorXd& d,
                            Eigen::VectorXd* x) {
  if (n_eq_ != 0) return InvalidResult(x);
  return Solve(H, g, empty_A_, empty_b_, C, d, x);
}

Result DenseQpSolver::Solve(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                            const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                            const Eigen::MatrixXd& C, const Eigen::VectorXd& d,
                            Eigen::VectorXd* x) {
  if (x == nullptr) return InvalidResult(x);
  if (x->size() != n_) x->resize(n_);

  // sizes; then finiteness, checked where it is cheapest: the equalities directly, H by the
  // factorization's pivots, g by x0, C and d by the slacks at x0 (a non-finite entry makes
  // its product with the finite x0 non-finite, whatever x0's entries are).
  const bool sizes_ok = H.rows() == n_ && H.cols() == n_ && g.size() == n_ && A.rows() == n_eq_ &&
                        (A.cols() == n_ || n_eq_ == 0) && b.size() == n_eq_ &&
                        C.rows() == n_ineq_ && (C.cols() == n_ || n_ineq_ == 0) &&
                        d.size() == n_ineq_;
  if (!sizes_ok) return InvalidResult(x);
  if (n_eq_ > 0 && (!AllFinite(A) || !AllFinite(b))) return InvalidResult(x);

  // H = L L', then the unconstrained minimizer x0 = -H^-1 g and its slacks s = C x0 - d.
  if (!Factorize(H, g)) return InvalidResult(x);
  j_formed_ = false;
  SolveWithLTranspose(x0_.data());
  if (!AllFinite(x0_)) return InvalidResult(x);
  if (n_ineq_ > 0) {
    s_.noalias() = C * x0_;
    s_ -= d;
    if (!AllFinite(s_)) return InvalidResult(x);
  }

  // x0 meeting every inequality, with no equalities, is the optimum: the commonest case of
  // a contact QP, answered without the active-set machinery.
  Result result;
  if (n_eq_ == 0 && (n_ineq_ == 0 || s_.minCoeff() >= -opts_.feasibility_tol)) {
    q_ = 0;
    x_ = x0_;
    *x = x0_;
    ineq_multipliers_.setZero();
    active_ineq_count_ = 0;
    warm_count_ = 0;
    result.status = Status::kSolved;
    result.objective = 0.5 * g.dot(x0_);
    return result;
  }

  // a warm attempt first if one is possible, then a cold one if that did not succeed.
  const bool warm = opts_.warm_start && warm_count_ > 0;
  Status status = Run(A, b, C, d, warm, &result.iterations);
  if (status == Status::kSolved && !Satisfies(A, b, C, d)) status = Status::kNumericalFailure;
  if (warm && status != Status::kSolved) {
    status = Run(A, b, C, d, false, &result.iterations);
    if (status == Status::kSolved && !Satisfies(A, b, C, d)) status = Status::kNumericalFailure;
  }
  result.status = status;

  // outputs: x (finite by construction; zeros otherwise), multipliers, active set.
  if (!AllFinite(x_)) x_.setZero();
  *x = x_;
  eq_multipliers_.setZero();
  ineq_multipliers_.setZero();
  active_ineq_count_ = 0;
  for (int j = 0; j < q_; ++j) {
    const int id = active_[j];
    if (id < n_eq_) {
      eq_multipliers_[id] = u_[j];
    } else {
      ineq_multipliers_[id - n_eq_] = std::max(u_[j], 0.0);
      active_ineq_[active_ineq_count_++] = id - n_eq_;
    }
  }
  result.active_count = active_ineq_count_;

  // objective 0.5 x'Hx + g'x. At a solution H x + g = N u and N'x equals the active
  // right-hand sides t, so it is 0.5 (u't + g'x) without the O(n^2) product.
  if (status == Status::kSolved) {
    double ut = 0.0;
    for (int j = 0; j < q_; ++j) {
      const int id = active_[j];
      ut += u_[j] * (id < n_eq_ ? b[id] : d[id - n_eq_]);
    }
    result.objective = 0.5 * (ut + g.dot(x_));
  } else {
    hx_.noalias() = H.selfadjointView<Eigen::Lower>() * x_;
    result.objective = 0.5 * x_.dot(hx_) + g.dot(x_);
  }

  // the active set to warm start from next time.
  if (status == Status::kSolved) {
    warm_set_.head(active_ineq_count_) = active_ineq_.head(active_ineq_count_);
    warm_count_ = active_ineq_count_;
  } else {
    warm_count_ = 0;
  }
  return result;
}

bool DenseQpSolver::Satisfies(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                              const Eigen::MatrixXd& C, const Eigen::VectorXd& d) {
  // every row, active ones included: the dual loop only ever checks the inactive ones, and
  // an active set whose factors lost accuracy can leave x off its own active rows. The
  // slacks s_ are those of x_ (the dual loop ends by computing them); a row within the
  // absolute tolerance meets the scale-aware one, so only the others need their norm.
  if (!AllFinite(x_)) return false;
  const double tol = opts_.feasibility_tol;
  double x_inf = -1.0;  // |x|_inf, once a row needs it
  for (int i = 0; i < n_eq_; ++i) {
    const double residual = A.row(i).dot(x_) - b[i];
    if (std::abs(residual) <= tol) continue;
    if (x_inf < 0.0) x_inf = x_.lpNorm<Eigen::Infinity>();
    if (std::abs(residual) > EqualityTolerance(tol, A.row(i).lpNorm<1>(), x_inf, b[i])) {
      return false;
    }
  }
  for (int i = 0; i < n_ineq_; ++i) {
    if (s_[i] >= -tol) continue;
    if (x_inf < 0.0) x_inf = x_.lpNorm<Eigen::Infinity>();
    if (s_[i] < -EqualityTolerance(tol, C.row(i).lpNorm<1>(), x_inf, d[i])) return false;
  }
  return true;
}

Result DenseQpSolver::InvalidResult(Eigen::VectorXd* x) {
  if (x != nullptr) x->setZero();
  eq_multipliers_.setZero();
  ineq_multipliers_.setZero();
  active_ineq_count_ = 0;
  q_ = 0;
  warm_count_ = 0;
  return Result{};
}

Status DenseQpSolver::Run(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                          const Eigen::MatrixXd& C, const Eigen::VectorXd& d, bool warm,
                          int* iterations) {
  const double tol = opts_.feasibility_tol;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  q_ = 0;
  x_ = x0_;
  is_active_.setZero();
  eq_skipped_.setZero();
  // s_ holds the slacks of x0 (Solve computed them) until x moves.
  bool slacks_current = true;

  // equalities enter first and stay; one dependent on earlier ones is only checked later.
  for (int i = 0; i < n_eq_; ++i) {
    LoadNormal(A, C, i);
    ProjectNormal();
    if (NormalIsDependent()) {
      eq_skipped_[i] = 1;
    } else {
      AppendActive(i);
    }
  }
  q_eq_ = q_;

  // warm start: the previous active inequalities, as long as they are independent.
  if (warm) {
    for (int k = 0; k < warm_count_; ++k) {
      const int id = n_eq_ + warm_set_[k];
      LoadNormal(A, C, id);
      ProjectNormal();
      if (!NormalIsDependent()) AppendActive(id);
    }
  }

  // x minimizes on the active set; a warm start drops negative multipliers until u >= 0,
  // which makes (x, active set) a valid starting pair of the dual method.
  if (q_ > 0) {
    SolveOnActiveSet(A, b, C, d);
    slacks_current = false;
    while (warm) {
      int k = -1;
      double most_negative = 0.0;
      for (int j = q_eq_; j < q_; ++j) {
        if (u_[j] < most_negative) {
          most_negative = u_[j];
          k = j;
        }
      }
      if (k < 0) break;
      if (*iterations >= opts_.max_iterations) return Status::kIterationLimit;
      DropActive(k, false);
      ++*iterations;
      SolveOnActiveSet(A, b, C, d);
    }
  }

  // a dependent equality must hold at x, or the equalities are inconsistent.
  if (q_eq_ < n_eq_) {
    const double x_inf = x_.lpNorm<Eigen::Infinity>();
    for (int i = 0; i < n_eq_; ++i) {
      if (!eq_skipped_[i]) continue;
      const double residual = A.row(i).dot(x_) - b[i];
      if (std::abs(residual) > EqualityTolerance(tol, A.row(i).lpNorm<1>(), x_inf, b[i])) {
        return Status::kInfeasible;
      }
    }
  }

  // dual loop: add the most violated inequality p, dropping blocking ones on the way.
  for (;;) {
    // slacks s = C x - d; p = argmin over inactive inequalities.
    int p = -1;
    double s_min = -tol;
    if (n_ineq_ > 0) {
      if (!slacks_current) {
        s_.noalias() = C * x_;
        s_ -= d;
      }
      slacks_current = false;
      for (int i = 0; i < n_ineq_; ++i) {
        if (!is_active_[i] && s_[i] < s_min) {
          s_min = s_[i];
          p = i;
        }
      }
    }
    if (p < 0) return Status::kSolved;

    const int id = n_eq_ + p;
    LoadNormal(A, C, id);
    ProjectNormal();
    u_[q_] = 0.0;
    for (;;) {
      if (*iterations >= opts_.max_iterations) return Status::kIterationLimit;

      // dual direction r = R^-1 d1.
      r_.head(q_) = d_.head(q_);
      R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(r_.head(q_));

      // partial step t1 = min u_j / r_j over active inequalities with r_j > 0.
      double t1 = kInf;
      int k = -1;
      for (int j = q_eq_; j < q_; ++j) {
        if (r_[j] > 0.0) {
          const double ratio = u_[j] / r_[j];
          if (ratio < t1) {
            t1 = ratio;
            k = j;
          }
        }
      }

      // no primal direction: a pure dual step, or infeasibility if the dual ray is unbounded.
      if (NormalIsDependent()) {
        if (k < 0) return Status::kInfeasible;
        u_.head(q_) -= t1 * r_.head(q_);
        u_[q_] += t1;
        DropActive(k, true);
        ++*iterations;
        continue;
      }

      // primal direction z = J2 J2' n_p = d_q J_q (d2 was rotated onto its first entry),
      // full step t2 = -s_p / z'n_p with z'n_p = d_q^2.
      const double dq = d_[q_];
      z_ = dq * J_.col(q_);
      const double s_p = np_.dot(x_) - d[p];
      const double t2 = std::max(-s_p / (dq * dq), 0.0);

      // x += t z, u += t [-r; 1]; add p on a full step, else drop the blocking constraint k.
      const double t = std::min(t1, t2);
      x_ += t * z_;
      u_.head(q_) -= t * r_.head(q_);
      u_[q_] += t;
      ++*iterations;
      if (t2 <= t1) {
        AppendActive(id);
        break;
      }
      DropActive(k, true);
    }
  }
}

bool DenseQpSolver::Factorize(const Eigen::MatrixXd& H, const Eigen::VectorXd& g) {
  // left-looking Cholesky on H's lower triangle, column by column: L(j.., j) = (H(j.., j) -
  // sum_{k<j} L(j, k) L(j.., k)) / L_jj, each update an axpy on contiguous storage, four
  // columns at a time so that each entry of column j is loaded and stored once per four
  // products. Row j of L, which the updates read, is also what the forward substitution
  // y_j = (-g_j - sum_{k<j} L_jk y_k) / L_jj needs, so y = L^-1 (-g) comes along.
  // Eigen's LLT does the same factorization with a dispatch per column and an L1 norm of H
  // that nothing here uses; at n = 12 to 24 that overhead costs about as much as the
  // arithmetic (shared/bench/peers, README).
  // A non-finite entry of the lower triangle reaches the pivot of its row (L_ij^2 is part of
  // L_ii^2), so the pivot test also rejects them.
  const int n = n_;
  if (n == 0) return true;
  double max_diagonal = 0.0;
  for (int j = 0; j < n; ++j) max_diagonal = std::max(max_diagonal, H(j, j));
  const double min_pivot = kMinPivotRatio * max_diagonal;
  double* L = L_.data();
  double* inv_diagonal = inv_diagonal_.data();
  double* y = x0_.data();
  const double* h = H.data();
  for (int j = 0; j < n; ++j) {
    double* lj = L + static_cast<std::ptrdiff_t>(j) * n;
    const double* hj = h + static_cast<std::ptrdiff_t>(j) * n;
    for (int i = j; i < n; ++i) lj[i] = hj[i];
    double yj = -g[j];
    int k = 0;
    for (; k + 4 <= j; k += 4) {
      const double* l0 = L + static_cast<std::ptrdiff_t>(k) * n;
      const double* l1 = l0 + n;
      const double* l2 = l1 + n;
      const double* l3 = l2 + n;
      const double a0 = l0[j];
      const double a1 = l1[j];
      const double a2 = l2[j];
      const double a3 = l3[j];
      yj -= (a0 * y[k] + a1 * y[k + 1]) + (a2 * y[k + 2] + a3 * y[k + 3]);
      for (int i = j; i < n; ++i) lj[i] -= (a0 * l0[i] + a1 * l1[i]) + (a2 * l2[i] + a3 * l3[i]);
    }
    for (; k < j; ++k) {
      const double* lk = L + static_cast<std::ptrdiff_t>(k) * n;
      const double a = lk[j];
      yj -= a * y[k];
      for (int i = j; i < n; ++i) lj[i] -= a * lk[i];
    }
    const double pivot = lj[j];
    if (!(pivot > min_pivot) || !std::isfinite(pivot)) return false;
    const double l_jj = std::sqrt(pivot);
    const double inv = 1.0 / l_jj;
    lj[j] = l_jj;
    inv_diagonal[j] = inv;
    y[j] = yj * inv;
    for (int i = j + 1; i < n; ++i) lj[i] *= inv;
  }
  return true;
}

void DenseQpSolver::SolveWithLTranspose(double* y) const {
  // L' x = y by rows of L' (dot products on contiguous storage, two partial sums to shorten
  // the chain of dependent additions), in place.
  const double* L = L_.data();
  const double* inv = inv_diagonal_.data();
  for (int j = n_ - 1; j >= 0; --j) {
    const double* lj = L + static_cast<std::ptrdiff_t>(j) * n_;
    double even = 0.0;
    double odd = 0.0;
    int i = j + 1;
    for (; i + 1 < n_; i += 2) {
      even += lj[i] * y[i];
      odd += lj[i + 1] * y[i + 1];
    }
    if (i < n_) even += lj[i] * y[i];
    y[j] = (y[j] - (even + odd)) * inv[j];
  }
}

void DenseQpSolver::FormJ() {
  // J = L^-T is upper triangular; from L' J = I, column j is
  // J(0..j, j) = (e_j - sum_{k<j} L_jk J(0..k, k)) / L_jj, built with axpy on earlier columns,
  // four at a time where their lengths overlap (as in Factorize).
  const int n = n_;
  const double* L = L_.data();
  const double* inv_diagonal = inv_diagonal_.data();
  double* J = J_.data();
  for (int j = 0; j < n; ++j) {
    double* y = J + static_cast<std::ptrdiff_t>(j) * n;
    std::fill(y, y + n, 0.0);
    const double inv = inv_diagonal[j];
    const double* row_j = L + j;  // L(j, k) = row_j[k n]
    int k = 0;
    for (; k + 4 <= j; k += 4) {
      const double* c0 = J + static_cast<std::ptrdiff_t>(k) * n;
      const double* c1 = c0 + n;
      const double* c2 = c1 + n;
      const double* c3 = c2 + n;
      const double a0 = -row_j[static_cast<std::ptrdiff_t>(k) * n] * inv;
      const double a1 = -row_j[static_cast<std::ptrdiff_t>(k + 1) * n] * inv;
      const double a2 = -row_j[static_cast<std::ptrdiff_t>(k + 2) * n] * inv;
      const double a3 = -row_j[static_cast<std::ptrdiff_t>(k + 3) * n] * inv;
      // column k + l has k + l + 1 entries
      for (int i = 0; i <= k; ++i) y[i] += (a0 * c0[i] + a1 * c1[i]) + (a2 * c2[i] + a3 * c3[i]);
      y[k + 1] += a1 * c1[k + 1] + (a2 * c2[k + 1] + a3 * c3[k + 1]);
      y[k + 2] += a2 * c2[k + 2] + a3 * c3[k + 2];
      y[k + 3] += a3 * c3[k + 3];
    }
    for (; k < j; ++k) {
      const double a = -row_j[static_cast<std::ptrdiff_t>(k) * n] * inv;
      const double* c = J + static_cast<std::ptrdiff_t>(k) * n;
      for (int i = 0; i <= k; ++i) y[i] += a * c[i];
    }
    y[j] = inv;
  }
  j_formed_ = true;
}

void DenseQpSolver::LoadNormal(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, int id) {
  // the normal, and the positions of its nonzeros (contact constraints touch few variables).
  if (id < n_eq_) {
    np_ = A.row(id).transpose();
  } else {
    np_ = C.row(id - n_eq_).transpose();
  }
  nnz_ = 0;
  for (int i = 0; i < n_; ++i) {
    if (np_[i] != 0.0) nonzeros_[nnz_++] = i;
  }
}

void DenseQpSolver::ProjectNormal() {
  // d = J' n_p, gathering only the nonzeros of n_p when it is sparse.
  if (!j_formed_) FormJ();
  if (nnz_ * kSparseRatio <= n_) {
    for (int j = 0; j < n_; ++j) {
      const double* c = J_.col(j).data();
      double sum = 0.0;
      for (int k = 0; k < nnz_; ++k) sum += c[nonzeros_[k]] * np_[nonzeros_[k]];
      d_[j] = sum;
    }
  } else {
    d_.noalias() = J_.transpose() * np_;
  }
  d_norm_ = d_.norm();

  // rotate d(q+1..n) into d(q) and apply the same rotations to J's null-space columns, so
  // that z = J2 d2 = d_q J_q. The rotation merging i into i-1 maps (d_{i-1}, |d(i..n)|) to
  // (|d(i-1..n)|, 0), so all of them follow from the suffix norms without a serial chain of
  // square roots: c = d_{i-1} / |d(i-1..n)|, s = |d(i..n)| / |d(i-1..n)|.
  if (q_ + 1 >= n_) return;
  double scale = 0.0;
  for (int i = q_; i < n_; ++i) scale = std::max(scale, std::abs(d_[i]));
  if (scale == 0.0) return;
  const double inv_scale = 1.0 / scale;
  double sum = 0.0;
  for (int i = n_ - 1; i >= q_; --i) {
    const double v = d_[i] * inv_scale;
    sum += v * v;
    suffix_[i] = std::sqrt(sum) * scale;
  }
  double b = d_[n_ - 1];  // current d(i): +-|d(i..n)|
  for (int i = n_ - 1; i > q_; --i) {
    if (b != 0.0) {
      const double rho = suffix_[i - 1];
      rot_c_[i] = d_[i - 1] / rho;
      rot_s_[i] = b / rho;
      b = rho;
    } else {
      rot_c_[i] = 1.0;
      rot_s_[i] = 0.0;
      b = d_[i - 1];
    }
    d_[i] = 0.0;
  }
  d_[q_] = b;
  for (int i = n_ - 1; i > q_; --i) {
    if (rot_s_[i] != 0.0) {
      RotateColumns(J_.col(i - 1).data(), J_.col(i).data(), n_, {rot_c_[i], rot_s_[i], 0.0});
    }
  }
}

bool DenseQpSolver::NormalIsDependent() const {
  return q_ >= n_ || std::abs(d_[q_]) <= kDependenceTol * d_norm_;
}

void DenseQpSolver::AppendActive(int id) {
  // new last column of R: [d1; d_q].
  R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
  active_[q_] = id;
  if (id >= n_eq_) is_active_[id - n_eq_] = 1;
  ++q_;
}

void DenseQpSolver::DropActive(int k, bool rotate_d) {
  // remove column k of R (and entry k of the active set and of u, including the candidate's
  // multiplier at q), leaving R upper Hessenberg from column k on.
  const int id = active_[k];
  if (id >= n_eq_) is_active_[id - n_eq_] = 0;
  for (int j = k; j + 1 < q_; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    active_[j] = active_[j + 1];
  }
  for (int j = k; j < q_; ++j) u_[j] = u_[j + 1];

  // rotations on rows (j, j+1) zero the subdiagonal; J <- J G' and d <- G d keep
  // J R = H^-1 N and d = J' n_p.
  for (int j = k; j + 1 < q_; ++j) {
    const double sub = R_(j + 1, j);
    if (sub == 0.0) continue;
    const Givens G = MakeGivens(R_(j, j), sub);
    R_(j, j) = G.rho;
    R_(j + 1, j) = 0.0;
    for (int l = j + 1; l + 1 < q_; ++l) {
      const double a = R_(j, l);
      const double b = R_(j + 1, l);
      R_(j, l) = G.c * a + G.s * b;
      R_(j + 1, l) = G.c * b - G.s * a;
    }
    RotateColumns(J_.col(j).data(), J_.col(j + 1).data(), n_, G);
    if (rotate_d) {
      const double a = d_[j];
      const double b = d_[j + 1];
      d_[j] = G.c * a + G.s * b;
      d_[j + 1] = G.c * b - G.s * a;
    }
  }
  --q_;

  // the null space grew by column q: merge d(q+1) into d(q) again.
  if (rotate_d && q_ + 1 < n_ && d_[q_ + 1] != 0.0) {
    const Givens G = MakeGivens(d_[q_], d_[q_ + 1]);
    d_[q_] = G.rho;
    d_[q_ + 1] = 0.0;
    RotateColumns(J_.col(q_).data(), J_.col(q_ + 1).data(), n_, G);
  }
}

void DenseQpSolver::SolveOnActiveSet(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                     const Eigen::MatrixXd& C, const Eigen::VectorXd& d) {
  // with N = L Q [R; 0]: R' w = b_A - N' x0, x = x0 + J1 w, u = R^-1 w.
  for (int j = 0; j < q_; ++j) {
    const int id = active_[j];
    if (id < n_eq_) {
      w_[j] = b[id] - A.row(id).dot(x0_);
    } else {
      w_[j] = d[id - n_eq_] - C.row(id - n_eq_).dot(x0_);
    }
  }
  const auto R = R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>();
  R.transpose().solveInPlace(w_.head(q_));
  x_ = x0_;
  x_.noalias() += J_.leftCols(q_) * w_.head(q_);
  u_.head(q_) = w_.head(q_);
  R.solveInPlace(u_.head(q_));
}

}  // namespace poise::qp
