// Tests of the proxnlp::Problem API: counts, multipliers, ownership, and
// misuse (recorded, reported by IsValid and by Solve, never fatal).

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ceres/ceres.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/proxnlp.h"

namespace proxnlp {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

// c_k(x) = k + Σ_b Σ_i x_b[i], for kNumOutputs outputs and parameter blocks
// of the given sizes. Counts its destructions in *num_deleted (when given),
// so that tests can check that each function is deleted exactly once.
template <int kNumOutputs, int... kBlockSizes>
class CountingFunction final
    : public ceres::SizedCostFunction<kNumOutputs, kBlockSizes...> {
 public:
  explicit CountingFunction(int* num_deleted = nullptr)
      : num_deleted_(num_deleted) {}
  ~CountingFunction() override {
    if (num_deleted_ != nullptr) ++*num_deleted_;
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    constexpr int kSizes[] = {kBlockSizes...};
    double sum = 0.0;
    for (int b = 0; b < static_cast<int>(sizeof...(kBlockSizes)); ++b) {
      for (int i = 0; i < kSizes[b]; ++i) sum += parameters[b][i];
    }
    for (int k = 0; k < kNumOutputs; ++k) residuals[k] = k + sum;
    if (jacobians != nullptr) {
      for (int b = 0; b < static_cast<int>(sizeof...(kBlockSizes)); ++b) {
        if (jacobians[b] == nullptr) continue;
        for (int j = 0; j < kNumOutputs * kSizes[b]; ++j) jacobians[b][j] = 1.0;
      }
    }
    return true;
  }

 private:
  int* num_deleted_;
};

// c(x) ≤ 0, counting its destructions.
class CountingSet final : public ConstraintSet {
 public:
  explicit CountingSet(int* num_deleted) : num_deleted_(num_deleted) {}
  ~CountingSet() override { ++*num_deleted_; }
  std::string Name() const override { return "CountingSet"; }
  void Project(const double* z, int size, double* projection) const override {
    for (int i = 0; i < size; ++i) projection[i] = std::min(z[i], 0.0);
  }
  void ComputeActiveSet(const double* z, int size,
                        bool* active) const override {
    for (int i = 0; i < size; ++i) active[i] = z[i] >= 0.0;
  }

 private:
  int* num_deleted_;
};

// A function that cannot be evaluated anywhere.
class FailingFunction final : public ceres::SizedCostFunction<1, 2> {
 public:
  bool Evaluate(double const* const* /*parameters*/, double* /*residuals*/,
                double** /*jacobians*/) const override {
    return false;
  }
};

// A function that cannot be evaluated where x[0] > 0.
class FailsForPositive final : public ceres::SizedCostFunction<1, 2> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (parameters[0][0] > 0.0) return false;
    residuals[0] = parameters[0][0] + parameters[0][1];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = 1.0;
      jacobians[0][1] = 1.0;
    }
    return true;
  }
};

// A function with no outputs at all (SizedCostFunction cannot express it).
class NoOutputs final : public ceres::CostFunction {
 public:
  NoOutputs() {
    set_num_residuals(0);
    mutable_parameter_block_sizes()->push_back(2);
  }
  bool Evaluate(double const* const* /*parameters*/, double* /*residuals*/,
                double** /*jacobians*/) const override {
    return true;
  }
};

using Scalar2 = CountingFunction<1, 2>;  // one output of a 2-vector
using Vector2 = CountingFunction<2, 2>;  // two outputs of a 2-vector

std::string Errors(const Problem& problem) {
  std::string error;
  EXPECT_FALSE(problem.IsValid(&error));
  return error;
}

// Solve must fail with the recorded misuse and leave x as it was.
void ExpectSolveFailsWith(Problem* problem, const std::string& needle,
                          const double* x, const std::vector<double>& x0) {
  Solver::Summary summary;
  Solve(Solver::Options(), problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message, HasSubstr(needle));
  EXPECT_FALSE(summary.IsSolutionUsable());
  for (size_t i = 0; i < x0.size(); ++i) EXPECT_EQ(x[i], x0[i]) << i;
}

