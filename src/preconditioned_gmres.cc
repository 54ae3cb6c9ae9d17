#include "preconditioned_gmres.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace proxnlp::internal {

using Vector = Eigen::VectorXd;

GmresResult SolveWithPreconditionedGmres(
    const std::function<void(const Vector&, Vector*)>& multiply,
    const std::function<bool(Vector*)>& precondition, const Vector& b,
    int max_iterations, double tolerance, Vector* x) {
  GmresResult result;
  const int size = static_cast<int>(b.size());
  x->setZero(size);
  const double b_norm = b.norm();
  if (b_norm == 0.0) {
    result.converged = true;
    return result;
  }
  const int k_max = std::max(1, max_iterations);
  // Arnoldi basis V (orthonormal vectors, allocated as the iteration
  // needs them: one per iteration, each of b's size), Hessenberg H reduced
  // to upper triangular R by Givens rotations as it grows; g is the rotated
  // right-hand side β e₁, whose last entry is the residual norm.
  std::vector<Vector> basis;
  basis.reserve(k_max + 1);
  Eigen::MatrixXd hessenberg = Eigen::MatrixXd::Zero(k_max + 1, k_max);
  Vector cosines(k_max), sines(k_max);
  Vector g = Vector::Zero(k_max + 1);
  g[0] = b_norm;
  basis.push_back(b / b_norm);
  Vector w, z;
  int k = 0;
  double residual = b_norm;
  while (k < k_max) {
    z = basis[k];
    if (!precondition(&z) || !z.allFinite()) break;
    multiply(z, &w);
    // Modified Gram–Schmidt, twice: the basis must stay orthogonal to
    // rounding for the residual estimate to be trusted.
    for (int pass = 0; pass < 2; ++pass) {
      for (int i = 0; i <= k; ++i) {
        const double h = basis[i].dot(w);
        hessenberg(i, k) += h;
        w -= h * basis[i];
      }
    }
    const double w_norm = w.norm();
    hessenberg(k + 1, k) = w_norm;
    for (int i = 0; i < k; ++i) {
      const double upper = hessenberg(i, k);
      const double lower = hessenberg(i + 1, k);
      hessenberg(i, k) = cosines[i] * upper + sines[i] * lower;
      hessenberg(i + 1, k) = -sines[i] * upper + cosines[i] * lower;
    }
    const double radius = std::hypot(hessenberg(k, k), hessenberg(k + 1, k));
    if (radius == 0.0) break;
    cosines[k] = hessenberg(k, k) / radius;
    sines[k] = hessenberg(k + 1, k) / radius;
    hessenberg(k, k) = radius;
    hessenberg(k + 1, k) = 0.0;
    g[k + 1] = -sines[k] * g[k];
    g[k] = cosines[k] * g[k];
    ++k;
    residual = std::abs(g[k]);
    if (residual <= tolerance * b_norm || w_norm == 0.0) break;
    basis.push_back(w / w_norm);
  }
  result.num_iterations = k;
  if (k == 0) return result;
  const Vector y =
      hessenberg.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(
          g.head(k));
  Vector combination = Vector::Zero(size);
  for (int i = 0; i < k; ++i) combination += y[i] * basis[i];
  if (!precondition(&combination) || !combination.allFinite()) return result;
  *x = combination;
  result.residual_norm = residual;
  result.converged = residual <= tolerance * b_norm;
  return result;
}

}  // namespace proxnlp::internal
