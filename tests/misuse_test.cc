// Misuse of the public API, one test per rule not already covered by
// problem_test.cc, program_test.cc and solver_options_test.cc. Every misuse
// must be recorded (and logged) where it happens, make Solve return FAILURE
// with a message naming the block and the rule, and leave the user's
// parameter values and multipliers exactly as they were.

#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "ceres/ceres.h"
#include "glog/logging.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/proxnlp.h"

namespace proxnlp {
namespace {

using ::testing::HasSubstr;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// c_k(x) = offset + Σ x_i for every output k, optionally overridden by a
// fixed `value` (NaN, ±∞) to model a function that breaks at the start point.
template <int kNumOutputs, int kSize>
class Linear final : public ceres::SizedCostFunction<kNumOutputs, kSize> {
 public:
  explicit Linear(double offset = 0.0, bool use_value = false,
                  double value = 0.0)
      : offset_(offset), use_value_(use_value), value_(value) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    double sum = offset_;
    for (int i = 0; i < kSize; ++i) sum += parameters[0][i];
    for (int k = 0; k < kNumOutputs; ++k) {
      residuals[k] = use_value_ ? value_ : sum;
    }
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int j = 0; j < kNumOutputs * kSize; ++j) jacobians[0][j] = 1.0;
    }
    return true;
  }

 private:
  double offset_;
  bool use_value_;
  double value_;
};

using Scalar2 = Linear<1, 2>;
using Vector2 = Linear<2, 2>;

// A function whose only parameter block has size 0, which SizedCostFunction
// cannot express.
class EmptyBlockFunction final : public ceres::CostFunction {
 public:
  EmptyBlockFunction() {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(0);
  }
  bool Evaluate(double const* const* /*parameters*/, double* residuals,
                double** /*jacobians*/) const override {
    residuals[0] = 0.0;
    return true;
  }
};

// Captures what glog logs, so that a test can check that a misuse is logged
// when it happens (not only reported later by Solve).
class LogCapture : public google::LogSink {
 public:
  LogCapture() { google::AddLogSink(this); }
  ~LogCapture() override { google::RemoveLogSink(this); }

  void send(google::LogSeverity severity, const char* /*full_filename*/,
            const char* /*base_filename*/, int /*line*/,
            const google::LogMessageTime& /*time*/, const char* message,
            size_t message_len) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (severity >= google::GLOG_ERROR) {
      text_.append(message, message_len).append("\n");
    }
  }

  std::string text() {
    std::lock_guard<std::mutex> lock(mutex_);
    return text_;
  }

 private:
  std::mutex mutex_;
  std::string text_;
};

// A small valid problem: min ½‖x − (1, 2)‖² s.t. x0 + x1 ≤ 1, with a
// multiplier warm start, so that a test can check that FAILURE touches
// neither x nor λ.
struct ValidProblem {
  ValidProblem() {
    problem.objective()->AddResidualBlock(
        new ceres::AutoDiffCostFunction<ToTarget, 2, 2>(new ToTarget), nullptr,
        x);
    constraint = problem.AddInequalityConstraintBlock(new Scalar2(-1.0), x);
    problem.SetMultipliers(constraint, {0.125});
  }

  struct ToTarget {
    template <typename T>
    bool operator()(const T* x, T* r) const {
      r[0] = x[0] - T(1.0);
      r[1] = x[1] - T(2.0);
      return true;
    }
  };

  double x[2] = {0.5, -0.25};
  Problem problem;
  ConstraintBlockId constraint = nullptr;
};

