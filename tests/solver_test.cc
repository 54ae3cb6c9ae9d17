// System tests of proxnlp::Solve: problems with independently known
// solutions (closed forms, direct KKT solves, ceres::Solve, finite-difference
// KKT checks), and the termination outcomes.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Dense"
#include "ceres/ceres.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/proxnlp.h"
#include "solve_expectations.h"
#include "test_problems.h"

namespace proxnlp {
namespace {

using ::testing::HasSubstr;

using testing::FinalConvergenceOrder;
using testing::Hs71;
using testing::kHs71OptimalCost;
using testing::kHs71Start;
using testing::KktResidual;
using testing::kSuperlinearOrder;
using testing::Recorder;
using testing::RelativePoseError;

// Returns `answer` from iteration `at_iteration` on.
class StopAt : public IterationCallback {
 public:
  StopAt(int at_iteration, CallbackReturnType answer)
      : at_iteration_(at_iteration), answer_(answer) {}
  CallbackReturnType operator()(const IterationSummary& summary) override {
    ++num_calls;
    return summary.iteration >= at_iteration_ ? answer_
                                              : ceres::SOLVER_CONTINUE;
  }
  int num_calls = 0;

 private:
  int at_iteration_;
  CallbackReturnType answer_;
};

// Tolerances well below the 1e-8 to which answers are checked.
Solver::Options TightOptions() {
  constexpr double kTolerance = 1e-10;
  Solver::Options options;
  options.primal_tolerance = kTolerance;
  options.dual_tolerance = kTolerance;
  // Only the KKT test ends a tight solve.
  options.function_tolerance = 0.0;
  options.parameter_tolerance = 0.0;
  return options;
}

TEST(SolverTest, Hs71ConvergesToKnownSolutionWithKktMultipliers) {
  Hs71 hs71(kHs71Start);
  Solver::Summary summary;
  Solve(TightOptions(), &hs71.problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  const double* x = hs71.x;
  EXPECT_NEAR(summary.final_cost, kHs71OptimalCost, 1e-8);
  EXPECT_NEAR(x[0], 1.0, 1e-8);
  EXPECT_NEAR(x[1], 4.7429996, 1e-6);
  EXPECT_NEAR(x[2], 3.8211499, 1e-6);
  EXPECT_NEAR(x[3], 1.3794082, 1e-6);
  const double f = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
  EXPECT_NEAR(f, kHs71OptimalCost, 1e-8);

  // Feasibility.
  const double product = x[0] * x[1] * x[2] * x[3];
  const double sum_of_squares =
      x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
  EXPECT_LE(25.0 - product, 1e-8);
  EXPECT_NEAR(sum_of_squares, 40.0, 1e-8);
  for (int i = 0; i < 4; ++i) {
    EXPECT_GE(x[i], 1.0 - 1e-8);
    EXPECT_LE(x[i], 5.0 + 1e-8);
  }
  EXPECT_LE(summary.primal_infeasibility, 1e-8);

  // Independent multipliers: stationarity ∇f + λ_g ∇g + λ_h ∇h + ν e_1 = 0
  // from the analytic gradients at the solution (x1 = 1 is the only active
  // bound), solved in least squares; the residual must vanish too.
  Eigen::Vector4d grad_f(x[3] * (2 * x[0] + x[1] + x[2]), x[0] * x[3],
                         x[0] * x[3] + 1.0, x[0] * (x[0] + x[1] + x[2]));
  Eigen::Vector4d grad_g(-x[1] * x[2] * x[3], -x[0] * x[2] * x[3],
                         -x[0] * x[1] * x[3], -x[0] * x[1] * x[2]);
  Eigen::Vector4d grad_h(2 * x[0], 2 * x[1], 2 * x[2], 2 * x[3]);
  Eigen::Matrix<double, 4, 3> a;
  a << grad_g, grad_h, Eigen::Vector4d::UnitX();
  const Eigen::Vector3d y = a.colPivHouseholderQr().solve(-grad_f);
  EXPECT_LE((a * y + grad_f).norm(), 1e-7);
  EXPECT_LT(y[2], 0.0);                 // active lower bound: ν ≤ 0
  EXPECT_NEAR(y[0], 0.55229366, 1e-7);  // c ≤ 0 active: λ ≥ 0
  EXPECT_NEAR(y[1], 0.16146856, 1e-7);

  const std::vector<double> lambda_g =
      hs71.problem.GetMultipliers(hs71.inequality);
  const std::vector<double> lambda_h =
      hs71.problem.GetMultipliers(hs71.equality);
  ASSERT_EQ(lambda_g.size(), 1u);
  ASSERT_EQ(lambda_h.size(), 1u);
  EXPECT_NEAR(lambda_g[0], y[0], 1e-7);
  EXPECT_NEAR(lambda_h[0], y[1], 1e-7);

  EXPECT_EQ(summary.num_bound_constraints, 4);  // one per bounded coordinate
  EXPECT_EQ(summary.num_constraint_blocks, 2);
  // Newton's method with the exact Hessian at a regular solution (LICQ and
  // strict complementarity hold at x*): the last step is quadratic.
  EXPECT_GE(FinalConvergenceOrder(summary.iterations), kSuperlinearOrder)
      << summary.FullReport();
}

// --- Equality-constrained QP -------------------------------------------------
//
//   min ½ xᵀQx + qᵀx  s.t.  Ax = b,   n = 5, m = 2.

Eigen::Matrix<double, 5, 5> QpQ() {
  Eigen::Matrix<double, 5, 5> l;
  l << 2.0, 0.0, 0.0, 0.0, 0.0,  //
      0.5, 1.5, 0.0, 0.0, 0.0,   //
      -0.3, 0.2, 1.8, 0.0, 0.0,  //
      0.1, -0.4, 0.6, 1.2, 0.0,  //
      0.7, 0.3, -0.2, 0.5, 1.1;
  return l * l.transpose();
}
Eigen::Matrix<double, 5, 1> QpQVec() {
  return (Eigen::Matrix<double, 5, 1>() << 1.0, -2.0, 0.5, 3.0, -1.0)
      .finished();
}
Eigen::Matrix<double, 2, 5> QpA() {
  return (Eigen::Matrix<double, 2, 5>() << 1.0, 1.0, 1.0, 1.0, 1.0,  //
          1.0, -2.0, 0.0, 3.0, 0.5)
      .finished();
}
Eigen::Vector2d QpB() { return Eigen::Vector2d(1.0, -2.0); }

struct QpObjective {
  template <typename T>
  bool operator()(const T* x, T* f) const {
    const Eigen::Matrix<double, 5, 5> q = QpQ();
    const Eigen::Matrix<double, 5, 1> qv = QpQVec();
    T value(0.0);
    for (int i = 0; i < 5; ++i) {
      value += qv[i] * x[i];
      for (int j = 0; j < 5; ++j) value += 0.5 * q(i, j) * x[i] * x[j];
    }
    f[0] = value;
    return true;
  }
};

struct QpConstraint {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    const Eigen::Matrix<double, 2, 5> a = QpA();
    const Eigen::Vector2d b = QpB();
    for (int k = 0; k < 2; ++k) {
      T value(-b[k]);
      for (int i = 0; i < 5; ++i) value += a(k, i) * x[i];
      c[k] = value;
    }
    return true;
  }
};

// x and λ from [Q Aᵀ; A 0] [x; λ] = [−q; b] (Lagrangian F + λᵀ(Ax − b)).
void SolveQpKkt(Eigen::Matrix<double, 5, 1>* x, Eigen::Vector2d* lambda) {
  Eigen::Matrix<double, 7, 7> kkt = Eigen::Matrix<double, 7, 7>::Zero();
  kkt.topLeftCorner<5, 5>() = QpQ();
  kkt.topRightCorner<5, 2>() = QpA().transpose();
  kkt.bottomLeftCorner<2, 5>() = QpA();
  Eigen::Matrix<double, 7, 1> rhs;
  rhs << -QpQVec(), QpB();
  const Eigen::Matrix<double, 7, 1> solution = kkt.fullPivLu().solve(rhs);
  *x = solution.head<5>();
  *lambda = solution.tail<2>();
}

// Solves `problem` (the QP, with x its variable and `id` the constraint)
// and compares x and the multipliers with the direct KKT solve.
void ExpectSolvesToTheQpKktSolution(Problem* problem, const double* x,
                                    ConstraintBlockId id) {
  Eigen::Matrix<double, 5, 1> x_star;
  Eigen::Vector2d lambda_star;
  SolveQpKkt(&x_star, &lambda_star);
  Solver::Summary summary;
  Solve(TightOptions(), problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(x[i], x_star[i], 1e-8) << i;
  const std::vector<double> lambda = problem->GetMultipliers(id);
  ASSERT_EQ(lambda.size(), 2u);
  EXPECT_NEAR(lambda[0], lambda_star[0], 1e-8);
  EXPECT_NEAR(lambda[1], lambda_star[1], 1e-8);
}

TEST(SolverTest, EqualityQpMatchesDirectKktSolve) {
  double x[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  Problem problem;
  problem.AddObjectiveTerm(
      new AutoDiffFunction<QpObjective, 1, 5>(new QpObjective), x);
  ConstraintBlockId id = problem.AddEqualityConstraintBlock(
      new AutoDiffFunction<QpConstraint, 2, 5>(new QpConstraint), x);
  ExpectSolvesToTheQpKktSolution(&problem, x, id);
}

// The same QP with F = ½‖Rx − d‖² as a Ceres residual block (Q = RᵀR,
// q = −Rᵀd): the Gauss–Newton part of the Hessian is then exact.
struct LinearResidual {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    const Eigen::Matrix<double, 5, 5> rt = QpQ().llt().matrixU();
    // d solves Rᵀd = −q, so that −Rᵀd = q.
    const Eigen::Matrix<double, 5, 1> d =
        rt.transpose().triangularView<Eigen::Lower>().solve(-QpQVec());
    for (int k = 0; k < 5; ++k) {
      T value(-d[k]);
      for (int i = 0; i < 5; ++i) value += rt(k, i) * x[i];
      r[k] = value;
    }
    return true;
  }
};

TEST(SolverTest, EqualityQpAsResidualBlockMatchesDirectKktSolve) {
  double x[5] = {1.0, -1.0, 2.0, 0.0, 0.5};
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<LinearResidual, 5, 5>(new LinearResidual),
      nullptr, x);
  Problem problem(&ceres_problem);
  ConstraintBlockId id = problem.AddEqualityConstraintBlock(
      new AutoDiffFunction<QpConstraint, 2, 5>(new QpConstraint), x);
  ExpectSolvesToTheQpKktSolution(&problem, x, id);
}

// --- Projection on the unit disc ---------------------------------------------
//
//   min ½‖x − p‖²  s.t.  ‖x‖² − 1 ≤ 0.
// Stationarity x − p + 2λx = 0: for ‖p‖ > 1, x = p/‖p‖ and λ = (‖p‖ − 1)/2;
// for ‖p‖ ≤ 1, x = p and λ = 0.

struct Fit2 {
  explicit Fit2(const double* p) : p0(p[0]), p1(p[1]) {}
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - p0;
    r[1] = x[1] - p1;
    return true;
  }
  double p0, p1;
};

struct InsideUnitCircle {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[0] + x[1] * x[1] - T(1.0);
    return true;
  }
};

