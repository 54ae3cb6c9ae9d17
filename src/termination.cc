#include "termination.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "wall_time.h"

namespace proxnlp::internal {
Termination::Termination(const TerminationOptions& options, double start_time)
    : options_(options),
      start_time_(start_time),
      previous_iteration_end_(WallTimeInSeconds()) {
  // Room for the rows of a typical solve at once, so that recording an
  // iteration does not allocate; longer solves grow the log geometrically.
  constexpr int kReservedRows = 256;
  const int rows = std::max(1, std::min(options.max_num_iterations + 1,
                                        kReservedRows));
  iterations_.reserve(rows);
  complementarities_.reserve(rows);
}

const IterationSummary& Termination::Record(const IterateReport& report) {
  const double now = WallTimeInSeconds();
  IterationSummary row;
  row.iteration = report.iteration;
  row.outer_iteration = report.outer_iteration;
  row.cost = report.cost;
  row.merit = report.merit;
  row.primal_infeasibility = report.violation;
  row.dual_infeasibility = report.kkt.dual;
  row.step_norm = report.step.step_norm;
  row.step_size = report.step.step_size;
  row.regularization = report.step.regularization;
  row.mu = report.mu;
  row.line_search_evaluations = report.step.line_search_evaluations;
  row.iteration_time_in_seconds = now - previous_iteration_end_;
  row.cumulative_time_in_seconds = now - start_time_;
  previous_iteration_end_ = now;
  last_complementarity_ = report.kkt.complementarity;
  last_x_norm_ = report.x_norm;
  last_step_ = report.step;
  const bool rounding_step =
      row.iteration > 0 &&
      row.step_norm <= kRoundingStepRatio * std::max(1.0, report.x_norm);
  rounding_level_iterations_ =
      rounding_step ? rounding_level_iterations_ + 1 : 0;
  iterations_.push_back(row);
  complementarities_.push_back(report.kkt.complementarity);
  // A row with a non-finite residual never becomes the best (the
  // comparison is false).
  const double score = Score(row, report.kkt.complementarity);
  if (best_row_ < 0 || score <= best_score_) {
    best_row_ = static_cast<int>(iterations_.size()) - 1;
    best_score_ = score;
  }

  if (options_.progress_to_stdout) {
    if (row.iteration == 0) {
      std::printf(
          "iter      cost         primal      dual        mu        "
          "step      reg       outer  time\n");
    }
    std::printf("%4d  % .6e  %.2e  %.2e  %.2e  %.2e  %.2e  %4d  %.2e\n",
                row.iteration, row.cost, row.primal_infeasibility,
                row.dual_infeasibility, row.mu, row.step_size,
                row.regularization, row.outer_iteration,
                row.cumulative_time_in_seconds);
  }
  return iterations_.back();
}

bool StepMeetsFunctionTolerance(const StepInfo& step, double cost_before,
                                double cost_after, double function_tolerance) {
  if (!(function_tolerance > 0.0) || step.step_size != 1.0) return false;
  const double bound = function_tolerance * std::abs(cost_before);
  return std::abs(cost_before - cost_after) <= bound &&
         0.5 * std::abs(step.merit_slope) <= bound;
}

bool StepMeetsFunctionToleranceWithConstraints(const StepInfo& step,
                                               double cost_before,
                                               double cost_after,
                                               double function_tolerance) {
  return step.regularization == 0.0 &&
         std::abs(step.merit_decrease) <=
             function_tolerance * std::abs(cost_before) &&
         StepMeetsFunctionTolerance(step, cost_before, cost_after,
                                    function_tolerance);
}

namespace {

std::string Format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2e", value);
  return buffer;
}

}  // namespace

double Termination::Score(const IterationSummary& row,
                          double complementarity) const {
  return std::max({row.primal_infeasibility / options_.primal_tolerance,
                   complementarity / options_.primal_tolerance,
                   row.dual_infeasibility / options_.dual_tolerance});
}

std::string Termination::ResidualsText(int index) const {
  if (index < 0) index = static_cast<int>(iterations_.size()) - 1;
  const IterationSummary& row = iterations_[index];
  return "primal " + Format(row.primal_infeasibility) + ", dual " +
         Format(row.dual_infeasibility) + ", complementarity " +
         Format(complementarities_[index]) + " (tolerances " +
         Format(options_.primal_tolerance) + ", " +
         Format(options_.dual_tolerance) + ")";
}