// Solve fails with every needle in its message and changes nothing the user
// owns: x (all `x0.size()` values from `x`) and the warm-start multipliers.
void ExpectSolveFails(const Solver::Options& options, ValidProblem* valid,
                      const std::vector<std::string>& needles) {
  Solver::Summary summary;
  Solve(options, &valid->problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE)
      << summary.message;
  for (const std::string& needle : needles) {
    EXPECT_THAT(summary.message, HasSubstr(needle));
  }
  EXPECT_FALSE(summary.IsSolutionUsable());
  EXPECT_EQ(valid->x[0], 0.5);
  EXPECT_EQ(valid->x[1], -0.25);
  EXPECT_EQ(valid->problem.GetMultipliers(valid->constraint),
            std::vector<double>{0.125});
  // Reports are built without crashing from a failed summary, and say why.
  EXPECT_THAT(summary.BriefReport(), HasSubstr(summary.message));
  EXPECT_THAT(summary.FullReport(), HasSubstr(summary.message));
}

void ExpectSolveFails(ValidProblem* valid,
                      const std::vector<std::string>& needles) {
  ExpectSolveFails(Solver::Options(), valid, needles);
}

// The control: without misuse the fixture solves, so every FAILURE below is
// caused by the misuse it adds.
TEST(Misuse, ValidProblemSolves) {
  ValidProblem valid;
  ASSERT_TRUE(valid.problem.IsValid(nullptr));
  Solver::Summary summary;
  Solve(Solver::Options(), &valid.problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  // Projection of (1, 2) on x0 + x1 ≤ 1: (0, 1), λ = 1.
  EXPECT_NEAR(valid.x[0], 0.0, 1e-6);
  EXPECT_NEAR(valid.x[1], 1.0, 1e-6);
  EXPECT_NEAR(valid.problem.GetMultipliers(valid.constraint)[0], 1.0, 1e-6);
}

// --- Rules checked at Add* time ----------------------------------------------

TEST(Misuse, MisuseIsLoggedWhenItHappens) {
  LogCapture capture;
  ValidProblem valid;
  EXPECT_EQ(valid.problem.AddEqualityConstraintBlock(nullptr, valid.x),
            nullptr);
  const std::string logged = capture.text();
  EXPECT_THAT(logged, HasSubstr("constraint block #2"));
  EXPECT_THAT(logged, HasSubstr("the function is null"));
}

TEST(Misuse, BoxSetWithNaNBoundIsRejected) {
  ValidProblem valid;
  EXPECT_EQ(valid.problem.AddConstraintBlock(
                new Vector2, new BoxSet({0.0, kNaN}, {1.0, 1.0}), valid.x),
            nullptr);
  ExpectSolveFails(&valid, {"constraint block #2 (BoxSet)", "lower[1] is NaN"});
}

TEST(Misuse, BoxSetWithNaNUpperBoundIsRejected) {
  ValidProblem valid;
  EXPECT_EQ(valid.problem.AddConstraintBlock(
                new Vector2, new BoxSet({0.0, 0.0}, {kNaN, 1.0}), valid.x),
            nullptr);
  ExpectSolveFails(&valid, {"constraint block #2 (BoxSet)", "upper[0] is NaN"});
}

TEST(Misuse, BoxSetWithBoundsOfDifferentSizesIsRejected) {
  ValidProblem valid;
  EXPECT_EQ(valid.problem.AddConstraintBlock(
                new Vector2, new BoxSet({0.0, 0.0}, {1.0, 1.0, 1.0}), valid.x),
            nullptr);
  ExpectSolveFails(&valid, {"constraint block #2 (BoxSet)",
                            "lower has 2 entries but upper has 3"});
}

TEST(Misuse, BoxSetWithNoFiniteFeasibleValueIsRejected) {
  ValidProblem valid;
  EXPECT_EQ(
      valid.problem.AddConstraintBlock(
          new Vector2, new BoxSet({0.0, kInfinity}, {1.0, kInfinity}), valid.x),
      nullptr);
  ExpectSolveFails(&valid, {"constraint block #2 (BoxSet)",
                            "lower[1] = inf leaves no finite value feasible"});
}

TEST(Misuse, ParameterBlockOfSizeZeroIsRejected) {
  ValidProblem valid;
  double y = 0.0;
  EXPECT_EQ(
      valid.problem.AddEqualityConstraintBlock(new EmptyBlockFunction, &y),
      nullptr);
  ExpectSolveFails(&valid,
                   {"constraint block #2", "has size 0 (must be positive)"});
}

TEST(Misuse, BlocksOverlappingInMemoryAreRejected) {
  // y[0..1] and y[1..2] share y[1]; Ceres would abort on the second one.
  ValidProblem valid;
  double y[3] = {0.0, 0.0, 0.0};
  ASSERT_NE(valid.problem.AddEqualityConstraintBlock(new Scalar2, y), nullptr);
  EXPECT_EQ(valid.problem.AddEqualityConstraintBlock(new Scalar2, y + 1),
            nullptr);
  EXPECT_FALSE(valid.problem.objective()->HasParameterBlock(y + 1));
  ExpectSolveFails(&valid, {"constraint block #3", "overlaps in memory"});
}

TEST(Misuse, BlockRegisteredWithTwoSizesByAnObjectiveTerm) {
  // x is known with size 2 (from the residual and constraint blocks); an
  // objective term claiming it has size 3 is rejected, and x keeps size 2.
  ValidProblem valid;
  EXPECT_EQ(valid.problem.AddObjectiveTerm(new Linear<1, 3>, valid.x), nullptr);
  EXPECT_EQ(valid.problem.objective()->ParameterBlockSize(valid.x), 2);
  ExpectSolveFails(&valid,
                   {"objective term #1",
                    "size 3 in the function but size 2 in the ceres::Problem"});
}

TEST(Misuse, ObjectiveTermWithWrongNumberOfParameterBlocks) {
  ValidProblem valid;
  double y[2] = {0.0, 0.0};
  EXPECT_EQ(valid.problem.AddObjectiveTerm(new Scalar2,
                                           std::vector<double*>{valid.x, y}),
            nullptr);
  EXPECT_FALSE(valid.problem.objective()->HasParameterBlock(y));
  ExpectSolveFails(&valid, {"objective term #1",
                            "expects 1 parameter blocks but 2 were given"});
}

TEST(Misuse, ObjectiveTermWithNullParameterBlock) {
  ValidProblem valid;
  EXPECT_EQ(valid.problem.AddObjectiveTerm(new Scalar2,
                                           std::vector<double*>{nullptr}),
            nullptr);
  ExpectSolveFails(&valid, {"objective term #1", "parameter block 0 is null"});
}

TEST(Misuse, NonFiniteWarmStartMultiplierIsRejected) {
  ValidProblem valid;
  valid.problem.SetMultipliers(valid.constraint, {kInfinity});
  ExpectSolveFails(&valid, {"SetMultipliers", "not finite"});
}

TEST(Misuse, WarmStartMultipliersOfWrongSizeAreRejected) {
  ValidProblem valid;
  valid.problem.SetMultipliers(valid.constraint, {1.0, 2.0});
  ExpectSolveFails(&valid, {"SetMultipliers",
                            "2 multipliers given for a "
                            "constraint block with 1 outputs"});
}

// --- Rules checked at Solve time ---------------------------------------------

TEST(Misuse, InvalidOptionsNameTheOption) {
  ValidProblem valid;
  Solver::Options options;
  options.mu_init = -1.0;
  ExpectSolveFails(options, &valid, {"Invalid options", "mu_init"});
}

TEST(Misuse, NaNInTheStartPointIsRejected) {
  ValidProblem valid;
  valid.x[1] = kNaN;
  Solver::Summary summary;
  Solve(Solver::Options(), &valid.problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message, HasSubstr("residual block #1"));
  EXPECT_THAT(summary.message,
              HasSubstr("non-finite value nan at coordinate 1"));
  EXPECT_EQ(valid.x[0], 0.5);
  EXPECT_TRUE(std::isnan(valid.x[1]));
}

TEST(Misuse, InfinityInTheStartPointIsRejected) {
  ValidProblem valid;
  valid.x[0] = -kInfinity;
  Solver::Summary summary;
  Solve(Solver::Options(), &valid.problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message,
              HasSubstr("non-finite value -inf at coordinate 0"));
  EXPECT_EQ(valid.x[0], -kInfinity);
  EXPECT_EQ(valid.x[1], -0.25);
}

TEST(Misuse, NaNInAConstantBlockIsRejected) {
  // Constant blocks are read by the functions like variables.
  ValidProblem valid;
  double c[2] = {kNaN, 0.0};
  valid.problem.AddInequalityConstraintBlock(new Scalar2, c);
  valid.problem.objective()->SetParameterBlockConstant(c);
  ExpectSolveFails(&valid, {"constraint block #2", "non-finite value nan"});
}

TEST(Misuse, ConstraintReturningNaNAtTheStartPoint) {
  ValidProblem valid;
  valid.problem.AddEqualityConstraintBlock(
      new Scalar2(0.0, /*use_value=*/true, kNaN), valid.x);
  ExpectSolveFails(&valid, {"initial point", "constraint block #2"});
}

TEST(Misuse, ResidualReturningInfinityAtTheStartPoint) {
  ValidProblem valid;
  valid.problem.objective()->AddResidualBlock(
      new Scalar2(0.0, /*use_value=*/true, kInfinity), nullptr, valid.x);
  ExpectSolveFails(&valid, {"initial point", "residual block #2"});
}

TEST(Misuse, ObjectiveTermReturningNaNAtTheStartPoint) {
  ValidProblem valid;
  valid.problem.AddObjectiveTerm(new Scalar2(0.0, /*use_value=*/true, kNaN),
                                 valid.x);
  ExpectSolveFails(&valid, {"initial point", "objective term #1"});
}

TEST(Misuse, ParameterBoundThatIsNaN) {
  ValidProblem valid;
  valid.problem.objective()->SetParameterLowerBound(valid.x, 0, kNaN);
  ExpectSolveFails(&valid, {"first used by residual block #1", "coordinate 0"});
}

TEST(Misuse, ParameterBlockRemovedAfterItsBlockWasAdded) {
  ValidProblem valid;
  double y[2] = {0.0, 0.0};
  valid.problem.AddEqualityConstraintBlock(new Scalar2, y);
  valid.problem.objective()->RemoveParameterBlock(y);
  ExpectSolveFails(&valid, {"constraint block #2", "was removed"});
}

TEST(Misuse, EmptyProblemFails) {
  Problem problem;
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message, HasSubstr("the problem is empty"));
}

