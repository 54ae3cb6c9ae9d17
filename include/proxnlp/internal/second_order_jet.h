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
// in namespace ceres, so that functors calling them qualified (ceres::sqrt(x))
// compile unchanged.

#ifndef PROXNLP_INTERNAL_SECOND_ORDER_JET_H_
#define PROXNLP_INTERNAL_SECOND_ORDER_JET_H_

#include <cmath>
#include <iosfwd>
#include <limits>
#include <ostream>

#include "Eigen/Core"
#include "ceres/jet.h"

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
  const double value = s / g.a;
  const double inverse = 1.0 / g.a;
  // d/dg (s/g) = −s/g², d²/dg² = 2s/g³.
  return ChainRule(g, value, -value * inverse, 2.0 * value * inverse * inverse);
}

// ---------------------------------------------------------------------------
// Comparisons: on values, as for ceres::Jet.

#define PROXNLP_SECOND_ORDER_JET_COMPARISON(op)                   \
  template <int N>                                                \
  inline bool operator op(const SecondOrderJet<N>& f,             \
                          const SecondOrderJet<N>& g) {           \
    return f.a op g.a;                                            \
  }                                                               \
  template <int N>                                                \
  inline bool operator op(const SecondOrderJet<N>& f, double s) { \
    return f.a op s;                                              \
  }                                                               \
  template <int N>                                                \
  inline bool operator op(double s, const SecondOrderJet<N>& f) { \
    return s op f.a;                                              \
  }
PROXNLP_SECOND_ORDER_JET_COMPARISON(<)   // NOLINT
PROXNLP_SECOND_ORDER_JET_COMPARISON(<=)  // NOLINT
PROXNLP_SECOND_ORDER_JET_COMPARISON(>)   // NOLINT
PROXNLP_SECOND_ORDER_JET_COMPARISON(>=)  // NOLINT
PROXNLP_SECOND_ORDER_JET_COMPARISON(==)  // NOLINT
PROXNLP_SECOND_ORDER_JET_COMPARISON(!=)  // NOLINT
#undef PROXNLP_SECOND_ORDER_JET_COMPARISON

// Functions of two scalars also accept a double for either argument (taken as
// a constant jet), so that code mixing T and double compiles; ceres::Jet
// offers this only for pow, fmax, fmin and fdim.
#define PROXNLP_SECOND_ORDER_JET_MIXED_BINARY(name)        \
  template <int N>                                         \
  inline auto name(const SecondOrderJet<N>& f, double g) { \
    return name(f, SecondOrderJet<N>(g));                  \
  }                                                        \
  template <int N>                                         \
  inline auto name(double f, const SecondOrderJet<N>& g) { \
    return name(SecondOrderJet<N>(f), g);                  \
  }

// ---------------------------------------------------------------------------
// Classification and ordering functions: on values.

template <int N>
inline bool isfinite(const SecondOrderJet<N>& f) {
  return std::isfinite(f.a);
}
template <int N>
inline bool isinf(const SecondOrderJet<N>& f) {
  return std::isinf(f.a);
}
template <int N>
inline bool isnan(const SecondOrderJet<N>& f) {
  return std::isnan(f.a);
}
template <int N>
inline bool isnormal(const SecondOrderJet<N>& f) {
  return std::isnormal(f.a);
}
template <int N>
inline int fpclassify(const SecondOrderJet<N>& f) {
  return std::fpclassify(f.a);
}
template <int N>
inline bool signbit(const SecondOrderJet<N>& f) {
  return std::signbit(f.a);
}
// The pre-C++11 names Ceres still accepts (deprecated there, not here).
template <int N>
inline bool IsFinite(const SecondOrderJet<N>& f) {
  return std::isfinite(f.a);
}
template <int N>
inline bool IsInfinite(const SecondOrderJet<N>& f) {
  return std::isinf(f.a);
}
template <int N>
inline bool IsNaN(const SecondOrderJet<N>& f) {
  return std::isnan(f.a);
}
template <int N>
inline bool IsNormal(const SecondOrderJet<N>& f) {
  return std::isnormal(f.a);
}

