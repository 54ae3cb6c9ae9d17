#include "dense_ldlt.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace proxnlp::internal {
namespace {

constexpr int kPanelWidth = 4;

// Columns c, …, c + kColumns − 1, each from its diagonal down, less
// Σ_t L(i, p_t) D(p_t) L(c', p_t) over the panel's columns
// p_t = panel_begin + t. Each entry is read and written once for the
// whole panel, and each panel entry read once for all kColumns columns.
template <int kWidth, int kColumns>
void SubtractPanelProducts(Eigen::MatrixXd* factor, int panel_begin, int c) {
  const int size = static_cast<int>(factor->rows());
  const double* panel[kWidth];
  double weights[kColumns][kWidth];
  for (int t = 0; t < kWidth; ++t) {
    const int p = panel_begin + t;
    panel[t] = factor->data() + static_cast<Eigen::Index>(p) * size;
    for (int u = 0; u < kColumns; ++u) {
      weights[u][t] = panel[t][p] * panel[t][c + u];
    }
  }
  double* columns[kColumns];
  for (int u = 0; u < kColumns; ++u) {
    columns[u] = factor->data() + static_cast<Eigen::Index>(c + u) * size;
  }
  // The triangle above the rows all the columns share.
  for (int u = 0; u + 1 < kColumns; ++u) {
    for (int i = c + u; i < c + kColumns - 1; ++i) {
      double sum = panel[0][i] * weights[u][0];
      for (int t = 1; t < kWidth; ++t) sum += panel[t][i] * weights[u][t];
      columns[u][i] -= sum;
    }
  }
  for (int i = c + kColumns - 1; i < size; ++i) {
    double entries[kWidth];
    for (int t = 0; t < kWidth; ++t) entries[t] = panel[t][i];
    for (int u = 0; u < kColumns; ++u) {
      double sum = entries[0] * weights[u][0];
      for (int t = 1; t < kWidth; ++t) sum += entries[t] * weights[u][t];
      columns[u][i] -= sum;
    }
  }
}

// The trailing columns after a panel, two at a time: four at a time spill
// the weights out of the registers and are slower.
template <int kWidth>
void UpdateTrailing(Eigen::MatrixXd* factor, int panel_begin, int panel_end) {
  constexpr int kColumns = 2;
  const int size = static_cast<int>(factor->rows());
  int c = panel_end;
  for (; c + kColumns <= size; c += kColumns) {
    SubtractPanelProducts<kWidth, kColumns>(factor, panel_begin, c);
  }
  for (; c < size; ++c) {
    SubtractPanelProducts<kWidth, 1>(factor, panel_begin, c);
  }
}

}  // namespace

DenseLdlt::DenseLdlt(int size)
    : size_(size),
      factor_(size, size),
      order_(size),
      diagonal_magnitudes_(size),
      pivots_(size),
      permuted_(size) {}

void DenseLdlt::ChoosePivotOrder(const Eigen::MatrixXd& matrix) {
  for (int i = 0; i < size_; ++i) {
    order_[i] = i;
    diagonal_magnitudes_[i] = std::abs(matrix(i, i));
  }
  // Eigen::LDLT's choice: the largest original diagonal magnitude among
  // the rows left, the first in the current order on ties, swapped into
  // place. The largest value is found first, in four lanes, then its first
  // position: a search for the position itself would chain every
  // comparison on the one before.
  double* magnitudes = diagonal_magnitudes_.data();
  for (int k = 0; k < size_; ++k) {
    double lanes[4] = {magnitudes[k], magnitudes[k], magnitudes[k],
                       magnitudes[k]};
    int i = k + 1;
    for (; i + 4 <= size_; i += 4) {
      for (int lane = 0; lane < 4; ++lane) {
        lanes[lane] = magnitudes[i + lane] > lanes[lane] ? magnitudes[i + lane]
                                                         : lanes[lane];
      }
    }
    for (; i < size_; ++i) {
      lanes[0] = magnitudes[i] > lanes[0] ? magnitudes[i] : lanes[0];
    }
    const double largest =
        std::max(std::max(lanes[0], lanes[1]), std::max(lanes[2], lanes[3]));
    int biggest = k;
    while (biggest + 1 < size_ && magnitudes[biggest] != largest) ++biggest;
    std::swap(magnitudes[k], magnitudes[biggest]);
    std::swap(order_[k], order_[biggest]);
  }
}

