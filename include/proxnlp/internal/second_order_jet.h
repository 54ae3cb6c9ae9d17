// proxnlp: a scalar type carrying a value, its gradient and its Hessian, for
// exact second-order forward-mode automatic differentiation.
//
// SecondOrderJet<N> is the T that AutoDiffFunction passes to a functor written
// for Ceres when it evaluates Hessians. It is not a nested
// ceres::Jet<ceres::Jet<double, N>, N> because Ceres functors rely on things
// nested Jets do not offer: implicit construction from double (T(1.0), "x = 0",
// 2.0 * x), comparison with double (x < 0.5), and a single overload set of math
// functions that ceres/rotation.h and Eigen find by argument-dependent lookup.
// It is also cheaper: the Hessian is stored once, as a packed upper triangle
// (N(N+1)/2 numbers instead of N² for the nested type), in fixed-size arrays,
// so every operation is a few short loops the compiler can vectorise.
//
// Every function ceres::Jet supports is supported here, with the same
// conventions for non-smooth points (abs, floor, copysign, fmax, pow at 0).
// Comparisons and classification (isfinite, fpclassify, ...) look at the value
// only, as for ceres::Jet. The math functions live in namespace
// proxnlp::internal (found by argument-dependent lookup) and are also declared
// in namespace ceres (second_order_scalars.h), so that functors calling them
// qualified (ceres::sqrt(x)) compile unchanged. The derivatives of the
// elementary functions are the tables of scalar_math.h, shared with
// TapedScalar.

#ifndef PROXNLP_INTERNAL_SECOND_ORDER_JET_H_
#define PROXNLP_INTERNAL_SECOND_ORDER_JET_H_

#include <cmath>
#include <iosfwd>
#include <limits>
#include <ostream>

#include "Eigen/Core"
#include "ceres/jet.h"
#include "proxnlp/internal/scalar_math.h"

namespace proxnlp {
namespace internal {

// A truncated second-order Taylor expansion in N variables:
//   f(x + h) ≈ a + vᵀh + ½ hᵀ H h.
// Plain data (public fields, like ceres::Jet) so that evaluation code can seed
// inputs and read outputs without accessors. A default-constructed or
// double-constructed jet is a constant: gradient and Hessian are zero.
template <int N>
struct SecondOrderJet {
  static_assert(N > 0, "SecondOrderJet needs at least one variable.");

  // Number of stored Hessian entries: the upper triangle, row by row.
  static constexpr int kHessianSize = N * (N + 1) / 2;

  // Tag for the constructor that leaves the fields uninitialised; used by the
  // operations below, which overwrite every field.
  struct Uninitialized {};

  // The constant 0.
  SecondOrderJet() : a(0.0) { SetDerivativesToZero(); }

  // The constant `value`. Implicit, so that functors written for Ceres can
  // write T(1.0), assign doubles to T and mix T and double in expressions.
  SecondOrderJet(double value) : a(value) {  // NOLINT(runtime/explicit)
    SetDerivativesToZero();
  }

  // The k-th independent variable, at `value`: gradient e_k, Hessian zero.
  SecondOrderJet(double value, int k) : a(value) {
    SetDerivativesToZero();
    v[k] = 1.0;
  }

  // Leaves every field uninitialised.
  explicit SecondOrderJet(Uninitialized) {}

  // Position of H(i, j), i <= j, in h.
  static constexpr int HessianIndex(int i, int j) {
    return i * (2 * N - i + 1) / 2 + (j - i);
  }

  // H(i, j) for any i, j (H is symmetric).
  double hessian(int i, int j) const {
    return i <= j ? h[HessianIndex(i, j)] : h[HessianIndex(j, i)];
  }

