// Double-pendulum swing-up by multiple shooting (the seed paper's second
// example): from hanging at rest to upright at rest, with a time step of
// 30 ms, torque limits, and a solve to tolerance 1e-4 in which the second
// derivatives of the dynamics are left out of the Hessian (Gauss–Newton).
//
// The model and the transcription are those of the trajectory benchmark,
// reused as they are (benchmarks/trajectory/double_pendulum.h and
// swing_up_problem.h): a fully actuated double pendulum of two point masses,
// RK4 steps, one shooting-defect equality block per interval, the torques
// boxed by parameter bounds, a quadratic cost towards upright rest. Unlike
// the benchmark, the knots start on the straight line from hanging to
// upright, not at the (feasible) hanging state.
//
// The program solves it, records the primal and dual infeasibility of every
// iteration through an IterationCallback, checks the answer independently
// (re-simulating the optimal controls from x0 in plain double, torques within
// the limits, some of them saturated) and, with --plot_dir, draws the
// trajectories and the convergence. It exits with 1 if a check fails.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "ceres/problem.h"
#include "gflags/gflags.h"
#include "plotting.h"
#include "proxnlp/proxnlp.h"
// SwingUpProblem, and through it the model of trajectory/double_pendulum.h
// (DoublePendulumStep).
#include "trajectory/swing_up_problem.h"

DEFINE_int32(num_intervals, 60,
             "Shooting intervals N (30 ms each): the horizon is N·30 ms.");
DEFINE_double(max_torque, 15.0, "Torque limit of both joints, N·m.");
DEFINE_double(dual_tolerance, 1e-4,
              "Dual tolerance of the solve (the paper's ε = 1e-4).");
DEFINE_double(primal_tolerance, 1e-8,
              "Primal tolerance of the solve: tighter than the paper's ε, so "
              "that the controls replayed open loop still swing the unstable "
              "pendulum up (see docs/example_double_pendulum.md).");
DEFINE_int32(max_num_iterations, 1000, "Iteration limit of the solve.");
DEFINE_string(hessian, "GAUSS_NEWTON",
              "GAUSS_NEWTON (the paper's choice: no second derivatives of "
              "the dynamics) or EXACT.");
DEFINE_double(terminal_tolerance, 1e-2,
              "Largest |x_N − upright| (rad, rad/s) accepted for the "
              "re-simulated trajectory.");
DEFINE_bool(hanging_start, false,
            "Start every knot hanging at rest (the trajectory benchmark's "
            "feasible start) instead of on the straight line from hanging "
            "to upright.");
DEFINE_bool(progress, false, "Print one line per iteration.");
DEFINE_string(plot_dir, "",
              "If set, write the data tables and "
              "double_pendulum_{trajectories,convergence}.png there.");

namespace {

using proxnlp::benchmarks::DoublePendulumStep;
using proxnlp::benchmarks::SwingUpOptions;
using proxnlp::benchmarks::SwingUpProblem;

// [callback]
// Keeps the convergence measures of every iteration for the plot.
class ConvergenceRecorder final : public proxnlp::IterationCallback {
 public:
  struct Row {
    int iteration;
    double primal;
    double dual;
    double mu;
  };

  proxnlp::CallbackReturnType operator()(
      const proxnlp::IterationSummary& summary) override {
    rows_.push_back({summary.iteration, summary.primal_infeasibility,
                     summary.dual_infeasibility, summary.mu});
    return ceres::SOLVER_CONTINUE;
  }

  const std::vector<Row>& rows() const { return rows_; }

