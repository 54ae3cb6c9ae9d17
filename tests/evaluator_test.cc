// Tests of the Evaluator: F, ∇F and the Gauss–Newton Hessian must equal
// Ceres's own (ceres::Problem::Evaluate, loss correction and manifolds
// included); the EXACT Hessian, the constraint Jacobian and the bound rows
// must match finite differences and PlusJacobian; failures must name the
// block; results must not depend on the number of threads.

#include "evaluator.h"

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "ceres/autodiff_cost_function.h"
#include "ceres/crs_matrix.h"
#include "ceres/loss_function.h"
#include "ceres/manifold.h"
#include "ceres/problem.h"
#include "ceres/product_manifold.h"
#include "ceres/rotation.h"
#include "ceres/sized_cost_function.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "program.h"
#include "proxnlp/autodiff_function.h"
#include "proxnlp/problem.h"

namespace proxnlp::internal {
namespace {

using ::testing::HasSubstr;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using RowMajorMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Pose = ceres::ProductManifold<ceres::EigenQuaternionManifold,
                                    ceres::EuclideanManifold<3>>;

// --- Functions ---------------------------------------------------------------

// Rotates a point by an Eigen-ordered quaternion (x, y, z, w); Ceres's
// rotation.h wants (w, x, y, z). QuaternionRotatePoint normalises, so the
// function is defined off the unit sphere too.
template <typename T>
void EigenRotate(const T* q, const T* point, T* out) {
  const T wxyz[4] = {q[3], q[0], q[1], q[2]};
  ceres::QuaternionRotatePoint(wxyz, point, out);
}

// R(q) p − target.
struct RotatedPoint {
  RotatedPoint(double p0, double p1, double p2, double scale)
      : point{p0, p1, p2}, scale(scale) {}
  template <typename T>
  bool operator()(const T* q, T* r) const {
    const T p[3] = {T(point[0]), T(point[1]), T(point[2])};
    EigenRotate(q, p, r);
    r[0] -= T(scale);
    r[1] -= T(0.5 * scale);
    r[2] += T(0.25 * scale);
    return true;
  }
  double point[3];
  double scale;
};

// R(pose_q) t + pose_t − constant.
struct PoseTransform {
  template <typename T>
  bool operator()(const T* pose, const T* t, const T* constant, T* r) const {
    EigenRotate(pose, t, r);
    for (int i = 0; i < 3; ++i) r[i] += pose[4 + i] - constant[i];
    return true;
  }
};

// R(qa) v1 − R(pose_q) v2 + R(qw) v3, qw in Ceres's (w, x, y, z) order.
struct RelativeRotation {
  template <typename T>
  bool operator()(const T* qa, const T* pose, const T* qw, T* r) const {
    const T v1[3] = {T(1.0), T(0.0), T(0.5)};
    const T v2[3] = {T(0.0), T(1.0), T(-0.5)};
    const T v3[3] = {T(0.3), T(0.3), T(1.0)};
    T a[3], b[3], c[3];
    EigenRotate(qa, v1, a);
    EigenRotate(pose, v2, b);
    ceres::QuaternionRotatePoint(qw, v3, c);
    for (int i = 0; i < 3; ++i) r[i] = a[i] - b[i] + c[i] - T(0.2);
    return true;
  }
};

// Nonlinear coupling of two 3-vectors.
struct Coupled {
  template <typename T>
  bool operator()(const T* t, const T* s, T* r) const {
    using std::sin;
    r[0] = t[0] * s[0] - T(1.0);
    r[1] = t[1] + s[2] * s[2];
    r[2] = t[2] - s[1] * t[0];
    r[3] = sin(s[0]) + T(0.1) * t[1];
    return true;
  }
};

// A constraint whose Hessian must not enter the Gauss–Newton model.
struct CoupledConstraint {
  template <typename T>
  bool operator()(const T* t, const T* s, T* c) const {
    c[0] = t[0] * t[1] - s[0];
    c[1] = s[2] * s[2] + t[2] * t[2] - T(1.0);
    return true;
  }
};

// --- Helpers -----------------------------------------------------------------

// The full symmetric matrix from its stored lower triangle.
MatrixXd SymmetricFromLower(const Evaluator::SparseMatrix& lower) {
  const MatrixXd l = MatrixXd(lower);
  MatrixXd upper_part = l.triangularView<Eigen::StrictlyLower>();
  return l + upper_part.transpose();
}

MatrixXd Dense(const ceres::CRSMatrix& crs) {
  MatrixXd dense = MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int k = crs.rows[r]; k < crs.rows[r + 1]; ++k) {
      dense(r, crs.cols[k]) = crs.values[k];
    }
  }
  return dense;
}

