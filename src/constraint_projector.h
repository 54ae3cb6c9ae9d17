// Π_C, Π_N and the active set of the whole constraint vector of a Program,
// applied block by block with each block's ConstraintSet.

#ifndef PROXNLP_SRC_CONSTRAINT_PROJECTOR_H_
#define PROXNLP_SRC_CONSTRAINT_PROJECTOR_H_

#include <memory>
#include <vector>

#include "Eigen/Core"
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

 private:
  const Program& program_;
  // Scratch for the sets' bool* interface (std::vector<bool> has no data()).
  std::unique_ptr<bool[]> active_buffer_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_CONSTRAINT_PROJECTOR_H_