// --- Counts and registration -------------------------------------------------

TEST(ProblemTest, EmptyProblemIsValidAndCountsNothing) {
  Problem problem;
  EXPECT_EQ(problem.NumConstraintBlocks(), 0);
  EXPECT_EQ(problem.NumConstraints(), 0);
  EXPECT_EQ(problem.NumObjectiveTerms(), 0);
  std::string error = "untouched";
  EXPECT_TRUE(problem.IsValid(&error));
  EXPECT_TRUE(problem.IsValid(nullptr));
  ASSERT_NE(problem.objective(), nullptr);
  EXPECT_EQ(problem.objective()->NumParameterBlocks(), 0);
}

TEST(ProblemTest, CountsAcceptedBlocksAndOutputs) {
  double x[2] = {0.0, 0.0};
  double y[3] = {0.0, 0.0, 0.0};
  Problem problem;
  EXPECT_NE(problem.AddEqualityConstraintBlock(new Vector2, x), nullptr);
  EXPECT_NE(problem.AddInequalityConstraintBlock(new Scalar2, {x}), nullptr);
  EXPECT_NE(
      problem.AddConstraintBlock(new CountingFunction<3, 2, 3>,
                                 new BoxSet({-1, -2, -3}, {1, 2, 3}), x, y),
      nullptr);
  EXPECT_NE(problem.AddObjectiveTerm(new CountingFunction<1, 3>, y), nullptr);
  EXPECT_NE(problem.AddObjectiveTerm(new Scalar2, {x}), nullptr);
  EXPECT_EQ(problem.NumConstraintBlocks(), 3);
  EXPECT_EQ(problem.NumConstraints(), 6);
  EXPECT_EQ(problem.NumObjectiveTerms(), 2);
  EXPECT_TRUE(problem.IsValid(nullptr));

  // A rejected block counts for nothing.
  EXPECT_EQ(problem.AddEqualityConstraintBlock(new Vector2, x, y), nullptr);
  EXPECT_EQ(problem.NumConstraintBlocks(), 3);
  EXPECT_EQ(problem.NumConstraints(), 6);
}

TEST(ProblemTest, NewParameterBlocksAreAddedToTheCeresProblem) {
  double x[2] = {0.5, -0.5};
  double y[3] = {1.0, 2.0, 3.0};
  Problem problem;
  problem.AddEqualityConstraintBlock(new Scalar2, x);
  problem.AddObjectiveTerm(new CountingFunction<1, 3>, y);
  ceres::Problem* objective = problem.objective();
  ASSERT_TRUE(objective->HasParameterBlock(x));
  ASSERT_TRUE(objective->HasParameterBlock(y));
  EXPECT_EQ(objective->ParameterBlockSize(x), 2);
  EXPECT_EQ(objective->ParameterBlockSize(y), 3);
  EXPECT_EQ(objective->NumResidualBlocks(), 0);
  // The usual Ceres calls work on them.
  objective->SetParameterLowerBound(x, 0, -1.0);
  EXPECT_EQ(objective->GetParameterLowerBound(x, 0), -1.0);
  objective->SetManifold(y, new ceres::SubsetManifold(3, {1}));
  EXPECT_EQ(objective->ParameterBlockTangentSize(y), 2);
  objective->SetParameterBlockConstant(y);
  EXPECT_TRUE(objective->IsParameterBlockConstant(y));
  // Values are not touched by registration.
  EXPECT_EQ(x[0], 0.5);
  EXPECT_EQ(y[2], 3.0);
}

TEST(ProblemTest, BlocksAlreadyInTheCeresProblemAreReused) {
  double x[2] = {0.0, 0.0};
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(new Scalar2, nullptr, x);
  Problem problem(&ceres_problem);
  EXPECT_EQ(problem.objective(), &ceres_problem);
  EXPECT_NE(problem.AddInequalityConstraintBlock(new Scalar2, x), nullptr);
  EXPECT_EQ(ceres_problem.NumParameterBlocks(), 1);
  EXPECT_TRUE(problem.IsValid(nullptr));
}

// --- Multipliers -------------------------------------------------------------

