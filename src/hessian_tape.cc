// The recording and the sweeps of HessianTape (include/proxnlp/internal/
// taped_scalar.h).
//
// For a tape of nodes v_i = φ_i(v_p0, v_p1) and f = Σ_k w_k v_out(k), the
// weighted Hessian's columns along directions e_j (j in a group of
// kDirections) come from
//   1. the adjoints v̄_i = ∂f/∂v_i, one reverse sweep, the same for every
//      group: v̄_p += v̄_i ∂φ_i/∂v_p;
//   2. per group, the tangents v̇_i = dv_i/dx · E (E the group's directions),
//      a forward sweep: v̇_i = Σ_p ∂φ_i/∂v_p v̇_p;
//   3. per group, the tangents of the adjoints, a reverse sweep:
//      (v̄_p)˙ += (v̄_i)˙ ∂φ_i/∂v_p + v̄_i Σ_q ∂²φ_i/∂v_p∂v_q v̇_q,
// after which (x̄_i)˙ = (∇²f E)_i for every input x_i (Griewank and Walther,
// "Evaluating Derivatives", §5.4, second-order adjoints).

#include <algorithm>
#include <cmath>

#include "proxnlp/internal/taped_scalar.h"

namespace proxnlp::internal {
namespace {

thread_local HessianTape* active_tape = nullptr;

constexpr int kDirections = HessianTape::kDirections;

// out += c t over a group of directions. Where c is not finite only the
// directions with t ≠ 0 receive it: a partial derivative that does not exist
// (pow's exponent at a negative base, −∞ at pow(0, 1)) makes only the
// derivatives along directions that use it undefined, as in SecondOrderJet.
inline void AddScaled(double c, const double* t, bool finite, double* out) {
  if (finite) {
    for (int s = 0; s < kDirections; ++s) out[s] += c * t[s];
  } else {
    for (int s = 0; s < kDirections; ++s) {
      if (t[s] != 0.0) out[s] += c * t[s];
    }
  }
}

}  // namespace

HessianTape::HessianTape() = default;
HessianTape::~HessianTape() = default;

HessianTape::Recording::Recording(HessianTape* tape) : previous_(active_tape) {
  active_tape = tape;
}

HessianTape::Recording::~Recording() { active_tape = previous_; }

TapedScalar HessianTape::AddInput(double value) {
  nodes_.push_back({{-1, -1}, {0.0, 0.0}, {0.0, 0.0, 0.0}, true});
  ++num_inputs_;
  return TapedScalar(value, static_cast<int>(nodes_.size()) - 1);
}

TapedScalar HessianTape::Append(int p0, int p1, double value, double d0,
                                double d1, double d00, double d01, double d11) {
  HessianTape* tape = active_tape;
  if (tape == nullptr) return TapedScalar(value);
  const bool finite = std::isfinite(d0) && std::isfinite(d1) &&
                      std::isfinite(d00) && std::isfinite(d01) &&
                      std::isfinite(d11);
  tape->nodes_.push_back({{p0, p1}, {d0, d1}, {d00, d01, d11}, finite});
  return TapedScalar(value, static_cast<int>(tape->nodes_.size()) - 1);
}

bool HessianTape::WeightedHessian(const TapedScalar* outputs,
                                  const double* weights, int num_outputs,
                                  double* hessian) const {
  const int n = num_inputs_;
  const int m = static_cast<int>(nodes_.size());
  std::fill(hessian, hessian + n * n, 0.0);

  // 1. Adjoints.
  std::vector<double> adjoint(m, 0.0);
  bool any = false;
  for (int k = 0; k < num_outputs; ++k) {
    const int node = outputs[k].index;
    if (node < 0 || node >= m || weights[k] == 0.0) continue;
    adjoint[node] += weights[k];
    any = true;
  }
  if (!any) return true;
  for (int i = m - 1; i >= n; --i) {
    const double a = adjoint[i];
    if (a == 0.0) continue;
    const Node& node = nodes_[i];
    adjoint[node.parent[0]] += a * node.d[0];
    if (node.parent[1] >= 0) adjoint[node.parent[1]] += a * node.d[1];
  }

  std::vector<double> tangent(static_cast<size_t>(m) * kDirections);
  std::vector<double> adjoint_tangent(static_cast<size_t>(m) * kDirections);
  for (int first = 0; first < n; first += kDirections) {
    const int width = std::min(kDirections, n - first);
    // 2. Tangents along e_first, ..., e_{first + width − 1}.
    std::fill(tangent.begin(), tangent.begin() + n * kDirections, 0.0);
    for (int s = 0; s < width; ++s) tangent[(first + s) * kDirections + s] = 1;
    for (int i = n; i < m; ++i) {
      const Node& node = nodes_[i];
      double* t = tangent.data() + static_cast<size_t>(i) * kDirections;
      std::fill(t, t + kDirections, 0.0);
      for (int p = 0; p < 2 && node.parent[p] >= 0; ++p) {
        AddScaled(
            node.d[p],
            tangent.data() + static_cast<size_t>(node.parent[p]) * kDirections,
            node.finite, t);
      }
    }
    // 3. Tangents of the adjoints.
    std::fill(adjoint_tangent.begin(), adjoint_tangent.end(), 0.0);
    for (int i = m - 1; i >= n; --i) {
      const Node& node = nodes_[i];
      const double a = adjoint[i];
      const double* at =
          adjoint_tangent.data() + static_cast<size_t>(i) * kDirections;
      const int p0 = node.parent[0];
      const int p1 = node.parent[1];
      const double* t0 = tangent.data() + static_cast<size_t>(p0) * kDirections;
      const double* t1 =
          p1 >= 0 ? tangent.data() + static_cast<size_t>(p1) * kDirections
                  : nullptr;
      double* at0 =
          adjoint_tangent.data() + static_cast<size_t>(p0) * kDirections;
      AddScaled(node.d[0], at, node.finite, at0);
      if (a != 0.0) {
        AddScaled(a * node.dd[0], t0, node.finite, at0);
        if (t1 != nullptr) AddScaled(a * node.dd[1], t1, node.finite, at0);
      }
      if (p1 < 0) continue;
      double* at1 =
          adjoint_tangent.data() + static_cast<size_t>(p1) * kDirections;
      AddScaled(node.d[1], at, node.finite, at1);
      if (a != 0.0) {
        AddScaled(a * node.dd[1], t0, node.finite, at1);
        AddScaled(a * node.dd[2], t1, node.finite, at1);
      }
    }
    for (int i = 0; i < n; ++i) {
      for (int s = 0; s < width; ++s) {
        hessian[i * n + first + s] =
            adjoint_tangent[static_cast<size_t>(i) * kDirections + s];
      }
    }
  }

  // Symmetric in exact arithmetic; make it so in floating point.
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      const double h = 0.5 * (hessian[i * n + j] + hessian[j * n + i]);
      if (!std::isfinite(h)) return false;
      hessian[i * n + j] = h;
      hessian[j * n + i] = h;
    }
  }
  return true;
}

}  // namespace proxnlp::internal
