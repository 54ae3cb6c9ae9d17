// Trajectory-optimisation benchmark: the double-pendulum swing-up by
// multiple shooting (trajectory/swing_up_problem.h) for N = 100, 1000 and
// 10000 shooting intervals, solved by proxnlp and (for the smaller N) by
// IPOPT, from the same start.
//
// Hessian model: both solvers use the exact Lagrangian Hessian. The cost is
// linear least squares, so its Gauss–Newton matrix is its exact Hessian;
// the shooting defects are proxnlp::AutoDiffFunctions whose weighted
// Hessians Σ λ_k ∇²c_k (forward-over-forward automatic differentiation)
// proxnlp adds with HessianApproximation::EXACT, and the IPOPT TNLP adds
// the same matrices in eval_h (common/ipopt_least_squares.h). The torque
// limits are parameter bounds (IPOPT: variable bounds).
//
// Every solve runs in its own forked child (peak RSS per solve). Time per
// iteration is the solve's wall time divided by its iterations. With
// --tsv=FILE the rows (N, per-iteration and total times) are also written
// for docs/trajectory_time_vs_n.gnuplot.
//
// Usage:
//   trajectory_benchmark [--knots=100,1000,10000] [--ipopt_knots=100,1000]
//                        [--hessian=EXACT] [--num_threads=1] [--tsv=FILE]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "ceres/problem.h"
#include "common/forked_run.h"
#include "common/timed_solve.h"
#include "gflags/gflags.h"
#include "proxnlp/proxnlp.h"
#include "trajectory/swing_up_problem.h"
#ifdef PROXNLP_HAVE_IPOPT
#include "common/ipopt_least_squares.h"
#endif

DEFINE_string(knots, "100,1000,10000",
              "Comma-separated numbers of shooting intervals N.");
DEFINE_string(ipopt_knots, "100,1000", "The N also solved by IPOPT.");
DEFINE_string(hessian, "EXACT",
              "proxnlp HessianApproximation (EXACT or GAUSS_NEWTON); IPOPT "
              "gets the constraint curvature iff EXACT.");
DEFINE_int32(num_threads, 1, "proxnlp evaluation threads.");
DEFINE_double(time_limit, 600.0, "Time limit of each solve in seconds.");
DEFINE_int32(max_num_iterations, 1000, "Iteration limit of both solvers.");
DEFINE_double(tolerance, 1e-6,
              "proxnlp primal and dual tolerances; IPOPT tol.");
DEFINE_double(proxnlp_function_tolerance, 0.0,
              "proxnlp function_tolerance. 0, the benchmark's default: the "
              "KKT test alone, which is IPOPT's, so that both solvers stop "
              "at the same accuracy (Solver::Options' default is Ceres's "
              "1e-6, which ends a solve earlier, once the constraints are "
              "met).");
DEFINE_double(max_torque, 5.0, "Torque limit of both joints, N·m.");
DEFINE_int32(repetitions, 1,
             "Run each solve this many times and keep the fastest.");
DEFINE_string(tsv, "", "Also write the timings to this file.");
DEFINE_bool(progress, false, "Print the solvers' per-iteration output.");

