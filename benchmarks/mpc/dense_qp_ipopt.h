// The dense QP of dense_qp.h as an Ipopt::TNLP: dense Jacobian A, dense lower
// triangle of σ H (the constraints are linear), start x = 0. IPOPT is not
// told that the problem is a QP (no hessian_constant, jac_c_constant), as
// proxnlp is not either.
#ifndef PROXNLP_BENCHMARKS_MPC_DENSE_QP_IPOPT_H_
#define PROXNLP_BENCHMARKS_MPC_DENSE_QP_IPOPT_H_

#include <vector>

#include "IpTNLP.hpp"
#include "mpc/dense_qp.h"

namespace proxnlp::benchmarks {

class DenseQpTnlp final : public Ipopt::TNLP {
 public:
  explicit DenseQpTnlp(const DenseQp* qp) : qp_(qp) {}

  // The point IPOPT returned, valid after finalize_solution.
  const std::vector<double>& solution() const { return solution_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                       Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x,
                          bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& f) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                  Ipopt::Index m, Ipopt::Index nele_jac, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda,
              Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n,
                         const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value,
                         const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  const DenseQp* qp_;
  std::vector<double> solution_;
};

}  // namespace proxnlp::benchmarks

#endif  // PROXNLP_BENCHMARKS_MPC_DENSE_QP_IPOPT_H_
