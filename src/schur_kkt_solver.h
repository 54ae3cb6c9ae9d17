// SPARSE_SCHUR: the condensed system of condensed_kkt_solver.h,
//
//   S(δ) dx = −(r_x + J_Aᵀ r_λ / μ),   S(δ) = H + δI + J_Aᵀ J_A / μ,
//
// solved by Schur-complement elimination, as Ceres's SPARSE_SCHUR solves
// the normal equations of bundle adjustment. The columns of S split into an
// elimination group E (elimination_group.h: blocks that share no function
// block with each other, so S_EE is block diagonal) and the rest C:
//
//   R(δ) = S_CC(δ) − S_CE S_EE(δ)⁻¹ S_EC,
//
// factored by CHOLMOD, with S_EE(δ) inverted block by block through the
// Cholesky factor of each small diagonal block. S(δ) ≻ 0 exactly when every
// block of S_EE(δ) and R(δ) is positive definite, so, as for the condensed
// solver, "every factorisation succeeded" is the inertia test of K(δ).
// The group is found once, from S's pattern, at construction, with R's
// pattern and CHOLMOD's symbolic analysis of it. The solution is refined
// against the full K(δ), and the solver falls back on a sparse LDLᵀ of the
// full system exactly as SPARSE_CHOLESKY does (full_kkt_fallback.h).

#ifndef PROXNLP_SRC_SCHUR_KKT_SOLVER_H_
#define PROXNLP_SRC_SCHUR_KKT_SOLVER_H_

#include <memory>
#include <string>

#include "kkt_solver.h"

namespace proxnlp::internal {

// Returns nullptr (and fills `error`) when CHOLMOD's symbolic analysis
// fails; otherwise the solver described above (options.type must be
// SPARSE_SCHUR).
std::unique_ptr<KktSolver> CreateSchurKktSolver(const KktSolverOptions& options,
                                                const SparseMatrix& hessian,
                                                const SparseMatrix& jacobian,
                                                std::string* error);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_SCHUR_KKT_SOLVER_H_