namespace proxnlp::benchmarks {
namespace {

std::vector<int> ParseList(const std::string& text) {
  std::vector<int> values;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    if (!part.empty()) values.push_back(std::stoi(part));
  }
  return values;
}

SwingUpOptions MakeOptions(int n) {
  SwingUpOptions options;
  options.num_intervals = n;
  options.max_torque = FLAGS_max_torque;
  return options;
}

bool ExactHessian() { return FLAGS_hessian == "EXACT"; }

void RunProxnlp(int n, SolveRecord* record) {
  SwingUpProblem swing_up(MakeOptions(n));
  ceres::Problem objective;
  swing_up.AddCost(&objective);
  Problem problem(&objective);
  for (int k = 0; k < n; ++k) {
    problem.AddEqualityConstraintBlock(swing_up.NewDefect(),
                                       swing_up.DefectBlocks(k));
  }
  Solver::Options options;
  options.hessian_approximation = ExactHessian()
                                      ? HessianApproximation::EXACT
                                      : HessianApproximation::GAUSS_NEWTON;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.max_solver_time_in_seconds = FLAGS_time_limit;
  options.primal_tolerance = FLAGS_tolerance;
  options.dual_tolerance = FLAGS_tolerance;
  options.function_tolerance = FLAGS_proxnlp_function_tolerance;
  options.num_threads = FLAGS_num_threads;
  options.minimizer_progress_to_stdout = FLAGS_progress;
  Solver::Summary summary;
  TimedSolve(options, &problem, &summary, record);
  record->max_violation = swing_up.MaxViolation();
  char status[64];
  std::snprintf(status, sizeof(status), "%s/%s, end err %.1e",
                ToString(summary.termination_type),
                ToString(summary.linear_solver_type_used),
                swing_up.TerminalError());
  SetStatus(status, record);
  if (FLAGS_progress) std::printf("%s\n", summary.FullReport().c_str());
}

#ifdef PROXNLP_HAVE_IPOPT
void RunIpopt(int n, SolveRecord* record) {
  SwingUpProblem swing_up(MakeOptions(n));
  ceres::Problem objective;
  swing_up.AddCost(&objective);
  std::vector<std::unique_ptr<ceres::CostFunction>> defects;
  std::vector<IpoptConstraint> constraints;
  for (int k = 0; k < n; ++k) {
    defects.emplace_back(swing_up.NewDefect());
    constraints.push_back({defects.back().get(), swing_up.DefectBlocks(k),
                           std::vector<double>(4, 0.0),
                           std::vector<double>(4, 0.0)});
  }
  IpoptRunOptions options;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.tolerance = FLAGS_tolerance;
  options.max_cpu_time_in_seconds = FLAGS_time_limit;
  options.max_wall_time_in_seconds = FLAGS_time_limit;
  options.constraint_curvature = ExactHessian();
  options.print_level = FLAGS_progress ? 5 : 0;
  IpoptRunSummary summary;
  std::string error;
  const auto begin = std::chrono::steady_clock::now();
  if (!SolveWithIpopt(options, &objective, constraints, &summary, &error)) {
    SetStatus("error: " + error, record);
    return;
  }
  record->wall_time_in_seconds = SecondsSince(begin);
  record->final_cost = summary.final_cost;
  record->num_iterations = summary.num_iterations;
  record->converged = summary.converged;
  record->max_violation = swing_up.MaxViolation();
  record->evaluation_time_in_seconds = summary.evaluation_time_in_seconds;
  char status[64];
  std::snprintf(status, sizeof(status), "%s, end err %.1e",
                summary.status.c_str(), swing_up.TerminalError());
  SetStatus(status, record);
}
#endif

SolveRecord RunRepeated(const std::function<void(SolveRecord*)>& solve) {
  const double kill_after = 3.0 * FLAGS_time_limit + 120.0;
  SolveRecord best = RunForked(solve, kill_after);
  for (int k = 1; k < FLAGS_repetitions && best.child_ok; ++k) {
    const SolveRecord record = RunForked(solve, kill_after);
    if (record.child_ok &&
        record.wall_time_in_seconds < best.wall_time_in_seconds) {
      best = record;
    }
  }
  return best;
}

double PerIteration(const SolveRecord& r) {
  return r.child_ok && r.num_iterations > 0
             ? r.wall_time_in_seconds / r.num_iterations
             : NAN;
}

void PrintRow(int n, const char* solver, const SolveRecord& r) {
  if (!r.child_ok) {
    std::printf("| %d | %s | %s | | | | | | | | |\n", n, solver, r.status);
    return;
  }
  char factorizations[64] = "";
  if (r.num_factorizations > 0) {
    std::snprintf(factorizations, sizeof(factorizations), "%d, %.2f ms each",
                  r.num_factorizations,
                  1e3 * r.linear_solver_time_in_seconds / r.num_factorizations);
  }
  std::printf(
      "| %d | %s | %d | %.3f | %.2f | %.1f | %s | %.10e | %.1e | %.1f | %s "
      "|\n",
      n, solver, r.num_iterations, r.wall_time_in_seconds,
      1e3 * PerIteration(r),
      r.evaluation_time_in_seconds >= 0.0
          ? 1e3 * r.evaluation_time_in_seconds / r.num_iterations
          : NAN,
      factorizations, r.final_cost, r.max_violation, r.peak_rss_in_mib,
      r.status);
  std::fflush(stdout);
}

}  // namespace
}  // namespace proxnlp::benchmarks

int main(int argc, char** argv) {
  using namespace proxnlp::benchmarks;
  gflags::SetUsageMessage(
      "Double-pendulum swing-up by multiple shooting: proxnlp vs IPOPT.");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  if (FLAGS_hessian != "EXACT" && FLAGS_hessian != "GAUSS_NEWTON") {
    std::fprintf(stderr, "--hessian must be EXACT or GAUSS_NEWTON\n");
    return 2;
  }
  const std::vector<int> knots = ParseList(FLAGS_knots);
  const std::vector<int> ipopt_knots = ParseList(FLAGS_ipopt_knots);
  const DoublePendulumParameters pendulum;
  std::printf(
      "\nDouble-pendulum swing-up: m1 = m2 = %.2f kg, l1 = l2 = %.2f m, "
      "dt = %.3f s (RK4), |tau| <= %.2f N·m, Hessian %s, %d thread(s).\n"
      "N shooting intervals: 6N variables, 4N equality constraints, 4N "
      "bounds. Time per iteration = wall time / iterations.\n\n",
      pendulum.mass1, pendulum.length1, pendulum.time_step, FLAGS_max_torque,
      FLAGS_hessian.c_str(), FLAGS_num_threads);
  std::printf(
      "| N | solver | iterations | total s | ms / iteration | evaluation ms "
      "/ iteration | factorisations | final cost | max violation | peak MiB "
      "| status |\n"
      "|---:|---|---:|---:|---:|---:|---|---:|---:|---:|---|\n");
  std::ofstream tsv;
  if (!FLAGS_tsv.empty()) {
    tsv.open(FLAGS_tsv);
    tsv << "# N\tproxnlp_s_per_iteration\tproxnlp_total_s\t"
           "ipopt_s_per_iteration\tipopt_total_s\n";
  }
  for (int n : knots) {
    const SolveRecord proxnlp_record =
        RunRepeated([n](SolveRecord* r) { RunProxnlp(n, r); });
    PrintRow(n, "proxnlp", proxnlp_record);
    SolveRecord ipopt_record;
#ifdef PROXNLP_HAVE_IPOPT
    if (std::find(ipopt_knots.begin(), ipopt_knots.end(), n) !=
        ipopt_knots.end()) {
      ipopt_record = RunRepeated([n](SolveRecord* r) { RunIpopt(n, r); });
      PrintRow(n, "IPOPT", ipopt_record);
    }
#endif
    if (tsv) {
      tsv << n << "\t" << PerIteration(proxnlp_record) << "\t"
          << (proxnlp_record.child_ok ? proxnlp_record.wall_time_in_seconds
                                      : NAN)
          << "\t" << PerIteration(ipopt_record) << "\t"
          << (ipopt_record.child_ok ? ipopt_record.wall_time_in_seconds : NAN)
          << "\n";
    }
  }
  return 0;
}
