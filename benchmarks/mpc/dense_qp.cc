#include "mpc/dense_qp.h"

#include <random>

#include "Eigen/Dense"
#include "ceres/cost_function.h"

namespace proxnlp::benchmarks {
namespace {

using RowMajorMap = Eigen::Map<
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

// f(x) = ½ xᵀ H x + gᵀ x, ∇f = H x + g, ∇²f = H.
class QuadraticCost final : public ceres::CostFunction,
                            public SecondOrderFunction {
 public:
  explicit QuadraticCost(const DenseQp* qp) : qp_(qp) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(qp->n);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::VectorXd> x(parameters[0], qp_->n);
    const Eigen::VectorXd hx = qp_->hessian * x;
    residuals[0] = 0.5 * x.dot(hx) + qp_->gradient.dot(x);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::VectorXd>(jacobians[0], qp_->n) = hx + qp_->gradient;
    }
    return true;
  }

  bool EvaluateWeightedHessian(double const* const*, const double* weights,
                               double* hessian) const override {
    RowMajorMap(hessian, qp_->n, qp_->n) = weights[0] * qp_->hessian;
    return true;
  }

 private:
  const DenseQp* qp_;
};

// c(x) = A x − b; its Hessians are zero.
class LinearConstraint final : public ceres::CostFunction,
                               public SecondOrderFunction {
 public:
  explicit LinearConstraint(const DenseQp* qp) : qp_(qp) {
    set_num_residuals(qp->m);
    mutable_parameter_block_sizes()->push_back(qp->n);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::VectorXd> x(parameters[0], qp_->n);
    Eigen::Map<Eigen::VectorXd>(residuals, qp_->m) =
        qp_->jacobian * x - qp_->rhs;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      RowMajorMap(jacobians[0], qp_->m, qp_->n) = qp_->jacobian;
    }
    return true;
  }

  bool EvaluateWeightedHessian(double const* const*, const double*,
                               double* hessian) const override {
    RowMajorMap(hessian, qp_->n, qp_->n).setZero();
    return true;
  }

 private:
  const DenseQp* qp_;
};

}  // namespace

DenseQp::DenseQp(int num_variables, int num_constraints, unsigned seed)
    : n(num_variables), m(num_constraints) {
  std::mt19937 engine(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  auto fill = [&](Eigen::MatrixXd* a) {
    for (int j = 0; j < a->cols(); ++j) {
      for (int i = 0; i < a->rows(); ++i) (*a)(i, j) = uniform(engine);
    }
  };
  Eigen::MatrixXd factor(n, n);
  fill(&factor);
  hessian = factor.transpose() * factor / n +
            Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd column(n, 1);
  fill(&column);
  gradient = column;
  jacobian.resize(m, n);
  fill(&jacobian);
  Eigen::MatrixXd rhs_column(m, 1);
  fill(&rhs_column);
  rhs = rhs_column;

  // [H Aᵀ; A 0] [x; λ] = [−g; b].
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + m, n + m);
  kkt.topLeftCorner(n, n) = hessian;
  kkt.topRightCorner(n, m) = jacobian.transpose();
  kkt.bottomLeftCorner(m, n) = jacobian;
  Eigen::VectorXd right(n + m);
  right << -gradient, rhs;
  solution = kkt.fullPivLu().solve(right).head(n);
  optimal_cost = Cost(solution.data());
}

double DenseQp::Cost(const double* x) const {
  const Eigen::Map<const Eigen::VectorXd> v(x, n);
  return 0.5 * v.dot(hessian * v) + gradient.dot(v);
}

double DenseQp::MaxViolation(const double* x) const {
  const Eigen::Map<const Eigen::VectorXd> v(x, n);
  return (jacobian * v - rhs).lpNorm<Eigen::Infinity>();
}

ConstraintBlockId AddDenseQp(const DenseQp& qp, double* x, Problem* problem) {
  problem->AddObjectiveTerm(new QuadraticCost(&qp), x);
  return problem->AddEqualityConstraintBlock(new LinearConstraint(&qp), x);
}

}  // namespace proxnlp::benchmarks