struct DiscProblem {
  DiscProblem(const double* p, const double* x0) {
    x[0] = x0[0];
    x[1] = x0[1];
    problem.objective()->AddResidualBlock(
        new ceres::AutoDiffCostFunction<Fit2, 2, 2>(new Fit2(p)), nullptr, x);
    id = problem.AddInequalityConstraintBlock(
        new AutoDiffFunction<InsideUnitCircle, 1, 2>(new InsideUnitCircle), x);
  }
  double x[2];
  Problem problem;
  ConstraintBlockId id = nullptr;
};

void ExpectDiscSolution(const double* p, HessianApproximation hessian) {
  const double start[2] = {0.0, 0.0};
  DiscProblem disc(p, start);
  Solver::Options options = TightOptions();
  options.hessian_approximation = hessian;
  Solver::Summary summary;
  Solve(options, &disc.problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << ToString(hessian) << "\n"
      << summary.FullReport();
  const double norm_p = std::hypot(p[0], p[1]);
  const std::vector<double> lambda = disc.problem.GetMultipliers(disc.id);
  ASSERT_EQ(lambda.size(), 1u);
  if (norm_p > 1.0) {
    EXPECT_NEAR(disc.x[0], p[0] / norm_p, 1e-8) << ToString(hessian);
    EXPECT_NEAR(disc.x[1], p[1] / norm_p, 1e-8) << ToString(hessian);
    EXPECT_NEAR(lambda[0], (norm_p - 1.0) / 2.0, 1e-8) << ToString(hessian);
  } else {
    EXPECT_NEAR(disc.x[0], p[0], 1e-8) << ToString(hessian);
    EXPECT_NEAR(disc.x[1], p[1], 1e-8) << ToString(hessian);
    EXPECT_NEAR(lambda[0], 0.0, 1e-8) << ToString(hessian);
  }
}

TEST(SolverTest, DiscProjectionOfOutsidePoint) {
  const double p[2] = {2.0, 1.0};
  ExpectDiscSolution(p, HessianApproximation::EXACT);
}

TEST(SolverTest, DiscProjectionOfInsidePoint) {
  const double p[2] = {0.3, -0.4};
  ExpectDiscSolution(p, HessianApproximation::EXACT);
}

TEST(SolverTest, DiscProjectionFromFeasibleAndInfeasibleStarts) {
  const double p[2] = {-1.5, 2.5};
  const double norm_p = std::hypot(p[0], p[1]);
  const double starts[3][2] = {{0.1, 0.1}, {3.0, -3.0}, {-0.5, 0.8}};
  for (const auto& start : starts) {
    DiscProblem disc(p, start);
    Solver::Summary summary;
    Solve(TightOptions(), &disc.problem, &summary);
    ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
        << summary.FullReport();
    EXPECT_NEAR(disc.x[0], p[0] / norm_p, 1e-8);
    EXPECT_NEAR(disc.x[1], p[1] / norm_p, 1e-8);
    EXPECT_NEAR(disc.problem.GetMultipliers(disc.id)[0], (norm_p - 1.0) / 2.0,
                1e-8);
  }
}

// --- Bounds only -------------------------------------------------------------

// Rosenbrock as residuals: r = (10 (x2 − x1²), 1 − x1).
struct RosenbrockResidual {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = T(10.0) * (x[1] - x[0] * x[0]);
    r[1] = T(1.0) - x[0];
    return true;
  }
};

// Without constraint rows the merit is the cost, and a step may raise it
// only if the steps after it bring the cost below its value before the
// rise: within the two watched steps, or else the solve returns to the point
// before the rise and steps from there with the monotone test (one row
// later). Far starts of Rosenbrock's valley take such rises.
TEST(SolverTest, UnconstrainedRisesAreUndoneWithinTheWatchedSteps) {
  constexpr int kWatchedSteps = 2;
  int num_rises = 0;
  for (const double start : {-1.2, -3.0, 4.0, 30.0, -50.0}) {
    SCOPED_TRACE(start);
    double x[2] = {start, 1.0};
    Problem problem;
    problem.objective()->AddResidualBlock(
        new ceres::AutoDiffCostFunction<RosenbrockResidual, 2, 2>(
            new RosenbrockResidual),
        nullptr, x);
    Solver::Summary summary;
    Solve(TightOptions(), &problem, &summary);
    ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
        << summary.FullReport();
    EXPECT_NEAR(x[0], 1.0, 1e-8);
    EXPECT_NEAR(x[1], 1.0, 1e-8);
    const auto& rows = summary.iterations;
    for (size_t i = 1; i < rows.size(); ++i) {
      if (rows[i].cost <= rows[i - 1].cost) continue;
      ++num_rises;
      const size_t last = std::min(rows.size() - 1, i + kWatchedSteps + 1);
      double lowest = rows[i].cost;
      for (size_t j = i + 1; j <= last; ++j) {
        lowest = std::min(lowest, rows[j].cost);
      }
      EXPECT_LT(lowest, rows[i - 1].cost) << "rise at iteration " << i;
    }
  }
  EXPECT_GT(num_rises, 0);
}

// The first rise of the cost that the two watched steps after it do not
// undo is returned from: the next row lies below the row before the rise,
// and from there on the cost never rises.
void ExpectARiseReturnedFrom(const Solver::Summary& summary) {
  constexpr int kWatchedSteps = 2;
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
  const auto& rows = summary.iterations;
  size_t returned_at = 0;
  for (size_t i = 1; i + kWatchedSteps + 1 < rows.size(); ++i) {
    if (rows[i].cost <= rows[i - 1].cost) continue;
    const double before = rows[i - 1].cost;
    bool undone = false;
    for (int k = 1; k <= kWatchedSteps; ++k) {
      undone = undone || rows[i + k].cost < before;
    }
    if (undone) continue;
    EXPECT_LT(rows[i + kWatchedSteps + 1].cost, before) << "rise at " << i;
    returned_at = i + kWatchedSteps + 1;
    break;
  }
  ASSERT_GT(returned_at, 0u) << "no rise was returned from";
  for (size_t i = returned_at + 1; i < rows.size(); ++i) {
    EXPECT_LE(rows[i].cost, rows[i - 1].cost) << "iteration " << i;
  }
  EXPECT_LE(summary.final_cost, rows[returned_at].cost);
}

