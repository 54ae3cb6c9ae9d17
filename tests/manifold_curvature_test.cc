// The retraction's curvature term of the EXACT Hessian (ManifoldCurvature):
// the evaluator's Hessian is the Hessian of δ ↦ L(Plus(x, δ)), measured by
// second differences of L's values, on every kind of block and manifold;
// flat manifolds add nothing; and solves on curved manifolds converge as
// fast as the same problems in Euclidean coordinates, superlinearly, where
// leaving the term out made them linear.

#include "manifold_curvature.h"

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/autodiff_cost_function.h"
#include "ceres/loss_function.h"
#include "ceres/manifold.h"
#include "ceres/product_manifold.h"
#include "ceres/rotation.h"
#include "ceres/sphere_manifold.h"
#include "curvature_test_utils.h"
#include "evaluator.h"
#include "gtest/gtest.h"
#include "program.h"
#include "proxnlp/proxnlp.h"
#include "solve_expectations.h"

namespace proxnlp::internal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using proxnlp::testing::FinalConvergenceOrder;
using proxnlp::testing::HessianAtZeroByDifferences;
using proxnlp::testing::KktResidual;
using proxnlp::testing::kSuperlinearOrder;
using proxnlp::testing::Recorder;

MatrixXd SymmetricFromLower(const Eigen::SparseMatrix<double>& lower) {
  const MatrixXd dense(lower);
  MatrixXd full = dense.selfadjointView<Eigen::Lower>();
  return full;
}

// --- The Hessian against second differences of the Lagrangian ---------------

// Functions in ambient coordinates of a sphere point n (3), an SE(3) pose
// (7), an SE(2) pose (3), an Eigen quaternion q (4) and a Euclidean y (2).
struct CurvedResidual {  // on (pose3, y)
  template <typename T>
  bool operator()(const T* pose, const T* y, T* r) const {
    const Eigen::Quaternion<T> q(pose[6], pose[3], pose[4], pose[5]);
    const Eigen::Matrix<T, 3, 1> p(T(0.3) + y[0], T(-0.2), T(0.7) * y[1]);
    const Eigen::Matrix<T, 3, 1> moved =
        q * p + Eigen::Matrix<T, 3, 1>(pose[0], pose[1], pose[2]);
    r[0] = moved[0] - T(1.0);
    r[1] = moved[1] * moved[2] + T(0.4);
    r[2] = moved[2] - y[0] * y[1];
    return true;
  }
};

struct LinearOnSphere {  // A n − b
  template <typename T>
  bool operator()(const T* n, T* r) const {
    r[0] = T(2.0) * n[0] - n[2] - T(0.3);
    r[1] = n[1] + T(0.5) * n[2] + T(1.1);
    return true;
  }
};

struct QuaternionTerm {  // on (q, y)
  template <typename T>
  bool operator()(const T* q, const T* y, T* g) const {
    g[0] = q[0] * q[1] + T(0.7) * q[2] * q[3] * y[0] + q[3] * q[3] * q[0] -
           T(0.2) * y[1] * q[1];
    return true;
  }
};

struct Se2Constraint {  // on (se2, n)
  template <typename T>
  bool operator()(const T* pose, const T* n, T* c) const {
    using std::cos;
    using std::sin;
    c[0] = pose[0] * cos(pose[2]) + n[0] * pose[1] - T(0.1);
    c[1] = sin(pose[2]) * n[2] + pose[1] * pose[1] + n[1];
    return true;
  }
};

class CurvatureHessianTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Eigen::Map<Eigen::Vector3d>(n_).normalize();
    Eigen::Map<Eigen::Vector4d>(pose3_ + 3).normalize();
    Eigen::Map<Eigen::Vector4d>(q_).normalize();
    ceres_problem_.AddResidualBlock(
        new AutoDiffFunction<CurvedResidual, 3, 7, 2>(new CurvedResidual),
        new ceres::TolerantLoss(0.2, 0.8), pose3_, y_);
    ceres_problem_.AddResidualBlock(
        new AutoDiffFunction<LinearOnSphere, 2, 3>(new LinearOnSphere), nullptr,
        n_);
    ceres_problem_.SetManifold(pose3_, new SE3Manifold);
    ceres_problem_.SetManifold(n_, new ceres::SphereManifold<3>);
    problem_ = std::make_unique<Problem>(&ceres_problem_);
    ASSERT_NE(
        problem_->AddObjectiveTerm(
            new AutoDiffFunction<QuaternionTerm, 1, 4, 2>(new QuaternionTerm),
            {q_, y_}),
        nullptr);
    ASSERT_NE(
        problem_->AddEqualityConstraintBlock(
            new AutoDiffFunction<Se2Constraint, 2, 3, 3>(new Se2Constraint),
            {pose2_, n_}),
        nullptr);
    ceres_problem_.SetManifold(q_, new ceres::EigenQuaternionManifold);
    ceres_problem_.SetManifold(pose2_, new SE2Manifold);
    // Bound rows on manifold variables are rows of c with multipliers.
    ceres_problem_.SetParameterUpperBound(q_, 1, 2.0);
    ceres_problem_.SetParameterLowerBound(n_, 2, -3.0);
    std::string error;
    ASSERT_TRUE(BuildProgram(problem_.get(), &program_, &error)) << error;
    x_.resize(program_.num_ambient);
    GatherState(program_, x_.data());
    multipliers_ = VectorXd::LinSpaced(program_.num_constraints, -0.9, 1.3);
  }

  // L(Plus(x, δ)) = F + λᵀc from the evaluator's values.
  double Lagrangian(Evaluator* evaluator, const VectorXd& delta) {
    std::vector<double> moved(x_.size());
    EXPECT_TRUE(evaluator->Plus(x_.data(), delta.data(), moved.data()));
    double cost;
    VectorXd constraints;
    std::string error;
    EXPECT_TRUE(
        evaluator->EvaluateValues(moved.data(), &cost, &constraints, &error));
    return cost + multipliers_.dot(constraints);
  }

  // Its tangent Hessian at 0, by second differences.
  MatrixXd HessianByDifferences(Evaluator* evaluator) {
    return HessianAtZeroByDifferences(
        [&](const VectorXd& delta) { return Lagrangian(evaluator, delta); },
        program_.num_tangent, 1e-3);
  }

  double n_[3] = {0.3, -0.8, 0.5};
  double pose3_[7] = {0.2, -0.1, 0.4, 0.3, -0.2, 0.6, 0.7};
  double pose2_[3] = {0.5, -0.7, 2.9};
  double q_[4] = {0.1, 0.6, -0.4, 0.5};
  double y_[2] = {0.4, -1.2};
  ceres::Problem ceres_problem_;
  std::unique_ptr<Problem> problem_;
  Program program_;
  std::vector<double> x_;
  VectorXd multipliers_;
};

TEST_F(CurvatureHessianTest, ExactHessianIsTheHessianAlongPlus) {
  for (const bool scaled : {false, true}) {
    SCOPED_TRACE(scaled ? "objective and constraint scales" : "unscaled");
    EvaluatorOptions options;
    options.hessian_approximation = HessianApproximation::EXACT;
    Evaluator evaluator(program_, options);
    if (scaled) {
      evaluator.set_objective_scale(0.3);
      VectorXd scales = VectorXd::Ones(program_.num_constraints);
      scales.head(2) << 4.0, 0.25;  // the constraint block; bounds stay 1
      evaluator.set_constraint_scales(scales);
    }
    std::string error;
    ASSERT_TRUE(evaluator.EvaluateDerivatives(x_.data(), multipliers_, &error))
        << error;
    const MatrixXd hessian = SymmetricFromLower(evaluator.hessian());
    const MatrixXd expected = HessianByDifferences(&evaluator);
    EXPECT_LT((hessian - expected).cwiseAbs().maxCoeff(), 1e-7)
        << "H =\n"
        << hessian << "\nby differences =\n"
        << expected;
  }
}

