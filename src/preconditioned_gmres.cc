#include "preconditioned_gmres.h"

#include <algorithm>
#include <cmath>

namespace proxnlp::internal {

using Vector = Eigen::VectorXd;

namespace {

// At least `count` Arnoldi vectors of `size` entries; the ones there are
// kept (a change of size recreates them).
void EnsureBasisVectors(int size, int count, GmresWorkspace* ws) {
  if (!ws->basis.empty() && ws->basis.front().size() != size) {
    ws->basis.clear();
  }
  while (static_cast<int>(ws->basis.size()) < count) {
    ws->basis.emplace_back(size);
  }
}

// The Hessenberg matrix, rotations and vectors of up to k_max iterations.
void SizeSmallArrays(int size, int k_max, GmresWorkspace* ws) {
  if (ws->hessenberg.rows() < k_max + 1 || ws->hessenberg.cols() < k_max) {
    ws->hessenberg.resize(k_max + 1, k_max);
    ws->cosines.resize(k_max);
    ws->sines.resize(k_max);
    ws->g.resize(k_max + 1);
    ws->y.resize(k_max);
  }
  ws->w.resize(size);
  ws->z.resize(size);
}

}  // namespace

void ReserveGmres(int size, int max_iterations, GmresWorkspace* workspace) {
  const int k_max = std::max(1, max_iterations);
  EnsureBasisVectors(size, k_max + 1, workspace);
  SizeSmallArrays(size, k_max, workspace);
}

GmresResult SolveWithPreconditionedGmres(
    FunctionRef<void(const Vector&, Vector*)> multiply,
    FunctionRef<bool(Vector*)> precondition, const Vector& b,
    int max_iterations, double tolerance, Vector* x,
    GmresWorkspace* workspace) {
  GmresResult result;
  const int size = static_cast<int>(b.size());
  x->setZero(size);
  const double b_norm = b.norm();
  if (b_norm == 0.0) {
    result.converged = true;
    return result;
  }
  GmresWorkspace local;
  GmresWorkspace& ws = workspace != nullptr ? *workspace : local;
  const int k_max = std::max(1, max_iterations);
  // Arnoldi basis V (orthonormal vectors of b's size, created as the
  // iteration needs them: one per iteration), Hessenberg H reduced to upper
  // triangular R by Givens rotations as it grows; g is the rotated
  // right-hand side β e₁, whose last entry is the residual norm.
  SizeSmallArrays(size, k_max, &ws);
  EnsureBasisVectors(size, 1, &ws);
  auto hessenberg = ws.hessenberg.topLeftCorner(k_max + 1, k_max);
  hessenberg.setZero();
  Vector& cosines = ws.cosines;
  Vector& sines = ws.sines;
  auto g = ws.g.head(k_max + 1);
  g.setZero();
  g[0] = b_norm;
  auto basis = [&ws](int i) -> Vector& { return ws.basis[i]; };
  basis(0) = b / b_norm;
  Vector& w = ws.w;
  Vector& z = ws.z;
  int k = 0;
  double residual = b_norm;
  while (k < k_max) {
    z = basis(k);
    if (!precondition(&z) || !z.allFinite()) break;
    multiply(z, &w);
    // Modified Gram–Schmidt, twice: the basis must stay orthogonal to
    // rounding for the residual estimate to be trusted.
    for (int pass = 0; pass < 2; ++pass) {
      for (int i = 0; i <= k; ++i) {
        const double h = basis(i).dot(w);
        hessenberg(i, k) += h;
        w -= h * basis(i);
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
    EnsureBasisVectors(size, k + 1, &ws);
    basis(k) = w / w_norm;
  }
  result.num_iterations = k;
  if (k == 0) return result;
  auto y = ws.y.head(k);
  y = g.head(k);
  hessenberg.topLeftCorner(k, k).triangularView<Eigen::Upper>().solveInPlace(
      y);
  // The combination V y, built in z.
  z.setZero();
  for (int i = 0; i < k; ++i) z += y[i] * basis(i);
  if (!precondition(&z) || !z.allFinite()) return result;
  *x = z;
  result.residual_norm = residual;
  result.converged = residual <= tolerance * b_norm;
  return result;
}

}  // namespace proxnlp::internal