// Gauss–Newton on Brown and Dennis's function takes full steps that raise
// the cost, and one of them is not undone by the watched steps.
TEST(SolverTest, AnUnconstrainedRiseNotUndoneIsReturnedFrom) {
  testing::BrownDennisGaussNewton brown_dennis;
  Solver::Options options;
  options.max_num_iterations = 60;
  Solver::Summary summary;
  Solve(options, &brown_dennis.problem, &summary);
  ExpectARiseReturnedFrom(summary);
}

// x₀ ≤ bound (on the first coordinate of the block).
struct AtMost {
  explicit AtMost(double bound) : bound(bound) {}
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] - bound;  // x ≤ bound
    return true;
  }
  double bound;
};

// With a constraint row that is never active the merit is the cost, and a
// rise is watched as without rows.
TEST(SolverTest, ARiseWithNoRowActiveIsReturnedFrom) {
  testing::BrownDennisGaussNewton brown_dennis;
  // x₀ ≤ 10⁶, never active on Brown and Dennis's path.
  brown_dennis.problem.AddInequalityConstraintBlock(
      new ceres::AutoDiffCostFunction<AtMost, 1, 4>(new AtMost(1e6)),
      brown_dennis.x);
  Solver::Options options;
  options.max_num_iterations = 60;
  Solver::Summary summary;
  Solve(options, &brown_dennis.problem, &summary);
  ExpectARiseReturnedFrom(summary);
  EXPECT_EQ(summary.primal_infeasibility, 0.0);
}

// With x1 ≤ 0.5 the minimum is on the bound: for fixed x1 the best x2 is x1²,
// and (1 − x1)² decreases up to x1 = 1, so x* = (0.5, 0.25), F* = 0.125.
TEST(SolverTest, RosenbrockWithActiveUpperBound) {
  double x[2] = {-1.2, 1.0};
  Problem problem;
  problem.objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<RosenbrockResidual, 2, 2>(
          new RosenbrockResidual),
      nullptr, x);
  problem.objective()->SetParameterLowerBound(x, 0, -2.0);
  problem.objective()->SetParameterUpperBound(x, 0, 0.5);
  problem.objective()->SetParameterLowerBound(x, 1, -1.0);
  problem.objective()->SetParameterUpperBound(x, 1, 3.0);
  Solver::Summary summary;
  Solve(TightOptions(), &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_NEAR(x[0], 0.5, 1e-8);
  EXPECT_LE(x[0], 0.5 + 1e-10);
  EXPECT_NEAR(x[1], 0.25, 1e-8);
  EXPECT_NEAR(summary.final_cost, 0.125, 1e-8);
  EXPECT_EQ(summary.num_bound_constraints, 2);
}

// A coupled linear least-squares problem ½‖Ax − b‖², −1 ≤ x ≤ 1, whose
// unconstrained minimum is outside the box so that several bounds are active.
// The reference is exact: the problem is convex, so the minimum over the box
// is the best feasible point among the 3⁴ choices of free / at-lower /
// at-upper per coordinate. (ceres::Solve is no reference here: from x = 0 it
// stops at the vertex (1, −1, −1, 1), cost 12.445, above the true 10.5724.)
struct CoupledResidual {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] + T(0.5) * x[1] - T(3.0);
    r[1] = x[1] - T(0.3) * x[2] + T(2.5);
    r[2] = x[2] + T(0.2) * x[3] - T(0.4);
    r[3] = x[3] - T(0.6) * x[0] - T(4.0);
    r[4] = T(0.5) * (x[0] + x[1] + x[2] + x[3]) - T(1.0);
    return true;
  }
};

void CoupledBoxReference(Eigen::Vector4d* x_best, double* cost_best) {
  Eigen::Matrix<double, 5, 4> a;
  a << 1.0, 0.5, 0.0, 0.0,  //
      0.0, 1.0, -0.3, 0.0,  //
      0.0, 0.0, 1.0, 0.2,   //
      -0.6, 0.0, 0.0, 1.0,  //
      0.5, 0.5, 0.5, 0.5;
  Eigen::Matrix<double, 5, 1> b;
  b << 3.0, -2.5, 0.4, 4.0, 1.0;
  *cost_best = std::numeric_limits<double>::infinity();
  for (int code = 0; code < 81; ++code) {
    Eigen::Vector4d x = Eigen::Vector4d::Zero();
    std::vector<int> free;
    for (int i = 0, rest = code; i < 4; ++i, rest /= 3) {
      if (rest % 3 == 0) free.push_back(i);
      if (rest % 3 == 1) x[i] = -1.0;
      if (rest % 3 == 2) x[i] = 1.0;
    }
    if (!free.empty()) {
      Eigen::MatrixXd a_free(5, free.size());
      for (size_t k = 0; k < free.size(); ++k) a_free.col(k) = a.col(free[k]);
      const Eigen::VectorXd x_free =
          a_free.colPivHouseholderQr().solve(b - a * x);
      for (size_t k = 0; k < free.size(); ++k) x[free[k]] = x_free[k];
    }
    if (x.cwiseAbs().maxCoeff() > 1.0) continue;
    const double cost = 0.5 * (a * x - b).squaredNorm();
    if (cost < *cost_best) {
      *cost_best = cost;
      *x_best = x;
    }
  }
}

TEST(SolverTest, CoupledBoxProblemMatchesExactActiveSetSolution) {
  Eigen::Vector4d x_star;
  double cost_star = 0.0;
  CoupledBoxReference(&x_star, &cost_star);

  double x[4] = {0.0, 0.0, 0.0, 0.0};
  Problem problem;
  problem.objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<CoupledResidual, 5, 4>(
          new CoupledResidual),
      nullptr, x);
  for (int i = 0; i < 4; ++i) {
    problem.objective()->SetParameterLowerBound(x, i, -1.0);
    problem.objective()->SetParameterUpperBound(x, i, 1.0);
  }
  Solver::Summary summary;
  Solve(TightOptions(), &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();

  int num_active = 0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_GE(x[i], -1.0 - 1e-9);
    EXPECT_LE(x[i], 1.0 + 1e-9);
    if (std::abs(x_star[i]) == 1.0) ++num_active;
    EXPECT_NEAR(x[i], x_star[i], 1e-8) << i;
  }
  EXPECT_EQ(num_active, 2);
  EXPECT_NEAR(summary.final_cost, cost_star, 1e-8 * cost_star);
}

// --- Unconstrained: the same answer as ceres::Solve --------------------------

struct ExponentialResidual {
  ExponentialResidual(double x, double y) : x(x), y(y) {}
  template <typename T>
  bool operator()(const T* m, const T* c, T* r) const {
    r[0] = y - exp(m[0] * x + c[0]);
    return true;
  }
  double x, y;
};

// y = exp(0.3 x + 0.1) plus deterministic pseudo-noise, with two outliers;
// every fifth residual (the outliers among them) has a HuberLoss.
void BuildCurveFit(double* m, double* c, ceres::Problem* problem) {
  for (int i = 0; i < 50; ++i) {
    const double x = 0.1 * i;
    double y = std::exp(0.3 * x + 0.1) + 0.05 * std::sin(12.9898 * i + 1.0);
    if (i == 10 || i == 30) y += 3.0;
    ceres::LossFunction* loss =
        i % 5 == 0 ? new ceres::HuberLoss(0.5) : nullptr;
    problem->AddResidualBlock(
        new ceres::AutoDiffCostFunction<ExponentialResidual, 1, 1, 1>(
            new ExponentialResidual(x, y)),
        loss, m, c);
  }
}