// C belongs to a block's second-order term: a Gauss–Newton block (a plain
// ceres::CostFunction) keeps J̃ᵀJ̃ under EXACT too, and Gauss–Newton adds C
// for no block.
TEST(ManifoldCurvature, GaussNewtonBlocksAddNoTerm) {
  double n[3] = {0.6, 0.0, 0.8};
  double q[4] = {0.1, 0.2, 0.3, 0.9};
  Eigen::Map<Eigen::Vector4d>(q).normalize();
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<LinearOnSphere, 2, 3>(new LinearOnSphere),
      nullptr, n);
  ceres_problem.SetManifold(n, new ceres::SphereManifold<3>);
  Problem problem(&ceres_problem);
  double y[2] = {0.4, -1.2};
  ASSERT_NE(
      problem.AddObjectiveTerm(
          new AutoDiffFunction<QuaternionTerm, 1, 4, 2>(new QuaternionTerm),
          {q, y}),
      nullptr);
  ceres_problem.SetManifold(q, new ceres::EigenQuaternionManifold);
  Program program;
  std::string error;
  ASSERT_TRUE(BuildProgram(&problem, &program, &error)) << error;
  std::vector<double> x(program.num_ambient);
  GatherState(program, x.data());
  const VectorXd multipliers;
  EvaluatorOptions options;
  options.hessian_approximation = HessianApproximation::EXACT;
  Evaluator exact(program, options);
  options.hessian_approximation = HessianApproximation::GAUSS_NEWTON;
  Evaluator gauss_newton(program, options);
  ASSERT_TRUE(exact.EvaluateDerivatives(x.data(), multipliers, &error));
  ASSERT_TRUE(gauss_newton.EvaluateDerivatives(x.data(), multipliers, &error));
  const MatrixXd h_exact = SymmetricFromLower(exact.hessian());
  const MatrixXd h_gauss_newton = SymmetricFromLower(gauss_newton.hessian());
  // The sphere (variable 0, tangent 2): the same bits.
  ASSERT_EQ(program.variables[0].user_values, n);
  EXPECT_EQ(h_exact.topLeftCorner(2, 2), h_gauss_newton.topLeftCorner(2, 2));
  // The quaternion's block: only the term's ∇²g and C under EXACT, nothing
  // under Gauss–Newton.
  EXPECT_EQ(h_gauss_newton.block(2, 2, 3, 3), Eigen::Matrix3d::Zero());
  EXPECT_NE(h_exact.block(2, 2, 3, 3), Eigen::Matrix3d::Zero());
}

TEST(ManifoldCurvature, FlatManifoldsHaveNoTerm) {
  double a[2] = {1.0, 2.0}, b[4] = {0.1, 0.2, 0.3, 0.4}, c[2] = {};
  ceres::Problem ceres_problem;
  Problem problem(&ceres_problem);
  ASSERT_NE(
      problem.AddObjectiveTerm(
          new AutoDiffFunction<QuaternionTerm, 1, 4, 2>(new QuaternionTerm),
          {b, c}),
      nullptr);
  ASSERT_NE(
      problem.AddObjectiveTerm(
          new AutoDiffFunction<QuaternionTerm, 1, 4, 2>(new QuaternionTerm),
          {b, a}),
      nullptr);
  ceres_problem.SetManifold(a, new ceres::EuclideanManifold<2>);
  ceres_problem.SetManifold(
      b, new ceres::ProductManifold<ceres::SubsetManifold,
                                    ceres::EuclideanManifold<2>>(
             ceres::SubsetManifold(2, {1}), ceres::EuclideanManifold<2>()));
  Program program;
  std::string error;
  ASSERT_TRUE(BuildProgram(&problem, &program, &error)) << error;
  EXPECT_EQ(ManifoldCurvature::Create(program, {}, {}), nullptr);
}

// --- Solves ------------------------------------------------------------------

