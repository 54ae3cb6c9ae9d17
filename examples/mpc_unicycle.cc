// Receding-horizon control of a unicycle chasing a moving target around an
// obstacle: one proxnlp::Problem, built once, re-solved at every tick of a
// closed loop from the previous solution and multipliers.
//
// At each of the 100 ticks (0.1 s each) the controller solves a 30-interval
// optimal control problem (benchmarks/mpc/unicycle_mpc_problem.h: RK2
// dynamics as equality blocks, the obstacle as inequality blocks, rate limits
// as box blocks, speed and turn-rate limits as parameter bounds), applies the
// first control to the plant (the exact unicycle flow, so the model is a
// little wrong), and shifts the solution by one step for the next tick. The
// first tick starts cold (every knot at the robot, controls 0).
//
// The program prints one line per tick and checks the closed loop: every
// solve converges, every solution satisfies its constraints, the plant never
// enters the obstacle, the applied controls respect their limits, and the
// robot ends on the target. It exits with 1 if a check fails. With
// --plot_dir it draws mpc_unicycle.png there (gnuplot).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "gflags/gflags.h"
#include "mpc/unicycle_model.h"
#include "mpc/unicycle_mpc_problem.h"
#include "plotting.h"
#include "proxnlp/proxnlp.h"

DEFINE_int32(num_ticks, 100, "Control ticks of the closed loop (0.1 s each).");
DEFINE_int32(num_intervals, 30, "Intervals of the prediction horizon.");
DEFINE_double(tolerance, 1e-6, "Primal and dual tolerance of every solve.");
DEFINE_double(target_tolerance, 0.05,
              "Largest distance (m) from the target accepted at the end.");
DEFINE_bool(quiet, false, "Do not print one line per tick.");
DEFINE_string(plot_dir, "",
              "If set, write the data tables and mpc_unicycle.png there.");

