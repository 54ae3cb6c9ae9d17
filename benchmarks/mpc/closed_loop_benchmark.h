// One run of the unicycle MPC in closed loop, with every tick's problem
// solved in several ways so that they are compared on the same data:
//
// - warm: the controller itself. The previous solution and multipliers,
//   shifted by one step (UnicycleMpcProblem::ShiftWarmStart), on the same
//   Problem; its first control drives the plant. Tick 0 has no previous
//   solution and is not counted.
// - zero: Solve called again on the warm Problem right after it converged,
//   which should take 0 iterations: the per-solve overhead.
// - cold: a second Problem, reset at every tick to the simple guess
//   (UnicycleMpcProblem::ColdStart).
// - cold_fresh (optional): a Problem built for the tick and solved cold
//   once; only its Solve is timed. It measures what re-using a Problem
//   saves, which does not depend much on the linear solver.
// - warm_small_mu (optional): warm starts as above, on a third Problem
//   following its own solutions, with another initial penalty μ.
#ifndef PROXNLP_BENCHMARKS_MPC_CLOSED_LOOP_BENCHMARK_H_
#define PROXNLP_BENCHMARKS_MPC_CLOSED_LOOP_BENCHMARK_H_

#include <vector>

#include "mpc/unicycle_model.h"
#include "mpc/unicycle_mpc_problem.h"
#include "proxnlp/proxnlp.h"

namespace proxnlp::benchmarks {

struct ClosedLoopOptions {
  UnicycleScenario scenario;
  UnicycleMpcWeights weights;
  // Used by every solve (warm_small_mu changes mu_init only).
  Solver::Options solver_options;
  bool wall_clock = false;
  bool cold_fresh = true;
  // 0: no warm_small_mu solves.
  double small_mu_init = 0.0;
};

// The solves of one kind, one entry per tick that has it.
struct SolveSamples {
  std::vector<double> seconds;
  std::vector<int> iterations;
  // Summary::num_factorizations (inertia corrections included).
  std::vector<int> factorizations;
  // The solver's own accounting: Summary::total_time_in_seconds and
  // Summary::preprocessor_time_in_seconds.
  std::vector<double> summary_seconds;
  std::vector<double> preprocessor_seconds;
  std::vector<int> ticks;
  int num_not_converged = 0;
};

struct ClosedLoopRun {
  SolveSamples warm;
  SolveSamples zero;
  SolveSamples cold;
  SolveSamples cold_fresh;
  SolveSamples warm_small_mu;
  // Largest |u₀(cold) − u₀(warm)| over the ticks: the two should find the
  // same solution, up to the tolerance.
  double max_first_control_difference = 0.0;
  int max_first_control_difference_tick = -1;
  // Ticks at which it exceeds 1e-3 (a different local solution).
  int num_disagreeing_ticks = 0;
  // Largest constraint violation of a warm solution (model, in double).
  double max_violation = 0.0;
  // Distance of the plant to the target after the last tick.
  double final_distance = 0.0;
};

ClosedLoopRun RunClosedLoop(const ClosedLoopOptions& options);

}  // namespace proxnlp::benchmarks

#endif  // PROXNLP_BENCHMARKS_MPC_CLOSED_LOOP_BENCHMARK_H_
