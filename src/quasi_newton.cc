#include "quasi_newton.h"

namespace proxnlp::internal {

QuasiNewtonModel::QuasiNewtonModel(
    const Eigen::SparseMatrix<double>& hessian_pattern)
    : model_(Eigen::MatrixXd::Identity(hessian_pattern.cols(),
                                       hessian_pattern.cols())),
      hessian_(hessian_pattern) {
  Write();
}

void QuasiNewtonModel::Write() {
  for (int col = 0; col < hessian_.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(hessian_, col); it;
         ++it) {
      it.valueRef() = model_(it.row(), col);
    }
  }
}

void QuasiNewtonModel::Update(const Eigen::VectorXd& s,
                              const Eigen::VectorXd& y) {
  // Powell's damping keeps the model positive definite.
  const Eigen::VectorXd bs = model_ * s;
  const double sbs = s.dot(bs);
  const double sy = s.dot(y);
  if (!(sbs > 0.0)) return;
  double theta = 1.0;
  if (sy < 0.2 * sbs) theta = 0.8 * sbs / (sbs - sy);
  const Eigen::VectorXd r = theta * y + (1.0 - theta) * bs;
  const double sr = s.dot(r);
  if (!(sr > 0.0)) return;
  model_ += r * r.transpose() / sr - bs * bs.transpose() / sbs;
  Write();
}

}  // namespace proxnlp::internal