TEST(ProblemTest, MultipliersAreZeroBeforeSolveAndSetForWarmStart) {
  double x[2] = {0.0, 0.0};
  Problem problem;
  ConstraintBlockId a = problem.AddEqualityConstraintBlock(new Vector2, x);
  ConstraintBlockId b = problem.AddInequalityConstraintBlock(new Scalar2, x);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_THAT(problem.GetMultipliers(a), ElementsAre(0.0, 0.0));
  EXPECT_THAT(problem.GetMultipliers(b), ElementsAre(0.0));

  problem.SetMultipliers(a, {1.5, -2.5});
  problem.SetMultipliers(b, {0.25});
  EXPECT_THAT(problem.GetMultipliers(a), ElementsAre(1.5, -2.5));
  EXPECT_THAT(problem.GetMultipliers(b), ElementsAre(0.25));
  EXPECT_TRUE(problem.IsValid(nullptr));
}

TEST(ProblemTest, GetMultipliersOfUnknownIdIsEmpty) {
  double x[2] = {0.0, 0.0};
  Problem problem, other;
  ConstraintBlockId foreign = other.AddEqualityConstraintBlock(new Scalar2, x);
  ASSERT_NE(foreign, nullptr);
  EXPECT_THAT(problem.GetMultipliers(nullptr), IsEmpty());
  EXPECT_THAT(problem.GetMultipliers(foreign), IsEmpty());
  // Reading is not a misuse.
  EXPECT_TRUE(problem.IsValid(nullptr));
}

TEST(ProblemTest, SetMultipliersOfWrongSizeIsRecorded) {
  double x[2] = {1.0, 2.0};
  Problem problem;
  ConstraintBlockId id = problem.AddEqualityConstraintBlock(new Vector2, x);
  problem.SetMultipliers(id, {1.0, 2.0, 3.0});
  EXPECT_THAT(problem.GetMultipliers(id), ElementsAre(0.0, 0.0));
  const std::string error = Errors(problem);
  EXPECT_THAT(error, AllOf(HasSubstr("SetMultipliers"), HasSubstr("3"),
                           HasSubstr("2 outputs")));
  ExpectSolveFailsWith(&problem, "SetMultipliers", x, {1.0, 2.0});
}

TEST(ProblemTest, SetMultipliersNonFiniteIsRecorded) {
  for (double bad : {std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    double x[2] = {1.0, 2.0};
    Problem problem;
    ConstraintBlockId id = problem.AddEqualityConstraintBlock(new Vector2, x);
    problem.SetMultipliers(id, {0.5, bad});
    EXPECT_THAT(problem.GetMultipliers(id), ElementsAre(0.0, 0.0)) << bad;
    EXPECT_THAT(Errors(problem),
                AllOf(HasSubstr("SetMultipliers"), HasSubstr("finite")))
        << bad;
    ExpectSolveFailsWith(&problem, "SetMultipliers", x, {1.0, 2.0});
  }
}

TEST(ProblemTest, SetMultipliersOfUnknownIdIsRecorded) {
  double x[2] = {0.0, 0.0};
  Problem problem, other;
  ConstraintBlockId foreign = other.AddEqualityConstraintBlock(new Scalar2, x);
  problem.SetMultipliers(foreign, {1.0});
  EXPECT_THAT(Errors(problem), HasSubstr("SetMultipliers"));
  EXPECT_THAT(other.GetMultipliers(foreign), ElementsAre(0.0));
  EXPECT_TRUE(other.IsValid(nullptr));
}

// r = x − (1, 2), and x0 + x1 = 1 after an inactive x0 ≤ 5: the solution
// is x = (0, 1) with the equality's multiplier 1 (∇F + λ(1, 1) = 0).
struct FromOneTwo {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - T(1.0);
    r[1] = x[1] - T(2.0);
    return true;
  }
};
struct SumIsOne {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] + x[1] - T(1.0);
    return true;
  }
};
struct FirstAtMostFive {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] - T(5.0);
    return true;
  }
};

