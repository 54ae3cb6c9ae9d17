// What the evaluator and its per-block stages (block_hessian.h) share for
// the flat arrays they write: row-major views of a block's Jacobians and
// Hessians (Ceres's layout), and the grow-only resize of scratch vectors,
// which keeps an evaluation from allocating once the sizes are known.

#ifndef PROXNLP_SRC_BLOCK_ARRAYS_H_
#define PROXNLP_SRC_BLOCK_ARRAYS_H_

#include <cstddef>
#include <vector>

#include "Eigen/Core"

namespace proxnlp::internal {

using RowMajorMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using MatrixRef = Eigen::Map<RowMajorMatrix>;
using ConstMatrixRef = Eigen::Map<const RowMajorMatrix>;

template <typename T>
void GrowTo(std::vector<T>* v, std::size_t size) {
  if (v->size() < size) v->resize(size);
}

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_BLOCK_ARRAYS_H_
