// How a solve ends. The minimizer records each iterate here (the iteration
// log, the progress printout), asks here whether the iterate ends the solve
// (convergence, the user's callbacks, the iteration and time budgets) and
// reports here the ways a solve fails; this is also the one place that
// writes the minimizer's part of the Summary.

#ifndef PROXNLP_SRC_TERMINATION_H_
#define PROXNLP_SRC_TERMINATION_H_

#include <functional>
#include <string>
#include <vector>

#include "kkt_residuals.h"
#include "minimizer_options.h"
#include "newton_step.h"
#include "proxnlp/iteration_callback.h"
#include "proxnlp/solver.h"
#include "proxnlp/types.h"

namespace proxnlp::internal {

// What the minimizer measured at one iterate, in the user's units.
struct IterateReport {
  int iteration = 0;
  int outer_iteration = 0;
  double cost = 0.0;   // F (+ penalties)
  double merit = 0.0;  // of the scaled problem
  double violation = 0.0;
  KktResiduals kkt;
  double mu = 0.0;
  double x_norm = 0.0;  // ‖x‖∞
  StepInfo step;        // the step that led here
};

// Ceres's function-tolerance test, for the accepted step that took the
// (scaled) cost from cost_before to cost_after: a full step that changed
// the cost by at most function_tolerance of cost_before, while the Newton
// model (half the merit's slope) predicted no more. A cost that barely
// moved while the model promised more is a flat region or a poor model,
// not a minimum. False when function_tolerance is 0.
bool StepMeetsFunctionTolerance(const StepInfo& step, double cost_before,
                                double cost_after, double function_tolerance);

// The same test where augmented-Lagrangian rows make the merit differ from
// the cost: the step must also be unregularised (one the inertia
// correction shortened predicts less than the Newton step would) and
// change the merit by no more than the cost.
bool StepMeetsFunctionToleranceWithConstraints(const StepInfo& step,
                                               double cost_before,
                                               double cost_after,
                                               double function_tolerance);

class Termination {
 public:
  // `start_time` is the Solve's start (steady clock, seconds).
  Termination(const TerminationOptions& options, double start_time);

  // Called before every callback (Options::update_state_every_iteration).
  void set_before_callbacks(std::function<void()> before_callbacks) {
    before_callbacks_ = std::move(before_callbacks);
  }

  // Appends the iterate's row to the log (and stdout); returns it.
  const IterationSummary& Record(const IterateReport& report);

  // True, after ending with CONVERGENCE, when the last recorded iterate
  // meets the tolerances; or, where `ceres_tests_apply` (no
  // augmented-Lagrangian row: the cost is the merit), as ceres::Solve
  // decides: the gradient is within gradient_tolerance, or the full step
  // that led to it changed the (scaled) cost by at most function_tolerance
  // of it (and the Newton model predicted no more), or, unregularised,
  // moved x by at most (‖x‖∞ + parameter_tolerance) parameter_tolerance;
  // with augmented-Lagrangian rows, when the iterate meets primal_tolerance
  // and its step passes StepMeetsFunctionToleranceWithConstraints (the
  // constraints are met, and the objective is as stationary as ceres::Solve
  // asks of an unconstrained one); or when the steps have stopped moving x
  // beyond rounding for kRoundingLevelIterations iterations and the KKT
  // residuals are within kNearToleranceFactor of the tolerances. The
  // callbacks see the converged iterate too; there is nothing left for
  // their answer to stop.
  bool Converged(double scaled_cost, bool ceres_tests_apply);

  // True, after ending, when a callback asks to stop, the iteration or time
  // budget is spent, or the steps have stopped moving x beyond rounding for
  // kRoundingLevelIterations iterations away from the tolerances
  // (NO_CONVERGENCE: no progress is left to make).
  bool StopRequested();

  // Steps of at most this × max(1, ‖x‖∞) do not move x beyond rounding.
  static constexpr double kRoundingStepRatio = 1e3 * 2.220446049250313e-16;
  // Consecutive such steps after which the solve ends.
  static constexpr int kRoundingLevelIterations = 5;
  // At the rounding level, KKT residuals within this factor of the
  // tolerances count as converged.
  static constexpr double kNearToleranceFactor = 100.0;

  // Ends the solve with `type` (FAILURE, INFEASIBLE) and `message`; the
  // last recorded iterate is the result.
  void End(TerminationType type, const std::string& message);

  // Ends the solve on a failed computation (a Newton step, a line search,
  // an evaluation) described by `message`. Before the first step (at most
  // the starting point recorded) it is FAILURE, and the solve returns
  // nothing. Later the result is the best iterate recorded (see
  // best_row()): CONVERGENCE if it met the tolerances, FAILURE otherwise,
  // with a message that says which iterate it is and how good.
  void Fail(const std::string& message);

  // The recorded iterate with the smallest KKT residuals relative to the
  // tolerances, max(primal/primal_tolerance, complementarity/
  // primal_tolerance, dual/dual_tolerance), the later one on ties; -1
  // before the first Record. An index into iterations().
  int best_row() const { return best_row_; }
  // Whether the last Record was of the best iterate, which the caller
  // should then keep.
  bool last_is_best() const {
    return best_row_ >= 0 && best_row_ + 1 == static_cast<int>(iterations_.size());
  }
  // The solve returns the best iterate rather than the last one: it
  // ended by Fail after the first step, or by the "No progress" stall,
  // where the iterates have stopped improving and the last one can be
  // much worse than an earlier one (a degenerate constraint). At an
  // iteration or time budget the last iterate is returned, the point a
  // continued solve would start from.
  bool returns_best() const { return returns_best_; }

  bool ended() const { return ended_; }
  TerminationType type() const { return type_; }
  const std::string& message() const { return message_; }
  const std::vector<IterationSummary>& iterations() const {
    return iterations_;
  }

  // The minimizer's part of the Summary: termination, final values, the
  // log, and the counts of the steps.
  void WriteSummary(double initial_cost, int num_outer_iterations,
                    int num_line_search_evaluations,
                    const LinearSolverStatistics& linear_solver,
                    Solver::Summary* summary) const;

 private:
  // A row's KKT residuals and the tolerances, for messages (the last row's
  // by default).
  std::string ResidualsText(int row = -1) const;
  // The best row's residuals relative to the tolerances (see best_row()).
  double Score(const IterationSummary& row, double complementarity) const;
  // Makes the best iterate the result, with a sentence that says so.
  std::string ReturnBest();

  const TerminationOptions options_;
  const double start_time_;
  std::function<void()> before_callbacks_;
  std::vector<IterationSummary> iterations_;
  double last_complementarity_ = -1.0;
  // The complementarity residual of every row (IterationSummary has none).
  std::vector<double> complementarities_;
  int best_row_ = -1;
  double best_score_ = 0.0;
  bool returns_best_ = false;
  double previous_iteration_end_;
  double previous_scaled_cost_ = 0.0;
  // Consecutive iterates reached by a step at the rounding level.
  int rounding_level_iterations_ = 0;
  double last_x_norm_ = 0.0;
  // The step that led to the last iterate.
  StepInfo last_step_;
  bool ended_ = false;
  TerminationType type_ = TerminationType::FAILURE;
  std::string message_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_TERMINATION_H_
