// Π_C, Π_N and the active set of the whole constraint vector of a Program,
// applied block by block with each block's ConstraintSet.

#ifndef PROXNLP_SRC_CONSTRAINT_PROJECTOR_H_
#define PROXNLP_SRC_CONSTRAINT_PROJECTOR_H_

#include <memory>
#include <vector>

#include "Eigen/Core"
#include "Eigen/SparseCore"
#include "program.h"

namespace proxnlp::internal {

class ConstraintProjector {
 public:
  explicit ConstraintProjector(const Program& program);

  // projection = Π_C(z).
  void Project(const Eigen::VectorXd& z, Eigen::VectorXd* projection) const;
  // normal = z − Π_C(z).
  void ProjectOnNormalCone(const Eigen::VectorXd& z,
                           Eigen::VectorXd* normal) const;
  // active[i]: Π_N is locally the identity at z_i.
  void ComputeActiveSet(const Eigen::VectorXd& z, std::vector<bool>* active);
  // ‖c − Π_C(c)‖∞, the constraint violation.
  double Violation(const Eigen::VectorXd& c) const;

  // --- The general forms, for penalties and non-diagonal Jacobians ----------
  // For blocks whose set is an indicator these call exactly the methods
  // above, so problems without penalties or cones see the same numbers.

  // prox = prox_{μh}(z) (Π_C(z) for indicators).
  void Prox(const Eigen::VectorXd& z, double mu, Eigen::VectorXd* prox) const;
  // residual = z − prox_{μh}(z) (Π_N(z) for indicators).
  void ProxResidual(const Eigen::VectorXd& z, double mu,
                    Eigen::VectorXd* residual) const;
  // Σ h_b(y_b) over the penalty blocks (0 when there are none).
  double Penalty(const Eigen::VectorXd& y) const;
  // Σ h_b(prox_{μh_b}(z_b)) over the penalty blocks: the value part of the
  // Moreau envelope in the merit function.
  double PenaltyAtProx(const Eigen::VectorXd& z, double mu) const;
  // active[i]: the proximal residual is locally the identity in output i.
  // Rows of blocks without a diagonal Jacobian are all marked active: they
  // enter the Newton system through their block's square root (below).
  void ComputeProxActiveSet(const Eigen::VectorXd& z, double mu,
                            std::vector<bool>* active);

  bool has_penalties() const { return has_penalties_; }

  // A block whose proximal-residual Jacobian is not diagonal. At the last
  // ComputeDenseJacobians, `jacobian` holds P = ∂(z − prox)/∂z on its rows
  // and `square_root` the symmetric S with S² = P (eigenvalues clamped to
  // [0, 1]), which the Newton system uses as a per-block row scaling of J.
  struct DenseBlock {
    const ConstraintSet* set = nullptr;
    int row_offset = 0;
    int size = 0;
    Eigen::MatrixXd jacobian;
    Eigen::MatrixXd square_root;
  };
  const std::vector<DenseBlock>& dense_blocks() const { return dense_blocks_; }
  void ComputeDenseJacobians(const Eigen::VectorXd& z, double mu);
  // Replaces each dense block's rows J_b of `jacobian` (same pattern as the
  // evaluator's) by S_b J_b. False if a column holds only some of a block's
  // rows, which the evaluator's dense blocks never do.
  bool ScaleDenseRows(Eigen::SparseMatrix<double>* jacobian) const;

 private:
  const Program& program_;
  bool has_penalties_ = false;
  std::vector<DenseBlock> dense_blocks_;
  // Scratch for the sets' bool* interface (std::vector<bool> has no data()).
  std::unique_ptr<bool[]> active_buffer_;
  // Violation's projection, kept so that it allocates nothing (the
  // projector is used by one thread).
  mutable Eigen::VectorXd violation_normal_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_CONSTRAINT_PROJECTOR_H_