#define PROXNLP_SECOND_ORDER_JET_ORDERING(name)                              \
  template <int N>                                                           \
  inline bool name(const SecondOrderJet<N>& f, const SecondOrderJet<N>& g) { \
    return std::name(f.a, g.a);                                              \
  }                                                                          \
  template <int N>                                                           \
  inline bool name(const SecondOrderJet<N>& f, double g) {                   \
    return std::name(f.a, g);                                                \
  }                                                                          \
  template <int N>                                                           \
  inline bool name(double f, const SecondOrderJet<N>& g) {                   \
    return std::name(f, g.a);                                                \
  }
PROXNLP_SECOND_ORDER_JET_ORDERING(isless)
PROXNLP_SECOND_ORDER_JET_ORDERING(isgreater)
PROXNLP_SECOND_ORDER_JET_ORDERING(islessequal)
PROXNLP_SECOND_ORDER_JET_ORDERING(isgreaterequal)
PROXNLP_SECOND_ORDER_JET_ORDERING(islessgreater)
PROXNLP_SECOND_ORDER_JET_ORDERING(isunordered)
#undef PROXNLP_SECOND_ORDER_JET_ORDERING

// ---------------------------------------------------------------------------
// Elementary functions of one argument.

template <int N>
inline SecondOrderJet<N> sqrt(const SecondOrderJet<N>& f) {
  const double s = std::sqrt(f.a);
  const double d1 = 0.5 / s;
  return ChainRule(f, s, d1, -0.5 * d1 / f.a);
}

template <int N>
inline SecondOrderJet<N> cbrt(const SecondOrderJet<N>& f) {
  const double c = std::cbrt(f.a);
  const double c2 = c * c;
  return ChainRule(f, c, 1.0 / (3.0 * c2), -2.0 / (9.0 * c2 * c2 * c));
}

template <int N>
inline SecondOrderJet<N> exp(const SecondOrderJet<N>& f) {
  const double e = std::exp(f.a);
  return ChainRule(f, e, e, e);
}

template <int N>
inline SecondOrderJet<N> expm1(const SecondOrderJet<N>& f) {
  const double e = std::exp(f.a);
  return ChainRule(f, std::expm1(f.a), e, e);
}

template <int N>
inline SecondOrderJet<N> exp2(const SecondOrderJet<N>& f) {
  const double e = std::exp2(f.a);
  const double ln2 = 0.69314718055994530942;
  return ChainRule(f, e, ln2 * e, ln2 * ln2 * e);
}

template <int N>
inline SecondOrderJet<N> log(const SecondOrderJet<N>& f) {
  const double d1 = 1.0 / f.a;
  return ChainRule(f, std::log(f.a), d1, -d1 * d1);
}

template <int N>
inline SecondOrderJet<N> log10(const SecondOrderJet<N>& f) {
  const double d1 = 1.0 / (f.a * 2.30258509299404568402);
  return ChainRule(f, std::log10(f.a), d1, -d1 / f.a);
}

template <int N>
inline SecondOrderJet<N> log2(const SecondOrderJet<N>& f) {
  const double d1 = 1.0 / (f.a * 0.69314718055994530942);
  return ChainRule(f, std::log2(f.a), d1, -d1 / f.a);
}

template <int N>
inline SecondOrderJet<N> log1p(const SecondOrderJet<N>& f) {
  const double d1 = 1.0 / (1.0 + f.a);
  return ChainRule(f, std::log1p(f.a), d1, -d1 * d1);
}

template <int N>
inline SecondOrderJet<N> sin(const SecondOrderJet<N>& f) {
  const double s = std::sin(f.a);
  return ChainRule(f, s, std::cos(f.a), -s);
}