  // Compound assignments, with jets or doubles, as ceres::Jet offers them.
  SecondOrderJet& operator+=(const SecondOrderJet& g) {
    a += g.a;
    for (int i = 0; i < N; ++i) v[i] += g.v[i];
    for (int k = 0; k < kHessianSize; ++k) h[k] += g.h[k];
    return *this;
  }
  SecondOrderJet& operator-=(const SecondOrderJet& g) {
    a -= g.a;
    for (int i = 0; i < N; ++i) v[i] -= g.v[i];
    for (int k = 0; k < kHessianSize; ++k) h[k] -= g.h[k];
    return *this;
  }
  SecondOrderJet& operator*=(const SecondOrderJet& g) {
    return *this = *this * g;
  }
  SecondOrderJet& operator/=(const SecondOrderJet& g) {
    return *this = *this / g;
  }
  SecondOrderJet& operator+=(double s) {
    a += s;
    return *this;
  }
  SecondOrderJet& operator-=(double s) {
    a -= s;
    return *this;
  }
  SecondOrderJet& operator*=(double s) {
    Scale(s);
    return *this;
  }
  SecondOrderJet& operator/=(double s) {
    Scale(1.0 / s);
    return *this;
  }

  // Multiplies value and all derivatives by s.
  void Scale(double s) {
    a *= s;
    for (int i = 0; i < N; ++i) v[i] *= s;
    for (int k = 0; k < kHessianSize; ++k) h[k] *= s;
  }

  // The value f(x).
  double a;
  // The gradient ∇f(x).
  double v[N];
  // The upper triangle of ∇²f(x), row by row: H(0,0..N-1), H(1,1..N-1), ...
  double h[kHessianSize];

