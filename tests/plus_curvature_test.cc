// PlusCurvature: C(x, g) = Σ_a g_a ∂²Plus_a(x, δ)/∂δ² at δ = 0 for every
// manifold with a closed form (proxnlp's Lie groups, Ceres 2.1's manifolds
// and their products) against second differences of g·Plus(x, δ), which
// define it; which manifolds are flat, exact or approximated; and the
// second-difference fallback for any other manifold.

#include "plus_curvature.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "ceres/line_manifold.h"
#include "ceres/manifold.h"
#include "ceres/product_manifold.h"
#include "ceres/sphere_manifold.h"
#include "curvature_test_utils.h"
#include "gtest/gtest.h"
#include "lie_group_test_utils.h"
#include "proxnlp/se2_manifold.h"
#include "proxnlp/se3_manifold.h"
#include "proxnlp/so3_manifold.h"

namespace proxnlp::internal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using proxnlp::testing::HessianAtZeroByDifferences;
using proxnlp::testing::OpaqueManifold;
using proxnlp::testing::QuaternionWithAngle;
using proxnlp::testing::RandomVector;
using RowMajorMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The Hessian at 0 of ψ(δ) = g·(Plus(x, δ) − x), by second differences
// (error ≈ 1e-12 at h = 1e-3, rounding ≈ 1e-10).
MatrixXd PlusHessianByDifferences(const ceres::Manifold& manifold,
                                  const VectorXd& x, const VectorXd& g) {
  return HessianAtZeroByDifferences(
      [&](const VectorXd& delta) {
        VectorXd plus(manifold.AmbientSize());
        EXPECT_TRUE(manifold.Plus(x.data(), delta.data(), plus.data()));
        return g.dot(plus - x);
      },
      manifold.TangentSize(), 1e-3);
}

MatrixXd Curvature(const PlusCurvature& curvature,
                   const ceres::Manifold& manifold, const VectorXd& x,
                   const VectorXd& g) {
  RowMajorMatrix c(manifold.TangentSize(), manifold.TangentSize());
  EXPECT_TRUE(curvature.Evaluate(x.data(), g.data(), c.data()));
  return c;
}

// A manifold, and points on it.
struct Case {
  std::string name;
  std::shared_ptr<const ceres::Manifold> manifold;
  std::function<VectorXd(std::mt19937*)> point;
};

VectorXd UnitVector(int size, std::mt19937* rng) {
  return RandomVector(size, 1.0, rng).normalized();
}

VectorXd Stack(const std::vector<VectorXd>& parts) {
  int size = 0;
  for (const VectorXd& part : parts) size += part.size();
  VectorXd stacked(size);
  int offset = 0;
  for (const VectorXd& part : parts) {
    stacked.segment(offset, part.size()) = part;
    offset += part.size();
  }
  return stacked;
}

VectorXd Quaternion(std::mt19937* rng) {
  std::uniform_real_distribution<double> angle(0.0, 6.0);
  return QuaternionWithAngle(angle(*rng), rng);
}

// A heading in [−π, π] and a random position.
VectorXd Se2Pose(std::mt19937* rng) {
  std::uniform_real_distribution<double> heading(-proxnlp::testing::kPi,
                                                 proxnlp::testing::kPi);
  VectorXd pose(3);
  pose << RandomVector(2, 1.0, rng), heading(*rng);
  return pose;
}

VectorXd Se3Pose(std::mt19937* rng) {
  return Stack({RandomVector(3, 2.0, rng), Quaternion(rng)});
}

template <typename M, typename... Args>
std::shared_ptr<const ceres::Manifold> Make(Args&&... args) {
  return std::make_shared<M>(std::forward<Args>(args)...);
}

const ceres::QuaternionManifold kQuaternionManifold;