// ‖a − b‖∞ ≤ tolerance · max(1, ‖b‖∞).
::testing::AssertionResult Near(const MatrixXd& a, const MatrixXd& b,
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

// Derivative of f at 0 by central differences with one Richardson step:
// error O(h⁴).
VectorXd Derivative(const std::function<VectorXd(double)>& f, double h) {
  const VectorXd d1 = (f(h) - f(-h)) / (2.0 * h);
  const VectorXd d2 = (f(0.5 * h) - f(-0.5 * h)) / h;
  return (4.0 * d2 - d1) / 3.0;
}

void Normalize(double* q, int n = 4) {
  double norm = 0.0;
  for (int i = 0; i < n; ++i) norm += q[i] * q[i];
  norm = std::sqrt(norm);
  for (int i = 0; i < n; ++i) q[i] /= norm;
}

std::vector<double*> VariableValues(const Program& program) {
  std::vector<double*> values;
  for (const VariableBlock& variable : program.variables) {
    values.push_back(variable.user_values);
  }
  return values;
}

// --- Gauss–Newton against Ceres ------------------------------------------------

// A problem with manifolds of several kinds, constant blocks and losses of
// every curvature: Huber (linear region: ρ'' < 0; quadratic region: ρ'' = 0),
// Cauchy (ρ'' < 0), Tolerant (ρ'' > 0, the case where Ceres applies the full
// Triggs correction), and no loss.
class GaussNewtonTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Normalize(qa_);
    Normalize(pose_);
    Normalize(qw_);
    ceres_problem_.AddResidualBlock(
        new ceres::AutoDiffCostFunction<RotatedPoint, 3, 4>(
            new RotatedPoint(1.0, 2.0, -1.0, 1.0)),
        new ceres::HuberLoss(0.1), qa_);
    ceres_problem_.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PoseTransform, 3, 7, 3, 3>(
            new PoseTransform),
        new ceres::CauchyLoss(0.5), pose_, t_, constant_);
    ceres_problem_.AddResidualBlock(
        new ceres::AutoDiffCostFunction<RelativeRotation, 3, 4, 7, 4>(
            new RelativeRotation),
        new ceres::TolerantLoss(0.3, 0.5), qa_, pose_, qw_);
    ceres_problem_.AddResidualBlock(
        new ceres::AutoDiffCostFunction<Coupled, 4, 3, 3>(new Coupled), nullptr,
        t_, s_);
    ceres_problem_.AddResidualBlock(
        new ceres::AutoDiffCostFunction<RotatedPoint, 3, 4>(
            new RotatedPoint(0.2, -0.1, 0.3, 0.1)),
        new ceres::HuberLoss(10.0), qw_);
    ceres_problem_.AddResidualBlock(
        new ceres::AutoDiffCostFunction<Coupled, 4, 3, 3>(new Coupled),
        new ceres::TolerantLoss(0.1, 2.0), s_, t_);
    // Only constants: adds to F, not to ∇F or H.
    ceres_problem_.AddResidualBlock(
        new ceres::AutoDiffCostFunction<RotatedPoint, 3, 4>(
            new RotatedPoint(-0.4, 0.8, 0.6, 0.5)),
        new ceres::CauchyLoss(2.0), fixed_q_);
    ceres_problem_.SetParameterBlockConstant(fixed_q_);
    ceres_problem_.SetManifold(qa_, new ceres::EigenQuaternionManifold);
    ceres_problem_.SetManifold(pose_, new Pose);
    ceres_problem_.SetManifold(qw_, new ceres::QuaternionManifold);
    ceres_problem_.SetManifold(s_, new ceres::SubsetManifold(3, {1}));
    ceres_problem_.SetParameterBlockConstant(constant_);
    problem_ = std::make_unique<Problem>(&ceres_problem_);
    ASSERT_NE(problem_->AddEqualityConstraintBlock(
                  new AutoDiffFunction<CoupledConstraint, 2, 3, 3>(
                      new CoupledConstraint),
                  {t_, s_}),
              nullptr);
    std::string error;
    ASSERT_TRUE(BuildProgram(problem_.get(), &program_, &error)) << error;
    ASSERT_EQ(program_.variables.size(), 5u);
    ASSERT_EQ(program_.num_tangent, 3 + 6 + 3 + 3 + 2);
    x_.resize(program_.num_ambient);
    GatherState(program_, x_.data());
  }

  // Ceres's cost, tangent gradient and loss-corrected tangent Jacobian, with
  // columns in program order.
  void EvaluateWithCeres(double* cost, VectorXd* gradient, MatrixXd* jacobian) {
    ceres::Problem::EvaluateOptions options;
    options.parameter_blocks = VariableValues(program_);
    std::vector<double> g;
    ceres::CRSMatrix j;
    ASSERT_TRUE(ceres_problem_.Evaluate(options, cost, nullptr, &g, &j));
    *gradient = Eigen::Map<VectorXd>(g.data(), static_cast<int>(g.size()));
    *jacobian = Dense(j);
  }

  double qa_[4] = {0.1, -0.3, 0.2, 0.9};
  double pose_[7] = {0.4, 0.1, -0.2, 0.8, 0.6, -1.0, 2.0};
  double qw_[4] = {0.7, 0.2, -0.5, 0.1};
  double t_[3] = {0.3, -1.2, 0.8};
  double s_[3] = {1.5, 0.4, -0.7};
  double constant_[3] = {0.2, 0.1, -0.3};
  double fixed_q_[4] = {0.3, 0.3, -0.1, 0.9};
  ceres::Problem ceres_problem_;
  std::unique_ptr<Problem> problem_;
  Program program_;
  std::vector<double> x_;
};

TEST_F(GaussNewtonTest, CostGradientAndHessianEqualCeres) {
  double ceres_cost = 0.0;
  VectorXd ceres_gradient;
  MatrixXd ceres_jacobian;
  EvaluateWithCeres(&ceres_cost, &ceres_gradient, &ceres_jacobian);
  ASSERT_EQ(ceres_gradient.size(), program_.num_tangent);
  ASSERT_EQ(ceres_jacobian.rows(), program_.num_residuals);

  EvaluatorOptions options;
  options.hessian_approximation = HessianApproximation::GAUSS_NEWTON;
  Evaluator evaluator(program_, options);
  // Constraint multipliers must not add curvature with Gauss–Newton.
  const VectorXd multipliers = VectorXd::Constant(program_.num_constraints, 3.0);
  std::string error;
  ASSERT_TRUE(evaluator.EvaluateDerivatives(x_.data(), multipliers, &error))
      << error;
  EXPECT_TRUE(error.empty());

  EXPECT_NEAR(evaluator.cost(), ceres_cost, 1e-12 * std::abs(ceres_cost));
  EXPECT_GT(ceres_cost, 0.1);
  EXPECT_TRUE(Near(evaluator.gradient(), ceres_gradient, 1e-10));
  const MatrixXd hessian = SymmetricFromLower(evaluator.hessian());
  EXPECT_TRUE(Near(hessian, ceres_jacobian.transpose() * ceres_jacobian, 1e-10));
  // The stored matrix is the lower triangle only.
  const MatrixXd stored = MatrixXd(evaluator.hessian());
  EXPECT_EQ(MatrixXd(stored.triangularView<Eigen::StrictlyUpper>()),
            MatrixXd::Zero(stored.rows(), stored.cols()));
  // hessian_diagonal() points at the diagonal entries.
  ASSERT_EQ(static_cast<int>(evaluator.hessian_diagonal().size()),
            program_.num_tangent);
  for (int k = 0; k < program_.num_tangent; ++k) {
    EXPECT_EQ(evaluator.hessian().valuePtr()[evaluator.hessian_diagonal()[k]],
              hessian(k, k))
        << k;
  }

  // EvaluateValues gives the same cost.
  double cost = 0.0;
  VectorXd constraints;
  ASSERT_TRUE(evaluator.EvaluateValues(x_.data(), &cost, &constraints, &error));
  EXPECT_EQ(cost, evaluator.cost());
  EXPECT_EQ(constraints, evaluator.constraints());
  EXPECT_NEAR(constraints[0], t_[0] * t_[1] - s_[0], 1e-15);
  EXPECT_NEAR(constraints[1], s_[2] * s_[2] + t_[2] * t_[2] - 1.0, 1e-15);
}