 private:
  void SetDerivativesToZero() {
    for (int i = 0; i < N; ++i) v[i] = 0.0;
    for (int k = 0; k < kHessianSize; ++k) h[k] = 0.0;
  }
};

// ---------------------------------------------------------------------------
// Chain rules. Every smooth operation is one of these two, with its partial
// derivatives computed on doubles.

// φ(f) given φ(f.a) = value, φ'(f.a) = d1, φ''(f.a) = d2:
//   ∇φ = d1 ∇f,  ∇²φ = d1 ∇²f + d2 ∇f ∇fᵀ.
template <int N>
inline SecondOrderJet<N> ChainRule(const SecondOrderJet<N>& f, double value,
                                   double d1, double d2) {
  SecondOrderJet<N> r{typename SecondOrderJet<N>::Uninitialized()};
  r.a = value;
  for (int i = 0; i < N; ++i) r.v[i] = d1 * f.v[i];
  int k = 0;
  for (int i = 0; i < N; ++i) {
    const double t = d2 * f.v[i];
    for (int j = i; j < N; ++j, ++k) r.h[k] = d1 * f.h[k] + t * f.v[j];
  }
  return r;
}

// φ(f, g) given its value, gradient (dx, dy) and Hessian
// [[dxx, dxy], [dxy, dyy]] at (f.a, g.a):
//   ∇φ = dx ∇f + dy ∇g,
//   ∇²φ = dx ∇²f + dy ∇²g + dxx ∇f∇fᵀ + dxy (∇f∇gᵀ + ∇g∇fᵀ) + dyy ∇g∇gᵀ.
template <int N>
inline SecondOrderJet<N> ChainRule(const SecondOrderJet<N>& f,
                                   const SecondOrderJet<N>& g, double value,
                                   double dx, double dy, double dxx, double dxy,
                                   double dyy) {
  SecondOrderJet<N> r{typename SecondOrderJet<N>::Uninitialized()};
  r.a = value;
  for (int i = 0; i < N; ++i) r.v[i] = dx * f.v[i] + dy * g.v[i];
  int k = 0;
  for (int i = 0; i < N; ++i) {
    // Row i of the outer-product terms is p ∇fᵀ + q ∇gᵀ.
    const double p = dxx * f.v[i] + dxy * g.v[i];
    const double q = dxy * f.v[i] + dyy * g.v[i];
    for (int j = i; j < N; ++j, ++k) {
      r.h[k] = dx * f.h[k] + dy * g.h[k] + p * f.v[j] + q * g.v[j];
    }
  }
  return r;
}

// The same with the partial derivatives from the tables of scalar_math.h.
template <int N>
inline SecondOrderJet<N> ChainRule(const SecondOrderJet<N>& f,
                                   const UnaryDerivatives& d) {
  return ChainRule(f, d.value, d.d1, d.d2);
}

template <int N>
inline SecondOrderJet<N> ChainRule(const SecondOrderJet<N>& f,
                                   const SecondOrderJet<N>& g,
                                   const BinaryDerivatives& d) {
  return ChainRule(f, g, d.value, d.dx, d.dy, d.dxx, d.dxy, d.dyy);
}

// ---------------------------------------------------------------------------
// Arithmetic: jet with jet, and jet with double on either side (the double is
// a constant, so those overloads skip the Hessian update).

template <int N>
inline const SecondOrderJet<N>& operator+(const SecondOrderJet<N>& f) {
  return f;
}

template <int N>
inline SecondOrderJet<N> operator-(const SecondOrderJet<N>& f) {
  SecondOrderJet<N> r{typename SecondOrderJet<N>::Uninitialized()};
  r.a = -f.a;
  for (int i = 0; i < N; ++i) r.v[i] = -f.v[i];
  for (int k = 0; k < SecondOrderJet<N>::kHessianSize; ++k) r.h[k] = -f.h[k];
  return r;
}

template <int N>
inline SecondOrderJet<N> operator+(const SecondOrderJet<N>& f,
                                   const SecondOrderJet<N>& g) {
  SecondOrderJet<N> r{typename SecondOrderJet<N>::Uninitialized()};
  r.a = f.a + g.a;
  for (int i = 0; i < N; ++i) r.v[i] = f.v[i] + g.v[i];
  for (int k = 0; k < SecondOrderJet<N>::kHessianSize; ++k) {
    r.h[k] = f.h[k] + g.h[k];
  }
  return r;
}

template <int N>
inline SecondOrderJet<N> operator-(const SecondOrderJet<N>& f,
                                   const SecondOrderJet<N>& g) {
  SecondOrderJet<N> r{typename SecondOrderJet<N>::Uninitialized()};
  r.a = f.a - g.a;
  for (int i = 0; i < N; ++i) r.v[i] = f.v[i] - g.v[i];
  for (int k = 0; k < SecondOrderJet<N>::kHessianSize; ++k) {
    r.h[k] = f.h[k] - g.h[k];
  }
  return r;
}

template <int N>
inline SecondOrderJet<N> operator*(const SecondOrderJet<N>& f,
                                   const SecondOrderJet<N>& g) {
  SecondOrderJet<N> r{typename SecondOrderJet<N>::Uninitialized()};
  r.a = f.a * g.a;
  for (int i = 0; i < N; ++i) r.v[i] = g.a * f.v[i] + f.a * g.v[i];
  int k = 0;
  for (int i = 0; i < N; ++i) {
    const double fi = f.v[i];
    const double gi = g.v[i];
    for (int j = i; j < N; ++j, ++k) {
      r.h[k] = g.a * f.h[k] + f.a * g.h[k] + gi * f.v[j] + fi * g.v[j];
    }
  }
  return r;
}

// From f = r g: ∇r = (∇f − r ∇g) / g and
// ∇²r = (∇²f − r ∇²g − ∇r∇gᵀ − ∇g∇rᵀ) / g, which reuses ∇r.
template <int N>
inline SecondOrderJet<N> operator/(const SecondOrderJet<N>& f,
                                   const SecondOrderJet<N>& g) {
  SecondOrderJet<N> r{typename SecondOrderJet<N>::Uninitialized()};
  const double inverse = 1.0 / g.a;
  r.a = f.a / g.a;
  for (int i = 0; i < N; ++i) r.v[i] = (f.v[i] - r.a * g.v[i]) * inverse;
  int k = 0;
  for (int i = 0; i < N; ++i) {
    const double ri = r.v[i];
    const double gi = g.v[i];
    for (int j = i; j < N; ++j, ++k) {
      r.h[k] = (f.h[k] - r.a * g.h[k] - ri * g.v[j] - gi * r.v[j]) * inverse;
    }
  }
  return r;
}

template <int N>
inline SecondOrderJet<N> operator+(const SecondOrderJet<N>& f, double s) {
  SecondOrderJet<N> r = f;
  r.a += s;
  return r;
}

template <int N>
inline SecondOrderJet<N> operator+(double s, const SecondOrderJet<N>& f) {
  return f + s;
}

template <int N>
inline SecondOrderJet<N> operator-(const SecondOrderJet<N>& f, double s) {
  SecondOrderJet<N> r = f;
  r.a -= s;
  return r;
}

template <int N>
inline SecondOrderJet<N> operator-(double s, const SecondOrderJet<N>& f) {
  SecondOrderJet<N> r = -f;
  r.a += s;
  return r;
}

template <int N>
inline SecondOrderJet<N> operator*(const SecondOrderJet<N>& f, double s) {
  SecondOrderJet<N> r = f;
  r.Scale(s);
  return r;
}

template <int N>
inline SecondOrderJet<N> operator*(double s, const SecondOrderJet<N>& f) {
  return f * s;
}

template <int N>
inline SecondOrderJet<N> operator/(const SecondOrderJet<N>& f, double s) {
  SecondOrderJet<N> r = f;
  r.Scale(1.0 / s);
  return r;
}

// s / g: the quotient rule with ∇f = 0, ∇²f = 0.
template <int N>
inline SecondOrderJet<N> operator/(double s, const SecondOrderJet<N>& g) {
  return ChainRule(g, ReciprocalDerivatives(s, g.a));
}

// Comparisons, classification and ordering (on values, as for ceres::Jet)
// are the templates of scalar_math.h.
template <int N>
struct IsSecondOrderScalar<SecondOrderJet<N>> : std::true_type {};

// ---------------------------------------------------------------------------
// Elementary functions of one argument.

#define PROXNLP_INTERNAL_SECOND_ORDER_JET_UNARY(name, Name)   \
  template <int N>                                            \
  inline SecondOrderJet<N> name(const SecondOrderJet<N>& f) { \
    return ChainRule(f, Name##Derivatives(f.a));              \
  }
PROXNLP_INTERNAL_SMOOTH_UNARY_FUNCTIONS(PROXNLP_INTERNAL_SECOND_ORDER_JET_UNARY)
#undef PROXNLP_INTERNAL_SECOND_ORDER_JET_UNARY

// sgn(x) x; the sign of zero decides at x = ±0, as in ceres::Jet.
template <int N>
inline SecondOrderJet<N> abs(const SecondOrderJet<N>& f) {
  SecondOrderJet<N> r = f;
  r.Scale(std::copysign(1.0, f.a));
  return r;
}

template <int N>
inline SecondOrderJet<N> fabs(const SecondOrderJet<N>& f) {
  return abs(f);
}

// Piecewise constant: zero derivatives, which give a solver no information.
template <int N>
inline SecondOrderJet<N> floor(const SecondOrderJet<N>& f) {
  return SecondOrderJet<N>(std::floor(f.a));
}

template <int N>
inline SecondOrderJet<N> ceil(const SecondOrderJet<N>& f) {
  return SecondOrderJet<N>(std::ceil(f.a));
}

// Bessel functions of the first kind (derivatives in scalar_math.h).
template <int N>
inline SecondOrderJet<N> BesselJn(int n, const SecondOrderJet<N>& f) {
  return ChainRule(f, BesselJnDerivatives(n, f.a));
}

template <int N>
inline SecondOrderJet<N> BesselJ0(const SecondOrderJet<N>& f) {
  return BesselJn(0, f);
}

template <int N>
inline SecondOrderJet<N> BesselJ1(const SecondOrderJet<N>& f) {
  return BesselJn(1, f);
}

// ---------------------------------------------------------------------------
// Elementary functions of two or three arguments.

template <int N>
inline SecondOrderJet<N> atan2(const SecondOrderJet<N>& y,
                               const SecondOrderJet<N>& x) {
  return ChainRule(y, x, Atan2Derivatives(y.a, x.a));
}

// Non-smooth at x = y = 0, where the derivatives are not finite.
template <int N>
inline SecondOrderJet<N> hypot(const SecondOrderJet<N>& x,
                               const SecondOrderJet<N>& y) {
  return ChainRule(x, y, HypotDerivatives(x.a, y.a));
}

template <int N>
inline SecondOrderJet<N> hypot(const SecondOrderJet<N>& x,
                               const SecondOrderJet<N>& y,
                               const SecondOrderJet<N>& z) {
  return ChainRule(x * x + y * y + z * z, Hypot3Derivatives(x.a, y.a, z.a));
}

// x y + z. The value is rounded once, like std::fma.
template <int N>
inline SecondOrderJet<N> fma(const SecondOrderJet<N>& x,
                             const SecondOrderJet<N>& y,
                             const SecondOrderJet<N>& z) {
  SecondOrderJet<N> r = x * y + z;
  r.a = std::fma(x.a, y.a, z.a);
  return r;
}

// a + t (b − a), extrapolating outside [0, 1].
template <int N>
inline SecondOrderJet<N> lerp(const SecondOrderJet<N>& a,
                              const SecondOrderJet<N>& b,
                              const SecondOrderJet<N>& t) {
  return a + t * (b - a);
}

// (a + b) / 2.
template <int N>
inline SecondOrderJet<N> midpoint(const SecondOrderJet<N>& a,
                                  const SecondOrderJet<N>& b) {
  return 0.5 * (a + b);
}

// The larger argument; NaN is treated as missing data, as in std::fmax.
template <int N>
inline SecondOrderJet<N> fmax(const SecondOrderJet<N>& f,
                              const SecondOrderJet<N>& g) {
  return (std::isnan(g.a) || f.a > g.a) ? f : g;
}

// The smaller argument; NaN is treated as missing data, as in std::fmin.
template <int N>
inline SecondOrderJet<N> fmin(const SecondOrderJet<N>& f,
                              const SecondOrderJet<N>& g) {
  return (std::isnan(f.a) || g.a < f.a) ? g : f;
}

// f − g if f > g, else 0; NaN if either is NaN.
template <int N>
inline SecondOrderJet<N> fdim(const SecondOrderJet<N>& f,
                              const SecondOrderJet<N>& g) {
  if (std::isnan(f.a) || std::isnan(g.a)) {
    return SecondOrderJet<N>(std::numeric_limits<double>::quiet_NaN());
  }
  return f.a > g.a ? f - g : SecondOrderJet<N>();
}

// sgn(g) |f|. Its derivative in g is a Dirac delta at g = 0; there, as in
// ceres::Jet, all derivatives are NaN.
template <int N>
inline SecondOrderJet<N> copysign(const SecondOrderJet<N>& f,
                                  const SecondOrderJet<N>& g) {
  SecondOrderJet<N> r = f;
  r.Scale(std::copysign(1.0, f.a) * std::copysign(1.0, g.a));
  if (std::fpclassify(g.a) == FP_ZERO) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < N; ++i) r.v[i] = nan;
    for (int k = 0; k < SecondOrderJet<N>::kHessianSize; ++k) r.h[k] = nan;
  }
  return r;
}

template <int N>
inline SecondOrderJet<N> copysign(const SecondOrderJet<N>& f, double g) {
  SecondOrderJet<N> r = f;
  r.Scale(std::copysign(1.0, f.a) * std::copysign(1.0, g));
  return r;
}

template <int N>
inline SecondOrderJet<N> copysign(double f, const SecondOrderJet<N>& g) {
  return copysign(SecondOrderJet<N>(f), g);
}

// Sets to NaN the derivatives that depend on the derivatives of `exponent`:
// used where x^y is defined at y but not in any neighbourhood of it (x < 0,
// integer y), so only derivatives along directions that keep y fixed exist.
template <int N>
inline void SetExponentDerivativesToNaN(const SecondOrderJet<N>& exponent,
                                        SecondOrderJet<N>* r) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int k = 0;
  for (int i = 0; i < N; ++i) {
    if (exponent.v[i] != 0.0) r->v[i] = nan;
    for (int j = i; j < N; ++j, ++k) {
      if (exponent.h[k] != 0.0 || exponent.v[i] != 0.0 ||
          exponent.v[j] != 0.0) {
        r->h[k] = nan;
      }
    }
  }
}