Solver::Options TightOptions(Recorder* recorder) {
  Solver::Options options;
  options.primal_tolerance = 1e-12;
  options.dual_tolerance = 1e-12;
  options.max_num_iterations = 100;
  options.callbacks = {recorder};
  return options;
}

struct Solved {
  Solver::Summary summary;
  Recorder recorder;
};

// Converged, and superlinearly at the end: the order FinalConvergenceOrder
// measures, or (when the last residual is already at rounding level) the
// ratio of the last two residuals.
void ExpectSuperlinearEnd(const Solved& solved) {
  ASSERT_EQ(solved.summary.termination_type, TerminationType::CONVERGENCE)
      << solved.summary.BriefReport();
  const std::vector<IterationSummary>& rows = solved.recorder.rows;
  ASSERT_GE(rows.size(), 3u);
  const double order = FinalConvergenceOrder(rows);
  const double last = KktResidual(rows.back());
  const double previous = KktResidual(rows[rows.size() - 2]);
  EXPECT_TRUE(order >= kSuperlinearOrder || last <= 1e-3 * previous)
      << "order " << order << ", last residuals " << previous << ", " << last;
}

Eigen::Vector3d RandomVector3(double scale, std::mt19937* rng) {
  std::normal_distribution<double> normal;
  return scale * Eigen::Vector3d(normal(*rng), normal(*rng), normal(*rng));
}

// n ∈ S², min ½‖n − m‖² subject to n_z = 0.5: one degree of freedom (the
// problem of issue 19, which took 100 iterations at a linear rate of 0.77
// without the curvature term).
constexpr double kHeight = 0.5;

struct SphereResidual {
  template <typename T>
  bool operator()(const T* n, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = n[i] - T(target[i]);
    return true;
  }
  Eigen::Vector3d target;
};
struct SphereHeight {
  template <typename T>
  bool operator()(const T* n, T* c) const {
    c[0] = n[2] - T(kHeight);
    return true;
  }
};
// A function of n written on spherical angles (θ, φ).
template <class Function>
struct OnAngles {
  template <typename T>
  bool operator()(const T* angles, T* out) const {
    using std::cos;
    using std::sin;
    const T n[3] = {sin(angles[0]) * cos(angles[1]),
                    sin(angles[0]) * sin(angles[1]), cos(angles[0])};
    return function(n, out);
  }
  Function function;
};

struct SphereInstance {
  Eigen::Vector3d start;  // unit
  Eigen::Vector3d target;
  // The point of the circle n_z = 0.5 nearest to the target.
  Eigen::Vector3d Answer() const {
    const Eigen::Vector2d direction = target.head<2>().normalized();
    return Eigen::Vector3d(std::sqrt(1.0 - kHeight * kHeight) * direction[0],
                           std::sqrt(1.0 - kHeight * kHeight) * direction[1],
                           kHeight);
  }
};

// Solves `instance` on `manifold`, or in angles when it is null; returns n.
Eigen::Vector3d SolveOnSphere(const SphereInstance& instance,
                              ceres::Manifold* manifold, Solved* solved) {
  double n[3] = {instance.start[0], instance.start[1], instance.start[2]};
  double angles[2] = {std::acos(instance.start[2]),
                      std::atan2(instance.start[1], instance.start[0])};
  ceres::Problem ceres_problem;
  Problem problem(&ceres_problem);
  if (manifold != nullptr) {
    ceres_problem.AddResidualBlock(new AutoDiffFunction<SphereResidual, 3, 3>(
                                       new SphereResidual{instance.target}),
                                   nullptr, n);
    ceres_problem.SetManifold(n, manifold);
    problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<SphereHeight, 1, 3>(new SphereHeight), {n});
  } else {
    ceres_problem.AddResidualBlock(
        new AutoDiffFunction<OnAngles<SphereResidual>, 3, 2>(
            new OnAngles<SphereResidual>{{instance.target}}),
        nullptr, angles);
    problem.AddEqualityConstraintBlock(
        new AutoDiffFunction<OnAngles<SphereHeight>, 1, 2>(
            new OnAngles<SphereHeight>),
        {angles});
  }
  Solve(TightOptions(&solved->recorder), &problem, &solved->summary);
  if (manifold != nullptr) return Eigen::Vector3d(n[0], n[1], n[2]);
  return Eigen::Vector3d(std::sin(angles[0]) * std::cos(angles[1]),
                         std::sin(angles[0]) * std::sin(angles[1]),
                         std::cos(angles[0]));
}

