#include "mpc/dense_qp_ipopt.h"

#include "Eigen/Core"

namespace proxnlp::benchmarks {

using Ipopt::Index;
using Ipopt::Number;

bool DenseQpTnlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g,
                               Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = qp_->n;
  m = qp_->m;
  nnz_jac_g = qp_->n * qp_->m;
  nnz_h_lag = qp_->n * (qp_->n + 1) / 2;
  index_style = C_STYLE;
  return true;
}

bool DenseQpTnlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m,
                                  Number* g_l, Number* g_u) {
  // IPOPT reads |bound| ≥ 1e19 as no bound.
  for (Index i = 0; i < n; ++i) {
    x_l[i] = -2e19;
    x_u[i] = 2e19;
  }
  for (Index i = 0; i < m; ++i) g_l[i] = g_u[i] = qp_->rhs[i];
  return true;
}

bool DenseQpTnlp::get_starting_point(Index n, bool init_x, Number* x, bool,
                                     Number*, Number*, Index, bool, Number*) {
  if (!init_x) return false;
  for (Index i = 0; i < n; ++i) x[i] = 0.0;
  return true;
}

bool DenseQpTnlp::eval_f(Index, const Number* x, bool, Number& f) {
  f = qp_->Cost(x);
  return true;
}

bool DenseQpTnlp::eval_grad_f(Index n, const Number* x, bool, Number* grad_f) {
  const Eigen::Map<const Eigen::VectorXd> v(x, n);
  Eigen::Map<Eigen::VectorXd>(grad_f, n) = qp_->hessian * v + qp_->gradient;
  return true;
}

// IPOPT's g(x) = A x with bounds b ≤ g ≤ b.
bool DenseQpTnlp::eval_g(Index n, const Number* x, bool, Index m, Number* g) {
  const Eigen::Map<const Eigen::VectorXd> v(x, n);
  Eigen::Map<Eigen::VectorXd>(g, m) = qp_->jacobian * v;
  return true;
}

bool DenseQpTnlp::eval_jac_g(Index n, const Number*, bool, Index m, Index,
                             Index* iRow, Index* jCol, Number* values) {
  int k = 0;
  for (Index r = 0; r < m; ++r) {
    for (Index i = 0; i < n; ++i, ++k) {
      if (values == nullptr) {
        iRow[k] = r;
        jCol[k] = i;
      } else {
        values[k] = qp_->jacobian(r, i);
      }
    }
  }
  return true;
}

bool DenseQpTnlp::eval_h(Index n, const Number*, bool, Number obj_factor,
                         Index, const Number*, bool, Index, Index* iRow,
                         Index* jCol, Number* values) {
  int k = 0;
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j <= i; ++j, ++k) {
      if (values == nullptr) {
        iRow[k] = i;
        jCol[k] = j;
      } else {
        values[k] = obj_factor * qp_->hessian(i, j);
      }
    }
  }
  return true;
}

void DenseQpTnlp::finalize_solution(Ipopt::SolverReturn, Index n,
                                    const Number* x, const Number*,
                                    const Number*, Index, const Number*,
                                    const Number*, Number,
                                    const Ipopt::IpoptData*,
                                    Ipopt::IpoptCalculatedQuantities*) {
  solution_.assign(x, x + n);
}

}  // namespace proxnlp::benchmarks
