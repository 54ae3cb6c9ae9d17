// Tests of SolveStructure: which changes of a problem make the structure of
// its last solve unusable (Serves), and that a Solve reusing it gives the
// solve of a new Problem, step for step.

#include "solve_structure.h"

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "ceres/ceres.h"
#include "gtest/gtest.h"
#include "minimizer_test_utils.h"
#include "program.h"
#include "proxnlp/proxnlp.h"
#include "test_problems.h"

namespace proxnlp::internal::test {
namespace {

using proxnlp::testing::Hs71;

Program Built(Problem* problem) {
  Program program;
  std::string error;
  EXPECT_TRUE(BuildProgram(problem, &program, &error)) << error;
  return program;
}

// Each structural change, applied to a fresh HS71, makes the structure
// built before it unusable; building again from the same problem does not.
TEST(SolveStructure, ServesTheSameStructureOnly) {
  {
    Hs71 hs71;
    const SolveStructure kept(Built(&hs71.problem));
    EXPECT_TRUE(kept.Serves(Built(&hs71.problem)));
    // Values and multipliers are not structure.
    hs71.x[0] = 3.0;
    hs71.problem.SetMultipliers(hs71.equality, {2.0});
    EXPECT_TRUE(kept.Serves(Built(&hs71.problem)));
  }
  auto changed = [](const std::function<void(Hs71*)>& change) {
    Hs71 hs71;
    const SolveStructure kept(Built(&hs71.problem));
    change(&hs71);
    return !kept.Serves(Built(&hs71.problem));
  };
  EXPECT_TRUE(changed([](Hs71* p) {
    p->problem.objective()->SetParameterUpperBound(p->x, 2, 4.5);
  }));
  {
    // A block made constant: HS71 with a second block y.
    Hs71 hs71;
    double y[1] = {0.0};
    hs71.problem.objective()->AddResidualBlock(OffsetResidual<1>({1.0}),
                                               nullptr, y);
    const SolveStructure kept(Built(&hs71.problem));
    hs71.problem.objective()->SetParameterBlockConstant(y);
    EXPECT_FALSE(kept.Serves(Built(&hs71.problem)));
  }
  EXPECT_TRUE(changed([](Hs71* p) {
    p->problem.AddEqualityConstraintBlock(
        AffineFunction<1, 4>({1.0, 0.0, 0.0, 0.0}, {1.0}), p->x);
  }));
  EXPECT_TRUE(changed([](Hs71* p) {
    p->problem.objective()->AddResidualBlock(
        OffsetResidual<4>({1.0, 1.0, 1.0, 1.0}), nullptr, p->x);
  }));
  EXPECT_TRUE(changed([](Hs71* p) {
    p->problem.objective()->SetManifold(
        p->x, new ceres::SubsetManifold(4, {3}));
  }));
}

// The iterations, the solution and the multipliers of a re-solve that
// reuses the structure are those of a new Problem's solve from the same
// start; a structural change in between is seen and rebuilt.
TEST(SolveStructure, AReusedStructureSolvesAsANewOne) {
  Solver::Options options;
  options.linear_solver_type = LinearSolverType::SPARSE_CHOLESKY;
  const double start[4] = {1.0, 5.0, 5.0, 1.0};

  Hs71 reference(start);
  Solver::Summary fresh;
  Solve(options, &reference.problem, &fresh);
  ASSERT_EQ(fresh.termination_type, TerminationType::CONVERGENCE);
  EXPECT_FALSE(fresh.structure_reused);

  Hs71 hs71(start);
  Solver::Summary first, again;
  Solve(options, &hs71.problem, &first);
  std::copy(start, start + 4, hs71.x);
  hs71.problem.SetMultipliers(hs71.equality, {0.0});
  hs71.problem.SetMultipliers(hs71.inequality, {0.0});
  Solve(options, &hs71.problem, &again);
  EXPECT_TRUE(again.structure_reused);
  ASSERT_EQ(again.num_iterations, fresh.num_iterations);
  EXPECT_EQ(again.num_factorizations, fresh.num_factorizations);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(hs71.x[i], reference.x[i]) << i;
  EXPECT_EQ(hs71.problem.GetMultipliers(hs71.equality),
            reference.problem.GetMultipliers(reference.equality));
  for (size_t k = 0; k < fresh.iterations.size(); ++k) {
    EXPECT_EQ(again.iterations[k].cost, fresh.iterations[k].cost) << k;
    EXPECT_EQ(again.iterations[k].regularization,
              fresh.iterations[k].regularization)
        << k;
  }

  // A tighter bound, x₃ ≤ 3.5 (3.82 at the solution): rebuilt, and met.
  hs71.problem.objective()->SetParameterUpperBound(hs71.x, 2, 3.5);
  Solver::Summary bounded;
  Solve(options, &hs71.problem, &bounded);
  EXPECT_FALSE(bounded.structure_reused);
  ASSERT_EQ(bounded.termination_type, TerminationType::CONVERGENCE);
  EXPECT_LE(hs71.x[2], 3.5 + 1e-9);

  // Other options that shape the structure rebuild it too.
  options.linear_solver_type = LinearSolverType::DENSE_LDLT;
  Solver::Summary dense;
  Solve(options, &hs71.problem, &dense);
  EXPECT_FALSE(dense.structure_reused);
  Solve(options, &hs71.problem, &dense);
  EXPECT_TRUE(dense.structure_reused);
  EXPECT_EQ(dense.num_iterations, 0);  // already converged
}

}  // namespace
}  // namespace proxnlp::internal::test