// f^g for a constant exponent g.
template <int N>
inline SecondOrderJet<N> pow(const SecondOrderJet<N>& f, double g) {
  return ChainRule(f, PowConstantExponentDerivatives(f.a, g));
}

// f^g for a constant base f: d/dg = log(f) f^g, d²/dg² = log(f)² f^g.
// At f = 0 with g > 0 the function is 0 around g, so all derivatives are 0.
// For f < 0 and integer g only the value exists.
template <int N>
inline SecondOrderJet<N> pow(double f, const SecondOrderJet<N>& g) {
  if (std::fpclassify(f) == FP_ZERO && g.a > 0.0) {
    return SecondOrderJet<N>(0.0);
  }
  if (f < 0.0 && g.a == std::floor(g.a)) {
    SecondOrderJet<N> r(std::pow(f, g.a));
    SetExponentDerivativesToNaN(g, &r);
    return r;
  }
  return ChainRule(g, PowConstantBaseDerivatives(f, g.a));
}

// f^g for f and g both varying. The special cases follow ceres::Jet:
// f = 0 and g ≥ 1 (f^g is differentiable in f, its derivatives in g vanish),
// f < 0 and integer g (only derivatives with g fixed exist), and otherwise
// the general formulas, which give non-finite derivatives where f^g is not
// differentiable (f = 0 with g < 1, f < 0 with non-integer g).
template <int N>
inline SecondOrderJet<N> pow(const SecondOrderJet<N>& f,
                             const SecondOrderJet<N>& g) {
  if (std::fpclassify(f.a) == FP_ZERO && g.a >= 1.0) {
    // ∂/∂g f^g = f^g log f → 0 and ∂²/∂f∂g = f^(g−1) (1 + g log f) → 0 for
    // g > 1; at g = 1 the mixed derivative is 1 + log f → −∞.
    const double dxx =
        g.a == 1.0 ? 0.0 : g.a * (g.a - 1.0) * std::pow(f.a, g.a - 2.0);
    const double dxy =
        g.a == 1.0 ? -std::numeric_limits<double>::infinity() : 0.0;
    const double dx = g.a == 1.0 ? 1.0 : 0.0;
    SecondOrderJet<N> r = ChainRule(f, g.a == 1.0 ? f.a : 0.0, dx, dxx);
    if (g.a == 1.0) {
      // Only where both f and g vary does the mixed term contribute.
      int k = 0;
      for (int i = 0; i < N; ++i) {
        for (int j = i; j < N; ++j, ++k) {
          const double mixed = f.v[i] * g.v[j] + g.v[i] * f.v[j];
          if (mixed != 0.0) r.h[k] += dxy * mixed;
        }
      }
    }
    return r;
  }
  if (f.a < 0.0 && g.a == std::floor(g.a)) {
    SecondOrderJet<N> r = pow(f, g.a);
    SetExponentDerivativesToNaN(g, &r);
    return r;
  }
  return ChainRule(f, g, PowDerivatives(f.a, g.a));
}

