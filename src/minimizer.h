// The ProxNLP primal-dual augmented Lagrangian minimizer: Newton steps on
// the pdAL merit function with a line search, inside a BCL outer loop that
// updates the penalty μ, the multiplier estimate λ_e and the subproblem
// tolerances (docs/algorithm.md, "The loop").

#ifndef PROXNLP_SRC_MINIMIZER_H_
#define PROXNLP_SRC_MINIMIZER_H_

#include "Eigen/Core"
#include "evaluator.h"
#include "kkt_solver.h"
#include "minimizer_options.h"
#include "nlp_scaling.h"
#include "program.h"
#include "proxnlp/solver.h"

namespace proxnlp::internal {

struct MinimizerResult {
  // The last iterate (ambient) and its certifying multipliers in the
  // user's units (one per constraint row).
  Eigen::VectorXd x;
  Eigen::VectorXd multipliers;
};

// Runs the minimizer from x0 (ambient, inside the box of hard bounds) and
// the scaled problem's multipliers lambda0, with the evaluator applying
// `scaling` and `kkt` created for the evaluator's patterns. Writes the
// minimizer's part of `summary` (termination, final values, iterations,
// counts). With `start_evaluated` the evaluator already holds its
// evaluation at (x0, lambda0).
void Minimize(const MinimizerOptions& options, const Program& program,
              Evaluator* evaluator, KktSolver* kkt, const NlpScaling& scaling,
              const Eigen::VectorXd& x0, const Eigen::VectorXd& lambda0,
              bool start_evaluated, double start_time_in_seconds,
              Solver::Summary* summary, MinimizerResult* result);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_MINIMIZER_H_
