// The driver every KKT solver runs, through a solver whose factorisation is
// a dense LU of a slightly perturbed K(δ) (so that the first solve is
// inexact and refinement has work to do) and whose inertia test is scripted.
#include "kkt_solver_base.h"

#include <limits>
#include <string>
#include <vector>

#include "Eigen/Dense"
#include "gtest/gtest.h"
#include "kkt_solver.h"
#include "kkt_test_utils.h"

namespace proxnlp::internal {
namespace {

using Eigen::MatrixXd;

class ScriptedKktSolver final : public KktSolverBase {
 public:
  ScriptedKktSolver(const KktSolverOptions& options, const KktProblem& p)
      : KktSolverBase(options, p.hessian, p.jacobian), problem_(p) {}

  // δ at and above which the factorisation shows the wanted inertia.
  double wanted_from = 0.0;
  // The trial (0-based) whose inertia cannot be decided; −1: none.
  int undecided_trial = -1;
  bool solves = true;
  bool accepts = true;
  // The δ of every Factorize, in order.
  std::vector<double> trials;

 private:
  void AssembleValues(const SparseMatrix& hessian, const SparseMatrix& jacobian,
                      const std::vector<bool>& active, double mu) override {
    problem_.hessian = hessian;
    problem_.jacobian = jacobian;
    problem_.active = active;
    problem_.mu = mu;
  }

  Inertia Factorize(double delta, std::string* rejection) override {
    trials.push_back(delta);
    if (static_cast<int>(trials.size()) - 1 == undecided_trial) {
      *rejection = "scripted: undecided";
      return Inertia::kUndecided;
    }
    if (delta < wanted_from) {
      *rejection = "scripted: wrong inertia";
      return Inertia::kWrong;
    }
    MatrixXd perturbed = DenseKkt(problem_, delta);
    perturbed *= 1.0 + 1e-4;
    lu_.compute(perturbed);
    return Inertia::kWanted;
  }

  bool SolveInPlace(const SparseMatrix& /*jacobian*/, Vector* b) override {
    if (!solves) return false;
    *b = lu_.solve(*b);
    return true;
  }

  bool AcceptsRefinedStep(double /*residual_norm*/,
                          double /*scale*/) const override {
    return accepts;
  }

