// Helpers of the tests of second derivatives: parameter blocks as vectors,
// the weighted gradient Σ_k w_k ∇c_k that a ceres::CostFunction's Jacobians
// give, a five-point finite-difference Hessian of it, and the check of a
// SecondOrderFunction's Hessian against that.

#ifndef PROXNLP_TESTS_HESSIAN_TEST_UTILS_H_
#define PROXNLP_TESTS_HESSIAN_TEST_UTILS_H_

#include <algorithm>
#include <cmath>
#include <vector>

#include "ceres/cost_function.h"
#include "gtest/gtest.h"
#include "proxnlp/second_order_function.h"

namespace proxnlp::testing {

using Blocks = std::vector<std::vector<double>>;

inline std::vector<const double*> Pointers(const Blocks& blocks) {
  std::vector<const double*> pointers;
  for (const auto& block : blocks) pointers.push_back(block.data());
  return pointers;
}

inline int TotalSize(const Blocks& blocks) {
  int n = 0;
  for (const auto& block : blocks) n += static_cast<int>(block.size());
  return n;
}

// Σ_k w_k ∇c_k(x), stacked over the parameter blocks, from the Jacobians
// `function` computes.
inline std::vector<double> WeightedGradient(
    const ceres::CostFunction& function, const Blocks& blocks,
    const std::vector<double>& weights) {
  const int m = function.num_residuals();
  std::vector<double> residuals(m);
  std::vector<std::vector<double>> jacobians;
  std::vector<double*> jacobian_pointers;
  for (const auto& block : blocks) {
    jacobians.emplace_back(m * block.size());
  }
  for (auto& jacobian : jacobians) jacobian_pointers.push_back(jacobian.data());
  EXPECT_TRUE(function.Evaluate(Pointers(blocks).data(), residuals.data(),
                                jacobian_pointers.data()));
  std::vector<double> gradient;
  for (size_t b = 0; b < blocks.size(); ++b) {
    const int size = static_cast<int>(blocks[b].size());
    for (int j = 0; j < size; ++j) {
      double sum = 0.0;
      for (int k = 0; k < m; ++k)
        sum += weights[k] * jacobians[b][k * size + j];
      gradient.push_back(sum);
    }
  }
  return gradient;
}

// Blocks with stacked coordinate `index` moved by `step`.
inline Blocks Perturbed(Blocks blocks, int index, double step) {
  for (auto& block : blocks) {
    if (index < static_cast<int>(block.size())) {
      block[index] += step;
      break;
    }
    index -= static_cast<int>(block.size());
  }
  return blocks;
}

// The Hessian of wᵀc by the five-point central difference of the exact
// weighted gradient (error O(h⁴) + O(ε/h), about 1e-11 here).
inline std::vector<double> FivePointHessian(const ceres::CostFunction& function,
                                            const Blocks& blocks,
                                            const std::vector<double>& weights,
                                            double h = 1e-3) {
  const int n = TotalSize(blocks);
  std::vector<double> hessian(n * n);
  for (int j = 0; j < n; ++j) {
    const auto gp1 =
        WeightedGradient(function, Perturbed(blocks, j, h), weights);
    const auto gm1 =
        WeightedGradient(function, Perturbed(blocks, j, -h), weights);
    const auto gp2 =
        WeightedGradient(function, Perturbed(blocks, j, 2 * h), weights);
    const auto gm2 =
        WeightedGradient(function, Perturbed(blocks, j, -2 * h), weights);
    for (int i = 0; i < n; ++i) {
      hessian[i * n + j] =
          (8.0 * (gp1[i] - gm1[i]) - (gp2[i] - gm2[i])) / (12.0 * h);
    }
  }
  return hessian;
}

inline std::vector<double> ExactHessian(const SecondOrderFunction& function,
                                        const Blocks& blocks,
                                        const std::vector<double>& weights) {
  const int n = TotalSize(blocks);
  std::vector<double> hessian(n * n, -12345.0);
  EXPECT_TRUE(function.EvaluateWeightedHessian(Pointers(blocks).data(),
                                               weights.data(), hessian.data()));
  return hessian;
}

// The exact Hessian is symmetric and within `relative_tolerance` (relative
// to its largest entry, or absolute below 1) of the finite-difference one.
template <typename Function>
void ExpectHessianMatchesFiniteDifferences(const Function& function,
                                           const Blocks& blocks,
                                           const std::vector<double>& weights,
                                           double relative_tolerance = 1e-8) {
  const int n = TotalSize(blocks);
  const std::vector<double> exact = ExactHessian(function, blocks, weights);
  const std::vector<double> numeric =
      FivePointHessian(function, blocks, weights);
  double scale = 1.0;
  for (double entry : exact) scale = std::max(scale, std::abs(entry));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      EXPECT_EQ(exact[i * n + j], exact[j * n + i]) << i << ", " << j;
      EXPECT_NEAR(exact[i * n + j], numeric[i * n + j],
                  relative_tolerance * scale)
          << "H(" << i << ", " << j << ")";
    }
  }
}

}  // namespace proxnlp::testing

#endif  // PROXNLP_TESTS_HESSIAN_TEST_UTILS_H_
