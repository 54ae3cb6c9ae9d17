// Real-time re-solves (issue 21): a receding-horizon unicycle MPC in closed
// loop, and small problems against IPOPT.
//
// Part 1, the MPC (closed_loop_benchmark.h, unicycle_mpc_problem.h): for each
// linear solver, --runs closed loops of --num_ticks ticks. At every tick the
// same problem is solved cold (a simple guess), warm (the previous solution
// and multipliers, shifted), warm with another initial μ, cold on a Problem
// built for the tick, and once more right after the warm solve (0 iterations
// expected: the per-solve overhead). Per run: the median and the maximum
// over the ticks; the tables give the median over the runs of each. A
// linear solver gets --runs runs, or fewer when they exceed
// --linear_solver_budget_seconds.
//
// Part 2, small problems (small_problem_benchmark.h): HS71 and a seeded
// dense equality QP (n = 50, m = 10), each solved --repetitions times from
// a cold start by proxnlp and IPOPT in a round-robin, tolerance 1e-8,
// exact Hessians; medians per solve.
//
// Times are CPU time of the process unless --wall_clock. Usage:
//   mpc_benchmark [--runs=3] [--linear_solvers=SPARSE_CHOLESKY,DENSE_LDLT]
//                 [--repetitions=2000] [--per_tick] [--wall_clock]

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "gflags/gflags.h"
#include "mpc/closed_loop_benchmark.h"
#include "mpc/sample_statistics.h"
#include "mpc/small_problem_benchmark.h"
#include "proxnlp/proxnlp.h"

DEFINE_int32(runs, 3, "Closed-loop runs per linear solver (0: no MPC part).");
DEFINE_string(linear_solvers, "SPARSE_CHOLESKY,DENSE_LDLT",
              "Comma-separated linear solvers of the MPC part (AUTO, "
              "DENSE_LDLT, SPARSE_LDLT, SPARSE_CHOLESKY).");
DEFINE_double(linear_solver_budget_seconds, 10.0,
              "No further run of a linear solver is started after this much "
              "wall time on it (one run at least), which bounds the "
              "program's time: a DENSE_LDLT run takes several times longer "
              "than a SPARSE_CHOLESKY run.");
DEFINE_int32(num_ticks, 100, "Control ticks per closed loop.");
DEFINE_int32(num_intervals, 30, "Intervals of the MPC horizon.");
DEFINE_double(mpc_tolerance, 1e-6,
              "Primal and dual tolerance of the MPC solves.");
DEFINE_double(small_mu_init, 1e-4,
              "mu_init of the extra warm-start series (0: none).");
DEFINE_bool(cold_fresh, true,
            "Also solve each tick cold on a Problem built for it, with the "
            "first of --linear_solvers only (it measures what re-using a "
            "Problem saves).");
DEFINE_bool(per_tick, false,
            "Print the iterations of every tick of the first run.");
DEFINE_int32(repetitions, 2000,
             "Solves of each small problem and solver (0: no small-problem "
             "part).");
DEFINE_int32(qp_num_variables, 50, "n of the dense QP.");
DEFINE_int32(qp_num_constraints, 10, "m of the dense QP.");
DEFINE_uint32(qp_seed, 1, "Seed of the dense QP.");
DEFINE_bool(full_reports, false,
            "Print the FullReport of the last proxnlp solve of each small "
            "problem.");
DEFINE_bool(wall_clock, false, "Time with the wall clock, not CPU time.");