TEST_F(GaussNewtonTest, EqualsCeresAtAMovedPoint) {
  // A second point, reached by Plus, and evaluated with the same evaluator:
  // values from the previous evaluation must not leak into the next.
  EvaluatorOptions options;
  options.hessian_approximation = HessianApproximation::GAUSS_NEWTON;
  Evaluator evaluator(program_, options);
  const VectorXd multipliers = VectorXd::Zero(program_.num_constraints);
  std::string error;
  ASSERT_TRUE(evaluator.EvaluateDerivatives(x_.data(), multipliers, &error));
  VectorXd dx(program_.num_tangent);
  for (int k = 0; k < dx.size(); ++k) dx[k] = 0.3 * std::sin(1.3 * k + 0.4);
  std::vector<double> moved(program_.num_ambient);
  ASSERT_TRUE(evaluator.Plus(x_.data(), dx.data(), moved.data()));
  ScatterState(program_, moved.data());
  ASSERT_TRUE(evaluator.EvaluateDerivatives(moved.data(), multipliers, &error));

  double ceres_cost = 0.0;
  VectorXd ceres_gradient;
  MatrixXd ceres_jacobian;
  EvaluateWithCeres(&ceres_cost, &ceres_gradient, &ceres_jacobian);
  EXPECT_NEAR(evaluator.cost(), ceres_cost, 1e-12 * std::abs(ceres_cost));
  EXPECT_TRUE(Near(evaluator.gradient(), ceres_gradient, 1e-10));
  EXPECT_TRUE(Near(SymmetricFromLower(evaluator.hessian()),
                   ceres_jacobian.transpose() * ceres_jacobian, 1e-10));
}

TEST_F(GaussNewtonTest, QuasiNewtonLeavesADenseZeroHessian) {
  EvaluatorOptions options;
  options.hessian_approximation = HessianApproximation::BFGS;
  options.dense_hessian = true;
  Evaluator evaluator(program_, options);
  std::string error;
  ASSERT_TRUE(evaluator.EvaluateDerivatives(
      x_.data(), VectorXd::Ones(program_.num_constraints), &error));
  const int n = program_.num_tangent;
  EXPECT_EQ(evaluator.hessian().nonZeros(), n * (n + 1) / 2);
  EXPECT_EQ(MatrixXd(evaluator.hessian()), MatrixXd::Zero(n, n));
  // F and ∇F as with Gauss–Newton.
  double ceres_cost = 0.0;
  VectorXd ceres_gradient;
  MatrixXd ceres_jacobian;
  EvaluateWithCeres(&ceres_cost, &ceres_gradient, &ceres_jacobian);
  EXPECT_NEAR(evaluator.cost(), ceres_cost, 1e-12 * std::abs(ceres_cost));
  EXPECT_TRUE(Near(evaluator.gradient(), ceres_gradient, 1e-10));
}

TEST_F(GaussNewtonTest, PlusMinusRoundTrip) {
  Evaluator evaluator(program_, EvaluatorOptions());
  VectorXd dx(program_.num_tangent);
  for (int k = 0; k < dx.size(); ++k) dx[k] = 0.4 * std::cos(0.7 * k + 0.1);
  std::vector<double> y(program_.num_ambient);
  ASSERT_TRUE(evaluator.Plus(x_.data(), dx.data(), y.data()));
  VectorXd delta(program_.num_tangent);
  ASSERT_TRUE(evaluator.Minus(y.data(), x_.data(), delta.data()));
  EXPECT_TRUE(Near(delta, dx, 1e-12));

  // Block by block, Plus is the block's manifold (or +).
  for (const VariableBlock& variable : program_.variables) {
    std::vector<double> expected(variable.ambient_size);
    if (variable.manifold == nullptr) {
      for (int k = 0; k < variable.ambient_size; ++k) {
        expected[k] = x_[variable.ambient_offset + k] +
                      dx[variable.tangent_offset + k];
      }
    } else {
      ASSERT_TRUE(variable.manifold->Plus(x_.data() + variable.ambient_offset,
                                          dx.data() + variable.tangent_offset,
                                          expected.data()));
    }
    for (int k = 0; k < variable.ambient_size; ++k) {
      EXPECT_EQ(y[variable.ambient_offset + k], expected[k]);
    }
  }
  // The fixed coordinate of the SubsetManifold block does not move.
  const VariableBlock& subset = program_.variables[4];
  ASSERT_EQ(subset.user_values, s_);
  EXPECT_EQ(y[subset.ambient_offset + 1], s_[1]);

  // Zero step: x ⊞ 0 = x, x ⊟ x = 0.
  const VectorXd zero = VectorXd::Zero(program_.num_tangent);
  ASSERT_TRUE(evaluator.Plus(x_.data(), zero.data(), y.data()));
  for (int k = 0; k < program_.num_ambient; ++k) {
    EXPECT_NEAR(y[k], x_[k], 1e-15) << k;
  }
  ASSERT_TRUE(evaluator.Minus(x_.data(), x_.data(), delta.data()));
  EXPECT_TRUE(Near(delta, zero, 1e-15));
}

// --- Exact Hessian, constraint Jacobian and bound rows ---------------------------