// A sphere whose type says nothing, so that its curvature comes from second
// differences of Plus.
using OpaqueSphere = proxnlp::testing::OpaqueManifold<ceres::SphereManifold<3>>;

// Random starts and targets: the global phase differs between coordinates
// (either may need more iterations on one instance), so the comparison is
// over the set; the local phase must be superlinear on every instance.
TEST(ManifoldCurvatureSolve, SphereConvergesLikeAnglesAndSuperlinearly) {
  std::mt19937 rng(1);
  int angle_iterations = 0, sphere_iterations = 0, opaque_iterations = 0;
  for (int trial = 0; trial < 20; ++trial) {
    SphereInstance instance;
    instance.target = RandomVector3(1.5, &rng);
    instance.start = RandomVector3(1.0, &rng).normalized();
    SCOPED_TRACE("target " + std::to_string(instance.target[0]) + ", " +
                 std::to_string(instance.target[1]) + ", " +
                 std::to_string(instance.target[2]));
    Solved angles, sphere, opaque;
    const Eigen::Vector3d n_angles = SolveOnSphere(instance, nullptr, &angles);
    const Eigen::Vector3d n_sphere =
        SolveOnSphere(instance, new ceres::SphereManifold<3>, &sphere);
    const Eigen::Vector3d n_opaque =
        SolveOnSphere(instance, new OpaqueSphere, &opaque);
    ASSERT_EQ(angles.summary.termination_type, TerminationType::CONVERGENCE);
    EXPECT_LT((n_angles - instance.Answer()).norm(), 1e-10);
    ExpectSuperlinearEnd(sphere);
    EXPECT_LT((n_sphere - instance.Answer()).norm(), 1e-10);
    // The second differences are accurate to ~1e-8: the same iterations.
    ExpectSuperlinearEnd(opaque);
    EXPECT_LT((n_opaque - instance.Answer()).norm(), 1e-10);
    angle_iterations += angles.summary.num_iterations;
    sphere_iterations += sphere.summary.num_iterations;
    opaque_iterations += opaque.summary.num_iterations;
  }
  EXPECT_LE(sphere_iterations, angle_iterations);
  EXPECT_LE(opaque_iterations, angle_iterations);
}

// A rotation fitted to point pairs (b_i, w_i), w_i = R b_i + noise, with the
// rotated z axis held at (R e_z)_x = 0.3; on EigenQuaternionManifold, or as
// an angle-axis vector.
constexpr int kNumPairs = 4;

template <typename T, bool kAngleAxis>
void Rotate(const T* rotation, const T* point, T* out) {
  if constexpr (kAngleAxis) {
    ceres::AngleAxisRotatePoint(rotation, point, out);
  } else {
    const Eigen::Map<const Eigen::Quaternion<T>> q(rotation);
    Eigen::Map<Eigen::Matrix<T, 3, 1>> rotated(out);
    rotated = q * Eigen::Map<const Eigen::Matrix<T, 3, 1>>(point);
  }
}

template <bool kAngleAxis>
struct PairResidual {
  template <typename T>
  bool operator()(const T* rotation, T* r) const {
    const T b[3] = {T(body[0]), T(body[1]), T(body[2])};
    Rotate<T, kAngleAxis>(rotation, b, r);
    for (int k = 0; k < 3; ++k) r[k] -= T(world[k]);
    return true;
  }
  Eigen::Vector3d body, world;
};

template <bool kAngleAxis>
struct TiltIs {
  template <typename T>
  bool operator()(const T* rotation, T* c) const {
    const T z[3] = {T(0.0), T(0.0), T(1.0)};
    T rotated[3];
    Rotate<T, kAngleAxis>(rotation, z, rotated);
    c[0] = rotated[0] - T(0.3);
    return true;
  }
};

