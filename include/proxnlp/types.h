/// \file
/// proxnlp: enums shared by the solver's options and summary.

#ifndef PROXNLP_TYPES_H_
#define PROXNLP_TYPES_H_

namespace proxnlp {

/// How a solve ended. An error (bad input, numerical breakdown) is FAILURE;
/// the other values are outcomes of a run on valid input.
enum class TerminationType {
  /// Primal and dual infeasibility below their tolerances: a KKT point.
  CONVERGENCE,
  /// Iteration or time limit reached first. The iterate may still be usable.
  NO_CONVERGENCE,
  /// The iterates converged to a stationary point of the constraint violation
  /// that is not feasible.
  INFEASIBLE,
  /// Bad input or a numerical breakdown; Summary::message says which.
  FAILURE,
  /// An IterationCallback returned SOLVER_TERMINATE_SUCCESSFULLY.
  USER_SUCCESS,
  /// An IterationCallback returned SOLVER_ABORT.
  USER_FAILURE,
};

/// The Hessian of the Lagrangian used in the Newton step.
enum class HessianApproximation {
  /// JᵀJ (with Ceres's loss-function correction) for residual blocks;
  /// objective terms and constraints contribute no curvature.
  GAUSS_NEWTON,
  /// The second-order terms of every block: ∇²g for objective terms and
  /// Σ λ_k ∇²c_k for constraint blocks, exact for SecondOrderFunctions
  /// (AutoDiffFunction, DynamicAutoDiffFunction) and by finite differences of
  /// the Jacobians for any other ceres::CostFunction; residual blocks are
  /// Gauss–Newton plus Σ ρ′ r_k ∇²r_k when they are SecondOrderFunctions
  /// (see Solver::Options::Expert::finite_difference_residual_hessians).
  EXACT,
  /// Damped BFGS model of the whole Lagrangian Hessian. Dense (n×n): meant for
  /// small problems, and only with the dense linear solver.
  BFGS,
};

/// How the Newton system is solved.
enum class LinearSolverType {
  /// DENSE_LDLT for small problems (and always with BFGS); otherwise
  /// SPARSE_SCHUR when the blocks it can eliminate hold at least 80% of the
  /// tangent dimension (bundle adjustment), SPARSE_CHOLESKY when they do not
  /// (pose graphs, trajectories).
  AUTO,
  /// Dense LDLᵀ factorisation of the KKT matrix, with 1×1 pivots chosen as
  /// Eigen::LDLT chooses them.
  DENSE_LDLT,
  /// Sparse simplicial LDLᵀ (Eigen) of the KKT matrix, with a fill-reducing
  /// ordering computed once per solve.
  SPARSE_LDLT,
  /// Supernodal sparse Cholesky (CHOLMOD, as Ceres's SPARSE_NORMAL_CHOLESKY)
  /// of the condensed system H + δI + J_Aᵀ J_A / μ, whose positive
  /// definiteness is the inertia test. The ordering and symbolic
  /// factorisation are computed once per solve. When μ is so small that the
  /// condensed solution cannot be refined to full accuracy, or the condensed
  /// matrix is nearly singular with constraints active (then only the full
  /// system tells whether H lacks curvature), the step, and every later step
  /// at that μ or below, is solved by SPARSE_LDLT of the full KKT matrix
  /// instead; Summary counts both kinds of solve.
  SPARSE_CHOLESKY,
  /// The condensed system of SPARSE_CHOLESKY solved by Schur-complement
  /// elimination, as Ceres's SPARSE_SCHUR solves bundle adjustment: the
  /// parameter blocks that share no residual block, constraint block or
  /// objective term with each other (the points; a constraint on a single
  /// point keeps it in the group) are found automatically and eliminated by
  /// the inverses of their small diagonal blocks, and the reduced system of
  /// the other blocks (the cameras) is factored by CHOLMOD. The inertia
  /// test, refinement and the fallback on SPARSE_LDLT are SPARSE_CHOLESKY's.
  SPARSE_SCHUR,
};

/// The enumerator's name, e.g. "CONVERGENCE"; "UNKNOWN" for a value
/// outside the enumeration.
const char* ToString(TerminationType type);
/// The enumerator's name, e.g. "EXACT".
const char* ToString(HessianApproximation type);
/// The enumerator's name, e.g. "SPARSE_LDLT".
const char* ToString(LinearSolverType type);

}  // namespace proxnlp

#endif  // PROXNLP_TYPES_H_
