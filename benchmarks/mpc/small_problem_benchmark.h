// Small problems, solved many times from a cold start by proxnlp and (when
// built with it) IPOPT in a round-robin in one process, so that both see
// the same machine state: HS71 (Tp071 of hs/hs_046_085.h) and the dense QP
// of dense_qp.h. Both solvers run with the options of the HS comparison
// (hs/proxnlp_driver.h and hs/ipopt_driver.h: exact Hessians, tolerance
// 1e-8). proxnlp keeps one Problem per problem and resets its values and
// multipliers before each solve; IPOPT keeps one IpoptApplication and gets
// a new TNLP for each solve. Only the Solve / OptimizeTNLP call is timed.
#ifndef PROXNLP_BENCHMARKS_MPC_SMALL_PROBLEM_BENCHMARK_H_
#define PROXNLP_BENCHMARKS_MPC_SMALL_PROBLEM_BENCHMARK_H_

#include <string>
#include <vector>

namespace proxnlp::benchmarks {

struct SmallProblemOptions {
  // Solves of each (problem, solver) pair.
  int repetitions = 2000;
  bool wall_clock = false;
  // The QP's size and seed.
  int qp_num_variables = 50;
  int qp_num_constraints = 10;
  unsigned qp_seed = 1;
};

struct SmallProblemResult {
  std::string problem;
  std::string solver;
  int num_solves = 0;
  double median_us = 0.0;
  // Of the last solve (every solve starts from the same point).
  int iterations = 0;
  std::string status;
  // Solves that did not end in the solver's success status.
  int num_failed = 0;
  // At the last solve's point: the objective minus the known optimum, and
  // the largest constraint violation, both computed by the benchmark.
  double cost_error = 0.0;
  double max_violation = 0.0;
  // proxnlp only (NaN for IPOPT): medians of the Summary's evaluation,
  // linear-solver and total times.
  double evaluation_us = 0.0;
  double linear_solver_us = 0.0;
  double summary_total_us = 0.0;
  // proxnlp only: the last solve's Summary::FullReport().
  std::string full_report;
};

std::vector<SmallProblemResult> RunSmallProblems(
    const SmallProblemOptions& options);

}  // namespace proxnlp::benchmarks

#endif  // PROXNLP_BENCHMARKS_MPC_SMALL_PROBLEM_BENCHMARK_H_
