// proxnlp: names of the public enums, as written in the source.

#include "proxnlp/types.h"

namespace proxnlp {

// Each switch lists every enumerator without a default, so that the compiler
// warns when one is added; the final return covers values cast from integers.

const char* ToString(TerminationType type) {
  switch (type) {
    case TerminationType::CONVERGENCE:
      return "CONVERGENCE";
    case TerminationType::NO_CONVERGENCE:
      return "NO_CONVERGENCE";
    case TerminationType::INFEASIBLE:
      return "INFEASIBLE";
    case TerminationType::FAILURE:
      return "FAILURE";
    case TerminationType::USER_SUCCESS:
      return "USER_SUCCESS";
    case TerminationType::USER_FAILURE:
      return "USER_FAILURE";
  }
  return "UNKNOWN";
}

const char* ToString(HessianApproximation type) {
  switch (type) {
    case HessianApproximation::GAUSS_NEWTON:
      return "GAUSS_NEWTON";
    case HessianApproximation::EXACT:
      return "EXACT";
    case HessianApproximation::BFGS:
      return "BFGS";
  }
  return "UNKNOWN";
}

const char* ToString(LinearSolverType type) {
  switch (type) {
    case LinearSolverType::AUTO:
      return "AUTO";
    case LinearSolverType::DENSE_LDLT:
      return "DENSE_LDLT";
    case LinearSolverType::SPARSE_LDLT:
      return "SPARSE_LDLT";
    case LinearSolverType::SPARSE_CHOLESKY:
      return "SPARSE_CHOLESKY";
    case LinearSolverType::SPARSE_SCHUR:
      return "SPARSE_SCHUR";
  }
  return "UNKNOWN";
}

}  // namespace proxnlp
