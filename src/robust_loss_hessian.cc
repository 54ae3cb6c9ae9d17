#include "robust_loss_hessian.h"

#include <algorithm>
#include <cmath>

#include "Eigen/Core"

namespace proxnlp::internal {

LossCorrection MakeLossCorrection(const double rho[3], double squared_norm,
                                  double curvature_weight) {
  LossCorrection correction;
  correction.sqrt_rho1 = std::sqrt(rho[1]);
  correction.residual_scaling = correction.sqrt_rho1;
  if (squared_norm > 0.0 && rho[2] > 0.0) {
    // (I − αrrᵀ/s)² = I + (α² − 2α) rrᵀ/s, and ρ′(α² − 2α)/s = 2ρ″.
    const double d = 1.0 + 2.0 * squared_norm * rho[2] / rho[1];
    const double alpha = 1.0 - std::sqrt(d);
    correction.residual_scaling = correction.sqrt_rho1 / (1.0 - alpha);
    correction.alpha_sq_norm = alpha / squared_norm;
  } else if (curvature_weight > 0.0 && squared_norm > 0.0 && rho[2] < 0.0) {
    correction.curvature = curvature_weight * 2.0 * rho[2];
  }
  return correction;
}

void CorrectJacobian(const LossCorrection& correction, const double* residuals,
                     int rows, int cols, double* jacobian,
                     double* loss_gradient) {
  using RowMajorMatrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<RowMajorMatrix> j(jacobian, rows, cols);
  const Eigen::Map<const RowMajorMatrix> r(residuals, rows, 1);
  if (correction.alpha_sq_norm != 0.0) {
    const Eigen::RowVectorXd rtj = r.transpose() * j;
    j -= correction.alpha_sq_norm * r * rtj;
  } else if (correction.curvature != 0.0) {
    Eigen::Map<Eigen::RowVectorXd> g(loss_gradient, cols);
    g.noalias() = r.transpose() * j;
  }
  j *= correction.sqrt_rho1;
}

void LossCurvatureDamping::Update(double step_size, double merit_decrease,
                                  double cost_decrease, double cost) {
  if (step_size < 1.0 || !(merit_decrease > 0.0)) {
    theta_ = std::min(1.0, kIncrease * theta_);
  } else if (cost_decrease < kSlowProgress * std::abs(cost)) {
    theta_ *= kDecrease;
  }
}

}  // namespace proxnlp::internal
