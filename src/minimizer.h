// The ProxNLP primal-dual augmented Lagrangian minimizer: Newton steps on
// the pdAL merit function with an Armijo line search, inside a BCL outer
// loop that updates the penalty μ, the multiplier estimate λ_e and the
// subproblem tolerances.

#ifndef PROXNLP_SRC_MINIMIZER_H_
#define PROXNLP_SRC_MINIMIZER_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "evaluator.h"
#include "program.h"
#include "proxnlp/solver.h"

namespace proxnlp::internal {

struct MinimizerResult {
  // Final primal state (ambient) and multipliers (one per constraint row).
  Eigen::VectorXd x;
  Eigen::VectorXd multipliers;
};

// Runs the minimizer from x0 (ambient) and multipliers lambda0, filling the
// termination, cost, infeasibility, iteration and timing fields of
// `summary`. `linear_solver_type` is DENSE_LDLT or SPARSE_LDLT.
void Minimize(const Solver::Options& options, LinearSolverType linear_solver_type,
              const Program& program, Evaluator* evaluator,
              const Eigen::VectorXd& x0, const Eigen::VectorXd& lambda0,
              double start_time_in_seconds, Solver::Summary* summary,
              MinimizerResult* result);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_MINIMIZER_H_
