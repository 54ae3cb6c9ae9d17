#include "mpc/closed_loop_benchmark.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "mpc/sample_statistics.h"

namespace proxnlp::benchmarks {
namespace {

void TimedSolve(const Solver::Options& options, bool wall_clock, int tick,
                UnicycleMpcProblem* mpc, SolveSamples* samples) {
  Solver::Summary summary;
  const double start = ClockSeconds(wall_clock);
  Solve(options, mpc->problem(), &summary);
  const double seconds = ClockSeconds(wall_clock) - start;
  if (samples == nullptr) return;
  samples->seconds.push_back(seconds);
  samples->iterations.push_back(summary.num_iterations);
  samples->factorizations.push_back(summary.num_factorizations);
  samples->summary_seconds.push_back(summary.total_time_in_seconds);
  samples->preprocessor_seconds.push_back(
      summary.preprocessor_time_in_seconds);
  samples->ticks.push_back(tick);
  if (summary.termination_type != TerminationType::CONVERGENCE) {
    ++samples->num_not_converged;
  }
}

// One step of the receding horizon: the shifted previous solution, then the
// tick's data.
void PrepareWarm(int tick, const UnicyclePlant& plant,
                 UnicycleMpcProblem* mpc) {
  if (tick == 0) {
    mpc->SetMeasurement(plant);
    mpc->ColdStart();
  } else {
    mpc->ShiftWarmStart();
    mpc->SetMeasurement(plant);
  }
}

}  // namespace

ClosedLoopRun RunClosedLoop(const ClosedLoopOptions& options) {
  const UnicycleScenario& scenario = options.scenario;
  ClosedLoopRun run;
  UnicyclePlant plant(scenario);
  UnicycleMpcProblem warm(scenario, options.weights);
  UnicycleMpcProblem cold(scenario, options.weights);
  std::unique_ptr<UnicycleMpcProblem> small_mu;
  Solver::Options small_mu_options = options.solver_options;
  if (options.small_mu_init > 0.0) {
    small_mu = std::make_unique<UnicycleMpcProblem>(scenario, options.weights);
    small_mu_options.mu_init = options.small_mu_init;
  }
  const Solver::Options& solver_options = options.solver_options;
  const bool wall = options.wall_clock;
  for (int tick = 0; tick < scenario.num_ticks; ++tick) {
    PrepareWarm(tick, plant, &warm);
    TimedSolve(solver_options, wall, tick, &warm,
               tick == 0 ? nullptr : &run.warm);
    TimedSolve(solver_options, wall, tick, &warm, &run.zero);
    run.max_violation = std::max(run.max_violation, warm.MaxViolation());

    cold.SetMeasurement(plant);
    cold.ColdStart();
    TimedSolve(solver_options, wall, tick, &cold, &run.cold);

    if (options.cold_fresh) {
      UnicycleMpcProblem fresh(scenario, options.weights);
      fresh.SetMeasurement(plant);
      fresh.ColdStart();
      TimedSolve(solver_options, wall, tick, &fresh, &run.cold_fresh);
    }
    if (small_mu != nullptr) {
      PrepareWarm(tick, plant, small_mu.get());
      TimedSolve(small_mu_options, wall, tick, small_mu.get(),
                 tick == 0 ? nullptr : &run.warm_small_mu);
    }

    const double difference =
        std::max(std::abs(cold.control(0)[0] - warm.control(0)[0]),
                 std::abs(cold.control(0)[1] - warm.control(0)[1]));
    if (difference > run.max_first_control_difference) {
      run.max_first_control_difference = difference;
      run.max_first_control_difference_tick = tick;
    }
    if (difference > 1e-3) ++run.num_disagreeing_ticks;
    plant.Apply(warm.control(0));
  }
  double target[2];
  scenario.TargetPosition(plant.time, target);
  run.final_distance =
      std::hypot(plant.state[0] - target[0], plant.state[1] - target[1]);
  return run;
}

}  // namespace proxnlp::benchmarks
