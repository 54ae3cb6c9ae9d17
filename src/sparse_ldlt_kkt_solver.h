// SPARSE_LDLT: the lower triangle of the KKT matrix assembled in a fixed
// sparse pattern and factored with a simplicial LDLᵀ in an AMD ordering.

#ifndef PROXNLP_SRC_SPARSE_LDLT_KKT_SOLVER_H_
#define PROXNLP_SRC_SPARSE_LDLT_KKT_SOLVER_H_

#include <memory>
#include <string>

#include "kkt_solver.h"

namespace proxnlp::internal {

// The arguments are those of KktSolver::Create, already checked there.
// Returns nullptr (and fills `error`) when the symbolic analysis fails.
std::unique_ptr<KktSolver> CreateSparseLdltKktSolver(
    const KktSolverOptions& options, const SparseMatrix& hessian,
    const SparseMatrix& jacobian, std::string* error);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_SPARSE_LDLT_KKT_SOLVER_H_