 private:
  std::vector<Row> rows_;
};
// [callback]

// Plots: angles and torques over time; primal and dual infeasibility per
// iteration on a log scale.
bool WritePlots(const std::string& dir, SwingUpProblem* swing_up,
                const std::vector<std::vector<double>>& simulated,
                const ConvergenceRecorder& recorder,
                const proxnlp::Solver::Summary& summary, double dt,
                double max_torque, double primal_tolerance,
                double dual_tolerance) {
  const int n = swing_up->num_intervals();
  std::vector<std::vector<double>> trajectory;
  for (int k = 0; k <= n; ++k) {
    const double* x = swing_up->state(k);
    // The torque of the last knot repeats the last control so that the
    // step plot closes at the end of the horizon.
    const double* u = swing_up->control(std::min(k, n - 1));
    trajectory.push_back(
        {k * dt, x[0], x[1], u[0], u[1], simulated[k][0], simulated[k][1]});
  }
  std::vector<std::vector<double>> convergence;
  for (const ConvergenceRecorder::Row& row : recorder.rows()) {
    convergence.push_back(
        {static_cast<double>(row.iteration), row.primal, row.dual, row.mu});
  }
  // The solver ends on the converged iterate without calling the callbacks
  // on it; its row is in the summary, and the plot shows it.
  if (!summary.iterations.empty() &&
      (recorder.rows().empty() || recorder.rows().back().iteration <
                                      summary.iterations.back().iteration)) {
    const proxnlp::IterationSummary& last = summary.iterations.back();
    convergence.push_back({static_cast<double>(last.iteration),
                           last.primal_infeasibility, last.dual_infeasibility,
                           last.mu});
  }
  if (!proxnlp::examples::WriteTable(
          dir + "/double_pendulum_trajectory.dat",
          "t theta1 theta2 tau1 tau2 theta1_resimulated theta2_resimulated",
          trajectory) ||
      !proxnlp::examples::WriteTable(
          dir + "/double_pendulum_convergence.dat",
          "iteration primal_infeasibility dual_infeasibility mu",
          convergence)) {
    return false;
  }
  char limits[128];
  std::snprintf(limits, sizeof(limits),
                "tmax = %.17g; primal_tol = %.17g; dual_tol = %.17g\n",
                max_torque, primal_tolerance, dual_tolerance);
  const std::string trajectories_script =
      std::string(limits) +
      "set terminal pngcairo size 900,700 font ',11'\n"
      "set output 'double_pendulum_trajectories.png'\n"
      "set multiplot layout 2,1\n"
      "set grid\n"
      "set key outside right\n"
      "set ylabel 'angle (rad)'\n"
      "set ytics ('0' 0, 'π/2' pi/2, 'π' pi, '3π/2' 3*pi/2, '2π' 2*pi, "
      "'-π/2' -pi/2, '-π' -pi)\n"
      "plot 'double_pendulum_trajectory.dat' u 1:2 w l lw 2 t 'θ₁', "
      "'' u 1:3 w l lw 2 t 'θ₂', "
      "'' u 1:6 w p pt 7 ps 0.4 lc rgb 'black' t 're-simulated', "
      "'' u 1:7 w p pt 7 ps 0.4 lc rgb 'black' notitle, "
      "pi w l dt 2 lc rgb 'gray40' t 'upright'\n"
      "set ytics auto\n"
      "set xlabel 'time (s)'\n"
      "set ylabel 'torque (N·m)'\n"
      "set yrange [-1.25*tmax:1.25*tmax]\n"
      "plot 'double_pendulum_trajectory.dat' u 1:4 w steps lw 2 t 'τ₁', "
      "'' u 1:5 w steps lw 2 t 'τ₂', "
      "tmax w l dt 2 lw 2 lc rgb 'red' t '±τ_{max}', "
      "-tmax w l dt 2 lw 2 lc rgb 'red' notitle\n"
      "unset multiplot\n";
  const std::string convergence_script =
      std::string(limits) +
      "set terminal pngcairo size 900,600 font ',11'\n"
      "set output 'double_pendulum_convergence.png'\n"
      "set logscale y\n"
      "set yrange [primal_tol / 10:*]\n"
      "set format y '10^{%L}'\n"
      "set grid\n"
      "set xlabel 'Newton iteration'\n"
      "set ylabel 'infeasibility (∞-norm)'\n"
      "plot 'double_pendulum_convergence.dat' u 1:2 w l lw 2 "
      "t 'primal infeasibility', "
      "'' u 1:3 w l lw 2 t 'dual infeasibility', "
      "'' u 1:4 w l dt 3 lw 2 lc rgb 'gray40' t 'penalty μ', "
      "primal_tol w l dt 2 lc 1 t 'primal tolerance', "
      "dual_tol w l dt 2 lc 2 t 'dual tolerance'\n";
  const bool a = proxnlp::examples::RunGnuplot(
      dir, "double_pendulum_trajectories", trajectories_script);
  const bool b = proxnlp::examples::RunGnuplot(
      dir, "double_pendulum_convergence", convergence_script);
  return a && b;
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "Double-pendulum swing-up by multiple shooting, dt = 30 ms, with "
      "torque limits; prints the FullReport and checks the answer.");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  if (FLAGS_num_intervals < 2 || !(FLAGS_max_torque > 0.0) ||
      !(FLAGS_primal_tolerance > 0.0) || !(FLAGS_dual_tolerance > 0.0) ||
      (FLAGS_hessian != "GAUSS_NEWTON" && FLAGS_hessian != "EXACT")) {
    std::cerr << "Need num_intervals >= 2, positive max_torque and "
                 "tolerances, hessian GAUSS_NEWTON or EXACT.\n";
    return 2;
  }

  // [problem]
  SwingUpOptions swing_up_options;
  swing_up_options.num_intervals = FLAGS_num_intervals;
  swing_up_options.max_torque = FLAGS_max_torque;
  SwingUpProblem swing_up(swing_up_options);