  KktProblem problem_;
  Eigen::FullPivLU<MatrixXd> lu_;
};

KktProblem SmallProblem() {
  Vector eigenvalues(4);
  eigenvalues << 1.0, 2.0, 3.0, 4.0;
  KktProblem p = MakeProblem(eigenvalues, 2, 0.1, 200);
  p.active = {true, false};
  return p;
}

KktSolverBase::SolveOutcome TrySolve(ScriptedKktSolver* solver,
                                     const KktProblem& p, KktStep* step,
                                     std::string* error) {
  return solver->TrySolve(p.hessian, p.jacobian, p.active, p.mu, p.r_x,
                          p.r_lambda, &step->dx, &step->dlambda, &step->stats,
                          error);
}

TEST(KktSolverBase, TakesTheFirstWantedRegularizationAndRefinesAgainstIt) {
  const KktProblem p = SmallProblem();
  ScriptedKktSolver solver(KktSolverOptions(), p);
  solver.wanted_from = 1e-6;
  KktStep step;
  std::string error;
  ASSERT_EQ(TrySolve(&solver, p, &step, &error),
            KktSolverBase::SolveOutcome::kSolved)
      << error;
  EXPECT_EQ(solver.trials, (std::vector<double>{0.0, 1e-8, 1e-6}));
  EXPECT_EQ(step.stats.num_factorizations, 3);
  EXPECT_EQ(step.stats.regularization, 1e-6);
  EXPECT_EQ(solver.last_factorization_regularization(), 1e-6);
  // The factor is off by 1e-4, so the unrefined step is too; refinement
  // against K(δ) (not K(0)) brings it to the tolerance.
  EXPECT_GE(step.stats.num_refinement_steps, 2);
  EXPECT_LE(RelativeResidual(p, 1e-6, step), 1e-14);
  const Vector residual = DenseKkt(p, 1e-6) * step.Stacked() + p.Rhs();
  EXPECT_NEAR(step.stats.residual_norm, residual.lpNorm<Eigen::Infinity>(),
              1e-13);

  // The next solve starts again at 0, then near the previous δ.
  solver.trials.clear();
  ASSERT_EQ(TrySolve(&solver, p, &step, &error),
            KktSolverBase::SolveOutcome::kSolved)
      << error;
  ASSERT_GE(solver.trials.size(), 2u);
  EXPECT_EQ(solver.trials[0], 0.0);
  EXPECT_EQ(solver.trials[1], 1e-6 / 3.0);
}

TEST(KktSolverBase, RefinementStopsAtMaxNumRefinementSteps) {
  const KktProblem p = SmallProblem();
  KktSolverOptions options;
  options.max_num_refinement_steps = 1;
  ScriptedKktSolver solver(options, p);
  KktStep step;
  std::string error;
  ASSERT_EQ(TrySolve(&solver, p, &step, &error),
            KktSolverBase::SolveOutcome::kSolved)
      << error;
  EXPECT_EQ(step.stats.num_refinement_steps, 1);
  EXPECT_GT(RelativeResidual(p, 0.0, step), 1e-14);
  EXPECT_LE(RelativeResidual(p, 0.0, step), 1e-6);
}

TEST(KktSolverBase, NoRegularizationNamesWhatTheLastTrialShowed) {
  const KktProblem p = SmallProblem();
  KktSolverOptions options;
  options.max_regularization = 1e-4;
  ScriptedKktSolver solver(options, p);
  solver.wanted_from = std::numeric_limits<double>::infinity();
  KktStep step;
  std::string error;
  EXPECT_EQ(TrySolve(&solver, p, &step, &error),
            KktSolverBase::SolveOutcome::kNoRegularization);
  // 0, then min_regularization growing by 100 up to max_regularization.
  ASSERT_EQ(solver.trials.size(), 4u);
  EXPECT_EQ(solver.trials[1], 1e-8);
  EXPECT_DOUBLE_EQ(solver.trials[3], 1e-4);
  EXPECT_EQ(step.stats.num_factorizations, 4);
  EXPECT_NE(error.find("scripted: wrong inertia"), std::string::npos) << error;
  EXPECT_FALSE(solver.Solve(p.hessian, p.jacobian, p.active, p.mu, p.r_x,
                            p.r_lambda, &step.dx, &step.dlambda, nullptr,
                            &error));
}

// An undecided inertia, a failed solve and a refused step end the solve at
// once, as kInaccurate, and leave no factorisation to apply.
TEST(KktSolverBase, InaccurateOutcomesLeaveNoFactorization) {
  const KktProblem p = SmallProblem();
  for (int failure = 0; failure < 3; ++failure) {
    SCOPED_TRACE(failure);
    ScriptedKktSolver solver(KktSolverOptions(), p);
    KktStep step;
    std::string error;
    ASSERT_EQ(TrySolve(&solver, p, &step, &error),
              KktSolverBase::SolveOutcome::kSolved);
    solver.trials.clear();
    solver.undecided_trial = failure == 0 ? 0 : -1;
    solver.solves = failure != 1;
    solver.accepts = failure != 2;
    error.clear();
    EXPECT_EQ(TrySolve(&solver, p, &step, &error),
              KktSolverBase::SolveOutcome::kInaccurate);
    EXPECT_FALSE(error.empty());
    EXPECT_EQ(solver.trials.size(), 1u);
    solver.solves = true;
    Vector z = Vector::Ones(p.n() + p.m());
    EXPECT_FALSE(solver.ApplyLastFactorization(p.jacobian, &z));
  }
}

// `p` with J of ones except at (row, column), outside its pattern.
KktProblem WithJacobianEntryMissing(const KktProblem& p, int row, int column) {
  KktProblem missing = p;
  missing.jacobian = AllEntries(MatrixXd::Ones(2, 4));
  missing.jacobian.coeffRef(row, column) = 0.0;
  missing.jacobian.prune(0.0);
  return missing;
}

// A solver created for `created_for` refuses `given`, before any trial.
void ExpectPatternRejected(const KktProblem& created_for,
                           const KktProblem& given) {
  ScriptedKktSolver created(KktSolverOptions(), created_for);
  KktStep step;
  std::string error;
  EXPECT_EQ(TrySolve(&created, given, &step, &error),
            KktSolverBase::SolveOutcome::kInvalidInput);
  EXPECT_NE(error.find("pattern"), std::string::npos) << error;
  EXPECT_TRUE(created.trials.empty());
}

// The pattern check compares row indices, not only their number.
TEST(KktSolverBase, RejectsAPatternWithTheSameNumberOfEntries) {
  const KktProblem p = SmallProblem();
  ScriptedKktSolver solver(KktSolverOptions(), p);
  KktStep step;
  std::string error;
  ASSERT_EQ(TrySolve(&solver, p, &step, &error),
            KktSolverBase::SolveOutcome::kSolved);

  // J with every entry but (0, 1), and with every entry but (1, 2).
  const KktProblem moved = WithJacobianEntryMissing(p, 0, 1);
  ExpectPatternRejected(WithJacobianEntryMissing(p, 1, 2), moved);

  // An invalid call keeps the last factorisation.
  Vector z = Vector::Ones(p.n() + p.m());
  EXPECT_EQ(TrySolve(&solver, moved, &step, &error),
            KktSolverBase::SolveOutcome::kInvalidInput);
  EXPECT_TRUE(solver.ApplyLastFactorization(p.jacobian, &z));
}

// The fingerprint reads the pattern, not its storage: the same pattern left
// uncompressed (as insert() leaves it) is accepted, and an entry moved to
// another column with the same number of entries is not.
TEST(KktSolverBase, PatternCheckReadsEntriesNotStorage) {
  const KktProblem p = SmallProblem();
  KktProblem uncompressed = p;
  uncompressed.jacobian.uncompress();
  ASSERT_FALSE(uncompressed.jacobian.isCompressed());
  ScriptedKktSolver solver(KktSolverOptions(), p);
  KktStep step;
  std::string error;
  EXPECT_EQ(TrySolve(&solver, uncompressed, &step, &error),
            KktSolverBase::SolveOutcome::kSolved)
      << error;

  // Every entry of J but (0, 0), and every entry but (0, 1): the same rows
  // in each column but the first two.
  ExpectPatternRejected(WithJacobianEntryMissing(p, 0, 0),
                        WithJacobianEntryMissing(p, 0, 1));
}

}  // namespace
}  // namespace proxnlp::internal