bool Termination::Converged(double scaled_cost, bool ceres_tests_apply) {
  const IterationSummary& row = iterations_.back();
  const double primal = options_.primal_tolerance;
  const double dual = options_.dual_tolerance;
  auto within = [&](double factor) {
    return row.primal_infeasibility <= factor * primal &&
           last_complementarity_ <= factor * primal &&
           row.dual_infeasibility <= factor * dual;
  };
  // Ceres's tests count only full steps, since a step the line search cut
  // short changes the cost and x little for another reason.
  const bool full_step = row.iteration > 0 && row.step_size == 1.0;
  const double previous = previous_scaled_cost_;
  previous_scaled_cost_ = scaled_cost;
  // The cost change of the function tests' messages.
  const double relative_change =
      previous == 0.0 ? 0.0
                      : std::abs(previous - scaled_cost) / std::abs(previous);
  std::string message;
  if (within(1.0)) {
    message = "Primal and dual infeasibility below tolerance.";
  } else if (ceres_tests_apply && row.iteration > 0 &&
             row.dual_infeasibility <= options_.gradient_tolerance) {
    message = "Gradient tolerance reached: |gradient| = " +
              Format(row.dual_infeasibility) + " <= gradient_tolerance.";
  } else if (ceres_tests_apply && row.iteration > 0 &&
             StepMeetsFunctionTolerance(last_step_, previous, scaled_cost,
                                        options_.function_tolerance)) {
    message = "Function tolerance reached: |cost change| / |cost| = " +
              Format(relative_change) + " <= function_tolerance.";
  } else if (!ceres_tests_apply && row.iteration > 0 &&
             row.primal_infeasibility <= primal &&
             last_complementarity_ <= primal &&
             StepMeetsFunctionToleranceWithConstraints(
                 last_step_, previous, scaled_cost,
                 options_.function_tolerance)) {
    message = "Function tolerance reached with the constraints met: |cost "
              "change| / |cost| = " +
              Format(relative_change) + " <= function_tolerance, " +
              ResidualsText() + ".";
  } else if (ceres_tests_apply && full_step && row.regularization == 0.0 &&
             options_.parameter_tolerance > 0.0 &&
             row.step_norm <= (last_x_norm_ + options_.parameter_tolerance) *
                                  options_.parameter_tolerance) {
    message = "Parameter tolerance reached: |step| = " + Format(row.step_norm) +
              " <= (|x| + parameter_tolerance) * parameter_tolerance.";
  } else if (rounding_level_iterations_ >= kRoundingLevelIterations &&
             within(kNearToleranceFactor)) {
    message = "Converged at the rounding level: the last " +
              std::to_string(rounding_level_iterations_) +
              " steps did not move x beyond rounding, with KKT residuals "
              "near tolerance: " +
              ResidualsText() + ".";
  } else {
    return false;
  }
  End(TerminationType::CONVERGENCE, message);
  if (before_callbacks_ && !options_.callbacks.empty()) before_callbacks_();
  for (IterationCallback* callback : options_.callbacks) (*callback)(row);
  return true;
}

bool Termination::StopRequested() {
  const IterationSummary& row = iterations_.back();
  if (before_callbacks_ && !options_.callbacks.empty()) before_callbacks_();
  for (IterationCallback* callback : options_.callbacks) {
    const CallbackReturnType answer = (*callback)(row);
    if (answer == ceres::SOLVER_ABORT) {
      End(TerminationType::USER_FAILURE,
          "User callback returned SOLVER_ABORT.");
      return true;
    }
    if (answer == ceres::SOLVER_TERMINATE_SUCCESSFULLY) {
      End(TerminationType::USER_SUCCESS,
          "User callback returned SOLVER_TERMINATE_SUCCESSFULLY.");
      return true;
    }
  }
  if (row.iteration >= options_.max_num_iterations) {
    End(TerminationType::NO_CONVERGENCE,
        "Maximum number of iterations reached.");
    return true;
  }
  if (row.cumulative_time_in_seconds >= options_.max_solver_time_in_seconds) {
    End(TerminationType::NO_CONVERGENCE, "Maximum solver time reached.");
    return true;
  }
  if (rounding_level_iterations_ >= kRoundingLevelIterations) {
    const std::string message =
        "No progress: the last " + std::to_string(rounding_level_iterations_) +
        " steps did not move x beyond rounding, away from the "
        "tolerances: " +
        ResidualsText() + ".";
    End(TerminationType::NO_CONVERGENCE, message + ReturnBest());
    return true;
  }
  return false;
}

void Termination::End(TerminationType type, const std::string& message) {
  ended_ = true;
  type_ = type;
  message_ = message;
}

std::string Termination::ReturnBest() {
  returns_best_ = true;
  return " The best iterate, iteration " +
         std::to_string(iterations_[best_row_].iteration) +
         ", is returned: " + ResidualsText(best_row_) + ".";
}

void Termination::Fail(const std::string& message) {
  // Before the first step there is only the starting point: nothing the
  // solve computed is worth returning.
  if (iterations_.size() <= 1) {
    End(TerminationType::FAILURE, message);
    return;
  }
  if (best_score_ <= 1.0) {
    returns_best_ = true;
    End(TerminationType::CONVERGENCE,
        "Converged: iteration " +
            std::to_string(iterations_[best_row_].iteration) +
            " met the tolerances (" + ResidualsText(best_row_) +
            ") and is returned; the solve then stopped on a failure: " +
            message);
    return;
  }
  End(TerminationType::FAILURE, message + ReturnBest());
}

void Termination::WriteSummary(double initial_cost, int num_outer_iterations,
                               int num_line_search_evaluations,
                               const LinearSolverStatistics& linear_solver,
                               Solver::Summary* summary) const {
  summary->termination_type = type_;
  summary->message = message_;
  summary->initial_cost = initial_cost;
  summary->iterations = iterations_;
  if (!iterations_.empty()) {
    // The final values describe the iterate returned.
    const int index = returns_best_ ? best_row_
                                    : static_cast<int>(iterations_.size()) - 1;
    const IterationSummary& final_row = iterations_[index];
    summary->num_iterations = iterations_.back().iteration;
    summary->final_cost = final_row.cost;
    summary->primal_infeasibility = final_row.primal_infeasibility;
    summary->dual_infeasibility = final_row.dual_infeasibility;
    summary->complementarity = complementarities_[index];
    summary->final_mu = final_row.mu;
  }
  summary->num_outer_iterations = num_outer_iterations;
  summary->num_line_search_evaluations = num_line_search_evaluations;
  summary->num_factorizations = linear_solver.num_factorizations;
  summary->num_condensed_linear_solves =
      linear_solver.num_condensed_linear_solves;
  summary->num_full_kkt_linear_solves =
      linear_solver.num_full_kkt_linear_solves;
  summary->linear_solver_time_in_seconds = linear_solver.time_in_seconds;
}

}  // namespace proxnlp::internal