namespace proxnlp::benchmarks {
namespace {

bool ParseLinearSolver(const std::string& name, LinearSolverType* type) {
  for (LinearSolverType t :
       {LinearSolverType::AUTO, LinearSolverType::DENSE_LDLT,
        LinearSolverType::SPARSE_LDLT, LinearSolverType::SPARSE_CHOLESKY}) {
    if (name == ToString(t)) {
      *type = t;
      return true;
    }
  }
  return false;
}

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

// One kind of solve over the runs: medians over the runs of the per-run
// median and maximum.
struct ModeStatistics {
  double median_ms = NAN;
  double max_ms = NAN;
  double median_iterations = NAN;
  double max_iterations = NAN;
  int max_iterations_tick = -1;
  double max_factorizations = NAN;
  // Factorisations per iteration over all the solves of the first run.
  double factorizations_per_iteration = NAN;
  double summary_median_ms = NAN;
  double preprocessor_median_ms = NAN;
  int num_not_converged = 0;
  int num_solves = 0;
};

ModeStatistics Summarise(const std::vector<const SolveSamples*>& runs) {
  std::vector<double> medians, maxima, summary, preprocessor;
  ModeStatistics stats;
  for (const SolveSamples* samples : runs) {
    if (samples->seconds.empty()) continue;
    medians.push_back(1e3 * Median(samples->seconds));
    maxima.push_back(1e3 * Max(samples->seconds));
    summary.push_back(1e3 * Median(samples->summary_seconds));
    preprocessor.push_back(1e3 * Median(samples->preprocessor_seconds));
    stats.num_not_converged += samples->num_not_converged;
    stats.num_solves += static_cast<int>(samples->seconds.size());
  }
  if (medians.empty()) return stats;
  stats.median_ms = Median(medians);
  stats.max_ms = Median(maxima);
  stats.summary_median_ms = Median(summary);
  stats.preprocessor_median_ms = Median(preprocessor);
  // Iterations do not depend on the run (the solver is deterministic); the
  // first run gives them.
  const SolveSamples& first = *runs.front();
  stats.median_iterations = Median(first.iterations);
  stats.max_iterations = Max(first.iterations);
  stats.max_factorizations = Max(first.factorizations);
  double total_factorizations = 0.0, total_iterations = 0.0;
  for (size_t i = 0; i < first.iterations.size(); ++i) {
    total_factorizations += first.factorizations[i];
    total_iterations += first.iterations[i];
  }
  if (total_iterations > 0) {
    stats.factorizations_per_iteration =
        total_factorizations / total_iterations;
  }
  for (size_t i = 0; i < first.iterations.size(); ++i) {
    if (first.iterations[i] == stats.max_iterations) {
      stats.max_iterations_tick = first.ticks[i];
      break;
    }
  }
  return stats;
}

void PrintModeRow(const char* name, const ModeStatistics& s) {
  if (s.num_solves == 0) return;
  std::printf(
      "| %s | %.3f | %.3f | %.0f | %.0f (tick %d) | %.0f | %.2f | %.3f | "
      "%.3f | %d of %d |\n",
      name, s.median_ms, s.max_ms, s.median_iterations, s.max_iterations,
      s.max_iterations_tick, s.max_factorizations,
      s.factorizations_per_iteration, s.summary_median_ms,
      s.preprocessor_median_ms,
      s.num_not_converged, s.num_solves);
}

void PrintPerTick(const ClosedLoopRun& run) {
  std::printf(
      "\nIterations per tick (first run): cold, warm, warm with mu_init = "
      "%g, zero.\n\n| tick | cold | warm | warm (small μ) | zero |\n"
      "|---:|---:|---:|---:|---:|\n",
      FLAGS_small_mu_init);
  for (size_t i = 0; i < run.cold.ticks.size(); ++i) {
    const int tick = run.cold.ticks[i];
    auto at = [tick](const SolveSamples& s) {
      for (size_t j = 0; j < s.ticks.size(); ++j) {
        if (s.ticks[j] == tick) return s.iterations[j];
      }
      return -1;
    };
    std::printf("| %d | %d | %d | %d | %d |\n", tick, run.cold.iterations[i],
                at(run.warm), at(run.warm_small_mu), at(run.zero));
  }
}

void RunMpcPart() {
  ClosedLoopOptions options;
  options.scenario.num_ticks = FLAGS_num_ticks;
  options.weights.num_intervals = FLAGS_num_intervals;
  options.solver_options.primal_tolerance = FLAGS_mpc_tolerance;
  options.solver_options.dual_tolerance = FLAGS_mpc_tolerance;
  options.wall_clock = FLAGS_wall_clock;
  options.cold_fresh = FLAGS_cold_fresh;
  options.small_mu_init = FLAGS_small_mu_init;
  {
    UnicycleMpcProblem sizes(options.scenario, options.weights);
    const int n = FLAGS_num_intervals;
    std::printf(
        "## Unicycle MPC\n\n"
        "%d intervals (dt = %.2f s), %d variables, %d constraint outputs "
        "(%d dynamics equalities, %d obstacle inequalities, %d control-change "
        "box rows) and %d parameter bounds; %d closed-loop ticks, up to %d "
        "runs per linear solver; tolerance %g, exact Hessians, %s time.\n",
        n, options.scenario.limits.time_step, 5 * n,
        sizes.problem()->NumConstraints(), 3 * n, n, 2 * n, 4 * n,
        FLAGS_num_ticks, FLAGS_runs, FLAGS_mpc_tolerance,
        FLAGS_wall_clock ? "wall" : "CPU");
  }
  const std::vector<std::string> solvers = Split(FLAGS_linear_solvers);
  for (const std::string& name : solvers) {
    options.cold_fresh = FLAGS_cold_fresh && name == solvers.front();
    LinearSolverType type;
    if (!ParseLinearSolver(name, &type)) {
      std::printf("\nunknown linear solver %s\n", name.c_str());
      continue;
    }
    options.solver_options.linear_solver_type = type;
    std::vector<ClosedLoopRun> runs;
    const double start = ClockSeconds(/*wall_clock=*/true);
    while (static_cast<int>(runs.size()) < FLAGS_runs &&
           (runs.empty() || ClockSeconds(true) - start <
                                FLAGS_linear_solver_budget_seconds)) {
      runs.push_back(RunClosedLoop(options));
    }
    auto collect = [&runs](SolveSamples ClosedLoopRun::*member) {
      std::vector<const SolveSamples*> samples;
      for (const ClosedLoopRun& run : runs) samples.push_back(&(run.*member));
      return Summarise(samples);
    };
    const ModeStatistics cold = collect(&ClosedLoopRun::cold);
    const ModeStatistics warm = collect(&ClosedLoopRun::warm);
    const ModeStatistics zero = collect(&ClosedLoopRun::zero);
    const ModeStatistics fresh = collect(&ClosedLoopRun::cold_fresh);
    const ModeStatistics small_mu = collect(&ClosedLoopRun::warm_small_mu);
    const ClosedLoopRun& first = runs.front();
    std::printf(
        "\n### %s\n\n%d run(s). Closed loop: final distance to the target %.2e m, "
        "largest violation of a warm solution %.1e, largest |u0(cold) - "
        "u0(warm)| %.1e (tick %d; %d ticks above 1e-3).\n\n"
        "| solve | median ms | max ms | median iterations | max iterations "
        "| max factorisations | factorisations per iteration | Summary "
        "total, median ms | of which preprocessor, ms | not converged |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
        name.c_str(), static_cast<int>(runs.size()), first.final_distance,
        first.max_violation,
        first.max_first_control_difference,
        first.max_first_control_difference_tick, first.num_disagreeing_ticks);
    PrintModeRow("cold", cold);
    PrintModeRow("warm", warm);
    char small_mu_name[64];
    std::snprintf(small_mu_name, sizeof(small_mu_name),
                  "warm, mu_init = %g", FLAGS_small_mu_init);
    PrintModeRow(small_mu_name, small_mu);
    PrintModeRow("cold, new Problem per tick", fresh);
    PrintModeRow("zero-iteration re-solve", zero);
    std::printf(
        "\n| ratio | value | goal (issue 21) |\n|---|---:|---|\n"
        "| warm / cold, median time | %.2f | ≤ 0.5 |\n"
        "| warm max iterations / cold max iterations | %.0f / %.0f | ≤ 1 |\n"
        "| zero-iteration / cold, median time | %.2f | ≤ 0.1 |\n",
        warm.median_ms / cold.median_ms, warm.max_iterations,
        cold.max_iterations, zero.median_ms / cold.median_ms);
    if (small_mu.num_solves > 0) {
      std::printf("| warm (mu_init = %g) / cold, median time | %.2f | |\n",
                  FLAGS_small_mu_init, small_mu.median_ms / cold.median_ms);
    }
    if (fresh.num_solves > 0) {
      std::printf("| cold on a new Problem / cold re-solve, median time | "
                  "%.2f | |\n",
                  fresh.median_ms / cold.median_ms);
    }
    if (FLAGS_per_tick) PrintPerTick(first);
    std::fflush(stdout);
  }
}

void RunSmallProblemPart() {
  SmallProblemOptions options;
  options.repetitions = FLAGS_repetitions;
  options.wall_clock = FLAGS_wall_clock;
  options.qp_num_variables = FLAGS_qp_num_variables;
  options.qp_num_constraints = FLAGS_qp_num_constraints;
  options.qp_seed = FLAGS_qp_seed;
  const std::vector<SmallProblemResult> results = RunSmallProblems(options);
  std::printf(
      "\n## Small problems, cold starts\n\n"
      "Round-robin of %d solves per problem and solver, tolerance 1e-8, "
      "exact Hessians, %s time; the dense QP has n = %d, m = %d, seed %u. "
      "f − f* and the violation are computed by the benchmark at the last "
      "solve's point.\n\n"
      "| problem | solver | µs per solve | iterations | µs per iteration "
      "| Summary total µs | evaluation µs | linear solver µs | f − f* | max "
      "violation | status | failed |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n",
      FLAGS_repetitions, FLAGS_wall_clock ? "wall" : "CPU",
      FLAGS_qp_num_variables, FLAGS_qp_num_constraints, FLAGS_qp_seed);
  for (const SmallProblemResult& r : results) {
    std::printf(
        "| %s | %s | %.1f | %d | %.1f | %.1f | %.1f | %.1f | %.1e | %.1e | %s "
        "| %d |\n",
        r.problem.c_str(), r.solver.c_str(), r.median_us, r.iterations,
        r.iterations > 0 ? r.median_us / r.iterations : NAN,
        r.summary_total_us, r.evaluation_us,
        r.linear_solver_us, r.cost_error, r.max_violation, r.status.c_str(),
        r.num_failed);
  }
  if (FLAGS_full_reports) {
    for (const SmallProblemResult& r : results) {
      if (r.full_report.empty()) continue;
      std::printf("\n%s, %s:\n\n```\n%s\n```\n", r.problem.c_str(),
                  r.solver.c_str(), r.full_report.c_str());
    }
  }
  std::printf("\n| problem | proxnlp / IPOPT, median time |\n|---|---:|\n");
  for (const SmallProblemResult& r : results) {
    if (r.solver != "proxnlp") continue;
    for (const SmallProblemResult& other : results) {
      if (other.problem == r.problem && other.solver == "IPOPT") {
        std::printf("| %s | %.2f |\n", r.problem.c_str(),
                    r.median_us / other.median_us);
      }
    }
  }
}

}  // namespace
}  // namespace proxnlp::benchmarks

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "Unicycle MPC re-solves (cold, warm, zero-iteration) and small "
      "problems (HS71, a dense QP) against IPOPT.");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  if (FLAGS_num_ticks < 2 || FLAGS_num_intervals < 2 || FLAGS_runs < 0 ||
      FLAGS_repetitions < 0 || !(FLAGS_mpc_tolerance > 0.0)) {
    std::fprintf(stderr,
                 "Need num_ticks >= 2, num_intervals >= 2, runs and "
                 "repetitions >= 0, a positive tolerance.\n");
    return 2;
  }
  if (FLAGS_runs > 0) proxnlp::benchmarks::RunMpcPart();
  if (FLAGS_repetitions > 0) proxnlp::benchmarks::RunSmallProblemPart();
  return 0;
}