// The manifolds with closed forms.
std::vector<Case> ExactCases() {
  using ceres::DYNAMIC;
  using ceres::EigenQuaternionManifold;
  using ceres::EuclideanManifold;
  using ceres::LineManifold;
  using ceres::ProductManifold;
  using ceres::QuaternionManifold;
  using ceres::SphereManifold;
  using ceres::SubsetManifold;
  auto sphere = [](int size, double radius) {
    return [size, radius](std::mt19937* rng) {
      return VectorXd(radius * UnitVector(size, rng));
    };
  };
  // Origin anywhere, direction of norm 1 (LineManifold's origin update
  // assumes a unit direction).
  auto line = [](int n) {
    return [n](std::mt19937* rng) {
      return Stack({RandomVector(n, 1.0, rng), UnitVector(n, rng)});
    };
  };
  auto quaternion = [](std::mt19937* rng) { return Quaternion(rng); };
  auto euclidean = [](int n) {
    return [n](std::mt19937* rng) { return RandomVector(n, 1.0, rng); };
  };
  return {
      {"SO3", Make<SO3Manifold>(), quaternion},
      {"SE2", Make<SE2Manifold>(), Se2Pose},
      {"SE3", Make<SE3Manifold>(), Se3Pose},
      {"Quaternion", Make<QuaternionManifold>(), quaternion},
      {"EigenQuaternion", Make<EigenQuaternionManifold>(), quaternion},
      {"Sphere3", Make<SphereManifold<3>>(), sphere(3, 1.0)},
      {"Sphere3Radius2", Make<SphereManifold<3>>(), sphere(3, 2.0)},
      {"Sphere5Dynamic", Make<SphereManifold<DYNAMIC>>(5), sphere(5, 0.7)},
      {"Line3", Make<LineManifold<3>>(), line(3)},
      {"Line4Dynamic", Make<LineManifold<DYNAMIC>>(4), line(4)},
      {"ProductQuaternionEuclidean3",
       Make<ProductManifold<EigenQuaternionManifold, EuclideanManifold<3>>>(),
       [](std::mt19937* rng) {
         return Stack({Quaternion(rng), RandomVector(3, 1.0, rng)});
       }},
      // A subset part, whose size only the product's own sizes give, and
      // parts held through pointers.
      {"ProductWithSubsetAndPointers",
       std::make_shared<ProductManifold<
           SubsetManifold, std::unique_ptr<SE3Manifold>,
           std::shared_ptr<SphereManifold<4>>, const QuaternionManifold*>>(
           SubsetManifold(4, {1, 2}), std::make_unique<SE3Manifold>(),
           std::make_shared<SphereManifold<4>>(), &kQuaternionManifold),
       [](std::mt19937* rng) {
         return Stack({RandomVector(4, 1.0, rng), Se3Pose(rng),
                       UnitVector(4, rng), Quaternion(rng)});
       }},
      {"NestedProduct",
       Make<ProductManifold<ProductManifold<SE2Manifold, LineManifold<2>>,
                            EuclideanManifold<DYNAMIC>, SO3Manifold>>(
           ProductManifold<SE2Manifold, LineManifold<2>>(),
           EuclideanManifold<DYNAMIC>(2), SO3Manifold()),
       [line, euclidean](std::mt19937* rng) {
         return Stack(
             {Se2Pose(rng), line(2)(rng), euclidean(2)(rng), Quaternion(rng)});
       }},
  };
}

TEST(PlusCurvature, ClosedFormsEqualSecondDifferencesOfPlus) {
  std::mt19937 rng(3);
  for (const Case& test : ExactCases()) {
    SCOPED_TRACE(test.name);
    const PlusCurvature curvature(test.manifold.get());
    EXPECT_TRUE(curvature.is_exact());
    EXPECT_FALSE(curvature.is_zero());
    for (int trial = 0; trial < 4; ++trial) {
      const VectorXd x = test.point(&rng);
      const VectorXd g = RandomVector(x.size(), 1.0, &rng);
      const MatrixXd expected = PlusHessianByDifferences(*test.manifold, x, g);
      const MatrixXd c = Curvature(curvature, *test.manifold, x, g);
      EXPECT_LT((c - expected).cwiseAbs().maxCoeff(),
                1e-8 * std::max(1.0, expected.cwiseAbs().maxCoeff()))
          << "C =\n"
          << c << "\nsecond differences =\n"
          << expected;
      EXPECT_EQ(c, c.transpose());
    }
  }
}