TEST(SolverTest, UnconstrainedCurveFitMatchesCeres) {
  double m_ceres = 0.0, c_ceres = 0.0;
  ceres::Problem ceres_problem;
  BuildCurveFit(&m_ceres, &c_ceres, &ceres_problem);
  ceres::Solver::Options ceres_options;
  ceres_options.linear_solver_type = ceres::DENSE_QR;
  ceres_options.max_num_iterations = 1000;
  ceres_options.function_tolerance = 1e-16;
  ceres_options.gradient_tolerance = 1e-16;
  ceres_options.parameter_tolerance = 1e-16;
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(ceres_options, &ceres_problem, &ceres_summary);
  ASSERT_TRUE(ceres_summary.IsSolutionUsable()) << ceres_summary.FullReport();

  double m = 0.0, c = 0.0;
  ceres::Problem borrowed;
  BuildCurveFit(&m, &c, &borrowed);
  Problem problem(&borrowed);
  Solver::Summary summary;
  Solve(TightOptions(), &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_NEAR(summary.initial_cost, ceres_summary.initial_cost,
              1e-12 * ceres_summary.initial_cost);
  EXPECT_NEAR(summary.final_cost, ceres_summary.final_cost,
              1e-8 * ceres_summary.final_cost);
  EXPECT_NEAR(m, m_ceres, 1e-6);
  EXPECT_NEAR(c, c_ceres, 1e-6);
  EXPECT_NEAR(m, 0.3, 0.05);
  EXPECT_NEAR(c, 0.1, 0.1);
}

// The curve fit solved by proxnlp, with m ≤ upper_bound on m when that is
// finite; m and c are the solution.
Solver::Summary SolveCurveFit(const Solver::Options& options,
                              double upper_bound, double* m, double* c) {
  *m = 0.0;
  *c = 0.0;
  ceres::Problem borrowed;
  BuildCurveFit(m, c, &borrowed);
  if (std::isfinite(upper_bound)) {
    borrowed.SetParameterUpperBound(m, 0, upper_bound);
  }
  Problem problem(&borrowed);
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  return summary;
}

TEST(SolverTest, FunctionToleranceStopsUnconstrainedSolvesLikeCeres) {
  // Ceres's own rule and tolerance on the same problem: both stop on
  // |Δcost| ≤ 1e-6 cost, so both final costs are within ~1e-6 of the
  // tightly converged one, and proxnlp needs fewer iterations than with
  // the dual tolerance alone.
  constexpr double kNoBound = std::numeric_limits<double>::infinity();
  double m, c;
  const Solver::Summary tight = SolveCurveFit(TightOptions(), kNoBound, &m, &c);
  ASSERT_EQ(tight.termination_type, TerminationType::CONVERGENCE);

  Solver::Options options = TightOptions();
  options.function_tolerance = 1e-6;
  const Solver::Summary summary = SolveCurveFit(options, kNoBound, &m, &c);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_THAT(summary.message, HasSubstr("Function tolerance"));
  EXPECT_LT(summary.num_iterations, tight.num_iterations);
  EXPECT_NEAR(summary.final_cost, tight.final_cost, 1e-6 * tight.final_cost);
  EXPECT_GT(summary.dual_infeasibility, TightOptions().dual_tolerance);
}

TEST(SolverTest, FunctionToleranceStopsBoundedSolvesLikeCeres) {
  // With hard parameter bounds every iterate lies in the box and the merit
  // is the cost, so Ceres's rule means what it means in ceres::Solve with
  // the same bound. The bound m ≤ 0.25 cuts the unconstrained fit
  // (m ≈ 0.3) and is active at the solution.
  constexpr double kUpper = 0.25;
  double m, c;
  const Solver::Summary tight = SolveCurveFit(TightOptions(), kUpper, &m, &c);
  ASSERT_EQ(tight.termination_type, TerminationType::CONVERGENCE)
      << tight.FullReport();
  ASSERT_EQ(m, kUpper);

  double m_ceres = 0.0, c_ceres = 0.0;
  ceres::Problem ceres_problem;
  BuildCurveFit(&m_ceres, &c_ceres, &ceres_problem);
  ceres_problem.SetParameterUpperBound(&m_ceres, 0, kUpper);
  ceres::Solver::Options ceres_options;
  ceres_options.linear_solver_type = ceres::DENSE_QR;
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(ceres_options, &ceres_problem, &ceres_summary);
  ASSERT_TRUE(ceres_summary.IsSolutionUsable()) << ceres_summary.FullReport();

  Solver::Options options = TightOptions();
  options.function_tolerance = ceres_options.function_tolerance;
  const Solver::Summary summary = SolveCurveFit(options, kUpper, &m, &c);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_THAT(summary.message, HasSubstr("Function tolerance"));
  EXPECT_LT(summary.num_iterations, tight.num_iterations);
  EXPECT_EQ(m, kUpper);
  EXPECT_NEAR(summary.final_cost, tight.final_cost, 1e-6 * tight.final_cost);
  // ceres::Solve stops on the same rule at 3.348, 0.4% above the minimum
  // 3.334 (a step of 7.8e-7 relative decrease, against the bound).
  EXPECT_LE(summary.final_cost, ceres_summary.final_cost)
      << ceres_summary.FullReport();
  EXPECT_GT(summary.dual_infeasibility, TightOptions().dual_tolerance);
}

TEST(SolverTest, FunctionToleranceWithAugmentedLagrangianRowsWaitsForThem) {
  // A bound kept as an augmented-Lagrangian row (hard_parameter_bounds
  // off) and active at the solution: the iterates may leave the box, so
  // Ceres's rule may end the solve only at an iterate that meets
  // primal_tolerance, and there the cost is as near the minimum as the
  // rule makes an unconstrained one.
  constexpr double kUpper = 0.25;
  Solver::Options tight_options = TightOptions();
  tight_options.hard_parameter_bounds = false;
  double m, c;
  const Solver::Summary tight = SolveCurveFit(tight_options, kUpper, &m, &c);
  ASSERT_EQ(tight.termination_type, TerminationType::CONVERGENCE)
      << tight.FullReport();
  EXPECT_THAT(tight.message, ::testing::Not(HasSubstr("Function")));
  for (double function_tolerance : {1e-6, 1e-3}) {
    SCOPED_TRACE(function_tolerance);
    Solver::Options options = tight_options;
    options.function_tolerance = function_tolerance;
    const Solver::Summary summary = SolveCurveFit(options, kUpper, &m, &c);
    ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
        << summary.FullReport();
    EXPECT_THAT(summary.message,
                HasSubstr("Function tolerance reached with the constraints "
                          "met"));
    EXPECT_LT(summary.num_iterations, tight.num_iterations);
    EXPECT_LE(summary.primal_infeasibility, options.primal_tolerance);
    EXPECT_LE(m, kUpper + options.primal_tolerance);
    EXPECT_NEAR(summary.final_cost, tight.final_cost,
                function_tolerance * tight.final_cost);
    EXPECT_GT(summary.dual_infeasibility, options.dual_tolerance);
  }
}

// m + c = 0.5 on the curve fit's two parameters.
struct FitSumConstraint {
  template <typename T>
  bool operator()(const T* m, const T* c, T* out) const {
    out[0] = m[0] + c[0] - T(0.5);
    return true;
  }
};

TEST(SolverTest, FunctionToleranceEndsConstrainedSubproblemsLikeCeres) {
  // An exponential fit to data with large residuals (±2x about the
  // curve), as plain AutoDiffCostFunctions: even under EXACT their Σ r∇²r
  // is missing and each subproblem converges only linearly, as Ceres's
  // Gauss–Newton does. With
  // Ceres's function tolerance a subproblem ends once its steps change the
  // cost by that fraction, and the solve once the constraint is met: in
  // fewer iterations than the KKT test alone, at a cost as near the
  // minimum as ceres::Solve would stop at.
  auto solve = [](double function_tolerance, double* m, double* c) {
    *m = 0.0;
    *c = 0.0;
    ceres::Problem borrowed;
    for (int i = 0; i < 50; ++i) {
      const double x = 0.1 * i;
      const double y = std::exp(0.3 * x + 0.1) + (i % 2 ? 2.0 : -2.0) * x;
      borrowed.AddResidualBlock(
          new ceres::AutoDiffCostFunction<ExponentialResidual, 1, 1, 1>(
              new ExponentialResidual(x, y)),
          nullptr, m, c);
    }
    Problem problem(&borrowed);
    problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<FitSumConstraint, 1, 1, 1>(new FitSumConstraint),
        m, c);
    Solver::Options options = TightOptions();
    options.function_tolerance = function_tolerance;
    Solver::Summary summary;
    Solve(options, &problem, &summary);
    return summary;
  };
  double m, c;
  const Solver::Summary tight = solve(0.0, &m, &c);
  ASSERT_EQ(tight.termination_type, TerminationType::CONVERGENCE)
      << tight.FullReport();
  const Solver::Summary summary = solve(1e-6, &m, &c);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_THAT(summary.message,
              HasSubstr("Function tolerance reached with the constraints met"));
  EXPECT_NEAR(m + c, 0.5, TightOptions().primal_tolerance);
  EXPECT_NEAR(summary.final_cost, tight.final_cost, 1e-5 * tight.final_cost);
  EXPECT_LT(summary.num_iterations, tight.num_iterations)
      << summary.num_iterations << " vs " << tight.num_iterations;
}

// 1e4 (x − 3)² as a Ceres residual, and x ≤ 1: x* = 1, λ* = 2e4 (3 − 1).
struct SteepParabola {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = std::sqrt(2e4) * (x[0] - 3.0);
    return true;
  }
};