// All functions below take (y ∈ R³, q ∈ R⁴) and are polynomial or smooth in
// the ambient coordinates, so their ambient Hessians exist off the sphere.
struct ExactResidual {
  template <typename T>
  bool operator()(const T* y, const T* q, T* r) const {
    using std::sin;
    r[0] = y[0] * y[1] - T(0.5) + q[0] * q[3];
    r[1] = sin(y[2]) * q[1] + y[0] * y[0] * q[2];
    return true;
  }
};

// Linear: its Gauss–Newton Hessian is its exact Hessian.
struct LinearResidual {
  template <typename T>
  bool operator()(const T* y, const T* q, T* r) const {
    r[0] = y[0] + T(2.0) * q[0] - T(1.0);
    r[1] = y[1] - q[3] + T(0.5) * y[2];
    r[2] = q[1] - q[2] + T(0.25);
    return true;
  }
};

struct ExactConstraint {
  template <typename T>
  bool operator()(const T* y, const T* q, T* c) const {
    using std::exp;
    using std::sin;
    c[0] = y[0] * y[1] + q[0] * q[3] - q[1] * q[2];
    c[1] = sin(y[2]) * exp(q[1]) + y[0] * y[0] - T(0.3);
    return true;
  }
};

struct ExactTerm {
  template <typename T>
  bool operator()(const T* y, const T* q, T* g) const {
    using std::cos;
    using std::exp;
    g[0] = exp(T(0.2) * y[0]) * y[2] * y[2] + q[0] * q[1] * q[2] +
           cos(y[1] * q[3]);
    return true;
  }
};

class ExactTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Normalize(q_);
    residual_ = new AutoDiffFunction<ExactResidual, 2, 3, 4>(new ExactResidual);
    linear_ = new ceres::AutoDiffCostFunction<LinearResidual, 3, 3, 4>(
        new LinearResidual);
    constraint_ =
        new AutoDiffFunction<ExactConstraint, 2, 3, 4>(new ExactConstraint);
    term_ = new AutoDiffFunction<ExactTerm, 1, 3, 4>(new ExactTerm);
    // ρ'' > 0, where Ceres's corrected J̃ᵀJ̃ is the exact ∇²(½ρ) up to the
    // residuals' own curvature, which EXACT adds.
    loss_ = new ceres::TolerantLoss(0.2, 0.8);
    ceres_problem_.AddResidualBlock(residual_, loss_, y_, q_);
    ceres_problem_.AddResidualBlock(linear_, nullptr, y_, q_);
    ceres_problem_.SetManifold(q_, new ceres::EigenQuaternionManifold);
    ceres_problem_.SetParameterLowerBound(y_, 1, -5.0);
    ceres_problem_.SetParameterUpperBound(y_, 1, 5.0);
    ceres_problem_.SetParameterUpperBound(q_, 3, 2.0);
    ceres_problem_.SetParameterLowerBound(q_, 0, -3.0);
    problem_ = std::make_unique<Problem>(&ceres_problem_);
    ASSERT_NE(problem_->AddConstraintBlock(
                  constraint_, new BoxSet({-1.0, 0.0}, {1.0, 0.0}), {y_, q_}),
              nullptr);
    ASSERT_NE(problem_->AddObjectiveTerm(term_, {y_, q_}), nullptr);
    std::string error;
    ASSERT_TRUE(BuildProgram(problem_.get(), &program_, &error)) << error;
    ASSERT_EQ(program_.variables.size(), 2u);
    ASSERT_EQ(program_.variables[0].user_values, y_);
    ASSERT_EQ(program_.num_tangent, 6);
    // Rows: the constraint block (2), bounds of y (1), bounds of q (2).
    ASSERT_EQ(program_.num_constraints, 5);
    x_.resize(program_.num_ambient);
    GatherState(program_, x_.data());
    multipliers_.resize(5);
    multipliers_ << 0.7, -1.3, 0.4, -0.2, 0.9;
  }

  // Ambient gradient of the Lagrangian F + λᵀc (the constraint block's rows;
  // bounds are linear) at z = (y, q), from first derivatives only; without
  // the Gauss–Newton block `linear_` if asked.
  VectorXd AmbientLagrangianGradient(const VectorXd& z,
                                     bool with_gauss_newton = true) const {
    const double* parameters[2] = {z.data(), z.data() + 3};
    VectorXd gradient = VectorXd::Zero(7);
    auto add = [&](const ceres::CostFunction* function, int rows,
                   const std::function<VectorXd(const VectorXd&)>& weights) {
      VectorXd values(rows);
      RowMajorMatrix j0(rows, 3), j1(rows, 4);
      double* jacobians[2] = {j0.data(), j1.data()};
      EXPECT_TRUE(function->Evaluate(parameters, values.data(), jacobians));
      const VectorXd w = weights(values);
      gradient.head(3) += j0.transpose() * w;
      gradient.tail(4) += j1.transpose() * w;
    };
    add(residual_, 2, [&](const VectorXd& r) {
      double rho[3];
      loss_->Evaluate(r.squaredNorm(), rho);
      return VectorXd(rho[1] * r);
    });
    if (with_gauss_newton) {
      add(linear_, 3, [](const VectorXd& r) { return r; });
    }
    add(term_, 1, [](const VectorXd&) { return VectorXd::Ones(1); });
    add(constraint_, 2,
        [&](const VectorXd&) { return VectorXd(multipliers_.head(2)); });
    return gradient;
  }

  // PlusJacobian of the whole state at x: blockdiag(I₃, P_q).
  MatrixXd PlusJacobian() const {
    MatrixXd plus = MatrixXd::Zero(7, 6);
    plus.topLeftCorner(3, 3).setIdentity();
    RowMajorMatrix pq(4, 3);
    EXPECT_TRUE(program_.variables[1].manifold->PlusJacobian(x_.data() + 3,
                                                             pq.data()));
    plus.bottomRightCorner(4, 3) = pq;
    return plus;
  }

  double y_[3] = {0.6, -0.4, 1.1};
  double q_[4] = {0.2, 0.5, -0.3, 0.7};
  AutoDiffFunction<ExactResidual, 2, 3, 4>* residual_ = nullptr;
  ceres::CostFunction* linear_ = nullptr;
  AutoDiffFunction<ExactConstraint, 2, 3, 4>* constraint_ = nullptr;
  AutoDiffFunction<ExactTerm, 1, 3, 4>* term_ = nullptr;
  ceres::LossFunction* loss_ = nullptr;
  ceres::Problem ceres_problem_;
  std::unique_ptr<Problem> problem_;
  Program program_;
  std::vector<double> x_;
  VectorXd multipliers_;
};