TEST(PlusCurvature, AffinePlusHasNoCurvature) {
  using ceres::EuclideanManifold;
  using ceres::ProductManifold;
  using ceres::SubsetManifold;
  const std::vector<std::shared_ptr<const ceres::Manifold>> flat = {
      Make<EuclideanManifold<3>>(),
      Make<EuclideanManifold<40>>(),
      Make<EuclideanManifold<ceres::DYNAMIC>>(7),
      Make<SubsetManifold>(5, std::vector<int>{0, 3}),
      Make<ProductManifold<EuclideanManifold<2>, SubsetManifold>>(
          EuclideanManifold<2>(), SubsetManifold(3, {1})),
  };
  for (const auto& manifold : flat) {
    const PlusCurvature curvature(manifold.get());
    EXPECT_TRUE(curvature.is_zero());
    EXPECT_TRUE(curvature.is_exact());
  }
  EXPECT_TRUE(PlusCurvature(nullptr).is_zero());
}

// A manifold whose type says nothing: a sphere seen through a wrapper.
using OpaqueSphere = OpaqueManifold<ceres::SphereManifold<3>>;

TEST(PlusCurvature, OtherManifoldsGetSecondDifferencesOfPlus) {
  std::mt19937 rng(5);
  const OpaqueSphere opaque;
  // A product with a part of unknown type, and one with two parts of
  // unknown size, whose layout cannot be read off the type.
  const ceres::ProductManifold<OpaqueSphere, ceres::EuclideanManifold<2>>
      with_opaque_part;
  const ceres::ProductManifold<ceres::SubsetManifold, ceres::SphereManifold<3>,
                               ceres::SubsetManifold>
      two_unknown_sizes(ceres::SubsetManifold(2, {0}),
                        ceres::SphereManifold<3>(),
                        ceres::SubsetManifold(3, {2}));
  for (const ceres::Manifold* manifold : std::vector<const ceres::Manifold*>{
           &opaque, &with_opaque_part, &two_unknown_sizes}) {
    const PlusCurvature curvature(manifold);
    EXPECT_FALSE(curvature.is_exact());
    EXPECT_FALSE(curvature.is_zero());
    for (int trial = 0; trial < 3; ++trial) {
      VectorXd x = RandomVector(manifold->AmbientSize(), 1.0, &rng);
      const int sphere_at = manifold == &opaque             ? 0
                            : manifold == &with_opaque_part ? 0
                                                            : 2;
      x.segment(sphere_at, 3) = UnitVector(3, &rng);
      const VectorXd g = RandomVector(x.size(), 1.0, &rng);
      const MatrixXd expected = PlusHessianByDifferences(*manifold, x, g);
      const MatrixXd c = Curvature(curvature, *manifold, x, g);
      // ~1e-8 relative: the rounding of Plus over h² = ε^½.
      EXPECT_LT((c - expected).cwiseAbs().maxCoeff(), 1e-6) << c << "\n\n"
                                                            << expected;
    }
  }
}

// A manifold whose Plus fails away from δ = 0.
class FailingPlus final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 2; }
  int TangentSize() const override { return 2; }
  bool Plus(const double* x, const double* delta,
            double* x_plus_delta) const override {
    x_plus_delta[0] = x[0] + delta[0];
    x_plus_delta[1] = x[1] + delta[1];
    return delta[0] == 0.0 && delta[1] == 0.0;
  }
  bool PlusJacobian(const double*, double* jacobian) const override {
    jacobian[0] = jacobian[3] = 1.0;
    jacobian[1] = jacobian[2] = 0.0;
    return true;
  }
  bool Minus(const double* y, const double* x, double* d) const override {
    d[0] = y[0] - x[0];
    d[1] = y[1] - x[1];
    return true;
  }
  bool MinusJacobian(const double* x, double* jacobian) const override {
    return PlusJacobian(x, jacobian);
  }
};

TEST(PlusCurvature, FailedPlusIsReported) {
  const FailingPlus manifold;
  const PlusCurvature curvature(&manifold);
  const double x[2] = {0.0, 1.0}, g[2] = {1.0, 1.0};
  double c[4];
  EXPECT_FALSE(curvature.Evaluate(x, g, c));
}

}  // namespace
}  // namespace proxnlp::internal
