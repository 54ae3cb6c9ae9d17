// The preprocessor: turns (Solver::Options, Problem) into what the
// minimizer runs on, once per Solve. It validates both, resolves AUTO,
// builds the Program, the evaluator and the KKT solver, decides the NLP
// scaling at the starting point, and translates Solver::Options into the
// minimizer's option structs; nothing after it reads Solver::Options.

#ifndef PROXNLP_SRC_PREPROCESSOR_H_
#define PROXNLP_SRC_PREPROCESSOR_H_

#include <memory>
#include <string>

#include "Eigen/Core"
#include "minimizer_options.h"
#include "nlp_scaling.h"
#include "program.h"
#include "solve_structure.h"
#include "proxnlp/problem.h"
#include "proxnlp/solver.h"

namespace proxnlp::internal {

// Everything the minimizer needs.
struct PreprocessedProblem {
  // The program, evaluator and KKT solver: built for this solve, or kept
  // by the Problem from the last one of the same structure. Owned by the
  // Problem (ProblemImpl::solve_structure).
  SolveStructure* structure = nullptr;
  // The structure came from an earlier solve.
  bool structure_reused = false;
  MinimizerOptions options;
  LinearSolverType linear_solver_type = LinearSolverType::AUTO;
  NlpScaling scaling;
  // The user's parameter values as given (ambient), restored when the solve
  // leaves no usable solution after writing iterates into them.
  Eigen::VectorXd user_state;
  // The starting point, inside the parameter bounds, and the scaled
  // problem's starting multipliers (hard-bound rows 0).
  Eigen::VectorXd x0;
  Eigen::VectorXd lambda0;
  // lambda0 is not all zero: the outer loop starts at the warm start's μ.
  bool warm_start = false;
  // The evaluator holds its evaluation at (x0, lambda0), made to decide the
  // scaling, which changed nothing: the minimizer need not evaluate there
  // again (a user function is called as often as it needs to be).
  bool start_evaluated = false;
};

// The minimizer's options for `program` (hard bounds, AUTO and the scaled
// dual tolerance resolved by the caller's `scaling`).
MinimizerOptions TranslateMinimizerOptions(const Solver::Options& options,
                                           const NlpScaling& scaling);

// The linear solver AUTO stands for on `program`.
LinearSolverType ResolveLinearSolverType(const Solver::Options& options,
                                         const Program& program);

// Fills `preprocessed`; the problem counts and the solver choices go into
// `summary` as soon as they are known. The structure is reused from the
// problem's last solve when it serves (SolveStructure::Serves, with the
// same evaluator and KKT solver options), and otherwise built and kept by
// the problem. False, with the Summary's message in `error`, for invalid
// input or when the starting point does not evaluate.
bool Preprocess(const Solver::Options& options, Problem* problem,
                PreprocessedProblem* preprocessed, Solver::Summary* summary,
                std::string* error);

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_PREPROCESSOR_H_
