// Shared pieces of the minimizer's unit tests: a proxnlp::Problem with the
// parts the minimizer builds from it (Program, Evaluator, projector, hard
// bounds, merit function), small smooth functions to build problems from,
// and finite differences.

#ifndef PROXNLP_TESTS_MINIMIZER_TEST_UTILS_H_
#define PROXNLP_TESTS_MINIMIZER_TEST_UTILS_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/SparseCore"
#include "ceres/autodiff_cost_function.h"
#include "ceres/problem.h"
#include "constraint_projector.h"
#include "evaluator.h"
#include "gtest/gtest.h"
#include "hard_bounds.h"
#include "kkt_solver.h"
#include "merit_function.h"
#include "program.h"
#include "proxnlp/autodiff_function.h"
#include "proxnlp/problem.h"

namespace proxnlp::internal::test {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// --- Functions ---------------------------------------------------------------

// r = x − target, a residual block whose Gauss–Newton Hessian is exact.
template <int N>
struct Offset {
  explicit Offset(const std::vector<double>& target) : target(target) {}
  template <typename T>
  bool operator()(const T* x, T* r) const {
    for (int i = 0; i < N; ++i) r[i] = x[i] - T(target[i]);
    return true;
  }
  std::vector<double> target;
};

template <int N>
ceres::CostFunction* OffsetResidual(const std::vector<double>& target) {
  return new ceres::AutoDiffCostFunction<Offset<N>, N, N>(
      new Offset<N>(target));
}

// c = A x − b (rows of A row-major, N columns).
template <int M, int N>
struct Affine {
  Affine(const std::vector<double>& a, const std::vector<double>& b)
      : a(a), b(b) {}
  template <typename T>
  bool operator()(const T* x, T* c) const {
    for (int i = 0; i < M; ++i) {
      c[i] = T(-b[i]);
      for (int j = 0; j < N; ++j) c[i] += T(a[i * N + j]) * x[j];
    }
    return true;
  }
  std::vector<double> a;
  std::vector<double> b;
};

template <int M, int N>
ceres::CostFunction* AffineFunction(const std::vector<double>& a,
                                    const std::vector<double>& b) {
  return new AutoDiffFunction<Affine<M, N>, M, N>(new Affine<M, N>(a, b));
}

// x₀² + x₁² − 1: the unit circle.
struct UnitCircle {
  template <typename T>
  bool operator()(const T* x, T* value) const {
    value[0] = x[0] * x[0] + x[1] * x[1] - T(1.0);
    return true;
  }
};

// ½xᵀQx + qᵀx on x ∈ R³, Q = [4 1 0; 1 3 1; 0 1 2] (positive definite).
struct QuadraticForm {
  explicit QuadraticForm(const std::vector<double>& q) : q(q) {}
  template <typename T>
  bool operator()(const T* x, T* f) const {
    f[0] = T(2.0) * x[0] * x[0] + T(1.5) * x[1] * x[1] + x[2] * x[2] +
           x[0] * x[1] + x[1] * x[2];
    for (int i = 0; i < 3; ++i) f[0] += T(q[i]) * x[i];
    return true;
  }
  static MatrixXd Hessian() {
    MatrixXd h(3, 3);
    h << 4, 1, 0, 1, 3, 1, 0, 1, 2;
    return h;
  }
  std::vector<double> q;
};

// --- The minimizer's parts ---------------------------------------------------

// A proxnlp::Problem on its own ceres::Problem; Build() then makes what the
// minimizer works on. The parameter blocks are the caller's and must
// outlive it.
class TestProblem {
 public:
  TestProblem() : problem_(&ceres_problem_) {}
  TestProblem(const TestProblem&) = delete;
  TestProblem& operator=(const TestProblem&) = delete;

  ceres::Problem& ceres_problem() { return ceres_problem_; }
  Problem& problem() { return problem_; }

  // Call once, after the last block is added.
  void Build(bool hard_bounds = false, double rho = 0.0,
             const EvaluatorOptions& options = EvaluatorOptions()) {
    std::string error;
    built_ = BuildProgram(&problem_, &program_, &error);
    ASSERT_TRUE(built_) << error;
    evaluator_ = std::make_unique<Evaluator>(program_, options);
    projector_ = std::make_unique<ConstraintProjector>(program_);
    bounds_ = std::make_unique<HardBounds>(program_, hard_bounds);
    merit_ = std::make_unique<MeritFunction>(projector_.get(), *evaluator_,
                                             *bounds_, rho);
  }

  const Program& program() const { return program_; }
  Evaluator& evaluator() { return *evaluator_; }
  ConstraintProjector& projector() { return *projector_; }
  HardBounds& bounds() { return *bounds_; }
  MeritFunction& merit() { return *merit_; }
  int n() const { return program_.num_tangent; }
  int m() const { return program_.num_constraints; }

  // The parameter blocks' values as a state vector.
  VectorXd State() const {
    VectorXd x(program_.num_ambient);
    GatherState(program_, x.data());
    return x;
  }