template <int N>
inline SecondOrderJet<N> cos(const SecondOrderJet<N>& f) {
  const double c = std::cos(f.a);
  return ChainRule(f, c, -std::sin(f.a), -c);
}

template <int N>
inline SecondOrderJet<N> tan(const SecondOrderJet<N>& f) {
  const double t = std::tan(f.a);
  const double d1 = 1.0 + t * t;
  return ChainRule(f, t, d1, 2.0 * t * d1);
}

template <int N>
inline SecondOrderJet<N> asin(const SecondOrderJet<N>& f) {
  const double d1 = 1.0 / std::sqrt(1.0 - f.a * f.a);
  return ChainRule(f, std::asin(f.a), d1, f.a * d1 * d1 * d1);
}

template <int N>
inline SecondOrderJet<N> acos(const SecondOrderJet<N>& f) {
  const double d1 = -1.0 / std::sqrt(1.0 - f.a * f.a);
  return ChainRule(f, std::acos(f.a), d1, f.a * d1 * d1 * d1);
}

template <int N>
inline SecondOrderJet<N> atan(const SecondOrderJet<N>& f) {
  const double d1 = 1.0 / (1.0 + f.a * f.a);
  return ChainRule(f, std::atan(f.a), d1, -2.0 * f.a * d1 * d1);
}

template <int N>
inline SecondOrderJet<N> sinh(const SecondOrderJet<N>& f) {
  const double s = std::sinh(f.a);
  return ChainRule(f, s, std::cosh(f.a), s);
}

template <int N>
inline SecondOrderJet<N> cosh(const SecondOrderJet<N>& f) {
  const double c = std::cosh(f.a);
  return ChainRule(f, c, std::sinh(f.a), c);
}

template <int N>
inline SecondOrderJet<N> tanh(const SecondOrderJet<N>& f) {
  const double t = std::tanh(f.a);
  const double d1 = 1.0 - t * t;
  return ChainRule(f, t, d1, -2.0 * t * d1);
}

template <int N>
inline SecondOrderJet<N> asinh(const SecondOrderJet<N>& f) {
  const double d1 = 1.0 / std::sqrt(1.0 + f.a * f.a);
  return ChainRule(f, std::asinh(f.a), d1, -f.a * d1 * d1 * d1);
}

template <int N>
inline SecondOrderJet<N> acosh(const SecondOrderJet<N>& f) {
  const double d1 = 1.0 / std::sqrt(f.a * f.a - 1.0);
  return ChainRule(f, std::acosh(f.a), d1, -f.a * d1 * d1 * d1);
}

template <int N>
inline SecondOrderJet<N> atanh(const SecondOrderJet<N>& f) {
  const double d1 = 1.0 / (1.0 - f.a * f.a);
  return ChainRule(f, std::atanh(f.a), d1, 2.0 * f.a * d1 * d1);
}

template <int N>
inline SecondOrderJet<N> erf(const SecondOrderJet<N>& f) {
  const double two_over_sqrt_pi = 1.12837916709551257390;
  const double d1 = two_over_sqrt_pi * std::exp(-f.a * f.a);
  return ChainRule(f, std::erf(f.a), d1, -2.0 * f.a * d1);
}

template <int N>
inline SecondOrderJet<N> erfc(const SecondOrderJet<N>& f) {
  const double two_over_sqrt_pi = 1.12837916709551257390;
  const double d1 = -two_over_sqrt_pi * std::exp(-f.a * f.a);
  return ChainRule(f, std::erfc(f.a), d1, -2.0 * f.a * d1);
}

// The square x², as std::norm of a real number (not a Euclidean norm).
template <int N>
inline SecondOrderJet<N> norm(const SecondOrderJet<N>& f) {
  return ChainRule(f, f.a * f.a, 2.0 * f.a, 2.0);
}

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

