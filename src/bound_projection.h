// Parameter bounds of Euclidean variables as a box: the starting point is
// moved into it (many objectives are undefined or meaningless outside their
// bounds: logarithms, square roots, reciprocals), and with hard bounds
// (Solver::Options::hard_parameter_bounds) every trial point too, and the
// minimizer reads the coordinates' rows and positions from here.
//
// Variables with a manifold are left out: their ambient coordinates cannot
// be clamped without leaving the manifold.

#ifndef PROXNLP_SRC_BOUND_PROJECTION_H_
#define PROXNLP_SRC_BOUND_PROJECTION_H_

#include <vector>

#include "Eigen/Core"
#include "program.h"

namespace proxnlp::internal {

class BoundProjection {
 public:
  explicit BoundProjection(const Program& program);

  // One bounded coordinate.
  struct Coordinate {
    int ambient = 0;  // index into x
    int tangent = 0;  // index into dx (equal offsets within the block)
    int row = 0;      // the bound's row in c
    double lower = 0.0;
    double upper = 0.0;
  };

  bool empty() const { return coordinates_.empty(); }
  const std::vector<Coordinate>& coordinates() const { return coordinates_; }

  // Clamps the bounded coordinates of the state vector x (ambient) into
  // their bounds. Returns true if any coordinate moved.
  bool Project(Eigen::VectorXd* x) const;

 private:
  std::vector<Coordinate> coordinates_;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_BOUND_PROJECTION_H_
