// DENSE_LDLT: the KKT matrix assembled densely and factored with a
// pivoted LDLᵀ (dense_ldlt.h), for small problems.

#ifndef PROXNLP_SRC_DENSE_LDLT_KKT_SOLVER_H_
#define PROXNLP_SRC_DENSE_LDLT_KKT_SOLVER_H_

#include <memory>

#include "kkt_solver.h"

namespace proxnlp::internal {

// The arguments are those of KktSolver::Create, already checked there.
std::unique_ptr<KktSolver> CreateDenseLdltKktSolver(
    const KktSolverOptions& options, const SparseMatrix& hessian,
    const SparseMatrix& jacobian);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_DENSE_LDLT_KKT_SOLVER_H_