struct WarmStartedProblem {
  WarmStartedProblem() {
    problem.objective()->AddResidualBlock(
        new ceres::AutoDiffCostFunction<FromOneTwo, 2, 2>(new FromOneTwo),
        nullptr, x);
    inequality = problem.AddInequalityConstraintBlock(
        new AutoDiffFunction<FirstAtMostFive, 1, 2>(new FirstAtMostFive), x);
    equality = problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<SumIsOne, 1, 2>(new SumIsOne), x);
  }
  void ExpectSolved() {
    Solver::Summary summary;
    Solve(Solver::Options(), &problem, &summary);
    ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
        << summary.FullReport();
    EXPECT_NEAR(x[0], 0.0, 1e-6);
    EXPECT_NEAR(x[1], 1.0, 1e-6);
    ASSERT_EQ(problem.GetMultipliers(equality).size(), 1u);
    EXPECT_NEAR(problem.GetMultipliers(equality)[0], 1.0, 1e-6);
  }
  double x[2] = {3.0, -1.0};
  Problem problem;
  ConstraintBlockId inequality = nullptr;
  ConstraintBlockId equality = nullptr;
};

// A rejected warm start fails every Solve until it is corrected, naming the
// block (by the number other messages use) and the rule; the corrected call
// is then used, and the problem solves as if the misuse never happened.
TEST(ProblemTest, WrongSizeSetMultipliersIsCorrectedByAValidCall) {
  WarmStartedProblem warm;
  warm.problem.SetMultipliers(warm.equality, {1.0, 2.0});
  for (int attempt = 0; attempt < 2; ++attempt) {
    Solver::Summary summary;
    Solve(Solver::Options(), &warm.problem, &summary);
    EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
    EXPECT_THAT(summary.message,
                AllOf(HasSubstr("SetMultipliers: constraint block #2 "
                                "(EqualitySet)"),
                      HasSubstr("2 multipliers given for a constraint block "
                                "with 1 outputs"),
                      HasSubstr("one multiplier per output")));
    EXPECT_EQ(warm.x[0], 3.0);
    EXPECT_EQ(warm.x[1], -1.0);
  }
  // A valid call on another block does not excuse this one.
  warm.problem.SetMultipliers(warm.inequality, {0.0});
  EXPECT_THAT(Errors(warm.problem), HasSubstr("constraint block #2"));

  warm.problem.SetMultipliers(warm.equality, {0.75});
  EXPECT_TRUE(warm.problem.IsValid(nullptr));
  EXPECT_THAT(warm.problem.GetMultipliers(warm.equality), ElementsAre(0.75));
  warm.ExpectSolved();
}

TEST(ProblemTest, NonFiniteSetMultipliersIsCorrectedByAValidCall) {
  WarmStartedProblem warm;
  warm.problem.SetMultipliers(warm.inequality,
                              {std::numeric_limits<double>::quiet_NaN()});
  EXPECT_THAT(Errors(warm.problem),
              AllOf(HasSubstr("constraint block #1 (NegativeOrthantSet)"),
                    HasSubstr("multiplier 0 is not finite")));
  warm.problem.SetMultipliers(warm.inequality, {0.0});
  EXPECT_TRUE(warm.problem.IsValid(nullptr));
  warm.ExpectSolved();
}

TEST(ProblemTest, UnknownIdSetMultipliersIsClearedByTheNextValidCall) {
  WarmStartedProblem warm;
  Problem other;
  double y[2] = {0.0, 0.0};
  ConstraintBlockId foreign = other.AddEqualityConstraintBlock(new Scalar2, y);
  warm.problem.SetMultipliers(foreign, {1.0});
  EXPECT_THAT(Errors(warm.problem), HasSubstr("not a constraint block"));
  warm.problem.SetMultipliers(warm.equality, {1.0});
  EXPECT_TRUE(warm.problem.IsValid(nullptr));
  warm.ExpectSolved();
}

// --- Ownership ---------------------------------------------------------------