bool DenseLdlt::FactorPanelColumn(int panel_begin, int k) {
  double* column = factor_.data() + static_cast<Eigen::Index>(k) * size_;
  for (int j = panel_begin; j < k; ++j) {
    const double* earlier =
        factor_.data() + static_cast<Eigen::Index>(j) * size_;
    const double weight = earlier[j] * earlier[k];
    for (int i = k; i < size_; ++i) column[i] -= earlier[i] * weight;
  }
  const double pivot = column[k];
  if (pivot != 0.0) {
    // By the reciprocal: a division per entry would cost more than the
    // column's share of the updates.
    const double inverse = 1.0 / pivot;
    for (int i = k + 1; i < size_; ++i) column[i] *= inverse;
    return true;
  }
  for (int i = k + 1; i < size_; ++i) {
    if (column[i] != 0.0) return false;
  }
  return true;
}

void DenseLdlt::UpdateTrailingColumns(int panel_begin, int panel_end) {
  switch (panel_end - panel_begin) {
    case 4:
      UpdateTrailing<4>(&factor_, panel_begin, panel_end);
      break;
    case 3:
      UpdateTrailing<3>(&factor_, panel_begin, panel_end);
      break;
    case 2:
      UpdateTrailing<2>(&factor_, panel_begin, panel_end);
      break;
    default:
      UpdateTrailing<1>(&factor_, panel_begin, panel_end);
      break;
  }
}

bool DenseLdlt::Factorize(const Eigen::MatrixXd& matrix) {
  ChoosePivotOrder(matrix);
  // The permuted lower triangle, from A's lower triangle.
  for (int j = 0; j < size_; ++j) {
    const int column = order_[j];
    for (int i = j; i < size_; ++i) {
      const int row = order_[i];
      factor_(i, j) = row >= column ? matrix(row, column) : matrix(column, row);
    }
  }
  for (int panel_begin = 0; panel_begin < size_; panel_begin += kPanelWidth) {
    const int panel_end = std::min(panel_begin + kPanelWidth, size_);
    for (int k = panel_begin; k < panel_end; ++k) {
      if (!FactorPanelColumn(panel_begin, k)) return false;
    }
    UpdateTrailingColumns(panel_begin, panel_end);
  }
  for (int k = 0; k < size_; ++k) pivots_[order_[k]] = factor_(k, k);
  return true;
}

void DenseLdlt::SolveInPlace(Eigen::VectorXd* b) const {
  double* z = permuted_.data();
  for (int k = 0; k < size_; ++k) z[k] = (*b)[order_[k]];
  // L y = P b, column by column.
  for (int k = 0; k < size_; ++k) {
    const double* column =
        factor_.data() + static_cast<Eigen::Index>(k) * size_;
    const double value = z[k];
    for (int i = k + 1; i < size_; ++i) z[i] -= column[i] * value;
  }
  for (int k = 0; k < size_; ++k) {
    const double pivot = factor_(k, k);
    z[k] = std::abs(pivot) > std::numeric_limits<double>::min() ? z[k] / pivot
                                                                : 0.0;
  }
  // Lᵀ x = D⁻¹ y, row by row of Lᵀ (column by column of L).
  for (int k = size_ - 1; k >= 0; --k) {
    const double* column =
        factor_.data() + static_cast<Eigen::Index>(k) * size_;
    // In four lanes, so that the additions do not chain on each other.
    double sums[4] = {0.0, 0.0, 0.0, 0.0};
    int i = k + 1;
    for (; i + 4 <= size_; i += 4) {
      for (int lane = 0; lane < 4; ++lane) {
        sums[lane] += column[i + lane] * z[i + lane];
      }
    }
    for (; i < size_; ++i) sums[0] += column[i] * z[i];
    z[k] -= (sums[0] + sums[1]) + (sums[2] + sums[3]);
  }
  for (int k = 0; k < size_; ++k) (*b)[order_[k]] = z[k];
}

}  // namespace proxnlp::internal