// Bessel functions of the first kind, with J_{-n} = (−1)ⁿ Jₙ and
// Jₙ' = (J_{n−1} − J_{n+1}) / 2, Jₙ'' = (J_{n−2} − 2Jₙ + J_{n+2}) / 4.
inline double BesselJnAnyOrder(int n, double x) {
  if (n >= 0) return ceres::BesselJn(n, x);
  return (n % 2 == 0) ? ceres::BesselJn(-n, x) : -ceres::BesselJn(-n, x);
}

template <int N>
inline SecondOrderJet<N> BesselJn(int n, const SecondOrderJet<N>& f) {
  const double jn_minus_2 = BesselJnAnyOrder(n - 2, f.a);
  const double jn_minus_1 = BesselJnAnyOrder(n - 1, f.a);
  const double jn_0 = BesselJnAnyOrder(n, f.a);
  const double jn_plus_1 = BesselJnAnyOrder(n + 1, f.a);
  const double jn_plus_2 = BesselJnAnyOrder(n + 2, f.a);
  return ChainRule(f, jn_0, 0.5 * (jn_minus_1 - jn_plus_1),
                   0.25 * (jn_minus_2 - 2.0 * jn_0 + jn_plus_2));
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

// atan2(y, x): with r² = x² + y², ∂/∂y = x/r², ∂/∂x = −y/r²,
// ∂²/∂y² = −2xy/r⁴, ∂²/∂x² = 2xy/r⁴, ∂²/∂y∂x = (y² − x²)/r⁴.
template <int N>
inline SecondOrderJet<N> atan2(const SecondOrderJet<N>& y,
                               const SecondOrderJet<N>& x) {
  const double inverse_r2 = 1.0 / (x.a * x.a + y.a * y.a);
  const double inverse_r4 = inverse_r2 * inverse_r2;
  const double xy = x.a * y.a;
  return ChainRule(y, x, std::atan2(y.a, x.a), x.a * inverse_r2,
                   -y.a * inverse_r2, -2.0 * xy * inverse_r4,
                   (y.a * y.a - x.a * x.a) * inverse_r4, 2.0 * xy * inverse_r4);
}
PROXNLP_SECOND_ORDER_JET_MIXED_BINARY(atan2)

// hypot(x, y) = r: ∂/∂x = x/r, ∂²/∂x² = y²/r³, ∂²/∂x∂y = −xy/r³.
// Non-smooth at x = y = 0, where the derivatives are not finite.
template <int N>
inline SecondOrderJet<N> hypot(const SecondOrderJet<N>& x,
                               const SecondOrderJet<N>& y) {
  const double r = std::hypot(x.a, y.a);
  const double inverse_r = 1.0 / r;
  const double inverse_r3 = inverse_r * inverse_r * inverse_r;
  return ChainRule(x, y, r, x.a * inverse_r, y.a * inverse_r,
                   y.a * y.a * inverse_r3, -x.a * y.a * inverse_r3,
                   x.a * x.a * inverse_r3);
}
PROXNLP_SECOND_ORDER_JET_MIXED_BINARY(hypot)

// hypot(x, y, z) = sqrt(s), s = x² + y² + z², with the value taken from
// std::hypot so that it does not overflow.
template <int N>
inline SecondOrderJet<N> hypot(const SecondOrderJet<N>& x,
                               const SecondOrderJet<N>& y,
                               const SecondOrderJet<N>& z) {
  const double r = std::hypot(x.a, y.a, z.a);
  const double d1 = 0.5 / r;
  return ChainRule(x * x + y * y + z * z, r, d1, -0.5 * d1 / (r * r));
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
PROXNLP_SECOND_ORDER_JET_MIXED_BINARY(fmax)

// The smaller argument; NaN is treated as missing data, as in std::fmin.
template <int N>
inline SecondOrderJet<N> fmin(const SecondOrderJet<N>& f,
                              const SecondOrderJet<N>& g) {
  return (std::isnan(f.a) || g.a < f.a) ? g : f;
}
PROXNLP_SECOND_ORDER_JET_MIXED_BINARY(fmin)

// f − g if f > g, else 0; NaN if either is NaN.
template <int N>
inline SecondOrderJet<N> fdim(const SecondOrderJet<N>& f,
                              const SecondOrderJet<N>& g) {
  if (std::isnan(f.a) || std::isnan(g.a)) {
    return SecondOrderJet<N>(std::numeric_limits<double>::quiet_NaN());
  }
  return f.a > g.a ? f - g : SecondOrderJet<N>();
}
PROXNLP_SECOND_ORDER_JET_MIXED_BINARY(fdim)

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

// f^g for a constant exponent g: d/df = g f^(g−1), d²/df² = g(g−1) f^(g−2).
// The factors g and g − 1 are applied before the power so that the
// derivatives are exactly zero (not 0·∞) when they vanish, e.g. pow(0, 1).
template <int N>
inline SecondOrderJet<N> pow(const SecondOrderJet<N>& f, double g) {
  const double d1 = g == 0.0 ? 0.0 : g * std::pow(f.a, g - 1.0);
  const double d2 =
      (g == 0.0 || g == 1.0) ? 0.0 : g * (g - 1.0) * std::pow(f.a, g - 2.0);
  return ChainRule(f, std::pow(f.a, g), d1, d2);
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
  const double value = std::pow(f, g.a);
  const double log_f = std::log(f);
  return ChainRule(g, value, log_f * value, log_f * log_f * value);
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
  const double value = std::pow(f.a, g.a);
  const double power_minus_1 = std::pow(f.a, g.a - 1.0);
  const double log_f = std::log(f.a);
  return ChainRule(f, g, value, g.a * power_minus_1, value * log_f,
                   g.a * (g.a - 1.0) * std::pow(f.a, g.a - 2.0),
                   power_minus_1 * (1.0 + g.a * log_f), value * log_f * log_f);
}

#undef PROXNLP_SECOND_ORDER_JET_MIXED_BINARY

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

// Functors written for Ceres may call math functions qualified with ceres::
// (ceres::sqrt(x), ceres::pow(x, 2.0), ceres::isfinite(x)); declaring the
// overloads there too makes those calls compile for SecondOrderJet. Only
// names that ceres/jet.h already declares for double are added, so that
// unqualified calls on doubles inside namespace ceres still find std's.
namespace ceres {
using proxnlp::internal::abs;
using proxnlp::internal::acos;
using proxnlp::internal::asin;
using proxnlp::internal::atan;
using proxnlp::internal::atan2;
using proxnlp::internal::BesselJ0;
using proxnlp::internal::BesselJ1;
using proxnlp::internal::BesselJn;
using proxnlp::internal::cbrt;
using proxnlp::internal::ceil;
using proxnlp::internal::copysign;
using proxnlp::internal::cos;
using proxnlp::internal::cosh;
using proxnlp::internal::erf;
using proxnlp::internal::erfc;
using proxnlp::internal::exp;
using proxnlp::internal::exp2;
using proxnlp::internal::expm1;
using proxnlp::internal::fdim;
using proxnlp::internal::floor;
using proxnlp::internal::fma;
using proxnlp::internal::fmax;
using proxnlp::internal::fmin;
using proxnlp::internal::fpclassify;
using proxnlp::internal::hypot;
using proxnlp::internal::IsFinite;
using proxnlp::internal::isfinite;
using proxnlp::internal::isgreater;
using proxnlp::internal::isgreaterequal;
using proxnlp::internal::isinf;
using proxnlp::internal::IsInfinite;
using proxnlp::internal::isless;
using proxnlp::internal::islessequal;
using proxnlp::internal::islessgreater;
using proxnlp::internal::IsNaN;
using proxnlp::internal::isnan;
using proxnlp::internal::IsNormal;
using proxnlp::internal::isnormal;
using proxnlp::internal::isunordered;
using proxnlp::internal::log;
using proxnlp::internal::log10;
using proxnlp::internal::log1p;
using proxnlp::internal::log2;
using proxnlp::internal::norm;
using proxnlp::internal::pow;
using proxnlp::internal::signbit;
using proxnlp::internal::sin;
using proxnlp::internal::sinh;
using proxnlp::internal::sqrt;
using proxnlp::internal::tan;
using proxnlp::internal::tanh;
}  // namespace ceres

namespace std {

// Limits of the value, as constant jets, as for ceres::Jet.
template <int N>
struct numeric_limits<proxnlp::internal::SecondOrderJet<N>> {
 private:
  using Jet = proxnlp::internal::SecondOrderJet<N>;
  using Limits = std::numeric_limits<double>;

 public:
  static constexpr bool is_specialized = true;
  static constexpr bool is_signed = Limits::is_signed;
  static constexpr bool is_integer = Limits::is_integer;
  static constexpr bool is_exact = Limits::is_exact;
  static constexpr bool has_infinity = Limits::has_infinity;
  static constexpr bool has_quiet_NaN = Limits::has_quiet_NaN;
  static constexpr bool has_signaling_NaN = Limits::has_signaling_NaN;
  static constexpr std::float_denorm_style has_denorm = Limits::has_denorm;
  static constexpr bool has_denorm_loss = Limits::has_denorm_loss;
  static constexpr std::float_round_style round_style = Limits::round_style;
  static constexpr bool is_iec559 = Limits::is_iec559;
  static constexpr bool is_bounded = Limits::is_bounded;
  static constexpr bool is_modulo = Limits::is_modulo;
  static constexpr int digits = Limits::digits;
  static constexpr int digits10 = Limits::digits10;
  static constexpr int max_digits10 = Limits::max_digits10;
  static constexpr int radix = Limits::radix;
  static constexpr int min_exponent = Limits::min_exponent;
  static constexpr int min_exponent10 = Limits::min_exponent10;
  static constexpr int max_exponent = Limits::max_exponent;
  static constexpr int max_exponent10 = Limits::max_exponent10;
  static constexpr bool traps = Limits::traps;
  static constexpr bool tinyness_before = Limits::tinyness_before;

  static Jet min() noexcept { return Jet((Limits::min)()); }
  static Jet max() noexcept { return Jet((Limits::max)()); }
  static Jet lowest() noexcept { return Jet(Limits::lowest()); }
  static Jet epsilon() noexcept { return Jet(Limits::epsilon()); }
  static Jet round_error() noexcept { return Jet(Limits::round_error()); }
  static Jet infinity() noexcept { return Jet(Limits::infinity()); }
  static Jet quiet_NaN() noexcept { return Jet(Limits::quiet_NaN()); }
  static Jet signaling_NaN() noexcept { return Jet(Limits::signaling_NaN()); }
  static Jet denorm_min() noexcept { return Jet(Limits::denorm_min()); }
};

}  // namespace std

namespace Eigen {

// Lets SecondOrderJet be the scalar of Eigen matrices, quaternions and maps,
// as functors written for Ceres use them (Eigen::Map<const Quaternion<T>>).
template <int N>
struct NumTraits<proxnlp::internal::SecondOrderJet<N>> {
  using Real = proxnlp::internal::SecondOrderJet<N>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;

  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 1,
    // A product updates value, gradient and Hessian.
    MulCost = 3,
  };

  static Real epsilon() { return Real(NumTraits<double>::epsilon()); }
  static Real dummy_precision() { return Real(1e-12); }
  static Real highest() { return Real(NumTraits<double>::highest()); }
  static Real lowest() { return Real(NumTraits<double>::lowest()); }
  static Real infinity() { return Real(NumTraits<double>::infinity()); }
  static Real quiet_NaN() { return Real(NumTraits<double>::quiet_NaN()); }
  static int digits10() { return NumTraits<double>::digits10(); }
  static int digits() { return NumTraits<double>::digits(); }
  static int min_exponent() { return NumTraits<double>::min_exponent(); }
  static int max_exponent() { return NumTraits<double>::max_exponent(); }
};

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