TEST(ProblemTest, TakesOwnershipOfFunctionsAndDeletesASharedSetOnce) {
  int functions_deleted = 0, sets_deleted = 0;
  double x[2] = {0.0, 0.0};
  double y[2] = {0.0, 0.0};
  {
    Problem problem;
    CountingSet* shared_set = new CountingSet(&sets_deleted);
    EXPECT_NE(problem.AddConstraintBlock(new Scalar2(&functions_deleted),
                                         shared_set, x),
              nullptr);
    EXPECT_NE(problem.AddConstraintBlock(new Scalar2(&functions_deleted),
                                         shared_set, y),
              nullptr);
    EXPECT_NE(problem.AddObjectiveTerm(new Scalar2(&functions_deleted), x),
              nullptr);
    EXPECT_EQ(functions_deleted, 0);
    EXPECT_EQ(sets_deleted, 0);
  }
  EXPECT_EQ(functions_deleted, 3);
  EXPECT_EQ(sets_deleted, 1);
}

TEST(ProblemTest, DeletesASharedFunctionOnce) {
  int functions_deleted = 0;
  double x[2] = {0.0, 0.0};
  double y[2] = {0.0, 0.0};
  {
    Problem problem;
    Scalar2* shared = new Scalar2(&functions_deleted);
    problem.AddEqualityConstraintBlock(shared, x);
    problem.AddInequalityConstraintBlock(shared, y);
    problem.AddObjectiveTerm(shared, y);
    EXPECT_TRUE(problem.IsValid(nullptr));
  }
  EXPECT_EQ(functions_deleted, 1);
}

TEST(ProblemTest, DoNotTakeOwnershipLeavesFunctionsAndSetsToTheCaller) {
  int functions_deleted = 0, sets_deleted = 0;
  double x[2] = {0.0, 0.0};
  Scalar2 constraint(&functions_deleted);
  Scalar2 term(&functions_deleted);
  CountingSet set(&sets_deleted);
  {
    Problem::Options options;
    options.function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    options.constraint_set_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    Problem problem(options);
    EXPECT_NE(problem.AddConstraintBlock(&constraint, &set, x), nullptr);
    EXPECT_NE(problem.AddObjectiveTerm(&term, x), nullptr);
    // Rejected blocks are not owned either.
    EXPECT_EQ(problem.AddConstraintBlock(&constraint, &set, x, x), nullptr);
  }
  EXPECT_EQ(functions_deleted, 0);
  EXPECT_EQ(sets_deleted, 0);
}

TEST(ProblemTest, OwnershipOfFunctionsAndSetsIsChosenSeparately) {
  int functions_deleted = 0, sets_deleted = 0;
  double x[2] = {0.0, 0.0};
  Scalar2 borrowed_function(&functions_deleted);
  {
    Problem::Options options;
    options.function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    Problem problem(options);
    problem.AddConstraintBlock(&borrowed_function,
                               new CountingSet(&sets_deleted), x);
  }
  EXPECT_EQ(functions_deleted, 0);
  EXPECT_EQ(sets_deleted, 1);

  CountingSet borrowed_set(&sets_deleted);
  {
    Problem::Options options;
    options.constraint_set_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    Problem problem(options);
    problem.AddConstraintBlock(new Scalar2(&functions_deleted), &borrowed_set,
                               x);
  }
  EXPECT_EQ(functions_deleted, 1);
  EXPECT_EQ(sets_deleted, 1);
}

TEST(ProblemTest, RejectedBlocksAreOwnedLikeAcceptedOnes) {
  int functions_deleted = 0, sets_deleted = 0;
  double x[2] = {0.0, 0.0};
  double y[3] = {0.0, 0.0, 0.0};
  {
    Problem problem;
    problem.objective()->AddParameterBlock(y, 3);
    // Null set: the function is still owned.
    EXPECT_EQ(
        problem.AddConstraintBlock(new Scalar2(&functions_deleted), nullptr, x),
        nullptr);
    // Null function: the set is still owned.
    EXPECT_EQ(
        problem.AddConstraintBlock(nullptr, new CountingSet(&sets_deleted), x),
        nullptr);
    // Wrong block size, and a bad objective term.
    EXPECT_EQ(problem.AddConstraintBlock(new Scalar2(&functions_deleted),
                                         new CountingSet(&sets_deleted), y),
              nullptr);
    EXPECT_EQ(problem.AddObjectiveTerm(new Vector2(&functions_deleted), x),
              nullptr);
    EXPECT_EQ(functions_deleted, 0);
    EXPECT_EQ(sets_deleted, 0);
  }
  EXPECT_EQ(functions_deleted, 3);
  EXPECT_EQ(sets_deleted, 2);
}