namespace {

using proxnlp::benchmarks::UnicycleMpcProblem;
using proxnlp::benchmarks::UnicycleMpcWeights;
using proxnlp::benchmarks::UnicyclePlant;
using proxnlp::benchmarks::UnicycleScenario;

struct TickRecord {
  double time;
  double state[3];
  double target[2];
  double control[2];
  int iterations;
  double solve_ms;
};

double Distance(const double* a, const double* b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

// Four panels: the path in the plane (with the horizon predicted at a few
// ticks), the distance to the target, the controls against their limits,
// and the iterations of each solve.
bool WritePlot(const std::string& dir, const UnicycleScenario& scenario,
               const std::vector<TickRecord>& ticks,
               const std::vector<std::vector<double>>& predictions) {
  std::vector<std::vector<double>> rows;
  for (const TickRecord& t : ticks) {
    rows.push_back({t.time, t.state[0], t.state[1], t.target[0], t.target[1],
                    Distance(t.state, t.target), t.control[0], t.control[1],
                    static_cast<double>(t.iterations), t.solve_ms});
  }
  if (!proxnlp::examples::WriteTable(
          dir + "/mpc_unicycle_loop.dat",
          "t x y target_x target_y distance v omega iterations solve_ms",
          rows) ||
      !proxnlp::examples::WriteTable(dir + "/mpc_unicycle_predictions.dat",
                                     "x y (one block per predicted horizon)",
                                     predictions)) {
    return false;
  }
  const auto& limits = scenario.limits;
  char parameters[256];
  std::snprintf(parameters, sizeof(parameters),
                "ox = %.17g; oy = %.17g; orad = %.17g\n"
                "vmin = %.17g; vmax = %.17g; wmax = %.17g\n",
                scenario.obstacle.center_x, scenario.obstacle.center_y,
                scenario.obstacle.radius, limits.min_speed, limits.max_speed,
                limits.max_turn_rate);
  const std::string script =
      std::string(parameters) +
      "set terminal pngcairo size 1100,800 font ',10'\n"
      "set output 'mpc_unicycle.png'\n"
      "set multiplot layout 2,2\n"
      "set grid\n"
      "set size ratio -1\n"
      "set xlabel 'x (m)'\n"
      "set ylabel 'y (m)'\n"
      "set key top left\n"
      "set xrange [-4.5:2.5]\n"
      "set yrange [-3:2.5]\n"
      "set object 1 circle at ox,oy size orad fc rgb 'gray70' fs solid "
      "noborder\n"
      "plot 'mpc_unicycle_loop.dat' u 4:5 w l dt 2 lw 2 lc rgb 'red' "
      "t 'target', "
      "'mpc_unicycle_predictions.dat' u 1:2 w l lw 1 lc rgb 'gray40' "
      "t 'predicted horizons', "
      "'mpc_unicycle_loop.dat' u 2:3 w l lw 2 lc rgb 'blue' t 'robot', "
      "'' u 2:3 every ::0::0 w p pt 7 ps 1.2 lc rgb 'blue' notitle\n"
      "unset object 1\n"
      "set size noratio\n"
      "set autoscale\n"
      "set key top right\n"
      "set xlabel 'time (s)'\n"
      "set ylabel 'distance to target (m)'\n"
      "set logscale y\n"
      "plot 'mpc_unicycle_loop.dat' u 1:6 w l lw 2 notitle\n"
      "unset logscale y\n"
      "set ylabel 'control'\n"
      "set yrange [-1.7:1.7]\n"
      "plot 'mpc_unicycle_loop.dat' u 1:7 w steps lw 2 t 'v (m/s)', "
      "'' u 1:8 w steps lw 2 t 'ω (rad/s)', "
      "vmax w l dt 2 lc 1 notitle, vmin w l dt 2 lc 1 notitle, "
      "wmax w l dt 3 lc 2 notitle, -wmax w l dt 3 lc 2 notitle\n"
      "set yrange [0:*]\n"
      "set ylabel 'Newton iterations'\n"
      "set y2label 'solve time (ms)'\n"
      "set y2tics\n"
      "set y2range [0:*]\n"
      "plot 'mpc_unicycle_loop.dat' u 1:9 w impulses lw 3 t 'iterations', "
      "'' u 1:10 axes x1y2 w p pt 7 ps 0.6 t 'time'\n"
      "unset multiplot\n";
  return proxnlp::examples::RunGnuplot(dir, "mpc_unicycle", script);
}

}  // namespace

int main(int argc, char** argv) {
  gflags::SetUsageMessage(
      "Unicycle MPC in closed loop: warm-started re-solves of one "
      "proxnlp::Problem; checks the loop and draws it with --plot_dir.");
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  if (FLAGS_num_ticks < 1 || FLAGS_num_intervals < 2 ||
      !(FLAGS_tolerance > 0.0)) {
    std::cerr << "Need num_ticks >= 1, num_intervals >= 2 and a positive "
                 "tolerance.\n";
    return 2;
  }

  // [setup]
  UnicycleScenario scenario;
  scenario.num_ticks = FLAGS_num_ticks;
  UnicycleMpcWeights weights;
  weights.num_intervals = FLAGS_num_intervals;
  UnicycleMpcProblem mpc(scenario, weights);
  UnicyclePlant plant(scenario);

  proxnlp::Solver::Options options;
  options.primal_tolerance = FLAGS_tolerance;
  options.dual_tolerance = FLAGS_tolerance;
  // [setup]

  const auto& limits = scenario.limits;
  std::vector<TickRecord> ticks;
  std::vector<std::vector<double>> predictions;
  bool ok = true;
  double worst_violation = 0.0;
  double closest_to_obstacle = 1e9;
  int max_warm_iterations = 0;
  if (!FLAGS_quiet) {
    std::printf("tick     t      x       y     dist  iters  time ms  status\n");
  }
  for (int tick = 0; tick < scenario.num_ticks; ++tick) {
    // [loop]
    if (tick == 0) {
      mpc.SetMeasurement(plant);
      mpc.ColdStart();
    } else {
      mpc.ShiftWarmStart();
      mpc.SetMeasurement(plant);
    }
    proxnlp::Solver::Summary summary;
    const auto begin = std::chrono::steady_clock::now();
    proxnlp::Solve(options, mpc.problem(), &summary);
    const double solve_ms = 1e3 * std::chrono::duration<double>(
                                      std::chrono::steady_clock::now() - begin)
                                      .count();
    // [loop]
    TickRecord record;
    record.time = plant.time;
    std::copy(plant.state, plant.state + 3, record.state);
    std::copy(mpc.target(0), mpc.target(0) + 2, record.target);
    std::copy(mpc.control(0), mpc.control(0) + 2, record.control);
    record.iterations = summary.num_iterations;
    record.solve_ms = solve_ms;
    ticks.push_back(record);
    if (tick > 0) {
      max_warm_iterations = std::max(max_warm_iterations, record.iterations);
    }
    if (tick % 20 == 0) {
      for (int k = 0; k <= mpc.num_intervals(); ++k) {
        predictions.push_back({mpc.state(k)[0], mpc.state(k)[1]});
      }
      predictions.push_back({});  // a blank line ends a gnuplot block
    }
    const double violation = mpc.MaxViolation();
    worst_violation = std::max(worst_violation, violation);
    closest_to_obstacle = std::min(
        closest_to_obstacle,
        std::hypot(plant.state[0] - scenario.obstacle.center_x,
                   plant.state[1] - scenario.obstacle.center_y) -
            scenario.obstacle.radius);
    if (!FLAGS_quiet) {
      std::printf("%4d %5.1f %7.3f %7.3f %8.2e %4d %8.3f  %s\n", tick,
                  plant.time, plant.state[0], plant.state[1],
                  Distance(plant.state, record.target), record.iterations,
                  solve_ms, proxnlp::ToString(summary.termination_type));
    }
    if (summary.termination_type != proxnlp::TerminationType::CONVERGENCE) {
      std::printf("FAILED: tick %d did not converge: %s\n", tick,
                  summary.message.c_str());
      ok = false;
    }
    // The controls the plant gets must be admissible as they are.
    const double* u = mpc.control(0);
    if (u[0] < limits.min_speed - 1e-9 || u[0] > limits.max_speed + 1e-9 ||
        std::abs(u[1]) > limits.max_turn_rate + 1e-9 ||
        std::abs(u[0] - plant.applied[0]) >
            limits.max_speed_change + 10 * FLAGS_tolerance ||
        std::abs(u[1] - plant.applied[1]) >
            limits.max_turn_rate_change + 10 * FLAGS_tolerance) {
      std::printf("FAILED: tick %d applies (%g, %g) outside its limits\n",
                  tick, u[0], u[1]);
      ok = false;
    }
    plant.Apply(u);
  }

  double final_target[2];
  scenario.TargetPosition(plant.time, final_target);
  const double final_distance = Distance(plant.state, final_target);
  std::printf(
      "\n%d ticks: warm starts took at most %d iterations; largest "
      "constraint violation of a solution %.1e; the plant passed %.3f m "
      "from the obstacle; final distance to the target %.2e m.\n",
      scenario.num_ticks, max_warm_iterations, worst_violation,
      closest_to_obstacle, final_distance);

  if (!FLAGS_plot_dir.empty()) {
    WritePlot(FLAGS_plot_dir, scenario, ticks, predictions);
  }

  // [checks]
  // The solver's tolerance applies to its own scaled rows; 10× leaves room
  // for that and for the model's violation measured in plain double.
  if (!(worst_violation <= 10 * FLAGS_tolerance)) {
    std::printf("FAILED: a solution violates its constraints by %.2e\n",
                worst_violation);
    ok = false;
  }
  // The obstacle constrains the predicted knots; the plant moves on arcs
  // between them, which may cut the disc by a hair.
  if (!(closest_to_obstacle >= -1e-3)) {
    std::printf("FAILED: the plant entered the obstacle (%.2e m deep)\n",
                -closest_to_obstacle);
    ok = false;
  }
  if (!(final_distance <= FLAGS_target_tolerance)) {
    std::printf("FAILED: the robot ends %.3f m from the target\n",
                final_distance);
    ok = false;
  }
  // [checks]
  return ok ? 0 : 1;
}