TEST(SolverTest, ObjectiveScalingKeepsTheUsersUnits) {
  for (double max_gradient : {0.0, 100.0}) {
    double x = 0.0;
    Problem problem;
    problem.objective()->AddResidualBlock(
        new ceres::AutoDiffCostFunction<SteepParabola, 1, 1>(new SteepParabola),
        nullptr, &x);
    const ConstraintBlockId id = problem.AddInequalityConstraintBlock(
        new AutoDiffFunction<AtMost, 1, 1>(new AtMost(1.0)), &x);
    Solver::Options options = TightOptions();
    options.expert.objective_scaling_max_gradient = max_gradient;
    Solver::Summary summary;
    Solve(options, &problem, &summary);
    ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
        << max_gradient << "\n"
        << summary.FullReport();
    // ∇F(0) = −6e4: scaled by 100/6e4 when enabled.
    EXPECT_NEAR(summary.objective_scale, max_gradient > 0.0 ? 100.0 / 6e4 : 1.0,
                1e-12);
    EXPECT_NEAR(x, 1.0, 1e-9);
    EXPECT_NEAR(problem.GetMultipliers(id)[0], 4e4, 1e-5);
    EXPECT_NEAR(summary.initial_cost, 9e4, 1e-6);
    EXPECT_NEAR(summary.final_cost, 4e4, 1e-5);
    EXPECT_LE(summary.dual_infeasibility, options.dual_tolerance);
  }
}

// (x − 2)² + (y − 1)² with 1000 (x + y − 1) = 0 and 1000 x − 2000 ≤ 0
// (inactive): x* = (1, 0), and ∇F(x*) = (−2, −2) = −1000 λ (1, 1) gives
// the user's multiplier λ* = 0.002 of the equality, 0 of the inequality.
struct DistanceToTwoOne {
  template <typename T>
  bool operator()(const T* x, T* f) const {
    f[0] = (x[0] - 2.0) * (x[0] - 2.0) + (x[1] - 1.0) * (x[1] - 1.0);
    return true;
  }
};
struct SteepLine {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = 1000.0 * (x[0] + x[1] - 1.0);
    return true;
  }
};
struct SteepHalfPlane {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = 1000.0 * x[0] - 2000.0;
    return true;
  }
};

TEST(SolverTest, ConstraintScalingKeepsTheUsersUnits) {
  for (double max_gradient : {0.0, 100.0}) {
    double x[2] = {0.0, 0.0};
    Problem problem;
    problem.AddObjectiveTerm(
        new AutoDiffFunction<DistanceToTwoOne, 1, 2>(new DistanceToTwoOne), x);
    const ConstraintBlockId line = problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<SteepLine, 1, 2>(new SteepLine), x);
    const ConstraintBlockId half_plane = problem.AddInequalityConstraintBlock(
        new AutoDiffFunction<SteepHalfPlane, 1, 2>(new SteepHalfPlane), x);
    Solver::Options options = TightOptions();
    options.expert.constraint_scaling_max_gradient = max_gradient;
    Solver::Summary summary;
    Solve(options, &problem, &summary);
    ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
        << max_gradient << "\n"
        << summary.FullReport();
    // Both rows have gradient 1000 at x₀: scaled by 100/1000 when enabled.
    EXPECT_EQ(summary.num_scaled_constraints, max_gradient > 0.0 ? 2 : 0);
    EXPECT_NEAR(summary.min_constraint_scale, max_gradient > 0.0 ? 0.1 : 1.0,
                1e-15);
    EXPECT_NEAR(x[0], 1.0, 1e-8);
    EXPECT_NEAR(x[1], 0.0, 1e-8);
    EXPECT_NEAR(problem.GetMultipliers(line)[0], 0.002, 1e-10);
    EXPECT_NEAR(problem.GetMultipliers(half_plane)[0], 0.0, 1e-12);
    // The user's violation 1000·|x + y − 1|, not the scaled one.
    EXPECT_LE(summary.primal_infeasibility, options.primal_tolerance);
    EXPECT_NEAR(summary.primal_infeasibility,
                1000.0 * std::abs(x[0] + x[1] - 1.0), 1e-12);
    EXPECT_LE(summary.dual_infeasibility, options.dual_tolerance);
    if (max_gradient > 0.0) {
      EXPECT_THAT(summary.FullReport(), HasSubstr("Scaled constraint outputs"));
    }
  }
}

// Nocedal and Wright's example 15.4 of the Maratos effect: near x* = (1, 0)
// on the unit circle the full Newton step lowers f but raises the
// violation by O(‖dx‖²), which a merit function with a small μ rejects.
struct MaratosObjective {
  template <typename T>
  bool operator()(const T* x, T* value) const {
    value[0] = T(2.0) * (x[0] * x[0] + x[1] * x[1] - T(1.0)) - x[0];
    return true;
  }
};

struct UnitCircle {
  template <typename T>
  bool operator()(const T* x, T* value) const {
    value[0] = x[0] * x[0] + x[1] * x[1] - T(1.0);
    return true;
  }
};

// A small μ (a stiff penalty) and the monotone Armijo test: every step the
// curvature of the constraints spoils is cut, which is what the
// second-order correction tests measure.
Solver::Options StiffMonotoneOptions(int max_num_iterations) {
  Solver::Options options = TightOptions();
  options.expert.line_search_nonmonotone_memory = 0;
  options.mu_init = 1e-6;
  options.max_num_iterations = max_num_iterations;
  return options;
}

TEST(SolverTest, SecondOrderCorrectionTakesFullStepsAlongACurvedConstraint) {
  // With a small μ and the monotone test the straight search cuts nearly
  // every step and crawls; the corrected path takes full steps near x*.
  for (bool correction : {false, true}) {
    double x[2] = {std::cos(0.5), std::sin(0.5)};
    Problem problem;
    problem.AddObjectiveTerm(
        new AutoDiffFunction<MaratosObjective, 1, 2>(new MaratosObjective), x);
    const ConstraintBlockId circle = problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<UnitCircle, 1, 2>(new UnitCircle), x);
    Solver::Options options = StiffMonotoneOptions(50);
    if (!correction) options.expert.max_num_second_order_corrections = 0;
    Solver::Summary summary;
    Solve(options, &problem, &summary);
    int cut_steps = 0;
    for (const IterationSummary& row : summary.iterations) {
      if (row.iteration > 0 && row.step_size < 1.0) ++cut_steps;
    }
    if (!correction) {
      EXPECT_EQ(summary.termination_type, TerminationType::NO_CONVERGENCE);
      EXPECT_GT(cut_steps, 40);
      continue;
    }
    ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
        << summary.FullReport();
    // Near x* (KKT residual below 0.1) every step is full, where the
    // Maratos effect cuts the straight ones, and the convergence is fast.
    for (size_t k = 1; k < summary.iterations.size(); ++k) {
      if (KktResidual(summary.iterations[k - 1]) < 0.1) {
        EXPECT_EQ(summary.iterations[k].step_size, 1.0) << "iteration " << k;
      }
    }
    EXPECT_GE(FinalConvergenceOrder(summary.iterations), kSuperlinearOrder)
        << summary.FullReport();
    EXPECT_NEAR(x[0], 1.0, 1e-9);
    EXPECT_NEAR(x[1], 0.0, 1e-9);
    // ∇f + λ∇c = (3, 0) + λ(2, 0) = 0.
    EXPECT_NEAR(problem.GetMultipliers(circle)[0], -1.5, 1e-8);
  }
}

// (x₀ − 2)² + x₁² on the curve x₁ = exp(3x₀), whose third and higher
// derivatives are large: x₀* solves 3x₁² = 2 − x₀ with x₁ = exp(3x₀), and
// λ* = −2x₁* (∂c/∂x₁ = 1).
struct ShiftedParaboloid {
  template <typename T>
  bool operator()(const T* x, T* value) const {
    value[0] = (x[0] - T(2.0)) * (x[0] - T(2.0)) + x[1] * x[1];
    return true;
  }
};
struct SteepExponential {
  template <typename T>
  bool operator()(const T* x, T* value) const {
    value[0] = x[1] - exp(T(3.0) * x[0]);
    return true;
  }
};

