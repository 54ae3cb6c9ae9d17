// Helpers shared by the tests of the retraction's curvature
// (plus_curvature_test.cc, manifold_curvature_test.cc): a Hessian by second
// differences of a scalar function, and a wrapper that hides a manifold's
// type, so that PlusCurvature falls back to second differences of Plus.

#ifndef PROXNLP_TESTS_CURVATURE_TEST_UTILS_H_
#define PROXNLP_TESTS_CURVATURE_TEST_UTILS_H_

#include <functional>

#include "Eigen/Core"
#include "ceres/manifold.h"

namespace proxnlp::testing {

// The Hessian of f: Rⁿ → R at 0 by central second differences (four points
// per entry), Richardson-extrapolated from steps h and h/2: error O(h⁴)
// plus rounding ~ ε|f|/h².
inline Eigen::MatrixXd HessianAtZeroByDifferences(
    const std::function<double(const Eigen::VectorXd&)>& f, int n, double h) {
  auto differences = [&](double step) {
    Eigen::MatrixXd hessian(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j) {
        double sum = 0.0;
        for (const int si : {1, -1}) {
          for (const int sj : {1, -1}) {
            Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
            delta[i] += si * step;
            delta[j] += sj * step;
            sum += si * sj * f(delta);
          }
        }
        hessian(i, j) = hessian(j, i) = sum / (4.0 * step * step);
      }
    }
    return hessian;
  };
  return (4.0 * differences(0.5 * h) - differences(h)) / 3.0;
}

// `M` behind a class of its own: the same Plus, Minus and Jacobians, a type
// that says nothing.
template <class M>
class OpaqueManifold final : public ceres::Manifold {
 public:
  int AmbientSize() const override { return manifold_.AmbientSize(); }
  int TangentSize() const override { return manifold_.TangentSize(); }
  bool Plus(const double* x, const double* delta,
            double* x_plus_delta) const override {
    return manifold_.Plus(x, delta, x_plus_delta);
  }
  bool PlusJacobian(const double* x, double* jacobian) const override {
    return manifold_.PlusJacobian(x, jacobian);
  }
  bool Minus(const double* y, const double* x,
             double* y_minus_x) const override {
    return manifold_.Minus(y, x, y_minus_x);
  }
  bool MinusJacobian(const double* x, double* jacobian) const override {
    return manifold_.MinusJacobian(x, jacobian);
  }

 private:
  M manifold_;
};

}  // namespace proxnlp::testing

#endif  // PROXNLP_TESTS_CURVATURE_TEST_UTILS_H_