struct RotationInstance {
  Eigen::AngleAxisd start;  // angle in (0, π): angle-axis at exactly 0 would
                            // use Ceres's first-order small-angle branch
  Eigen::Vector3d body[kNumPairs], world[kNumPairs];
};

RotationInstance RandomRotationInstance(std::mt19937* rng) {
  std::uniform_real_distribution<double> angle(0.1, 2.5);
  RotationInstance instance;
  instance.start =
      Eigen::AngleAxisd(angle(*rng), RandomVector3(1.0, rng).normalized());
  const Eigen::AngleAxisd truth(angle(*rng),
                                RandomVector3(1.0, rng).normalized());
  for (int i = 0; i < kNumPairs; ++i) {
    instance.body[i] = RandomVector3(1.0, rng);
    // Noise large enough that the fit keeps nonzero residuals.
    instance.world[i] = truth * instance.body[i] + RandomVector3(0.3, rng);
  }
  return instance;
}

// Solves `instance`; returns the rotation matrix found.
template <bool kAngleAxis>
Eigen::Matrix3d SolveRotation(const RotationInstance& instance,
                              Solved* solved) {
  const Eigen::Quaterniond q0(instance.start);
  double q[4] = {q0.x(), q0.y(), q0.z(), q0.w()};
  const Eigen::Vector3d aa0 = instance.start.angle() * instance.start.axis();
  double aa[3] = {aa0[0], aa0[1], aa0[2]};
  double* rotation = kAngleAxis ? aa : q;
  constexpr int kSize = kAngleAxis ? 3 : 4;
  ceres::Problem ceres_problem;
  Problem problem(&ceres_problem);
  for (int i = 0; i < kNumPairs; ++i) {
    ceres_problem.AddResidualBlock(
        new AutoDiffFunction<PairResidual<kAngleAxis>, 3, kSize>(
            new PairResidual<kAngleAxis>{instance.body[i], instance.world[i]}),
        nullptr, rotation);
  }
  if (!kAngleAxis) {
    ceres_problem.SetManifold(q, new ceres::EigenQuaternionManifold);
  }
  problem.AddEqualityConstraintBlock(
      new AutoDiffFunction<TiltIs<kAngleAxis>, 1, kSize>(
          new TiltIs<kAngleAxis>),
      {rotation});
  Solve(TightOptions(&solved->recorder), &problem, &solved->summary);
  if (kAngleAxis) {
    const Eigen::Vector3d v(aa[0], aa[1], aa[2]);
    return Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix();
  }
  return Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
}

TEST(ManifoldCurvatureSolve, QuaternionConvergesLikeAngleAxisAndSuperlinearly) {
  std::mt19937 rng(2);
  int angle_axis_iterations = 0, quaternion_iterations = 0;
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const RotationInstance instance = RandomRotationInstance(&rng);
    Solved angle_axis, quaternion;
    const Eigen::Matrix3d r_angle_axis =
        SolveRotation<true>(instance, &angle_axis);
    const Eigen::Matrix3d r_quaternion =
        SolveRotation<false>(instance, &quaternion);
    ASSERT_EQ(angle_axis.summary.termination_type, TerminationType::CONVERGENCE)
        << angle_axis.summary.BriefReport();
    ExpectSuperlinearEnd(quaternion);
    EXPECT_NEAR(r_quaternion(0, 2), 0.3, 1e-12);
    angle_axis_iterations += angle_axis.summary.num_iterations;
    quaternion_iterations += quaternion.summary.num_iterations;
    // Both are local solutions; where they are the same one, they agree.
    if ((r_quaternion - r_angle_axis).norm() < 1e-3) {
      EXPECT_LT((r_quaternion - r_angle_axis).norm(), 1e-9);
    }
  }
  EXPECT_LE(quaternion_iterations, angle_axis_iterations);
}

}  // namespace
}  // namespace proxnlp::internal