TEST(ProblemTest, BorrowedCeresProblemOutlivesTheProblem) {
  int functions_deleted = 0;
  double x[2] = {1.0, 2.0};
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(new Scalar2(&functions_deleted), nullptr, x);
  {
    Problem problem(&ceres_problem);
    problem.AddEqualityConstraintBlock(new Scalar2(&functions_deleted), x);
  }
  // Only the constraint function went with the Problem; the residual block
  // still belongs to, and works in, the ceres::Problem.
  EXPECT_EQ(functions_deleted, 1);
  EXPECT_EQ(ceres_problem.NumResidualBlocks(), 1);
  double cost = 0.0;
  ASSERT_TRUE(ceres_problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost,
                                     nullptr, nullptr, nullptr));
  EXPECT_EQ(cost, 0.5 * 3.0 * 3.0);
}

// --- Misuse ------------------------------------------------------------------
//
// Each case adds a good block first, so that the bad one is "constraint block
// #2": the message must name it and the rule, Add* must return nullptr, and
// Solve must fail with that message without touching x.

class ProblemMisuseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NE(problem_.AddInequalityConstraintBlock(new Scalar2, x_), nullptr);
  }

  void ExpectRejected(ConstraintBlockId id, const std::string& rule) {
    EXPECT_EQ(id, nullptr);
    EXPECT_EQ(problem_.NumConstraintBlocks(), 1);
    const std::string error = Errors(problem_);
    EXPECT_THAT(error, HasSubstr("constraint block #2"));
    EXPECT_THAT(error, HasSubstr(rule));
    ExpectSolveFailsWith(&problem_, "constraint block #2", x_, {0.5, -0.25});
    ExpectSolveFailsWith(&problem_, rule, x_, {0.5, -0.25});
  }

  double x_[2] = {0.5, -0.25};
  Problem problem_;
};

TEST_F(ProblemMisuseTest, NullFunction) {
  ExpectRejected(problem_.AddEqualityConstraintBlock(nullptr, x_),
                 "the function is null");
}

TEST_F(ProblemMisuseTest, NullSet) {
  ExpectRejected(problem_.AddConstraintBlock(new Scalar2, nullptr, x_),
                 "the constraint set is null");
}

TEST_F(ProblemMisuseTest, TooManyParameterBlocks) {
  double y[2] = {0.0, 0.0};
  ExpectRejected(problem_.AddEqualityConstraintBlock(new Scalar2, x_, y),
                 "expects 1 parameter blocks but 2 were given");
  // The extra block was not registered either.
  EXPECT_FALSE(problem_.objective()->HasParameterBlock(y));
}

TEST_F(ProblemMisuseTest, TooFewParameterBlocks) {
  ExpectRejected(problem_.AddEqualityConstraintBlock(
                     new CountingFunction<1, 2, 2>, std::vector<double*>{x_}),
                 "expects 2 parameter blocks but 1 were given");
}

TEST_F(ProblemMisuseTest, NullParameterBlock) {
  ExpectRejected(problem_.AddEqualityConstraintBlock(
                     new Scalar2, std::vector<double*>{nullptr}),
                 "parameter block 0 is null");
}

TEST_F(ProblemMisuseTest, RepeatedParameterBlock) {
  ExpectRejected(problem_.AddEqualityConstraintBlock(
                     new CountingFunction<1, 2, 2>, x_, x_),
                 "the same block");
}

TEST_F(ProblemMisuseTest, SizeDisagreesWithCeresProblem) {
  // x_ is known to objective() with size 2.
  ExpectRejected(
      problem_.AddEqualityConstraintBlock(new CountingFunction<1, 3>, x_),
      "size 3 in the function but size 2 in the ceres::Problem");
  EXPECT_EQ(problem_.objective()->ParameterBlockSize(x_), 2);
}

