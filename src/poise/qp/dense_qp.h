#pragma once

#include <Eigen/Core>
#include <memory>

namespace poise::qp {

// Outcome of a DenseQpSolver::Solve call.
enum class Status {
  kSolved,          // x is the optimum to within the tolerances
  kInfeasible,      // the constraints admit no point; x is the last (finite) iterate
  kIterationLimit,  // max_iterations add/drop steps were not enough; x is the last iterate
  kInvalidInput,    // wrong sizes, non-finite data or H not positive definite; x is zero
  kNumericalFailure,  // the active-set factors lost accuracy: the final x violates a
                      // constraint (checked on every row after each attempt); x is the
                      // last iterate
};

// Short English name of a status, e.g. "solved".
const char* ToString(Status status);

// Options of DenseQpSolver, fixed at construction.
struct SolverOptions {
  // Add/drop steps allowed per attempt (see Result::iterations).
  int max_iterations = 200;
  // An inequality counts as satisfied when C_i x - d_i >= -feasibility_tol (absolute).
  double feasibility_tol = 1e-9;
  // Start from the active set of the previous kSolved call. If that attempt does not end in
  // kSolved, the call falls back to a cold start, so the option only changes how (and how
  // fast) the optimum is reached.
  bool warm_start = false;
};

// Summary of one Solve call.
struct Result {
  Status status = Status::kInvalidInput;
  // Add/drop steps of the dual active-set loop (summed over the warm attempt and its
  // fallback). Factorizing the equalities and a warm-start active set is not counted.
  int iterations = 0;
  // Number of active inequalities at the returned x.
  int active_count = 0;
  // 0.5 x'Hx + g'x at the returned x (0 on kInvalidInput).
  double objective = 0.0;
};

// Dense dual active-set solver (Goldfarb-Idnani) for small strictly convex QPs.
//
//   minimize 0.5 x'Hx + g'x   subject to   A x = b,   C x >= d.
//
// Shapes: H n x n symmetric positive definite (only its lower triangle is read), g n,
// A n_eq x n, b n_eq, C n_ineq x n, d n_ineq. A zero-row block may have 0 columns. All
// workspace is allocated by the constructor, in two blocks; Solve never allocates (as long
// as x already has size n), never throws and never leaves a NaN in x. Movable, not
// copyable; not thread-safe: one solver per thread.
class DenseQpSolver {
 public:
  DenseQpSolver(int n, int n_eq, int n_ineq, SolverOptions opts = {});
  DenseQpSolver(DenseQpSolver&&) = default;  // the views move with the blocks they view
  DenseQpSolver(const DenseQpSolver&) = delete;
  DenseQpSolver& operator=(const DenseQpSolver&) = delete;
  DenseQpSolver& operator=(DenseQpSolver&&) = delete;

  // Solves the QP; x receives the solution (it is resized to n first if it has another size,
  // the only case in which Solve allocates). On failure x holds the last finite iterate, or
  // zeros, and the status says why.
  Result Solve(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& A,
               const Eigen::VectorXd& b, const Eigen::MatrixXd& C, const Eigen::VectorXd& d,
               Eigen::VectorXd* x);

  // Same as Solve with no equality constraints (only valid when n_eq == 0).
  Result Solve(const Eigen::MatrixXd& H, const Eigen::VectorXd& g, const Eigen::MatrixXd& C,
               const Eigen::VectorXd& d, Eigen::VectorXd* x);

  // Multipliers of the last solve, sign convention H x + g - A'lambda - C'mu = 0:
  // lambda (n_eq, any sign) and mu (n_ineq, >= 0, zero for inactive inequalities).
  Eigen::Ref<const Eigen::VectorXd> eq_multipliers() const { return eq_multipliers_; }
  Eigen::Ref<const Eigen::VectorXd> ineq_multipliers() const { return ineq_multipliers_; }

  // Indices into C of the inequalities active after the last solve (active_count entries,
  // in the order they entered the active set).
  Eigen::Ref<const Eigen::VectorXi> active_set() const {
    return active_ineq_.head(active_ineq_count_);
  }

  // Forgets the active set that a warm start would begin from.
  void ResetWarmStart() { warm_count_ = 0; }

  int n() const { return n_; }
  int n_eq() const { return n_eq_; }
  int n_ineq() const { return n_ineq_; }
  const SolverOptions& options() const { return opts_; }

 private:
  using VectorMap = Eigen::Map<Eigen::VectorXd>;
  using IndexMap = Eigen::Map<Eigen::VectorXi>;