  if (!FLAGS_hanging_start) {
    // Multiple shooting lets the knots start off the dynamics: on the
    // straight line from hanging to upright, at the constant speed that
    // covers it in the horizon (the torques start at 0).
    const int n = swing_up.num_intervals();
    const double speed = M_PI / (n * swing_up_options.pendulum.time_step);
    for (int k = 1; k <= n; ++k) {
      double* x = swing_up.state(k);
      x[0] = x[1] = M_PI * k / n;
      x[2] = x[3] = speed;
    }
  }
  ceres::Problem objective;
  swing_up.AddCost(&objective);  // tracking residuals, torque bounds, x0 fixed
  proxnlp::Problem problem(&objective);
  for (int k = 0; k < swing_up.num_intervals(); ++k) {
    problem.AddEqualityConstraintBlock(swing_up.NewDefect(),
                                       swing_up.DefectBlocks(k));
  }
  // [problem]

  // [solve]
  ConvergenceRecorder recorder;
  proxnlp::Solver::Options options;
  options.hessian_approximation =
      FLAGS_hessian == "EXACT" ? proxnlp::HessianApproximation::EXACT
                               : proxnlp::HessianApproximation::GAUSS_NEWTON;
  options.primal_tolerance = FLAGS_primal_tolerance;
  options.dual_tolerance = FLAGS_dual_tolerance;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.minimizer_progress_to_stdout = FLAGS_progress;
  options.callbacks.push_back(&recorder);
  proxnlp::Solver::Summary summary;
  proxnlp::Solve(options, &problem, &summary);
  // [solve]
  std::cout << summary.FullReport() << "\n";

  const int n = swing_up.num_intervals();
  const double dt = swing_up_options.pendulum.time_step;
  // [checks]
  // Independent check: the optimal controls, applied from x0 in plain double
  // arithmetic, must bring the pendulum to upright rest; no knot of the
  // solver is used beyond x0.
  std::vector<std::vector<double>> simulated(n + 1);
  simulated[0].assign(swing_up.state(0), swing_up.state(0) + 4);
  for (int k = 0; k < n; ++k) {
    simulated[k + 1].resize(4);
    DoublePendulumStep(swing_up_options.pendulum, simulated[k].data(),
                       swing_up.control(k), simulated[k + 1].data());
  }
  const std::vector<double>& x_end = simulated[n];
  const double terminal_error =
      std::max({std::abs(x_end[0] - M_PI), std::abs(x_end[1] - M_PI),
                std::abs(x_end[2]), std::abs(x_end[3])});
  double max_abs_torque = 0.0;
  int num_saturated = 0;  // knots with a torque at its limit
  for (int k = 0; k < n; ++k) {
    const double* u = swing_up.control(k);
    max_abs_torque = std::max({max_abs_torque, std::abs(u[0]), std::abs(u[1])});
    if (std::max(std::abs(u[0]), std::abs(u[1])) >=
        FLAGS_max_torque * (1.0 - 1e-3)) {
      ++num_saturated;
    }
  }
  // [checks]
  std::printf("swing-up: N = %d (%.2f s), %s Hessian, %d iterations, %.3f s\n",
              n, n * dt, FLAGS_hessian.c_str(), summary.num_iterations,
              summary.total_time_in_seconds);
  std::printf(
      "  max defect or bound violation %.2e; knot x_N is %.2e from "
      "upright\n",
      swing_up.MaxViolation(), swing_up.TerminalError());
  std::printf(
      "  re-simulated final state: (%.6f, %.6f, %.6f, %.6f), "
      "distance to upright %.2e\n",
      x_end[0], x_end[1], x_end[2], x_end[3], terminal_error);
  std::printf(
      "  max |torque| %.6f (limit %.3f), %d of %d knots saturated "
      "(%.0f ms)\n",
      max_abs_torque, FLAGS_max_torque, num_saturated, n,
      1000.0 * num_saturated * dt);

  if (!FLAGS_plot_dir.empty()) {
    WritePlots(FLAGS_plot_dir, &swing_up, simulated, recorder, summary, dt,
               FLAGS_max_torque, FLAGS_primal_tolerance, FLAGS_dual_tolerance);
  }

  bool ok = true;
  if (summary.termination_type != proxnlp::TerminationType::CONVERGENCE) {
    std::printf("FAILED: the solve did not converge (%s)\n",
                proxnlp::ToString(summary.termination_type));
    ok = false;
  }
  if (!(swing_up.MaxViolation() <= FLAGS_primal_tolerance)) {
    std::printf("FAILED: constraint violation above the tolerance\n");
    ok = false;
  }
  if (!(terminal_error <= FLAGS_terminal_tolerance)) {
    std::printf("FAILED: the re-simulated swing-up ends %.2e from upright\n",
                terminal_error);
    ok = false;
  }
  if (!(max_abs_torque <= FLAGS_max_torque + FLAGS_primal_tolerance)) {
    std::printf("FAILED: a torque exceeds its limit\n");
    ok = false;
  }
  if (num_saturated == 0) {
    std::printf("FAILED: no torque reaches its limit\n");
    ok = false;
  }
  return ok ? 0 : 1;
}
