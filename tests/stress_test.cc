// Randomised stress test, deterministic: many small random problems (random
// sizes, sets, manifolds, bounds, losses, solver options), some with NaN
// start values, functions returning NaN in a region or failing now and
// then, or API misuse. Whatever happens, Solve must return a status with a
// message, never crash or leak (the sanitizer build checks that), never
// leave a non-finite iterate, leave the user's values alone when the
// solution is not usable, and never call a point converged that violates
// the constraints.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/proxnlp.h"
#include "random_problem.h"
#include "solve_expectations.h"

namespace proxnlp {
namespace {

using test::Random;
using test::RandomProblem;
using test::RandomProblemOptions;
using ::testing::HasSubstr;
using testing::SaysWhy;

constexpr int kNumCases = 1000;

bool BitwiseEqual(const std::vector<double>& a, const std::vector<double>& b) {
  // memcmp must not see the null data() of an empty vector.
  return a.size() == b.size() &&
         (a.empty() ||
          std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0);
}

Solver::Options RandomOptions(uint64_t seed) {
  Random random(seed ^ 0x9e3779b97f4a7c15ULL);
  Solver::Options options;
  options.max_num_iterations = 100;
  options.max_solver_time_in_seconds = 5.0;
  const HessianApproximation hessians[] = {HessianApproximation::EXACT,
                                           HessianApproximation::GAUSS_NEWTON,
                                           HessianApproximation::BFGS};
  options.hessian_approximation = hessians[random.Int(0, 2)];
  const LinearSolverType solvers[] = {LinearSolverType::AUTO,
                                      LinearSolverType::DENSE_LDLT,
                                      LinearSolverType::SPARSE_LDLT};
  options.linear_solver_type = solvers[random.Int(0, 2)];
  // BFGS keeps a dense model: SPARSE_LDLT with it is an invalid option,
  // which misuse_test covers.
  if (options.hessian_approximation == HessianApproximation::BFGS &&
      options.linear_solver_type == LinearSolverType::SPARSE_LDLT) {
    options.linear_solver_type = LinearSolverType::DENSE_LDLT;
  }
  options.num_threads = random.Int(1, 2);
  return options;
}

TEST(Stress, RandomProblemsEndWithAStatusAndNeverAWrongConvergence) {
  RandomProblemOptions faults;
  faults.nan_start = 0.05;
  faults.nan_region = 0.15;
  faults.flaky_function = 0.15;
  faults.misuse = 0.08;
  std::map<TerminationType, int> outcomes;
  int num_clean = 0, num_clean_converged = 0;
  for (int seed = 1; seed <= kNumCases; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    RandomProblem random_problem(seed, faults);
    const std::vector<double> start = random_problem.Values();
    bool start_finite = true;
    for (double v : start) start_finite = start_finite && std::isfinite(v);
    std::vector<std::vector<double>> start_multipliers;
    for (const auto& constraint : random_problem.constraints) {
      start_multipliers.push_back(
          random_problem.problem->GetMultipliers(constraint.id));
    }

    Solver::Summary summary;
    Solve(RandomOptions(seed), random_problem.problem.get(), &summary);
    ++outcomes[summary.termination_type];

    EXPECT_THAT(summary.message, SaysWhy(summary.termination_type));
    EXPECT_THAT(summary.BriefReport(),
                HasSubstr(ToString(summary.termination_type)));
    EXPECT_THAT(summary.FullReport(), HasSubstr(summary.message));
    if (random_problem.expect_misuse || !start_finite) {
      EXPECT_EQ(summary.termination_type, TerminationType::FAILURE)
          << summary.message;
      EXPECT_THAT(summary.message, HasSubstr("Invalid problem: "));
    }
    const bool clean = !random_problem.expect_misuse && start_finite;
    num_clean += clean;
    num_clean_converged +=
        clean && summary.termination_type == TerminationType::CONVERGENCE;
    if (summary.termination_type == TerminationType::INFEASIBLE) {
      EXPECT_GT(summary.primal_infeasibility,
                Solver::Options().primal_tolerance);
    }
    const std::vector<double> end = random_problem.Values();
    if (!summary.IsSolutionUsable()) {
      EXPECT_TRUE(BitwiseEqual(start, end));
      for (size_t j = 0; j < random_problem.constraints.size(); ++j) {
        EXPECT_EQ(random_problem.problem->GetMultipliers(
                      random_problem.constraints[j].id),
                  start_multipliers[j]);
      }
      continue;
    }
    for (double v : end) EXPECT_TRUE(std::isfinite(v));
    for (const RandomProblem::Block& block : random_problem.blocks) {
      if (!block.quaternion) continue;
      double norm = 0.0;
      for (double v : block.values) norm += v * v;
      EXPECT_NEAR(std::sqrt(norm), 1.0, 1e-9);
    }
    if (summary.termination_type == TerminationType::CONVERGENCE) {
      // Checked from the functions themselves, not from the summary.
      EXPECT_LE(random_problem.Violation(), 1e-5) << summary.FullReport();
      const Solver::Options defaults;
      const double tolerance = defaults.dual_tolerance;
      if (summary.message.find("Function tolerance reached with the "
                               "constraints met") == 0) {
        // Ceres's function test with constraint blocks: only at an iterate
        // that meets primal_tolerance.
        EXPECT_LE(summary.primal_infeasibility, defaults.primal_tolerance);
        EXPECT_LE(summary.complementarity, defaults.primal_tolerance);
      } else if (summary.message.find("Function tolerance") == 0 ||
                 summary.message.find("Parameter tolerance") == 0) {
        // Ceres's tests as such, only where no augmented-Lagrangian row
        // exists.
        EXPECT_EQ(summary.num_constraint_blocks, 0) << summary.message;
      } else if (summary.message.find("rounding level") != std::string::npos) {
        EXPECT_LE(summary.dual_infeasibility, 100.0 * tolerance);
      } else {
        EXPECT_LE(summary.dual_infeasibility, tolerance);
      }
    }
  }
  // The generator makes mostly solvable problems: the test would be empty
  // if most of them failed.
  EXPECT_GT(num_clean_converged, num_clean / 2)
      << num_clean_converged << " of " << num_clean;
  std::string tally;
  for (const auto& [type, count] : outcomes) {
    tally += std::string(ToString(type)) + ": " + std::to_string(count) + "  ";
  }
  std::printf(
      "%d cases (%d without misuse or NaN start, %d of them "
      "converged): %s\n",
      kNumCases, num_clean, num_clean_converged, tally.c_str());
}

}  // namespace
}  // namespace proxnlp
