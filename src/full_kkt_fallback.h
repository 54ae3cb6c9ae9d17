// A KKT solver that solves through a condensed form of the system (the
// condensed matrix S = H + δI + J_Aᵀ J_A / μ, factored whole or by Schur
// elimination) while that is accurate enough, and by a sparse LDLᵀ of the
// full KKT matrix at and below a μ where it was not. S(δ) ≻ 0 exactly when
// K(δ) has the wanted inertia (Haynsworth), so a condensed solve that finds
// no δ is final; one that is inaccurate (refined residual above the
// acceptance tolerance, or a nearly singular S with active rows) moves the
// solve to the full system. KktSolveStats::used_condensed_system says
// which system gave the step.

#ifndef PROXNLP_SRC_FULL_KKT_FALLBACK_H_
#define PROXNLP_SRC_FULL_KKT_FALLBACK_H_

#include <memory>

#include "kkt_solver.h"
#include "kkt_solver_base.h"

namespace proxnlp::internal {

// `condensed` must have been created for `hessian` and `jacobian`.
std::unique_ptr<KktSolver> CreateFullKktFallbackSolver(
    const KktSolverOptions& options, const SparseMatrix& hessian,
    const SparseMatrix& jacobian, std::unique_ptr<KktSolverBase> condensed);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_FULL_KKT_FALLBACK_H_