TEST_F(ExactTest, HessianIncludesSecondOrderTerms) {
  EvaluatorOptions options;
  options.hessian_approximation = HessianApproximation::EXACT;
  Evaluator evaluator(program_, options);
  std::string error;
  ASSERT_TRUE(evaluator.EvaluateDerivatives(x_.data(), multipliers_, &error))
      << error;

  // Ambient Hessian of the Lagrangian by differences of its exact gradient,
  // taken to the tangent space by the PlusJacobian, plus the retraction's
  // curvature below.
  const VectorXd z = Eigen::Map<const VectorXd>(x_.data(), 7);
  MatrixXd ambient_hessian(7, 7);
  for (int j = 0; j < 7; ++j) {
    ambient_hessian.col(j) = Derivative(
        [&](double h) {
          VectorXd zj = z;
          zj[j] += h;
          return AmbientLagrangianGradient(zj);
        },
        1e-3);
  }
  const MatrixXd plus = PlusJacobian();
  MatrixXd expected = plus.transpose() * ambient_hessian * plus;
  // EigenQuaternionManifold: ∂²Plus/∂δ_i∂δ_j = −δ_ij q, so the curvature
  // term is −(g·q) I on q's block, g the ambient Lagrangian gradient of the
  // blocks with second-order terms (not the Gauss–Newton `linear_`) with
  // the bound rows' multipliers (∇c = a unit vector) added.
  VectorXd gradient = AmbientLagrangianGradient(z, /*with_gauss_newton=*/false);
  for (const FunctionBlock& block : program_.constraint_blocks) {
    if (block.kind != FunctionKind::kBound) continue;
    const int offset =
        program_.variables[block.parameters[0].variable].ambient_offset;
    for (int r = 0; r < block.num_rows; ++r) {
      gradient[offset + block.bounded_coordinates[r]] +=
          multipliers_[block.row_offset + r];
    }
  }
  expected.bottomRightCorner(3, 3) -=
      gradient.tail(4).dot(z.tail(4)) * Eigen::Matrix3d::Identity();
  const MatrixXd hessian = SymmetricFromLower(evaluator.hessian());
  EXPECT_TRUE(Near(hessian, expected, 1e-9));

  // And it differs from Gauss–Newton by more than rounding, so the
  // comparison above is about the second-order terms.
  EvaluatorOptions gn_options;
  gn_options.hessian_approximation = HessianApproximation::GAUSS_NEWTON;
  Evaluator gauss_newton(program_, gn_options);
  ASSERT_TRUE(gauss_newton.EvaluateDerivatives(x_.data(), multipliers_, &error));
  EXPECT_GT((SymmetricFromLower(gauss_newton.hessian()) - expected)
                .cwiseAbs()
                .maxCoeff(),
            0.1);
  // Same cost, gradient, c and J in both modes.
  EXPECT_EQ(gauss_newton.cost(), evaluator.cost());
  EXPECT_EQ(gauss_newton.gradient(), evaluator.gradient());
  EXPECT_EQ(gauss_newton.constraints(), evaluator.constraints());
  EXPECT_EQ(MatrixXd(gauss_newton.jacobian()), MatrixXd(evaluator.jacobian()));
}