  // sizes of the two workspace blocks, and the constructor's cursor into them
  static int DoubleCount(int n, int n_eq, int n_ineq);
  static int IntCount(int n, int n_eq, int n_ineq);
  double* TakeDoubles(int count);
  int* TakeInts(int count);

  // L_ = the Cholesky factor of H's lower triangle and x0_ = L^-1 (-g); false if H is not
  // positive definite to working precision or a pivot is not finite.
  bool Factorize(const Eigen::MatrixXd& H, const Eigen::VectorXd& g);
  // y <- L^-T y with the factor L_.
  void SolveWithLTranspose(double* y) const;
  // One attempt from the factorized H: cold when warm is false, else from warm_set_.
  // Expects s_ to hold the slacks of x0_.
  Status Run(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& C,
             const Eigen::VectorXd& d, bool warm, int* iterations);
  // J = L^-T, formed on first use.
  void FormJ();
  // Loads the normal n_p of constraint id (id < n_eq: row of A, else row id - n_eq of C).
  void LoadNormal(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, int id);
  // d = J' n_p, then Givens rotations on d(q..n) and J so that d(q+1..n) = 0.
  void ProjectNormal();
  // True if the loaded normal is (numerically) in the span of the active normals.
  bool NormalIsDependent() const;
  // Appends the projected normal to R and constraint id to the active set.
  void AppendActive(int id);
  // Removes active position k, restoring R triangular; also rotates d_ if rotate_d.
  void DropActive(int k, bool rotate_d);
  // Solves for x and the multipliers u_ on the current active set taken as equalities.
  void SolveOnActiveSet(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                        const Eigen::MatrixXd& C, const Eigen::VectorXd& d);
  // Whether x_ meets every equality and inequality to the (scale-aware) tolerance, with s_
  // the slacks of x_.
  bool Satisfies(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& C,
                 const Eigen::VectorXd& d);
  // Clears every output for a kInvalidInput return.
  Result InvalidResult(Eigen::VectorXd* x);

  int n_;
  int n_eq_;
  int n_ineq_;
  SolverOptions opts_;

  // all workspace: the views below point into these two blocks (so a new solver costs two
  // allocations, not one per vector)
  std::unique_ptr<double[]> doubles_;
  std::unique_ptr<int[]> ints_;
  double* next_double_;
  int* next_int_;

  Eigen::Map<Eigen::MatrixXd> L_;  // n x n, Cholesky factor of H in the lower triangle
  Eigen::Map<Eigen::MatrixXd> J_;  // n x n, J = L^-T Q
  Eigen::Map<Eigen::MatrixXd> R_;  // n x n, upper triangle of the leading q x q block used
  VectorMap inv_diagonal_;         // 1 / L_jj
  VectorMap x0_;                   // unconstrained minimizer -H^-1 g
  VectorMap x_;                    // current iterate
  VectorMap np_;                   // normal of the constraint being added
  VectorMap d_;                    // J' np_
  VectorMap z_;                    // primal step direction
  VectorMap r_;                    // dual step direction R^-1 d_(0..q)
  VectorMap u_;                    // multipliers of the active set, plus the candidate at q
  VectorMap w_;                    // R u on the active set
  VectorMap s_;                    // slacks C x - d
  VectorMap hx_;                   // H x for the objective
  VectorMap suffix_;               // suffix norms |d(i..n)| for the rotations
  VectorMap rot_c_;                // cosines and sines of the rotations of one add
  VectorMap rot_s_;
  VectorMap eq_multipliers_;
  VectorMap ineq_multipliers_;
  IndexMap active_;       // constraint ids of the active set (equalities first)
  IndexMap nonzeros_;     // positions of the nonzeros of np_
  IndexMap active_ineq_;  // inequality indices of the final active set
  IndexMap warm_set_;     // inequality indices to warm start from
  IndexMap is_active_;    // per inequality: 1 while in the active set
  IndexMap eq_skipped_;   // per equality: 1 if dependent on earlier ones, not in the set
  Eigen::MatrixXd empty_A_;  // 0 x n, for the overload without equalities
  Eigen::VectorXd empty_b_;
  int nnz_ = 0;          // number of nonzeros of np_
  int q_ = 0;            // size of the active set
  int q_eq_ = 0;         // leading active entries that are equalities
  double d_norm_ = 0.0;  // |d_|, unchanged by the rotations
  bool j_formed_ = false;
  int active_ineq_count_ = 0;
  int warm_count_ = 0;
};

}  // namespace poise::qp