TEST_F(ProblemMisuseTest, BoxSetOfWrongSize) {
  ExpectRejected(problem_.AddConstraintBlock(
                     new Vector2, new BoxSet({0, 0, 0}, {1, 1, 1}), x_),
                 "BoxSet: the bounds have 3 entries but the constraint "
                 "function has 2 outputs");
}

TEST_F(ProblemMisuseTest, BoxSetWithLowerAboveUpper) {
  ExpectRejected(
      problem_.AddConstraintBlock(new Vector2, new BoxSet({0, 2}, {1, 1}), x_),
      "lower[1] = 2 > upper[1] = 1");
}

TEST_F(ProblemMisuseTest, FunctionWithoutOutputs) {
  ExpectRejected(problem_.AddEqualityConstraintBlock(new NoOutputs, x_),
                 "0 outputs");
}

TEST(ProblemTest, ObjectiveTermWithTwoOutputsIsRejected) {
  double x[2] = {0.5, -0.25};
  Problem problem;
  EXPECT_NE(problem.AddObjectiveTerm(new Scalar2, x), nullptr);
  EXPECT_EQ(problem.AddObjectiveTerm(new Vector2, x), nullptr);
  EXPECT_EQ(problem.AddObjectiveTerm(nullptr, x), nullptr);
  EXPECT_EQ(problem.NumObjectiveTerms(), 1);
  const std::string error = Errors(problem);
  EXPECT_THAT(error, HasSubstr("objective term #2"));
  EXPECT_THAT(error, HasSubstr("2 outputs"));
  EXPECT_THAT(error, HasSubstr("exactly 1"));
  EXPECT_THAT(error, HasSubstr("objective term #3"));
  ExpectSolveFailsWith(&problem, "objective term #2", x, {0.5, -0.25});
}

TEST(ProblemTest, EveryMisuseIsReportedOnItsOwnLine) {
  double x[2] = {0.0, 0.0};
  Problem problem;
  problem.AddEqualityConstraintBlock(nullptr, x);
  problem.AddInequalityConstraintBlock(new Scalar2, x);
  problem.AddConstraintBlock(new Scalar2, nullptr, x);
  const std::string error = Errors(problem);
  EXPECT_THAT(error, HasSubstr("constraint block #1"));
  EXPECT_THAT(error, HasSubstr("constraint block #3"));
  EXPECT_THAT(error, ::testing::Not(HasSubstr("constraint block #2")));
  EXPECT_EQ(std::count(error.begin(), error.end(), '\n'), 1);
  EXPECT_EQ(problem.NumConstraintBlocks(), 1);
}

// --- Evaluation failures at the start point ----------------------------------

TEST(ProblemTest, FunctionFailingAtTheStartMakesSolveFail) {
  double x[2] = {0.5, -0.25};
  Problem problem;
  problem.objective()->AddResidualBlock(new Scalar2, nullptr, x);
  ConstraintBlockId id =
      problem.AddEqualityConstraintBlock(new FailingFunction, x);
  ASSERT_NE(id, nullptr);
  problem.SetMultipliers(id, {0.75});
  ASSERT_TRUE(problem.IsValid(nullptr));
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message, HasSubstr("initial point"));
  EXPECT_FALSE(summary.IsSolutionUsable());
  EXPECT_EQ(x[0], 0.5);
  EXPECT_EQ(x[1], -0.25);
  EXPECT_THAT(problem.GetMultipliers(id), ElementsAre(0.75));
}

TEST(ProblemTest, ObjectiveTermFailingAtTheStartMakesSolveFail) {
  double x[2] = {0.5, -0.25};
  Problem problem;
  problem.AddObjectiveTerm(new FailsForPositive, x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_EQ(x[0], 0.5);
  EXPECT_EQ(x[1], -0.25);
}

TEST(ProblemTest, SolveOfNullProblemFails) {
  Solver::Summary summary;
  Solve(Solver::Options(), nullptr, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message, HasSubstr("Problem is null"));
}

}  // namespace
}  // namespace proxnlp