TEST(SolverTest,
     RepeatedSecondOrderCorrectionsFollowAStronglyCurvedConstraint) {
  // One correction cancels the constraint's second-order error along the
  // step and leaves the rest, which 1/μ = 10⁶ magnifies: the search cuts
  // most steps. A second one, from the error left at the corrected point,
  // lets far more full steps through (82 → 29 iterations when written).
  int iterations[2] = {0, 0};
  for (int corrections : {1, 2}) {
    double x[2] = {1.0, std::exp(3.0)};
    Problem problem;
    problem.AddObjectiveTerm(
        new AutoDiffFunction<ShiftedParaboloid, 1, 2>(new ShiftedParaboloid),
        x);
    const ConstraintBlockId curve = problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<SteepExponential, 1, 2>(new SteepExponential), x);
    Solver::Options options = StiffMonotoneOptions(200);
    options.expert.max_num_second_order_corrections = corrections;
    Solver::Summary summary;
    Solve(options, &problem, &summary);
    ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
        << summary.FullReport();
    EXPECT_NEAR(x[1], std::exp(3.0 * x[0]), 1e-8);
    EXPECT_NEAR(3.0 * x[1] * x[1], 2.0 - x[0], 1e-7);
    EXPECT_NEAR(x[0], -0.062453, 1e-6);
    EXPECT_NEAR(problem.GetMultipliers(curve)[0], -2.0 * x[1], 1e-6);
    iterations[corrections - 1] = summary.num_iterations;
  }
  EXPECT_LT(2 * iterations[1], iterations[0]);
}

// --- Poses with quaternion blocks and equality constraints -------------------

constexpr double kPoseDistance = 1.5;

// ‖p_b − p_a‖² − d² = 0.
struct SquaredDistance {
  template <typename T>
  bool operator()(const T* p_a, const T* p_b, T* c) const {
    const T dx = p_b[0] - p_a[0], dy = p_b[1] - p_a[1], dz = p_b[2] - p_a[2];
    c[0] = dx * dx + dy * dy + dz * dz - T(kPoseDistance * kPoseDistance);
    return true;
  }
};

// p_z = 0.
struct ZeroHeight {
  template <typename T>
  bool operator()(const T* p, T* c) const {
    c[0] = p[2];
    return true;
  }
};

Eigen::Quaterniond SmallRotation(double ax, double ay, double az) {
  const Eigen::Vector3d axis_angle(ax, ay, az);
  return Eigen::Quaterniond(
      Eigen::AngleAxisd(axis_angle.norm(), axis_angle.normalized()));
}

// Four poses in a chain with a loop closure; pose 0 constant.
struct PoseChain {
  static constexpr int kNumPoses = 4;

  PoseChain() {
    for (int i = 0; i < kNumPoses; ++i) {
      p[i][0] = 1.0 * i;
      p[i][1] = 0.1 * i;
      p[i][2] = 0.05 * i;
      const Eigen::Quaterniond q0 =
          SmallRotation(0.02 * i, -0.01 * i, 0.05 * i);
      q[i][0] = q0.x();
      q[i][1] = q0.y();
      q[i][2] = q0.z();
      q[i][3] = q0.w();
    }
    ceres::Problem* objective = problem.objective();
    auto add_edge = [&](int a, int b, const Eigen::Vector3d& p_ab,
                        const Eigen::Quaterniond& q_ab) {
      objective->AddResidualBlock(
          new ceres::AutoDiffCostFunction<RelativePoseError, 6, 3, 4, 3, 4>(
              new RelativePoseError(p_ab, q_ab)),
          nullptr, p[a], q[a], p[b], q[b]);
    };
    add_edge(0, 1, Eigen::Vector3d(1.0, 0.05, 0.1), SmallRotation(0.1, 0, 0.2));
    add_edge(1, 2, Eigen::Vector3d(0.9, -0.1, 0.2),
             SmallRotation(0, 0.1, -0.1));
    add_edge(2, 3, Eigen::Vector3d(1.1, 0.2, -0.1),
             SmallRotation(0.05, 0, 0.1));
    add_edge(0, 3, Eigen::Vector3d(2.9, 0.3, 0.1),
             SmallRotation(0.1, 0.1, 0.3));
    add_edge(1, 3, Eigen::Vector3d(2.1, 0.0, 0.0), SmallRotation(0, 0.05, 0.0));
    for (int i = 0; i < kNumPoses; ++i) {
      objective->SetManifold(q[i], new ceres::EigenQuaternionManifold);
    }
    objective->SetParameterBlockConstant(p[0]);
    objective->SetParameterBlockConstant(q[0]);
    distance = problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<SquaredDistance, 1, 3, 3>(new SquaredDistance),
        p[1], p[3]);
    height = problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<ZeroHeight, 1, 3>(new ZeroHeight), p[3]);
  }

  // F + λ_d c_d + λ_h c_h at the values in p and q.
  double Lagrangian(double lambda_distance, double lambda_height) {
    double cost = 0.0;
    problem.objective()->Evaluate(ceres::Problem::EvaluateOptions(), &cost,
                                  nullptr, nullptr, nullptr);
    double c_distance = 0.0, c_height = 0.0;
    SquaredDistance()(p[1], p[3], &c_distance);
    ZeroHeight()(p[3], &c_height);
    return cost + lambda_distance * c_distance + lambda_height * c_height;
  }

  double p[kNumPoses][3];
  double q[kNumPoses][4];
  Problem problem;
  ConstraintBlockId distance = nullptr;
  ConstraintBlockId height = nullptr;
};

TEST(SolverTest, QuaternionPoseChainSatisfiesKktOnTheManifold) {
  PoseChain chain;
  Solver::Summary summary;
  Solve(TightOptions(), &chain.problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_EQ(summary.num_parameter_blocks, 6);
  EXPECT_EQ(summary.num_parameters, 21);
  EXPECT_EQ(summary.num_effective_parameters, 18);

  // Constraints hold.
  double c_distance = 0.0, c_height = 0.0;
  SquaredDistance()(chain.p[1], chain.p[3], &c_distance);
  ZeroHeight()(chain.p[3], &c_height);
  EXPECT_NEAR(c_distance, 0.0, 1e-8);
  EXPECT_NEAR(c_height, 0.0, 1e-8);
  // Pose 0 untouched, quaternions on the manifold.
  EXPECT_EQ(chain.p[0][0], 0.0);
  EXPECT_EQ(chain.q[0][3], 1.0);
  for (int i = 0; i < PoseChain::kNumPoses; ++i) {
    EXPECT_NEAR(Eigen::Map<const Eigen::Vector4d>(chain.q[i]).norm(), 1.0,
                1e-12);
  }

  const std::vector<double> lambda_distance =
      chain.problem.GetMultipliers(chain.distance);
  const std::vector<double> lambda_height =
      chain.problem.GetMultipliers(chain.height);
  ASSERT_EQ(lambda_distance.size(), 1u);
  ASSERT_EQ(lambda_height.size(), 1u);
  // The measurements disagree with both constraints, so both are binding.
  EXPECT_GT(std::abs(lambda_distance[0]), 1e-3);
  EXPECT_GT(std::abs(lambda_height[0]), 1e-3);

  // Tangent-space gradient of F + λᵀc by central differences along Plus.
  const ceres::EigenQuaternionManifold quaternion_manifold;
  const double h = 1e-5;
  auto lagrangian = [&] {
    return chain.Lagrangian(lambda_distance[0], lambda_height[0]);
  };
  for (int i = 1; i < PoseChain::kNumPoses; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double saved = chain.p[i][j];
      chain.p[i][j] = saved + h;
      const double plus = lagrangian();
      chain.p[i][j] = saved - h;
      const double minus = lagrangian();
      chain.p[i][j] = saved;
      EXPECT_NEAR((plus - minus) / (2 * h), 0.0, 1e-6)
          << "position " << i << " coordinate " << j;
    }
    double saved[4];
    std::copy(chain.q[i], chain.q[i] + 4, saved);
    for (int j = 0; j < 3; ++j) {
      double delta[3] = {0.0, 0.0, 0.0};
      delta[j] = h;
      ASSERT_TRUE(quaternion_manifold.Plus(saved, delta, chain.q[i]));
      const double plus = lagrangian();
      delta[j] = -h;
      ASSERT_TRUE(quaternion_manifold.Plus(saved, delta, chain.q[i]));
      const double minus = lagrangian();
      std::copy(saved, saved + 4, chain.q[i]);
      EXPECT_NEAR((plus - minus) / (2 * h), 0.0, 1e-6)
          << "rotation " << i << " direction " << j;
    }
  }
  // The check has teeth: with the multipliers zeroed the gradient is not ~0.
  double worst = 0.0;
  for (int j = 0; j < 3; ++j) {
    const double saved = chain.p[3][j];
    chain.p[3][j] = saved + h;
    const double plus = chain.Lagrangian(0.0, 0.0);
    chain.p[3][j] = saved - h;
    const double minus = chain.Lagrangian(0.0, 0.0);
    chain.p[3][j] = saved;
    worst = std::max(worst, std::abs((plus - minus) / (2 * h)));
  }
  EXPECT_GT(worst, 1e-3);
}

// --- Warm start --------------------------------------------------------------

