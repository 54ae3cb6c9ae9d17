// proxnlp vs ceres::Solve on the ten bound-constrained Moré–Garbow–Hillstrom
// problems of mgh_problems.h (the set Ceres's examples/more_garbow_hillstrom.cc
// uses). For each problem one ceres::Problem is built (one residual block,
// the bounds as parameter bounds) and solved twice from the published x0:
// by ceres::Solve (trust-region Levenberg–Marquardt, DENSE_QR, tolerances
// 1e-18 and 1000 iterations, as Ceres's example), then, after x is reset, by
// proxnlp::Solve on a proxnlp::Problem that borrows that same ceres::Problem
// (EXACT Hessian: the residuals are proxnlp::AutoDiffFunction, which for
// Ceres is an ordinary CostFunction and for proxnlp also gives Σ r_k ∇²r_k;
// and GAUSS_NEWTON, Ceres's own model of the Hessian).
//
// A solve counts as solved, as in Ceres's example, when the final
// f = Σ r² = 2·cost agrees with the published constrained optimum f* to
// −log10(|f − f*| / (f* if f* > 0, else 1)) ≥ 4, at a point within 1e-6 of
// the bounds.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <tuple>

#include "ceres/ceres.h"
#include "gflags/gflags.h"
#include "glog/logging.h"
#include "mgh/mgh_problems.h"
#include "proxnlp/proxnlp.h"

DEFINE_string(table, "", "Also write the Markdown table and summary here.");

namespace proxnlp_mgh {
namespace {

struct Outcome {
  std::string status;
  int iterations = 0;
  double f = NAN;  // Σ r² = 2 · cost
  double bound_violation = NAN;
};

// proxnlp treats bounds as constraints and meets them to its tolerance, not
// exactly as Ceres's projection does.
constexpr double kMaxBoundViolation = 1e-6;

double LogRelativeError(double f, double f_star) {
  return -std::log10(std::abs(f - f_star) / (f_star > 0.0 ? f_star : 1.0));
}

bool IsSolved(const Outcome& o, double f_star) {
  return o.bound_violation <= kMaxBoundViolation &&
         LogRelativeError(o.f, f_star) >= 4.0;
}

// Largest distance of x outside the box (NaN for a non-finite x).
template <class P>
double BoundViolation(const double* x) {
  double violation = 0.0;
  for (int i = 0; i < P::kNumParameters; ++i) {
    if (!std::isfinite(x[i])) return NAN;
    violation = std::max({violation, P::kLower[i] - x[i], x[i] - P::kUpper[i]});
  }
  return violation;
}

template <class P>
double SumOfSquares(const double* x) {
  double r[P::kNumResiduals];
  P()(x, r);
  double f = 0.0;
  for (double v : r) f += v * v;
  return f;
}

struct Row {
  int number;
  std::string name;
  double f_star;
  Outcome ceres, exact, gauss_newton;
};

template <class P>
Row SolveBoth() {
  std::array<double, P::kNumParameters> x = P::kStart;
  ceres::Problem objective;
  objective.AddResidualBlock(
      new proxnlp::AutoDiffFunction<P, P::kNumResiduals, P::kNumParameters>(
          new P),
      nullptr, x.data());
  for (int i = 0; i < P::kNumParameters; ++i) {
    objective.SetParameterLowerBound(x.data(), i, P::kLower[i]);
    objective.SetParameterUpperBound(x.data(), i, P::kUpper[i]);
  }
  Row row{P::kNumber, P::kName, P::kOptimum, {}, {}, {}};

  ceres::Solver::Options ceres_options;
  ceres_options.linear_solver_type = ceres::DENSE_QR;
  ceres_options.parameter_tolerance = 1e-18;
  ceres_options.function_tolerance = 1e-18;
  ceres_options.gradient_tolerance = 1e-18;
  ceres_options.max_num_iterations = 1000;
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(ceres_options, &objective, &ceres_summary);
  row.ceres.status =
      ceres::TerminationTypeToString(ceres_summary.termination_type);
  row.ceres.iterations = static_cast<int>(ceres_summary.iterations.size()) - 1;
  row.ceres.f = SumOfSquares<P>(x.data());
  row.ceres.bound_violation = BoundViolation<P>(x.data());

  for (auto hessian : {proxnlp::HessianApproximation::EXACT,
                       proxnlp::HessianApproximation::GAUSS_NEWTON}) {
    x = P::kStart;
    proxnlp::Problem problem(&objective);
    proxnlp::Solver::Options options;
    options.hessian_approximation = hessian;
    options.primal_tolerance = 1e-10;
    options.dual_tolerance = 1e-10;
    options.max_num_iterations = 1000;
    // As tight as Ceres's 1e-18 above: only the KKT test ends a solve.
    options.function_tolerance = 0.0;
    options.parameter_tolerance = 0.0;
    proxnlp::Solver::Summary summary;
    proxnlp::Solve(options, &problem, &summary);
    Outcome& o = hessian == proxnlp::HessianApproximation::EXACT
                     ? row.exact
                     : row.gauss_newton;
    o.status = proxnlp::ToString(summary.termination_type);
    o.iterations = summary.num_iterations;
    o.f = SumOfSquares<P>(x.data());
    o.bound_violation = BoundViolation<P>(x.data());
  }
  return row;
}

std::string Cells(const Outcome& o, double f_star) {
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), "%s%s%s | %d | %.8e | %.1f | %.0e",
                IsSolved(o, f_star) ? "" : "**", o.status.c_str(),
                IsSolved(o, f_star) ? "" : "**", o.iterations, o.f,
                LogRelativeError(o.f, f_star), o.bound_violation);
  return buffer;
}

