// One timed solve into a SolveRecord, for proxnlp and for Ceres: the wall
// time of Solve and what its Summary says of the cost, the iterations,
// convergence and where the time went. Each benchmark adds its own status
// and violation.

#ifndef PROXNLP_BENCHMARKS_COMMON_TIMED_SOLVE_H_
#define PROXNLP_BENCHMARKS_COMMON_TIMED_SOLVE_H_

#include <chrono>

#include "ceres/ceres.h"
#include "common/forked_run.h"
#include "proxnlp/proxnlp.h"

namespace proxnlp::benchmarks {

double SecondsSince(std::chrono::steady_clock::time_point begin);

// proxnlp::Solve; converged means CONVERGENCE.
void TimedSolve(const Solver::Options& options, Problem* problem,
                Solver::Summary* summary, SolveRecord* record);

// ceres::Solve; iterations are Ceres's successful and unsuccessful steps,
// converged means CONVERGENCE, evaluation time is residuals plus Jacobians.
void TimedSolve(const ceres::Solver::Options& options, ceres::Problem* problem,
                ceres::Solver::Summary* summary, SolveRecord* record);

}  // namespace proxnlp::benchmarks

#endif  // PROXNLP_BENCHMARKS_COMMON_TIMED_SOLVE_H_
