#include "proxnlp/solver.h"

#include <chrono>

#include "evaluator.h"
#include "minimizer.h"
#include "problem_impl.h"
#include "program.h"

namespace proxnlp {
namespace {

double Now() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void FillProblemCounts(const internal::Program& program,
                       Solver::Summary* summary) {
  summary->num_parameter_blocks = static_cast<int>(program.variables.size());
  summary->num_parameters = program.num_ambient;
  summary->num_effective_parameters = program.num_tangent;
  summary->num_residual_blocks =
      static_cast<int>(program.residual_blocks.size());
  summary->num_residuals = program.num_residuals;
  summary->num_objective_terms =
      static_cast<int>(program.objective_terms.size());
  summary->num_constraint_blocks = program.num_user_constraint_blocks;
  summary->num_constraints = program.num_constraints;
  summary->num_equality_constraints = program.num_equality_constraints;
  summary->num_inequality_constraints = program.num_inequality_constraints;
  summary->num_bound_constraints = program.num_bound_constraints;
}

}  // namespace

void Solve(const Solver::Options& options, Problem* problem,
           Solver::Summary* summary) {
  if (summary == nullptr) return;
  const double start = Now();
  *summary = Solver::Summary();
  summary->hessian_approximation = options.hessian_approximation;
  summary->linear_solver_type_given = options.linear_solver_type;
  summary->num_threads_given = options.num_threads;
  auto fail = [&](const std::string& message) {
    summary->termination_type = TerminationType::FAILURE;
    summary->message = message;
    summary->total_time_in_seconds = Now() - start;
  };
  if (problem == nullptr) return fail("Problem is null.");
  std::string error;
  if (!options.IsValid(&error)) return fail("Invalid options: " + error);
  if (!problem->IsValid(&error)) return fail("Invalid problem: " + error);

  internal::Program program;
  if (!internal::BuildProgram(problem, &program, &error)) {
    return fail("Invalid problem: " + error);
  }
  FillProblemCounts(program, summary);

  LinearSolverType solver_type = options.linear_solver_type;
  const bool quasi_newton =
      options.hessian_approximation == HessianApproximation::BFGS;
  if (solver_type == LinearSolverType::AUTO) {
    solver_type =
        (quasi_newton || program.num_tangent + program.num_constraints <=
                             options.expert.max_dense_kkt_size)
            ? LinearSolverType::DENSE_LDLT
            : LinearSolverType::SPARSE_CHOLESKY;
  }
  summary->linear_solver_type_used = solver_type;
  summary->num_threads_used = options.num_threads;

  internal::EvaluatorOptions evaluator_options;
  evaluator_options.hessian_approximation = options.hessian_approximation;
  evaluator_options.num_threads = options.num_threads;
  evaluator_options.dense_hessian = quasi_newton;
  internal::Evaluator evaluator(program, evaluator_options);

  Eigen::VectorXd x0(program.num_ambient);
  internal::GatherState(program, x0.data());
  Eigen::VectorXd lambda0 = Eigen::VectorXd::Zero(program.num_constraints);
  for (const internal::FunctionBlock& block : program.constraint_blocks) {
    if (block.source == nullptr) continue;
    const std::vector<double>& multipliers = block.source->multipliers();
    for (int k = 0; k < block.num_rows; ++k) {
      lambda0[block.row_offset + k] = multipliers[k];
    }
  }
  const double minimizer_start = Now();
  summary->preprocessor_time_in_seconds = minimizer_start - start;

  internal::MinimizerResult result;
  internal::Minimize(options, solver_type, program, &evaluator, x0, lambda0,
                     start, summary, &result);
  summary->minimizer_time_in_seconds = Now() - minimizer_start;
  summary->evaluation_time_in_seconds = evaluator.time_in_seconds();

  if (summary->IsSolutionUsable() && result.x.size() == x0.size()) {
    internal::ScatterState(program, result.x.data());
    for (const internal::FunctionBlock& block : program.constraint_blocks) {
      if (block.source == nullptr) continue;
      std::vector<double>& multipliers = block.source->multipliers();
      for (int k = 0; k < block.num_rows; ++k) {
        multipliers[k] = result.multipliers[block.row_offset + k];
      }
    }
  }
  summary->total_time_in_seconds = Now() - start;
}

}  // namespace proxnlp