  // Evaluates the derivatives at (x, λ) and returns the iterate there,
  // shifted for `subproblem`.
  Iterate At(const Subproblem& subproblem, const VectorXd& x,
             const VectorXd& lambda) {
    std::string error;
    EXPECT_TRUE(evaluator_->EvaluateDerivatives(x.data(), lambda, &error))
        << error;
    Iterate iterate;
    iterate.x = x;
    iterate.lambda = lambda;
    merit_->Shift(subproblem, evaluator_->constraints(), &iterate.shifted);
    return iterate;
  }

  // M(x, λ) from the values at x (the evaluator's derivatives are left
  // alone, its values are not).
  double Merit(const Subproblem& subproblem, const VectorXd& x,
               const VectorXd& lambda) {
    double cost = 0.0;
    VectorXd c;
    std::string error;
    EXPECT_TRUE(evaluator_->EvaluateValues(x.data(), &cost, &c, &error))
        << error;
    return merit_->Value(subproblem, cost, c, lambda, x);
  }

  // x ⊞ dx.
  VectorXd Plus(const VectorXd& x, const VectorXd& dx) const {
    VectorXd x_plus(x.size());
    EXPECT_TRUE(evaluator_->Plus(x.data(), dx.data(), x_plus.data()));
    return x_plus;
  }

 private:
  ceres::Problem ceres_problem_;
  Problem problem_;
  bool built_ = false;
  Program program_;
  std::unique_ptr<Evaluator> evaluator_;
  std::unique_ptr<ConstraintProjector> projector_;
  std::unique_ptr<HardBounds> bounds_;
  std::unique_ptr<MeritFunction> merit_;
};

// The convex QP min ½xᵀQx + qᵀx s.t. A x = b, A = kQpA (2 × 3), b = kQpB.
constexpr double kQpA[6] = {1.0, 1.0, 1.0, 1.0, -1.0, 2.0};
constexpr double kQpB[2] = {1.0, 0.5};
inline void AddEqualityQp(const std::vector<double>& q, double* x,
                          Problem* problem) {
  problem->AddObjectiveTerm(
      new AutoDiffFunction<QuadraticForm, 1, 3>(new QuadraticForm(q)), x);
  problem->AddEqualityConstraintBlock(
      AffineFunction<2, 3>(std::vector<double>(kQpA, kQpA + 6),
                           std::vector<double>(kQpB, kQpB + 2)),
      x);
}
inline MatrixXd QpJacobian() {
  return Eigen::Map<const Eigen::Matrix<double, 2, 3, Eigen::RowMajor>>(kQpA);
}

// A dense-LDLᵀ KKT solver for the evaluator's patterns.
inline std::unique_ptr<KktSolver> MakeKktSolver(const Evaluator& evaluator) {
  std::string error;
  std::unique_ptr<KktSolver> kkt = KktSolver::Create(
      KktSolverOptions(), evaluator.hessian(), evaluator.jacobian(), &error);
  EXPECT_NE(kkt, nullptr) << error;
  return kkt;
}

inline Subproblem MakeSubproblem(double mu, const VectorXd& lambda_e,
                                 const VectorXd& x_e) {
  Subproblem subproblem;
  subproblem.mu = mu;
  subproblem.lambda_e = lambda_e;
  subproblem.x_e = x_e;
  return subproblem;
}

// --- Numerics ----------------------------------------------------------------

// f'(0) by central differences with one Richardson step: error O(h⁴).
inline double Derivative(const std::function<double(double)>& f, double h) {
  const double d1 = (f(h) - f(-h)) / (2.0 * h);
  const double d2 = (f(0.5 * h) - f(-0.5 * h)) / h;
  return (4.0 * d2 - d1) / 3.0;
}

// Uniform in [−1, 1)ⁿ from a fixed 64-bit Mersenne twister, with fixed
// arithmetic (the standard distributions are implementation-defined).
inline VectorXd RandomVector(int n, uint64_t seed) {
  std::mt19937_64 engine(seed);
  VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = 2.0 * ((engine() >> 11) * 0x1.0p-53) - 1.0;
  return v;
}

// The full symmetric matrix from its stored lower triangle.
inline MatrixXd SymmetricFromLower(const Eigen::SparseMatrix<double>& lower) {
  const MatrixXd l = MatrixXd(lower);
  const MatrixXd strictly_lower = l.triangularView<Eigen::StrictlyLower>();
  return l + strictly_lower.transpose();
}

// ‖a − b‖∞ ≤ tolerance · max(1, ‖b‖∞).
inline ::testing::AssertionResult Near(const MatrixXd& a, const MatrixXd& b,
                                       double tolerance) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure()
           << "sizes " << a.rows() << "x" << a.cols() << " and " << b.rows()
           << "x" << b.cols();
  }
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  const double error = (a - b).cwiseAbs().maxCoeff();
  if (error <= tolerance * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "max error " << error << " > " << tolerance << " * " << scale
         << "\nactual:\n"
         << a << "\nexpected:\n"
         << b;
}

}  // namespace proxnlp::internal::test

#endif  // PROXNLP_TESTS_MINIMIZER_TEST_UTILS_H_