int Run() {
  std::vector<Row> rows;
  std::apply(
      [&](auto... problems) {
        (rows.push_back(SolveBoth<decltype(problems)>()), ...);
      },
      BoundedProblems{});

  std::ostringstream out;
  out << "| MGH | problem | f* (published) | Ceres status | it | f | LRE | "
         "viol | proxnlp EXACT status | it | f | LRE | viol | proxnlp "
         "GAUSS_NEWTON status | it | f | LRE | viol |\n"
      << "|--:|---|--:|---|--:|--:|--:|--:|---|--:|--:|--:|--:|---|--:|--:|"
         "--:|--:|\n";
  int solved[3] = {0, 0, 0};
  for (const Row& row : rows) {
    char f_star[32];
    std::snprintf(f_star, sizeof(f_star), "%.8e", row.f_star);
    out << "| " << row.number << " | " << row.name << " | " << f_star << " | "
        << Cells(row.ceres, row.f_star) << " | " << Cells(row.exact, row.f_star)
        << " | " << Cells(row.gauss_newton, row.f_star) << " |\n";
    solved[0] += IsSolved(row.ceres, row.f_star);
    solved[1] += IsSolved(row.exact, row.f_star);
    solved[2] += IsSolved(row.gauss_newton, row.f_star);
  }
  const int total = static_cast<int>(rows.size());
  out << "\n```\n"
      << "ceres::Solve: solved " << solved[0] << "/" << total << "\n"
      << "proxnlp (EXACT): solved " << solved[1] << "/" << total << "\n"
      << "proxnlp (GAUSS_NEWTON): solved " << solved[2] << "/" << total << "\n"
      << "(solved: bound violation <= 1e-6 and LRE = -log10(|f - f*| / "
         "max(f*, 1 if f* = 0)) >= 4, f = sum of squares = 2 cost)\n"
      << "```\n";
  std::cout << out.str();
  if (!FLAGS_table.empty()) {
    std::ofstream file(FLAGS_table);
    file << out.str();
    if (!file) {
      std::cerr << "cannot write " << FLAGS_table << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace proxnlp_mgh

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);
  google::InitGoogleLogging(argv[0]);
  return proxnlp_mgh::Run();
}
