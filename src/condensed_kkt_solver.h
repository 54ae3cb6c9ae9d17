// Solves the pdAL Newton system through its condensed form
//
//   S(δ) dx = −(r_x + J_Aᵀ r_λ / μ),   S(δ) = H + δI + J_Aᵀ J_A / μ,
//   dλ = (J_A dx + r_λ) / μ,
//
// with a supernodal sparse Cholesky factorisation (CHOLMOD), as Ceres's
// SPARSE_NORMAL_CHOLESKY does for the normal equations. By Haynsworth's
// inertia theorem the KKT matrix K(δ) has the wanted inertia (n, m, 0)
// exactly when S(δ) is positive definite, so "the Cholesky factorisation
// succeeded" is the inertia test. The ordering and the symbolic factor are
// computed once, at construction, from the pattern of H + JᵀJ (all rows of
// J, so that a change of the active set never changes the pattern).
//
// S(δ) grows ill-conditioned as μ shrinks; the solution is therefore
// refined against the full K(δ), and when refinement cannot bring the
// residual below `acceptance_relative_tolerance` the step is solved by a
// full-KKT LDLᵀ instead, and so is every later step with μ no larger than
// the one that failed. That switch is automatic and counted in
// KktSolveStats::used_condensed_system. Both systems are solved by the
// driver of kkt_solver_base.h: the same checks, inertia correction and
// refinement as every solver.

#ifndef PROXNLP_SRC_CONDENSED_KKT_SOLVER_H_
#define PROXNLP_SRC_CONDENSED_KKT_SOLVER_H_

#include <memory>
#include <string>

#include "kkt_solver.h"

namespace proxnlp::internal {

// Returns nullptr (and fills `error`) when CHOLMOD's symbolic analysis
// fails or the matrices are malformed; otherwise the composite solver
// described above (options.type must be SPARSE_CHOLESKY).
std::unique_ptr<KktSolver> CreateCondensedKktSolver(
    const KktSolverOptions& options, const SparseMatrix& hessian,
    const SparseMatrix& jacobian, std::string* error);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_CONDENSED_KKT_SOLVER_H_
