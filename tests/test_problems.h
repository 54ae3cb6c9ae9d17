// Test problems that several tests solve or differentiate: HS71 (problem 71
// of Hock and Schittkowski) and the relative-pose error of Ceres's
// pose_graph_3d example.

#ifndef PROXNLP_TESTS_TEST_PROBLEMS_H_
#define PROXNLP_TESTS_TEST_PROBLEMS_H_

#include <algorithm>
#include <cmath>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/ceres.h"
#include "proxnlp/proxnlp.h"

namespace proxnlp::testing {

// --- HS71 --------------------------------------------------------------------
//
//   min  x1 x4 (x1 + x2 + x3) + x3
//   s.t. 25 − x1 x2 x3 x4 ≤ 0,   x1² + x2² + x3² + x4² − 40 = 0,
//        1 ≤ xi ≤ 5,
// from the book's start (1, 5, 5, 1).

inline constexpr double kHs71OptimalCost = 17.0140172891519;
inline constexpr double kHs71Solution[4] = {1.0, 4.7429996, 3.8211499,
                                            1.3794082};
inline constexpr double kHs71Start[4] = {1.0, 5.0, 5.0, 1.0};

struct Hs71Objective {
  template <typename T>
  bool operator()(const T* x, T* f) const {
    f[0] = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    return true;
  }
};

struct Hs71Inequality {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = T(25.0) - x[0] * x[1] * x[2] * x[3];
    return true;
  }
};

struct Hs71Equality {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3] - T(40.0);
    return true;
  }
};

// The bounds 1 ≤ x ≤ 5 written as a constraint block (identity in a BoxSet),
// so that every multiplier of the problem is visible to Get/SetMultipliers.
struct Identity4 {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    for (int i = 0; i < 4; ++i) c[i] = x[i];
    return true;
  }
};

// The three functions of HS71, which a test may wrap (to inject faults, to
// count calls) before Hs71 adds them. Hs71's problem takes ownership: a
// field may be replaced only by a function that owns the one it replaces.
struct Hs71Functions {
  ceres::CostFunction* objective =
      new AutoDiffFunction<Hs71Objective, 1, 4>(new Hs71Objective);
  ceres::CostFunction* inequality =
      new AutoDiffFunction<Hs71Inequality, 1, 4>(new Hs71Inequality);
  ceres::CostFunction* equality =
      new AutoDiffFunction<Hs71Equality, 1, 4>(new Hs71Equality);
};

// HS71 built in place (Problem is not copyable). With `bounds_as_block`, the
// bounds are a BoxSet constraint block instead of parameter bounds.
struct Hs71 {
  explicit Hs71(const double (&x0)[4] = kHs71Start,
                bool bounds_as_block = false,
                const Hs71Functions& functions = Hs71Functions()) {
    std::copy(x0, x0 + 4, x);
    problem.AddObjectiveTerm(functions.objective, x);
    inequality = problem.AddInequalityConstraintBlock(functions.inequality, x);
    equality = problem.AddEqualityConstraintBlock(functions.equality, x);
    if (bounds_as_block) {
      bounds = problem.AddConstraintBlock(
          new AutoDiffFunction<Identity4, 4, 4>(new Identity4),
          new BoxSet({1, 1, 1, 1}, {5, 5, 5, 5}), x);
    } else {
      for (int i = 0; i < 4; ++i) {
        problem.objective()->SetParameterLowerBound(x, i, 1.0);
        problem.objective()->SetParameterUpperBound(x, i, 5.0);
      }
    }
  }

  double x[4];
  Problem problem;
  ConstraintBlockId inequality = nullptr;
  ConstraintBlockId equality = nullptr;
  ConstraintBlockId bounds = nullptr;
};

// --- Brown and Dennis -------------------------------------------------------
//
// Brown and Dennis's function (MGH 16) from its standard start: 20 residuals
// that stay large at the solution, where Gauss–Newton crawls and its full
// steps raise the cost.
inline constexpr double kBrownDennisStart[4] = {25.0, 5.0, -5.0, -1.0};

struct BrownDennis {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    for (int i = 0; i < 20; ++i) {
      const double t = (i + 1) / 5.0;
      const T a = x[0] + t * x[1] - std::exp(t);
      const T b = x[2] + x[3] * std::sin(t) - std::cos(t);
      r[i] = a * a + b * b;
    }
    return true;
  }
};