TEST(Misuse, ProblemWithOnlyConstantBlocksFails) {
  // Nothing can move, so CONVERGENCE would be a claim about the constraints
  // that nobody checked.
  double x[2] = {3.0, 4.0};
  Problem problem;
  problem.AddInequalityConstraintBlock(new Scalar2, x);
  problem.objective()->SetParameterBlockConstant(x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message, HasSubstr("no variables"));
  EXPECT_THAT(summary.message,
              HasSubstr("all 1 parameter blocks are constant"));
  EXPECT_EQ(x[0], 3.0);
  EXPECT_EQ(x[1], 4.0);
}

TEST(Misuse, NullSummaryDoesNotCrash) {
  ValidProblem valid;
  Solve(Solver::Options(), &valid.problem, nullptr);
  EXPECT_EQ(valid.x[0], 0.5);
  EXPECT_EQ(valid.x[1], -0.25);
}

TEST(Misuse, SolveAgainAfterFailureStillFails) {
  // A recorded misuse is not forgotten by a failed Solve.
  ValidProblem valid;
  valid.problem.AddConstraintBlock(new Scalar2, nullptr, valid.x);
  ExpectSolveFails(&valid, {"constraint block #2", "null"});
  ExpectSolveFails(&valid, {"constraint block #2", "null"});
}

}  // namespace
}  // namespace proxnlp