TEST(SolverTest, WarmStartWithMultipliersNeedsFewerIterations) {
  Hs71 reference(kHs71Start, /*bounds_as_block=*/true);
  Solver::Summary reference_summary;
  Solve(TightOptions(), &reference.problem, &reference_summary);
  ASSERT_EQ(reference_summary.termination_type, TerminationType::CONVERGENCE)
      << reference_summary.FullReport();
  EXPECT_NEAR(reference_summary.final_cost, kHs71OptimalCost, 1e-8);

  // A nearby start: the solution slightly perturbed.
  double perturbed[4];
  for (int i = 0; i < 4; ++i) perturbed[i] = reference.x[i] + 1e-3 * (i + 1);

  Hs71 cold(perturbed, /*bounds_as_block=*/true);
  Solver::Summary cold_summary;
  Solve(TightOptions(), &cold.problem, &cold_summary);
  ASSERT_EQ(cold_summary.termination_type, TerminationType::CONVERGENCE)
      << cold_summary.FullReport();

  Hs71 warm(perturbed, /*bounds_as_block=*/true);
  warm.problem.SetMultipliers(
      warm.inequality, reference.problem.GetMultipliers(reference.inequality));
  warm.problem.SetMultipliers(
      warm.equality, reference.problem.GetMultipliers(reference.equality));
  warm.problem.SetMultipliers(
      warm.bounds, reference.problem.GetMultipliers(reference.bounds));
  ASSERT_TRUE(warm.problem.IsValid(nullptr));
  Solver::Summary warm_summary;
  Solve(TightOptions(), &warm.problem, &warm_summary);
  ASSERT_EQ(warm_summary.termination_type, TerminationType::CONVERGENCE)
      << warm_summary.FullReport();

  EXPECT_NEAR(warm_summary.final_cost, kHs71OptimalCost, 1e-8);
  EXPECT_NEAR(cold_summary.final_cost, kHs71OptimalCost, 1e-8);
  EXPECT_LT(warm_summary.num_iterations, cold_summary.num_iterations)
      << "warm " << warm_summary.num_iterations << ", cold "
      << cold_summary.num_iterations;
}

TEST(SolverTest, ResolveFromSolutionWithItsMultipliersStopsAtOnce) {
  Hs71 hs71(kHs71Start, /*bounds_as_block=*/true);
  Solver::Summary first;
  Solve(TightOptions(), &hs71.problem, &first);
  ASSERT_EQ(first.termination_type, TerminationType::CONVERGENCE);
  // The Problem keeps the solution and its multipliers: solving again starts
  // at a point that passes the same convergence test, so no step is taken.
  Solver::Summary second;
  Solve(TightOptions(), &hs71.problem, &second);
  ASSERT_EQ(second.termination_type, TerminationType::CONVERGENCE)
      << second.FullReport();
  EXPECT_EQ(second.num_iterations, 0) << second.FullReport();
  EXPECT_NEAR(second.final_cost, kHs71OptimalCost, 1e-8);
}

// --- Dense and sparse linear solvers agree -----------------------------------

void ExpectSameIterates(const std::vector<IterationSummary>& dense,
                        const std::vector<IterationSummary>& sparse) {
  EXPECT_EQ(dense.size(), sparse.size());
  // Compare the common prefix too, so that a failure shows where they part.
  for (size_t k = 0; k < std::min(dense.size(), sparse.size()); ++k) {
    EXPECT_NEAR(dense[k].cost, sparse[k].cost,
                1e-10 * std::max(1.0, std::abs(dense[k].cost)))
        << "iteration " << k;
    EXPECT_NEAR(dense[k].primal_infeasibility, sparse[k].primal_infeasibility,
                1e-10 * std::max(1.0, dense[k].primal_infeasibility))
        << "iteration " << k;
    // Near the end the dual residual is evaluated with λ⁺, whose rounding
    // error is that of c amplified by 1/μ; 1e-9 covers it at μ ≥ 1e-6.
    EXPECT_NEAR(dense[k].dual_infeasibility, sparse[k].dual_infeasibility,
                1e-10 * std::max(1.0, dense[k].dual_infeasibility) + 1e-9)
        << "iteration " << k;
    EXPECT_EQ(dense[k].mu, sparse[k].mu) << "iteration " << k;
    EXPECT_NEAR(dense[k].step_size, sparse[k].step_size, 1e-10)
        << "iteration " << k;
  }
}

// Solves two copies of a problem, one per linear solver, and checks that
// both converge through the same iterates.
void ExpectDenseAndSparseAgree(Problem* dense, Problem* sparse) {
  Recorder dense_rows, sparse_rows;
  Solver::Options options = TightOptions();
  options.linear_solver_type = LinearSolverType::DENSE_LDLT;
  options.callbacks = {&dense_rows};
  Solver::Summary dense_summary;
  Solve(options, dense, &dense_summary);
  options.linear_solver_type = LinearSolverType::SPARSE_LDLT;
  options.callbacks = {&sparse_rows};
  Solver::Summary sparse_summary;
  Solve(options, sparse, &sparse_summary);

  ASSERT_EQ(dense_summary.termination_type, TerminationType::CONVERGENCE);
  ASSERT_EQ(sparse_summary.termination_type, TerminationType::CONVERGENCE);
  EXPECT_EQ(dense_summary.linear_solver_type_used,
            LinearSolverType::DENSE_LDLT);
  EXPECT_EQ(sparse_summary.linear_solver_type_used,
            LinearSolverType::SPARSE_LDLT);
  EXPECT_EQ(dense_summary.num_iterations, sparse_summary.num_iterations);
  EXPECT_GT(dense_rows.rows.size(), 5u);
  ExpectSameIterates(dense_rows.rows, sparse_rows.rows);
}

TEST(SolverTest, DenseAndSparseLinearSolversGiveTheSameIteratesOnHs71) {
  Hs71 dense(kHs71Start), sparse(kHs71Start);
  ExpectDenseAndSparseAgree(&dense.problem, &sparse.problem);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(dense.x[i], sparse.x[i], 1e-10);
}

TEST(SolverTest, DenseAndSparseLinearSolversGiveTheSameIteratesOnPoses) {
  PoseChain dense, sparse;
  ExpectDenseAndSparseAgree(&dense.problem, &sparse.problem);
  for (int i = 0; i < PoseChain::kNumPoses; ++i) {
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(dense.p[i][j], sparse.p[i][j], 1e-10);
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(dense.q[i][j], sparse.q[i][j], 1e-10);
  }
}

// --- Hessian approximations --------------------------------------------------

TEST(SolverTest, GaussNewtonSolvesDiscProjection) {
  const double outside[2] = {2.0, 1.0};
  ExpectDiscSolution(outside, HessianApproximation::GAUSS_NEWTON);
  const double inside[2] = {0.3, -0.4};
  ExpectDiscSolution(inside, HessianApproximation::GAUSS_NEWTON);
}

TEST(SolverTest, BfgsSolvesDiscProjection) {
  const double outside[2] = {2.0, 1.0};
  ExpectDiscSolution(outside, HessianApproximation::BFGS);
  const double inside[2] = {0.3, -0.4};
  ExpectDiscSolution(inside, HessianApproximation::BFGS);
}

TEST(SolverTest, BfgsSolvesHs71) {
  Hs71 hs71(kHs71Start);
  Solver::Options options = TightOptions();
  options.hessian_approximation = HessianApproximation::BFGS;
  Solver::Summary summary;
  Solve(options, &hs71.problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_EQ(summary.linear_solver_type_used, LinearSolverType::DENSE_LDLT);
  EXPECT_NEAR(summary.final_cost, kHs71OptimalCost, 1e-8);
  EXPECT_NEAR(hs71.x[0], 1.0, 1e-8);
  EXPECT_NEAR(hs71.x[1], 4.7429996, 1e-6);
  EXPECT_NEAR(hs71.x[2], 3.8211499, 1e-6);
  EXPECT_NEAR(hs71.x[3], 1.3794082, 1e-6);
}

// --- Function failures during the solve --------------------------------------

// x0 + x1, which cannot be evaluated where x0 > 0.5.
// c = x0 + x1, which cannot be evaluated where x0 > `limit`; records the
// largest x0 it was asked to evaluate in `largest_x0` if given.
class SumUndefinedBeyond final : public ceres::SizedCostFunction<1, 2> {
 public:
  explicit SumUndefinedBeyond(double limit, double* largest_x0 = nullptr)
      : limit_(limit), largest_x0_(largest_x0) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (largest_x0_ != nullptr) {
      *largest_x0_ = std::max(*largest_x0_, parameters[0][0]);
    }
    if (parameters[0][0] > limit_) return false;
    residuals[0] = parameters[0][0] + parameters[0][1];
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = 1.0;
      jacobians[0][1] = 1.0;
    }
    return true;
  }

 private:
  double limit_;
  double* largest_x0_;
};

struct PullRight {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - T(2.0);
    r[1] = x[1] + T(3.0);
    return true;
  }
};