// Brown and Dennis's function as a plain ceres::AutoDiffCostFunction
// residual block (Gauss–Newton under EXACT) at its start, wrapped in a
// proxnlp::Problem without constraints.
struct BrownDennisGaussNewton {
  BrownDennisGaussNewton() : problem(&objective) {
    objective.AddResidualBlock(
        new ceres::AutoDiffCostFunction<BrownDennis, 20, 4>(new BrownDennis),
        nullptr, x);
  }
  double x[4] = {kBrownDennisStart[0], kBrownDennisStart[1],
                 kBrownDennisStart[2], kBrownDennisStart[3]};
  ceres::Problem objective;
  Problem problem;
};

// --- Relative pose -----------------------------------------------------------

// The relative-pose error of Ceres's pose_graph_3d example between poses a
// and b (positions p, unit quaternions q in Eigen's order x, y, z, w): the
// measured relative position and twice the vector part of the rotation
// error, 6 residuals weighted by the square root of an information matrix.
struct RelativePoseError {
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW

  RelativePoseError(const Eigen::Vector3d& p_ab, const Eigen::Quaterniond& q_ab,
                    const Eigen::Matrix<double, 6, 6>& sqrt_info =
                        Eigen::Matrix<double, 6, 6>::Identity())
      : p_ab_measured(p_ab), q_ab_measured(q_ab), sqrt_information(sqrt_info) {}

  template <typename T>
  bool operator()(const T* const p_a_ptr, const T* const q_a_ptr,
                  const T* const p_b_ptr, const T* const q_b_ptr,
                  T* residuals_ptr) const {
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_a(p_a_ptr);
    Eigen::Map<const Eigen::Quaternion<T>> q_a(q_a_ptr);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_b(p_b_ptr);
    Eigen::Map<const Eigen::Quaternion<T>> q_b(q_b_ptr);

    const Eigen::Quaternion<T> q_a_inverse = q_a.conjugate();
    const Eigen::Quaternion<T> q_ab = q_a_inverse * q_b;
    const Eigen::Matrix<T, 3, 1> p_ab = q_a_inverse * (p_b - p_a);
    const Eigen::Quaternion<T> delta_q =
        q_ab_measured.template cast<T>() * q_ab.conjugate();

    Eigen::Map<Eigen::Matrix<T, 6, 1>> residuals(residuals_ptr);
    residuals.template head<3>() = p_ab - p_ab_measured.template cast<T>();
    residuals.template tail<3>() = T(2.0) * delta_q.vec();
    residuals.applyOnTheLeft(sqrt_information.template cast<T>());
    return true;
  }

  Eigen::Vector3d p_ab_measured;
  Eigen::Quaterniond q_ab_measured;
  Eigen::Matrix<double, 6, 6> sqrt_information;
};

// A relative-pose error with a full upper-triangular information factor,
// and a point (p_a, q_a, p_b, q_b) away from its minimum, for derivative
// tests.
inline RelativePoseError ExampleRelativePoseError() {
  Eigen::Matrix<double, 6, 6> sqrt_information;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      sqrt_information(i, j) =
          (i == j) ? 2.0 + 0.5 * i : (j > i ? 0.1 * (i + j) : 0.0);
    }
  }
  return RelativePoseError(Eigen::Vector3d(1.0, -0.5, 0.25),
                           Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized(),
                           sqrt_information);
}

inline std::vector<std::vector<double>> ExamplePosePair() {
  const Eigen::Quaterniond q_a =
      Eigen::Quaterniond(0.8, 0.2, 0.1, -0.4).normalized();
  const Eigen::Quaterniond q_b =
      Eigen::Quaterniond(0.7, -0.3, 0.4, 0.1).normalized();
  return {{0.1, 0.2, -0.3},
          {q_a.x(), q_a.y(), q_a.z(), q_a.w()},
          {1.2, -0.4, 0.3},
          {q_b.x(), q_b.y(), q_b.z(), q_b.w()}};
}

}  // namespace proxnlp::testing

#endif  // PROXNLP_TESTS_TEST_PROBLEMS_H_