TEST(ExactHessian, ClosedFormOfTermAndWeightedConstraints) {
  // No residual blocks: H is exactly ∇²g + Σ λ_k ∇²c_k, taken to the tangent
  // space, with (ambient, closed form)
  //   g  = e^{0.2 y0} y2² + q0 q1 q2 + cos(y1 q3),
  //   c0 = y0 y1 + q0 q3 − q1 q2,
  //   c1 = sin(y2) e^{q1} + y0² − 0.3.
  double y[3] = {0.6, -0.4, 1.1};
  double q[4] = {0.2, 0.5, -0.3, 0.7};
  Normalize(q);
  Problem problem;
  ASSERT_NE(problem.AddObjectiveTerm(
                new AutoDiffFunction<ExactTerm, 1, 3, 4>(new ExactTerm), {y, q}),
            nullptr);
  ASSERT_NE(problem.AddEqualityConstraintBlock(
                new AutoDiffFunction<ExactConstraint, 2, 3, 4>(
                    new ExactConstraint),
                {y, q}),
            nullptr);
  problem.objective()->SetManifold(q, new ceres::EigenQuaternionManifold);
  Program program;
  std::string error;
  ASSERT_TRUE(BuildProgram(&problem, &program, &error)) << error;
  ASSERT_EQ(program.num_tangent, 6);
  std::vector<double> x(7);
  GatherState(program, x.data());
  VectorXd multipliers(2);
  multipliers << 0.7, -1.3;

  EvaluatorOptions options;
  options.hessian_approximation = HessianApproximation::EXACT;
  Evaluator evaluator(program, options);
  ASSERT_TRUE(evaluator.EvaluateDerivatives(x.data(), multipliers, &error))
      << error;

  // Ambient indices: y0 y1 y2 = 0 1 2, q0 q1 q2 q3 = 3 4 5 6.
  MatrixXd h = MatrixXd::Zero(7, 7);
  auto add = [&h](int i, int j, double value) {
    h(i, j) += value;
    if (i != j) h(j, i) += value;
  };
  const double e = std::exp(0.2 * y[0]);
  const double cos_yq = std::cos(y[1] * q[3]);
  const double sin_yq = std::sin(y[1] * q[3]);
  add(0, 0, 0.04 * e * y[2] * y[2]);
  add(0, 2, 0.4 * e * y[2]);
  add(2, 2, 2.0 * e);
  add(1, 1, -q[3] * q[3] * cos_yq);
  add(1, 6, -sin_yq - y[1] * q[3] * cos_yq);
  add(6, 6, -y[1] * y[1] * cos_yq);
  add(3, 4, q[2]);
  add(3, 5, q[1]);
  add(4, 5, q[0]);
  const double l0 = multipliers[0], l1 = multipliers[1];
  add(0, 1, l0);
  add(3, 6, l0);
  add(4, 5, -l0);
  const double eq = std::exp(q[1]);
  add(2, 2, -l1 * std::sin(y[2]) * eq);
  add(2, 4, l1 * std::cos(y[2]) * eq);
  add(4, 4, l1 * std::sin(y[2]) * eq);
  add(0, 0, 2.0 * l1);

  MatrixXd plus = MatrixXd::Zero(7, 6);
  plus.topLeftCorner(3, 3).setIdentity();
  RowMajorMatrix pq(4, 3);
  ASSERT_TRUE(program.variables[1].manifold->PlusJacobian(q, pq.data()));
  plus.bottomRightCorner(4, 3) = pq;
  // The retraction's curvature: −(∂L/∂q · q) I on q's block
  // (EigenQuaternionManifold, ∂²Plus = −δ_ij q), with
  //   ∂g/∂q = (q1 q2, q0 q2, q0 q1, −y1 sin(y1 q3)),
  //   ∂c0/∂q = (q3, −q2, −q1, q0),   ∂c1/∂q = (0, sin(y2) e^{q1}, 0, 0).
  const double radial = 3.0 * q[0] * q[1] * q[2] - y[1] * q[3] * sin_yq +
                        l0 * (2.0 * q[0] * q[3] - 2.0 * q[1] * q[2]) +
                        l1 * std::sin(y[2]) * eq * q[1];
  MatrixXd expected = plus.transpose() * h * plus;
  expected.bottomRightCorner(3, 3) -= radial * Eigen::Matrix3d::Identity();
  EXPECT_TRUE(Near(SymmetricFromLower(evaluator.hessian()), expected, 1e-13));

  // Gradient of g alone (constraints are not in F), closed form in y.
  EXPECT_NEAR(evaluator.gradient()[0], 0.2 * e * y[2] * y[2], 1e-14);
  EXPECT_NEAR(evaluator.gradient()[1], -q[3] * sin_yq, 1e-14);
  EXPECT_NEAR(evaluator.gradient()[2], 2.0 * e * y[2], 1e-14);

  // Gauss–Newton: no residual blocks, so no curvature at all.
  options.hessian_approximation = HessianApproximation::GAUSS_NEWTON;
  Evaluator gauss_newton(program, options);
  ASSERT_TRUE(gauss_newton.EvaluateDerivatives(x.data(), multipliers, &error));
  EXPECT_EQ(MatrixXd(gauss_newton.hessian()), MatrixXd::Zero(6, 6));
}

TEST(ConstraintScales, ScaleRowsAndTheirSecondOrderWeights) {
  // Scaled rows d_i c_i with multipliers λ_i are the original rows with
  // multipliers d_i λ_i: same Lagrangian, so the same Hessian.
  double y[3] = {0.6, -0.4, 1.1};
  double q[4] = {0.2, 0.5, -0.3, 0.7};
  Normalize(q);
  Problem problem;
  problem.AddObjectiveTerm(
      new AutoDiffFunction<ExactTerm, 1, 3, 4>(new ExactTerm), {y, q});
  problem.AddEqualityConstraintBlock(
      new AutoDiffFunction<ExactConstraint, 2, 3, 4>(new ExactConstraint),
      {y, q});
  problem.objective()->SetManifold(q, new ceres::EigenQuaternionManifold);
  Program program;
  std::string error;
  ASSERT_TRUE(BuildProgram(&problem, &program, &error)) << error;
  std::vector<double> x(7);
  GatherState(program, x.data());
  VectorXd scales(2);
  scales << 0.25, 3.0;
  VectorXd multipliers(2);
  multipliers << 0.7, -1.3;

  EvaluatorOptions options;
  options.hessian_approximation = HessianApproximation::EXACT;
  Evaluator plain(program, options);
  ASSERT_TRUE(plain.EvaluateDerivatives(
      x.data(), multipliers.cwiseProduct(scales), &error))
      << error;
  Evaluator scaled(program, options);
  scaled.set_constraint_scales(scales);
  ASSERT_TRUE(scaled.EvaluateDerivatives(x.data(), multipliers, &error))
      << error;

  EXPECT_TRUE(scaled.constraints().isApprox(
      plain.constraints().cwiseProduct(scales), 1e-15));
  EXPECT_TRUE(Near(MatrixXd(scaled.jacobian()),
                   scales.asDiagonal() * MatrixXd(plain.jacobian()), 1e-15));
  EXPECT_TRUE(Near(SymmetricFromLower(scaled.hessian()),
                   SymmetricFromLower(plain.hessian()), 1e-13));
  EXPECT_EQ(scaled.gradient(), plain.gradient());
  EXPECT_EQ(scaled.cost(), plain.cost());

  // The values-only path (line search) scales the rows too.
  double cost = 0.0;
  VectorXd values;
  ASSERT_TRUE(scaled.EvaluateValues(x.data(), &cost, &values, &error));
  EXPECT_TRUE(values.isApprox(plain.constraints().cwiseProduct(scales), 1e-15));
}

