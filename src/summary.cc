// proxnlp: the reports of Solver::Summary.
//
// Fields that Solve did not reach keep their negative defaults; the reports
// show them as "-" (or leave their section out) rather than print a
// meaningless -1. Costs can be negative, so whether the minimizer ran is read
// from the iteration log and the minimizer timer, not from the costs.

#include <cstdarg>
#include <cstdio>
#include <string>

#include "proxnlp/solver.h"
#include "proxnlp/types.h"

namespace proxnlp {
namespace {

// Keep in step with project(VERSION) in CMakeLists.txt.
constexpr char kVersion[] = "0.1.0";

// Label column and value column widths of FullReport.
constexpr int kLabelWidth = 30;
constexpr int kValueWidth = 20;

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
void StringAppendF(std::string* output, const char* format, ...) {
  va_list arguments;
  va_start(arguments, format);
  va_list copy;
  va_copy(copy, arguments);
  const int length = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  if (length > 0) {
    const size_t old_size = output->size();
    output->resize(old_size + length + 1);  // vsnprintf writes the '\0'.
    std::vsnprintf(&(*output)[old_size], length + 1, format, arguments);
    output->resize(old_size + length);
  }
  va_end(arguments);
}

// Value cells; a negative count, norm or time is a field Solve did not fill.
std::string Int(int value) {
  if (value < 0) return "-";
  return std::to_string(value);
}

std::string Scientific(double value) {
  std::string cell;
  StringAppendF(&cell, "%e", value);
  return cell;
}

std::string NonNegativeScientific(double value) {
  return value < 0.0 ? "-" : Scientific(value);
}

std::string Seconds(double value) {
  if (value < 0.0) return "-";
  std::string cell;
  StringAppendF(&cell, "%f", value);
  return cell;
}

void Row(std::string* report, const char* label, const std::string& value) {
  StringAppendF(report, "%-*s%*s\n", kLabelWidth, label, kValueWidth,
                value.c_str());
}

void Row(std::string* report, const char* label, const std::string& given,
         const std::string& used) {
  StringAppendF(report, "%-*s%*s%*s\n", kLabelWidth, label, kValueWidth,
                given.c_str(), kValueWidth, used.c_str());
}

bool ProblemWasBuilt(const Solver::Summary& summary) {
  return summary.num_parameter_blocks >= 0;
}

// True once the starting point was evaluated: before that the costs and
// infeasibilities are unset.
bool MinimizerRan(const Solver::Summary& summary) {
  return !summary.iterations.empty() || summary.num_iterations > 0;
}

}  // namespace

std::string Solver::Summary::BriefReport() const {
  std::string report = "proxnlp Solver Report: ";
  if (!MinimizerRan(*this)) {
    // There is nothing to report but why.
    StringAppendF(&report, "Termination: %s (%s)", ToString(termination_type),
                  message.c_str());
    return report;
  }
  StringAppendF(&report,
                "Iterations: %d, Initial cost: %e, Final cost: %e, "
                "Primal: %.2e, Dual: %.2e, Termination: %s",
                num_iterations, initial_cost, final_cost, primal_infeasibility,
                dual_infeasibility, ToString(termination_type));
  return report;
}

std::string Solver::Summary::FullReport() const {
  std::string report;
  StringAppendF(&report, "\nSolver Summary (v %s)\n\n", kVersion);

  if (ProblemWasBuilt(*this)) {
    report += "Problem:\n";
    Row(&report, "Parameter blocks", Int(num_parameter_blocks));
    Row(&report, "Parameters", Int(num_parameters));
    Row(&report, "Effective parameters", Int(num_effective_parameters));
    Row(&report, "Residual blocks", Int(num_residual_blocks));
    Row(&report, "Residuals", Int(num_residuals));
    Row(&report, "Objective terms", Int(num_objective_terms));
    Row(&report, "Constraint blocks", Int(num_constraint_blocks));
    Row(&report, "Constraints", Int(num_constraints));
    Row(&report, "  Equality", Int(num_equality_constraints));
    Row(&report, "  Inequality", Int(num_inequality_constraints));
    Row(&report, "  Bounds", Int(num_bound_constraints));
    report += "\n";
  }

  report += "Minimizer:\n";
  Row(&report, "Hessian approximation", ToString(hessian_approximation));
  // Which second-order term each kind of block got (BFGS models them all).
  if (hessian_approximation != HessianApproximation::BFGS &&
      num_exact_hessian_blocks >= 0) {
    Row(&report, "  Exact block Hessians", Int(num_exact_hessian_blocks));
    Row(&report, "  Finite-difference Hessians",
        Int(num_finite_difference_hessian_blocks));
    Row(&report, "  Gauss-Newton blocks", Int(num_gauss_newton_hessian_blocks));
  }
  Row(&report, "", "Given", "Used");
  Row(&report, "Linear solver", ToString(linear_solver_type_given),
      ToString(linear_solver_type_used));
  if (linear_solver_type_used == LinearSolverType::SPARSE_SCHUR) {
    Row(&report, "  Eliminated blocks", Int(num_eliminated_blocks));
    Row(&report, "  Eliminated parameters", Int(num_eliminated_parameters));
  }
  Row(&report, "Threads", Int(num_threads_given), Int(num_threads_used));
  if (num_threads_used >= 0) {
    Row(&report, "Structure",
        structure_reused ? "reused from the last solve" : "built");
    Row(&report, "Start", warm_start ? "warm (multipliers given)" : "cold");
  }
  report += "\n";

  if (MinimizerRan(*this)) {
    report += "Cost:\n";
    Row(&report, "Initial", Scientific(initial_cost));
    Row(&report, "Final", Scientific(final_cost));
    // As in Ceres: positive when the cost went down. With constraints it may
    // go up, since the start need not be feasible.
    Row(&report, "Change", Scientific(initial_cost - final_cost));
    report += "\n";

    Row(&report, "Primal infeasibility",
        NonNegativeScientific(primal_infeasibility));
    Row(&report, "Dual infeasibility",
        NonNegativeScientific(dual_infeasibility));
    Row(&report, "Complementarity", NonNegativeScientific(complementarity));
    Row(&report, "Final mu", NonNegativeScientific(final_mu));
    if (objective_scale != 1.0) {
      Row(&report, "Objective scale", Scientific(objective_scale));
    }
    if (num_scaled_constraints > 0) {
      Row(&report, "Scaled constraint outputs",
          Int(num_scaled_constraints) + " (smallest scale " +
              Scientific(min_constraint_scale) + ")");
    }
    report += "\n";

    report += "Iterations:\n";
    Row(&report, "Newton", Int(num_iterations));
    Row(&report, "Outer", Int(num_outer_iterations));
    Row(&report, "Line search evaluations", Int(num_line_search_evaluations));
    Row(&report, "Factorizations", Int(num_factorizations));
    Row(&report, "Linear solves condensed", Int(num_condensed_linear_solves));
    Row(&report, "Linear solves full KKT", Int(num_full_kkt_linear_solves));
    report += "\n";
  }

  report += "Time (in seconds):\n";
  Row(&report, "Preprocessor", Seconds(preprocessor_time_in_seconds));
  Row(&report, "  Evaluation", Seconds(evaluation_time_in_seconds));
  Row(&report, "  Linear solver", Seconds(linear_solver_time_in_seconds));
  Row(&report, "Minimizer", Seconds(minimizer_time_in_seconds));
  Row(&report, "Total", Seconds(total_time_in_seconds));
  report += "\n";

  StringAppendF(&report, "%-*s%*s", kLabelWidth, "Termination:", kValueWidth,
                ToString(termination_type));
  if (!message.empty()) {
    StringAppendF(&report, " (%s)", message.c_str());
  }
  report += "\n";
  return report;
}

bool Solver::Summary::IsSolutionUsable() const {
  switch (termination_type) {
    case TerminationType::CONVERGENCE:
    case TerminationType::NO_CONVERGENCE:
    case TerminationType::USER_SUCCESS:
      return true;
    case TerminationType::FAILURE:
      // A failure after the first step returns the best iterate; one before
      // it (invalid input, the start point, the first step) returns nothing.
      return num_iterations > 0;
    case TerminationType::INFEASIBLE:
    case TerminationType::USER_FAILURE:
      return false;
  }
  return false;
}

}  // namespace proxnlp
