#include "common/timed_solve.h"

namespace proxnlp::benchmarks {

double SecondsSince(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin)
      .count();
}

void TimedSolve(const Solver::Options& options, Problem* problem,
                Solver::Summary* summary, SolveRecord* record) {
  const auto begin = std::chrono::steady_clock::now();
  Solve(options, problem, summary);
  record->wall_time_in_seconds = SecondsSince(begin);
  record->final_cost = summary->final_cost;
  record->num_iterations = summary->num_iterations;
  record->converged =
      summary->termination_type == TerminationType::CONVERGENCE;
  record->evaluation_time_in_seconds = summary->evaluation_time_in_seconds;
  record->linear_solver_time_in_seconds =
      summary->linear_solver_time_in_seconds;
  record->num_factorizations = summary->num_factorizations;
}

void TimedSolve(const ceres::Solver::Options& options, ceres::Problem* problem,
                ceres::Solver::Summary* summary, SolveRecord* record) {
  const auto begin = std::chrono::steady_clock::now();
  ceres::Solve(options, problem, summary);
  record->wall_time_in_seconds = SecondsSince(begin);
  record->final_cost = summary->final_cost;
  record->num_iterations =
      summary->num_successful_steps + summary->num_unsuccessful_steps;
  record->converged = summary->termination_type == ceres::CONVERGENCE;
  record->evaluation_time_in_seconds =
      summary->residual_evaluation_time_in_seconds +
      summary->jacobian_evaluation_time_in_seconds;
  record->linear_solver_time_in_seconds =
      summary->linear_solver_time_in_seconds;
}

}  // namespace proxnlp::benchmarks