TEST_F(ExactTest, GradientAndConstraintJacobianMatchDifferencesAlongPlus) {
  Evaluator evaluator(program_, EvaluatorOptions());
  std::string error;
  ASSERT_TRUE(evaluator.EvaluateDerivatives(x_.data(), multipliers_, &error))
      << error;
  // F and c along x ⊞ h e_j.
  auto along = [&](int j, bool cost) {
    return [&, j, cost](double h) {
      VectorXd dx = VectorXd::Zero(program_.num_tangent);
      dx[j] = h;
      std::vector<double> moved(program_.num_ambient);
      EXPECT_TRUE(evaluator.Plus(x_.data(), dx.data(), moved.data()));
      double f = 0.0;
      VectorXd c;
      std::string message;
      EXPECT_TRUE(evaluator.EvaluateValues(moved.data(), &f, &c, &message));
      return cost ? VectorXd::Constant(1, f) : c;
    };
  };
  // EvaluateValues overwrites the stored cost and constraints, so the
  // derivatives at x are evaluated again after the differences.
  VectorXd gradient(program_.num_tangent);
  MatrixXd jacobian(program_.num_constraints, program_.num_tangent);
  for (int j = 0; j < program_.num_tangent; ++j) {
    gradient[j] = Derivative(along(j, true), 1e-3)[0];
    jacobian.col(j) = Derivative(along(j, false), 1e-3);
  }
  ASSERT_TRUE(evaluator.EvaluateDerivatives(x_.data(), multipliers_, &error));
  EXPECT_TRUE(Near(evaluator.gradient(), gradient, 1e-9));
  EXPECT_TRUE(Near(MatrixXd(evaluator.jacobian()), jacobian, 1e-9));

  // The constraint values are the functions' outputs, then the bounded
  // coordinates: y1, then q0 and q3 (coordinate order).
  const VectorXd& c = evaluator.constraints();
  EXPECT_NEAR(c[0], y_[0] * y_[1] + q_[0] * q_[3] - q_[1] * q_[2], 1e-15);
  EXPECT_NEAR(c[1], std::sin(y_[2]) * std::exp(q_[1]) + y_[0] * y_[0] - 0.3,
              1e-15);
  EXPECT_EQ(c[2], y_[1]);
  EXPECT_EQ(c[3], q_[0]);
  EXPECT_EQ(c[4], q_[3]);
  // Bound rows of J are PlusJacobian rows, exactly.
  const MatrixXd j = MatrixXd(evaluator.jacobian());
  const MatrixXd plus = PlusJacobian();
  EXPECT_EQ(j.row(2), plus.row(1));
  EXPECT_EQ(j.row(3), plus.row(3 + 0));
  EXPECT_EQ(j.row(4), plus.row(3 + 3));
  // Rows of a block touch only its variable's columns.
  EXPECT_EQ(j.block(2, 3, 1, 3), MatrixXd::Zero(1, 3));
  EXPECT_EQ(j.block(3, 0, 2, 3), MatrixXd::Zero(2, 3));
}

// --- Failures ----------------------------------------------------------------------

// f(x) = x, but fails for x > 1 and returns NaN for x < −1.
class Fragile final : public ceres::SizedCostFunction<1, 1> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const double x = parameters[0][0];
    if (x > 1.0) return false;
    residuals[0] = x < -1.0 ? std::numeric_limits<double>::quiet_NaN() : x;
    if (jacobians != nullptr && jacobians[0] != nullptr) jacobians[0][0] = 1.0;
    return true;
  }
};

// f(x) = x + 10 and a healthy derivative: never the block that fails.
class Healthy final : public ceres::SizedCostFunction<1, 1> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    residuals[0] = parameters[0][0] + 10.0;
    if (jacobians != nullptr && jacobians[0] != nullptr) jacobians[0][0] = 1.0;
    return true;
  }
};

TEST(EvaluatorFailure, NamesTheBlockThatFailed) {
  double a = 0.5;
  double b = 0.5;
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(new Healthy, nullptr, &a);
  ceres_problem.AddResidualBlock(new Fragile, nullptr, &a);
  Problem problem(&ceres_problem);
  ASSERT_NE(problem.AddEqualityConstraintBlock(new Healthy, {&b}), nullptr);
  ASSERT_NE(problem.AddInequalityConstraintBlock(new Fragile, {&b}), nullptr);
  ASSERT_NE(problem.AddObjectiveTerm(new Fragile, {&b}), nullptr);
  Program program;
  std::string error;
  ASSERT_TRUE(BuildProgram(&problem, &program, &error)) << error;
  Evaluator evaluator(program, EvaluatorOptions());
  const VectorXd multipliers = VectorXd::Zero(program.num_constraints);

  struct Case {
    double a, b;
    const char* block;
  };
  const Case cases[] = {
      {2.0, 0.0, "residual block #2"},   // returns false
      {-2.0, 0.0, "residual block #2"},  // NaN
      {0.0, 2.0, "constraint block #2"},
      {0.0, -2.0, "constraint block #2"},
  };
  for (const Case& test : cases) {
    SCOPED_TRACE(std::string(test.block) + " at a = " + std::to_string(test.a) +
                 ", b = " + std::to_string(test.b));
    const double x[2] = {test.a, test.b};
    double cost = 0.0;
    VectorXd constraints;
    error.clear();
    EXPECT_FALSE(evaluator.EvaluateValues(x, &cost, &constraints, &error));
    EXPECT_THAT(error, HasSubstr(test.block));
    error.clear();
    EXPECT_FALSE(evaluator.EvaluateDerivatives(x, multipliers, &error));
    EXPECT_THAT(error, HasSubstr(test.block));
  }

  // Objective terms are named too. Above, the constraint block on b fails
  // before the term on b is reported, so the term gets a problem of its own.
  {
    double c = 0.0;
    ceres::Problem term_problem;
    term_problem.AddResidualBlock(new Healthy, nullptr, &c);
    Problem with_term(&term_problem);
    ASSERT_NE(with_term.AddObjectiveTerm(new Fragile, {&c}), nullptr);
    Program term_program;
    ASSERT_TRUE(BuildProgram(&with_term, &term_program, &error)) << error;
    Evaluator term_evaluator(term_program, EvaluatorOptions());
    const double x[1] = {1.5};
    double cost = 0.0;
    VectorXd constraints;
    EXPECT_FALSE(term_evaluator.EvaluateValues(x, &cost, &constraints, &error));
    EXPECT_THAT(error, HasSubstr("objective term #1"));
  }

  // And at a good point everything evaluates: F = ½(a+10)² + ½a² + b.
  const double x[2] = {0.5, -0.25};
  double cost = 0.0;
  VectorXd constraints;
  ASSERT_TRUE(evaluator.EvaluateValues(x, &cost, &constraints, &error))
      << error;
  EXPECT_NEAR(cost, 0.5 * 10.5 * 10.5 + 0.5 * 0.25 - 0.25, 1e-14);
  ASSERT_EQ(constraints.size(), 2);
  EXPECT_EQ(constraints[0], 9.75);
  EXPECT_EQ(constraints[1], -0.25);
}