// The objective pulls x0 to 2, beyond the bound x0 ≤ 0 and into the region
// x0 > 0.5 where the constraint x0 + x1 ≤ 0 cannot be evaluated; the
// solution is x* = (0, −3). (The failure region starts at 0.5, not at the
// bound: the augmented Lagrangian approaches a bound from outside, so a
// function undefined just beyond the bound would stop any such method.)
void AddPullPastABound(double* x, Problem* problem) {
  problem->objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<PullRight, 2, 2>(new PullRight), nullptr,
      x);
  problem->AddInequalityConstraintBlock(new SumUndefinedBeyond(0.5), x);
  problem->objective()->SetParameterUpperBound(x, 0, 0.0);
}

// A trial point where a function fails is rejected (shorter step), never
// accepted: with the bound as an augmented-Lagrangian row and without the
// active-set rounds (which would place the first step at the bound and
// never try the failing region) the first full Newton step lands where the
// constraint fails.
TEST(SolverTest, TrialPointsWhereAFunctionFailsAreNeverAccepted) {
  double x[2] = {-1.0, 0.0};
  Problem problem;
  AddPullPastABound(x, &problem);
  Recorder recorder;
  Solver::Options options = TightOptions();
  options.hard_parameter_bounds = false;
  options.expert.max_num_active_set_iterations = 0;
  options.callbacks = {&recorder};
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
  EXPECT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_LE(x[0], 1e-9);  // the bound holds to primal_tolerance
  EXPECT_NEAR(x[0], 0.0, 1e-8);
  EXPECT_NEAR(x[1], -3.0, 1e-8);
  ASSERT_GE(recorder.rows.size(), 2u);
  // The first step was shortened: the full step to x0 = 2 failed.
  EXPECT_LT(recorder.rows[1].step_size, 1.0);
  EXPECT_GT(recorder.rows[1].line_search_evaluations, 1);
  for (const IterationSummary& row : recorder.rows) {
    EXPECT_TRUE(std::isfinite(row.cost)) << row.iteration;
  }
}

// The same problem with the default active-set rounds: the first step is
// re-solved with the bound x0 ≤ 0 active (the unrefined step crosses it),
// lands on the bound at full length and never meets the failing region.
TEST(SolverTest, ActiveSetRoundsPlaceTheFirstStepAtTheBound) {
  double x[2] = {-1.0, 0.0};
  Problem problem;
  AddPullPastABound(x, &problem);
  Recorder recorder;
  Solver::Options options = TightOptions();
  options.hard_parameter_bounds = false;
  options.callbacks = {&recorder};
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_NEAR(x[0], 0.0, 1e-8);
  EXPECT_NEAR(x[1], -3.0, 1e-8);
  ASSERT_GE(recorder.rows.size(), 2u);
  EXPECT_EQ(recorder.rows[1].step_size, 1.0);
  EXPECT_EQ(recorder.rows[1].line_search_evaluations, 1);
}

// With hard bounds (the default) no point outside the box is evaluated,
// so a function undefined right beyond the bound is safe; the bound's
// multiplier, read off the Lagrangian gradient, certifies the solution
// x* = (0, −3): ∂F/∂x0 = −2 there, cancelled by a multiplier of 2 on
// x0 ≤ 0, and the constraint x0 + x1 ≤ 0 is inactive (−3).
TEST(SolverTest, HardBoundsKeepEveryEvaluatedPointInTheBox) {
  double x[2] = {-1.0, 0.0};
  double largest_x0 = -std::numeric_limits<double>::infinity();
  Problem problem;
  problem.objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<PullRight, 2, 2>(new PullRight), nullptr,
      x);
  const ConstraintBlockId sum = problem.AddInequalityConstraintBlock(
      new SumUndefinedBeyond(0.0, &largest_x0), x);
  problem.objective()->SetParameterUpperBound(x, 0, 0.0);
  const Solver::Options options = TightOptions();
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.FullReport();
  EXPECT_LE(largest_x0, 0.0);
  EXPECT_EQ(x[0], 0.0);
  EXPECT_NEAR(x[1], -3.0, 1e-8);
  EXPECT_LE(summary.dual_infeasibility, options.dual_tolerance);
  EXPECT_NEAR(problem.GetMultipliers(sum)[0], 0.0, 1e-10);

  // The constraint, inactive from start to end, costs no iteration: the
  // solve takes no more than with the bound alone.
  double y[2] = {-1.0, 0.0};
  Problem bound_only;
  bound_only.objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<PullRight, 2, 2>(new PullRight), nullptr,
      y);
  bound_only.objective()->SetParameterUpperBound(y, 0, 0.0);
  Solver::Summary bound_only_summary;
  Solve(options, &bound_only, &bound_only_summary);
  ASSERT_EQ(bound_only_summary.termination_type, TerminationType::CONVERGENCE)
      << bound_only_summary.FullReport();
  EXPECT_LE(summary.num_iterations, bound_only_summary.num_iterations);
}

// --- Termination outcomes ----------------------------------------------------

TEST(SolverTest, CallbackAbortEndsWithUserFailureAndKeepsInitialValues) {
  Hs71 hs71(kHs71Start);
  StopAt stop(3, ceres::SOLVER_ABORT);
  Solver::Options options;
  options.callbacks = {&stop};
  Solver::Summary summary;
  Solve(options, &hs71.problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::USER_FAILURE);
  EXPECT_FALSE(summary.IsSolutionUsable());
  EXPECT_EQ(summary.num_iterations, 3);
  EXPECT_EQ(stop.num_calls, 4);  // iterations 0 to 3
  for (int i = 0; i < 4; ++i) EXPECT_EQ(hs71.x[i], kHs71Start[i]);
  EXPECT_EQ(hs71.problem.GetMultipliers(hs71.inequality)[0], 0.0);
}

TEST(SolverTest, CallbackTerminateEndsWithUserSuccessAndWritesIterate) {
  Hs71 hs71(kHs71Start);
  StopAt stop(2, ceres::SOLVER_TERMINATE_SUCCESSFULLY);
  Recorder recorder;
  Solver::Options options;
  options.callbacks = {&recorder, &stop};
  Solver::Summary summary;
  Solve(options, &hs71.problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::USER_SUCCESS);
  EXPECT_TRUE(summary.IsSolutionUsable());
  EXPECT_EQ(summary.num_iterations, 2);
  ASSERT_EQ(recorder.rows.size(), 3u);
  EXPECT_EQ(recorder.rows[0].iteration, 0);
  EXPECT_EQ(recorder.rows[2].iteration, 2);
  EXPECT_EQ(summary.final_cost, recorder.rows[2].cost);
  // The iterate of iteration 2 is written back.
  const double* x = hs71.x;
  EXPECT_NEAR(x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2], summary.final_cost,
              1e-12 * std::abs(summary.final_cost));
  bool moved = false;
  for (int i = 0; i < 4; ++i) moved = moved || x[i] != kHs71Start[i];
  EXPECT_TRUE(moved);
}

TEST(SolverTest, IterationLimitEndsWithNoConvergence) {
  Hs71 hs71(kHs71Start);
  Solver::Options options;
  options.max_num_iterations = 2;
  Solver::Summary summary;
  Solve(options, &hs71.problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::NO_CONVERGENCE);
  EXPECT_TRUE(summary.IsSolutionUsable());
  EXPECT_EQ(summary.num_iterations, 2);
  EXPECT_EQ(summary.iterations.size(), 3u);
}

struct AtLeast {
  explicit AtLeast(double bound) : bound(bound) {}
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = bound - x[0];  // x ≥ bound
    return true;
  }
  double bound;
};

struct Scalar {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - T(0.25);
    return true;
  }
};

TEST(SolverTest, ContradictoryInequalitiesAreInfeasible) {
  double x = 0.5;
  Problem problem;
  problem.objective()->AddResidualBlock(
      new ceres::AutoDiffCostFunction<Scalar, 1, 1>(new Scalar), nullptr, &x);
  problem.AddInequalityConstraintBlock(
      new AutoDiffFunction<AtMost, 1, 1>(new AtMost(-1.0)), &x);
  problem.AddInequalityConstraintBlock(
      new AutoDiffFunction<AtLeast, 1, 1>(new AtLeast(1.0)), &x);
  Solver::Summary summary;
  Solve(Solver::Options(), &problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::INFEASIBLE)
      << ToString(summary.termination_type) << ": " << summary.message << "\n"
      << summary.FullReport();
  // The least violation ½(x + 1)₊² + ½(1 − x)₊² is at x = 0, violation 1.
  EXPECT_NEAR(summary.primal_infeasibility, 1.0, 1e-6);
  EXPECT_THAT(summary.message, HasSubstr("not feasible"));
}

}  // namespace
}  // namespace proxnlp