// Prints "[value ; gradient ; packed upper-triangular Hessian]".
template <int N>
inline std::ostream& operator<<(std::ostream& s, const SecondOrderJet<N>& f) {
  s << "[" << f.a << " ; ";
  for (int i = 0; i < N; ++i) s << (i ? ", " : "") << f.v[i];
  s << " ; ";
  for (int k = 0; k < SecondOrderJet<N>::kHessianSize; ++k) {
    s << (k ? ", " : "") << f.h[k];
  }
  return s << "]";
}

}  // namespace internal
}  // namespace proxnlp

namespace std {

// Limits of the value, as constant jets, as for ceres::Jet.
template <int N>
struct numeric_limits<proxnlp::internal::SecondOrderJet<N>>
    : proxnlp::internal::SecondOrderScalarLimits<
          proxnlp::internal::SecondOrderJet<N>> {};

}  // namespace std

namespace Eigen {

// Lets SecondOrderJet be the scalar of Eigen matrices (a product updates
// value, gradient and Hessian: MulCost 3).
template <int N>
struct NumTraits<proxnlp::internal::SecondOrderJet<N>>
    : proxnlp::internal::SecondOrderScalarNumTraits<
          proxnlp::internal::SecondOrderJet<N>, 3> {};

// Mixed jet–double matrix expressions (2.0 * q.vec()) use the jet–double
// operators above instead of converting every double to a jet.
template <typename BinaryOp, int N>
struct ScalarBinaryOpTraits<proxnlp::internal::SecondOrderJet<N>, double,
                            BinaryOp> {
  using ReturnType = proxnlp::internal::SecondOrderJet<N>;
};
template <typename BinaryOp, int N>
struct ScalarBinaryOpTraits<double, proxnlp::internal::SecondOrderJet<N>,
                            BinaryOp> {
  using ReturnType = proxnlp::internal::SecondOrderJet<N>;
};

}  // namespace Eigen

#endif  // PROXNLP_INTERNAL_SECOND_ORDER_JET_H_