// --- Threads -------------------------------------------------------------------------

// Relative rotation error between consecutive quaternions.
struct Chain {
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    const T v[3] = {T(1.0), T(-0.5), T(0.25)};
    T ra[3], rb[3];
    EigenRotate(a, v, ra);
    EigenRotate(b, v, rb);
    for (int i = 0; i < 3; ++i) r[i] = ra[i] - rb[i] + T(0.01 * (i + 1));
    return true;
  }
};

struct Dot {
  template <typename T>
  bool operator()(const T* a, const T* b, T* c) const {
    c[0] = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] - T(0.9);
    return true;
  }
};

TEST(EvaluatorThreads, ResultsDoNotDependOnTheThreadCount) {
  constexpr int kNumBlocks = 160;
  std::vector<std::array<double, 4>> q(kNumBlocks);
  for (int i = 0; i < kNumBlocks; ++i) {
    q[i] = {std::sin(0.3 * i), std::cos(0.7 * i), 0.2 * std::sin(1.1 * i + 1),
            1.0};
    Normalize(q[i].data());
  }
  ceres::Problem ceres_problem;
  for (int i = 0; i + 1 < kNumBlocks; ++i) {
    ceres_problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<Chain, 3, 4, 4>(new Chain),
        i % 3 == 0 ? new ceres::CauchyLoss(0.2) : nullptr, q[i].data(),
        q[i + 1].data());
  }
  for (int i = 0; i < kNumBlocks; ++i) {
    ceres_problem.SetManifold(q[i].data(), new ceres::EigenQuaternionManifold);
  }
  ceres_problem.SetParameterUpperBound(q[5].data(), 3, 0.99);
  Problem problem(&ceres_problem);
  for (int i = 0; i + 7 < kNumBlocks; i += 7) {
    ASSERT_NE(problem.AddInequalityConstraintBlock(
                  new AutoDiffFunction<Dot, 1, 4, 4>(new Dot),
                  {q[i].data(), q[i + 7].data()}),
              nullptr);
  }
  Program program;
  std::string error;
  ASSERT_TRUE(BuildProgram(&problem, &program, &error)) << error;
  ASSERT_GT(program.residual_blocks.size(), 100u);
  std::vector<double> x(program.num_ambient);
  GatherState(program, x.data());
  VectorXd multipliers(program.num_constraints);
  for (int k = 0; k < multipliers.size(); ++k) {
    multipliers[k] = 0.5 + 0.1 * std::sin(k);
  }

  EvaluatorOptions options;
  options.hessian_approximation = HessianApproximation::EXACT;
  Evaluator serial(program, options);
  options.num_threads = 4;
  Evaluator parallel(program, options);
  for (int round = 0; round < 2; ++round) {
    ASSERT_TRUE(serial.EvaluateDerivatives(x.data(), multipliers, &error));
    ASSERT_TRUE(parallel.EvaluateDerivatives(x.data(), multipliers, &error));
    // Bit-identical.
    EXPECT_EQ(serial.cost(), parallel.cost());
    EXPECT_EQ(serial.gradient(), parallel.gradient());
    EXPECT_EQ(serial.constraints(), parallel.constraints());
    ASSERT_EQ(serial.jacobian().nonZeros(), parallel.jacobian().nonZeros());
    ASSERT_EQ(serial.hessian().nonZeros(), parallel.hessian().nonZeros());
    for (int k = 0; k < serial.jacobian().nonZeros(); ++k) {
      ASSERT_EQ(serial.jacobian().valuePtr()[k],
                parallel.jacobian().valuePtr()[k]);
    }
    for (int k = 0; k < serial.hessian().nonZeros(); ++k) {
      ASSERT_EQ(serial.hessian().valuePtr()[k],
                parallel.hessian().valuePtr()[k]);
    }
    double serial_cost = 0.0, parallel_cost = 0.0;
    VectorXd serial_c, parallel_c;
    ASSERT_TRUE(serial.EvaluateValues(x.data(), &serial_cost, &serial_c, &error));
    ASSERT_TRUE(
        parallel.EvaluateValues(x.data(), &parallel_cost, &parallel_c, &error));
    EXPECT_EQ(serial_cost, parallel_cost);
    EXPECT_EQ(serial_c, parallel_c);
    // Move and evaluate again.
    VectorXd dx(program.num_tangent);
    for (int k = 0; k < dx.size(); ++k) dx[k] = 0.05 * std::sin(0.9 * k);
    std::vector<double> moved(x.size());
    ASSERT_TRUE(serial.Plus(x.data(), dx.data(), moved.data()));
    x = moved;
  }

  // The parallel result is also the right one: Ceres's cost and gradient.
  ScatterState(program, x.data());
  ceres::Problem::EvaluateOptions ceres_options;
  ceres_options.parameter_blocks = VariableValues(program);
  ceres_options.num_threads = 1;
  double ceres_cost = 0.0;
  std::vector<double> ceres_gradient;
  ASSERT_TRUE(ceres_problem.Evaluate(ceres_options, &ceres_cost, nullptr,
                                     &ceres_gradient, nullptr));
  ASSERT_TRUE(parallel.EvaluateDerivatives(x.data(), multipliers, &error));
  EXPECT_NEAR(parallel.cost(), ceres_cost, 1e-12 * ceres_cost);
  EXPECT_TRUE(Near(parallel.gradient(),
                   Eigen::Map<VectorXd>(ceres_gradient.data(),
                                        static_cast<int>(ceres_gradient.size())),
                   1e-10));
}

}  // namespace
}  // namespace proxnlp::internal
