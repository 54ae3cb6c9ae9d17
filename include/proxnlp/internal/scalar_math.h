// proxnlp: what the two second-order scalar types share. SecondOrderJet
// (forward over forward mode, AutoDiffFunction) and TapedScalar (forward over
// reverse mode, DynamicAutoDiffFunction) differ in how they propagate
// derivatives but not in the derivatives of each elementary function, nor in
// the functions that only look at the value (comparisons, classification),
// nor in what Ceres functors need of a scalar type besides arithmetic
// (numeric_limits, Eigen::NumTraits, the names declared in namespace ceres).
// Those live here, once:
//
// - <Name>Derivatives(x): value, first and second derivative of a smooth
//   function of one argument at x, for every name in
//   PROXNLP_INTERNAL_SMOOTH_UNARY_FUNCTIONS; likewise for atan2, hypot and
//   pow of two arguments (value, gradient, Hessian).
// - Value-only functions, templates for every type with IsSecondOrderScalar.
// - SecondOrderScalarLimits and SecondOrderScalarNumTraits, the bodies of the
//   std::numeric_limits and Eigen::NumTraits specialisations.

#ifndef PROXNLP_INTERNAL_SCALAR_MATH_H_
#define PROXNLP_INTERNAL_SCALAR_MATH_H_

#include <cmath>
#include <limits>
#include <type_traits>

#include "Eigen/Core"
#include "ceres/jet.h"

namespace proxnlp {
namespace internal {

// φ(x), φ'(x), φ''(x).
struct UnaryDerivatives {
  double value;
  double d1;
  double d2;
};

// φ(x, y), its gradient (dx, dy) and Hessian [[dxx, dxy], [dxy, dyy]].
struct BinaryDerivatives {
  double value;
  double dx;
  double dy;
  double dxx;
  double dxy;
  double dyy;
};

// ---------------------------------------------------------------------------
// Smooth functions of one argument. X(name, Name) for each; Name##Derivatives
// is defined below for every entry.
#define PROXNLP_INTERNAL_SMOOTH_UNARY_FUNCTIONS(X) \
  X(sqrt, Sqrt)                                    \
  X(cbrt, Cbrt)                                    \
  X(exp, Exp)                                      \
  X(expm1, Expm1)                                  \
  X(exp2, Exp2)                                    \
  X(log, Log)                                      \
  X(log10, Log10)                                  \
  X(log2, Log2)                                    \
  X(log1p, Log1p)                                  \
  X(sin, Sin)                                      \
  X(cos, Cos)                                      \
  X(tan, Tan)                                      \
  X(asin, Asin)                                    \
  X(acos, Acos)                                    \
  X(atan, Atan)                                    \
  X(sinh, Sinh)                                    \
  X(cosh, Cosh)                                    \
  X(tanh, Tanh)                                    \
  X(asinh, Asinh)                                  \
  X(acosh, Acosh)                                  \
  X(atanh, Atanh)                                  \
  X(erf, Erf)                                      \
  X(erfc, Erfc)                                    \
  X(norm, Norm)

inline UnaryDerivatives SqrtDerivatives(double x) {
  const double s = std::sqrt(x);
  const double d1 = 0.5 / s;
  return {s, d1, -0.5 * d1 / x};
}

inline UnaryDerivatives CbrtDerivatives(double x) {
  const double c = std::cbrt(x);
  const double c2 = c * c;
  return {c, 1.0 / (3.0 * c2), -2.0 / (9.0 * c2 * c2 * c)};
}

inline UnaryDerivatives ExpDerivatives(double x) {
  const double e = std::exp(x);
  return {e, e, e};
}

inline UnaryDerivatives Expm1Derivatives(double x) {
  const double e = std::exp(x);
  return {std::expm1(x), e, e};
}

inline UnaryDerivatives Exp2Derivatives(double x) {
  const double e = std::exp2(x);
  const double ln2 = 0.69314718055994530942;
  return {e, ln2 * e, ln2 * ln2 * e};
}

inline UnaryDerivatives LogDerivatives(double x) {
  const double d1 = 1.0 / x;
  return {std::log(x), d1, -d1 * d1};
}

inline UnaryDerivatives Log10Derivatives(double x) {
  const double d1 = 1.0 / (x * 2.30258509299404568402);
  return {std::log10(x), d1, -d1 / x};
}

inline UnaryDerivatives Log2Derivatives(double x) {
  const double d1 = 1.0 / (x * 0.69314718055994530942);
  return {std::log2(x), d1, -d1 / x};
}

inline UnaryDerivatives Log1pDerivatives(double x) {
  const double d1 = 1.0 / (1.0 + x);
  return {std::log1p(x), d1, -d1 * d1};
}

inline UnaryDerivatives SinDerivatives(double x) {
  const double s = std::sin(x);
  return {s, std::cos(x), -s};
}

inline UnaryDerivatives CosDerivatives(double x) {
  const double c = std::cos(x);
  return {c, -std::sin(x), -c};
}

inline UnaryDerivatives TanDerivatives(double x) {
  const double t = std::tan(x);
  const double d1 = 1.0 + t * t;
  return {t, d1, 2.0 * t * d1};
}

inline UnaryDerivatives AsinDerivatives(double x) {
  const double d1 = 1.0 / std::sqrt(1.0 - x * x);
  return {std::asin(x), d1, x * d1 * d1 * d1};
}

inline UnaryDerivatives AcosDerivatives(double x) {
  const double d1 = -1.0 / std::sqrt(1.0 - x * x);
  return {std::acos(x), d1, x * d1 * d1 * d1};
}

inline UnaryDerivatives AtanDerivatives(double x) {
  const double d1 = 1.0 / (1.0 + x * x);
  return {std::atan(x), d1, -2.0 * x * d1 * d1};
}

inline UnaryDerivatives SinhDerivatives(double x) {
  const double s = std::sinh(x);
  return {s, std::cosh(x), s};
}

inline UnaryDerivatives CoshDerivatives(double x) {
  const double c = std::cosh(x);
  return {c, std::sinh(x), c};
}

inline UnaryDerivatives TanhDerivatives(double x) {
  const double t = std::tanh(x);
  const double d1 = 1.0 - t * t;
  return {t, d1, -2.0 * t * d1};
}

inline UnaryDerivatives AsinhDerivatives(double x) {
  const double d1 = 1.0 / std::sqrt(1.0 + x * x);
  return {std::asinh(x), d1, -x * d1 * d1 * d1};
}

inline UnaryDerivatives AcoshDerivatives(double x) {
  const double d1 = 1.0 / std::sqrt(x * x - 1.0);
  return {std::acosh(x), d1, -x * d1 * d1 * d1};
}

inline UnaryDerivatives AtanhDerivatives(double x) {
  const double d1 = 1.0 / (1.0 - x * x);
  return {std::atanh(x), d1, 2.0 * x * d1 * d1};
}

inline UnaryDerivatives ErfDerivatives(double x) {
  const double two_over_sqrt_pi = 1.12837916709551257390;
  const double d1 = two_over_sqrt_pi * std::exp(-x * x);
  return {std::erf(x), d1, -2.0 * x * d1};
}

inline UnaryDerivatives ErfcDerivatives(double x) {
  const double two_over_sqrt_pi = 1.12837916709551257390;
  const double d1 = -two_over_sqrt_pi * std::exp(-x * x);
  return {std::erfc(x), d1, -2.0 * x * d1};
}

// The square x², as std::norm of a real number (not a Euclidean norm).
inline UnaryDerivatives NormDerivatives(double x) {
  return {x * x, 2.0 * x, 2.0};
}

// Bessel functions of the first kind, with J_{-n} = (−1)ⁿ Jₙ and
// Jₙ' = (J_{n−1} − J_{n+1}) / 2, Jₙ'' = (J_{n−2} − 2Jₙ + J_{n+2}) / 4.
inline double BesselJnAnyOrder(int n, double x) {
  if (n >= 0) return ceres::BesselJn(n, x);
  return (n % 2 == 0) ? ceres::BesselJn(-n, x) : -ceres::BesselJn(-n, x);
}

inline UnaryDerivatives BesselJnDerivatives(int n, double x) {
  const double jn_minus_2 = BesselJnAnyOrder(n - 2, x);
  const double jn_minus_1 = BesselJnAnyOrder(n - 1, x);
  const double jn_0 = BesselJnAnyOrder(n, x);
  const double jn_plus_1 = BesselJnAnyOrder(n + 1, x);
  const double jn_plus_2 = BesselJnAnyOrder(n + 2, x);
  return {jn_0, 0.5 * (jn_minus_1 - jn_plus_1),
          0.25 * (jn_minus_2 - 2.0 * jn_0 + jn_plus_2)};
}

// s / g for a constant s: d/dg = −s/g², d²/dg² = 2s/g³.
inline UnaryDerivatives ReciprocalDerivatives(double s, double g) {
  const double value = s / g;
  const double inverse = 1.0 / g;
  return {value, -value * inverse, 2.0 * value * inverse * inverse};
}

// f^g for a constant exponent g: d/df = g f^(g−1), d²/df² = g(g−1) f^(g−2).
// The factors g and g − 1 are applied before the power so that the
// derivatives are exactly zero (not 0·∞) when they vanish, e.g. pow(0, 1).
inline UnaryDerivatives PowConstantExponentDerivatives(double f, double g) {
  const double d1 = g == 0.0 ? 0.0 : g * std::pow(f, g - 1.0);
  const double d2 =
      (g == 0.0 || g == 1.0) ? 0.0 : g * (g - 1.0) * std::pow(f, g - 2.0);
  return {std::pow(f, g), d1, d2};
}

// f^g for a constant base f > 0: d/dg = log(f) f^g, d²/dg² = log(f)² f^g.
inline UnaryDerivatives PowConstantBaseDerivatives(double f, double g) {
  const double value = std::pow(f, g);
  const double log_f = std::log(f);
  return {value, log_f * value, log_f * log_f * value};
}

// ---------------------------------------------------------------------------
// Smooth functions of two arguments.

// atan2(y, x): with r² = x² + y², ∂/∂y = x/r², ∂/∂x = −y/r²,
// ∂²/∂y² = −2xy/r⁴, ∂²/∂x² = 2xy/r⁴, ∂²/∂y∂x = (y² − x²)/r⁴.
inline BinaryDerivatives Atan2Derivatives(double y, double x) {
  const double inverse_r2 = 1.0 / (x * x + y * y);
  const double inverse_r4 = inverse_r2 * inverse_r2;
  const double xy = x * y;
  return {std::atan2(y, x),
          x * inverse_r2,
          -y * inverse_r2,
          -2.0 * xy * inverse_r4,
          (y * y - x * x) * inverse_r4,
          2.0 * xy * inverse_r4};
}

// hypot(x, y) = r: ∂/∂x = x/r, ∂²/∂x² = y²/r³, ∂²/∂x∂y = −xy/r³.
// Non-smooth at x = y = 0, where the derivatives are not finite.
inline BinaryDerivatives HypotDerivatives(double x, double y) {
  const double r = std::hypot(x, y);
  const double inverse_r = 1.0 / r;
  const double inverse_r3 = inverse_r * inverse_r * inverse_r;
  return {r,
          x * inverse_r,
          y * inverse_r,
          y * y * inverse_r3,
          -x * y * inverse_r3,
          x * x * inverse_r3};
}

// hypot(x, y, z) = sqrt(s), s = x² + y² + z², as a function of s, with the
// value taken from std::hypot so that it does not overflow.
inline UnaryDerivatives Hypot3Derivatives(double x, double y, double z) {
  const double r = std::hypot(x, y, z);
  const double d1 = 0.5 / r;
  return {r, d1, -0.5 * d1 / (r * r)};
}

// f^g with both varying, away from the special cases (f = 0 with g ≥ 1, f < 0
// with integer g); non-finite where f^g is not differentiable (f = 0 with
// g < 1, f < 0 with non-integer g).
inline BinaryDerivatives PowDerivatives(double f, double g) {
  const double value = std::pow(f, g);
  const double power_minus_1 = std::pow(f, g - 1.0);
  const double log_f = std::log(f);
  return {value,
          g * power_minus_1,
          value * log_f,
          g * (g - 1.0) * std::pow(f, g - 2.0),
          power_minus_1 * (1.0 + g * log_f),
          value * log_f * log_f};
}

// ---------------------------------------------------------------------------
// Functions of the value only, for both scalar types: comparisons,
// classification and ordering, as for ceres::Jet. A type opts in by
// specialising IsSecondOrderScalar and having a double field `a`.

template <typename T>
struct IsSecondOrderScalar : std::false_type {};

template <typename S>
using EnableIfScalar = std::enable_if_t<IsSecondOrderScalar<S>::value, int>;

#define PROXNLP_INTERNAL_SCALAR_COMPARISON(op)      \
  template <typename S, EnableIfScalar<S> = 0>      \
  inline bool operator op(const S& f, const S& g) { \
    return f.a op g.a;                              \
  }                                                 \
  template <typename S, EnableIfScalar<S> = 0>      \
  inline bool operator op(const S& f, double s) {   \
    return f.a op s;                                \
  }                                                 \
  template <typename S, EnableIfScalar<S> = 0>      \
  inline bool operator op(double s, const S& f) {   \
    return s op f.a;                                \
  }
PROXNLP_INTERNAL_SCALAR_COMPARISON(<)   // NOLINT
PROXNLP_INTERNAL_SCALAR_COMPARISON(<=)  // NOLINT
PROXNLP_INTERNAL_SCALAR_COMPARISON(>)   // NOLINT
PROXNLP_INTERNAL_SCALAR_COMPARISON(>=)  // NOLINT
PROXNLP_INTERNAL_SCALAR_COMPARISON(==)  // NOLINT
PROXNLP_INTERNAL_SCALAR_COMPARISON(!=)  // NOLINT
#undef PROXNLP_INTERNAL_SCALAR_COMPARISON

// Classification; the pre-C++11 names Ceres still accepts (deprecated there,
// not here) too.
#define PROXNLP_INTERNAL_SCALAR_CLASSIFICATION(name, result, std_name) \
  template <typename S, EnableIfScalar<S> = 0>                         \
  inline result name(const S& f) {                                     \
    return std::std_name(f.a);                                         \
  }
PROXNLP_INTERNAL_SCALAR_CLASSIFICATION(isfinite, bool, isfinite)
PROXNLP_INTERNAL_SCALAR_CLASSIFICATION(isinf, bool, isinf)
PROXNLP_INTERNAL_SCALAR_CLASSIFICATION(isnan, bool, isnan)
PROXNLP_INTERNAL_SCALAR_CLASSIFICATION(isnormal, bool, isnormal)
PROXNLP_INTERNAL_SCALAR_CLASSIFICATION(fpclassify, int, fpclassify)
PROXNLP_INTERNAL_SCALAR_CLASSIFICATION(signbit, bool, signbit)
PROXNLP_INTERNAL_SCALAR_CLASSIFICATION(IsFinite, bool, isfinite)
PROXNLP_INTERNAL_SCALAR_CLASSIFICATION(IsInfinite, bool, isinf)
PROXNLP_INTERNAL_SCALAR_CLASSIFICATION(IsNaN, bool, isnan)
PROXNLP_INTERNAL_SCALAR_CLASSIFICATION(IsNormal, bool, isnormal)
#undef PROXNLP_INTERNAL_SCALAR_CLASSIFICATION

#define PROXNLP_INTERNAL_SCALAR_ORDERING(name) \
  template <typename S, EnableIfScalar<S> = 0> \
  inline bool name(const S& f, const S& g) {   \
    return std::name(f.a, g.a);                \
  }                                            \
  template <typename S, EnableIfScalar<S> = 0> \
  inline bool name(const S& f, double g) {     \
    return std::name(f.a, g);                  \
  }                                            \
  template <typename S, EnableIfScalar<S> = 0> \
  inline bool name(double f, const S& g) {     \
    return std::name(f, g.a);                  \
  }
PROXNLP_INTERNAL_SCALAR_ORDERING(isless)
PROXNLP_INTERNAL_SCALAR_ORDERING(isgreater)
PROXNLP_INTERNAL_SCALAR_ORDERING(islessequal)
PROXNLP_INTERNAL_SCALAR_ORDERING(isgreaterequal)
PROXNLP_INTERNAL_SCALAR_ORDERING(islessgreater)
PROXNLP_INTERNAL_SCALAR_ORDERING(isunordered)
#undef PROXNLP_INTERNAL_SCALAR_ORDERING

// Functions of two scalars also accept a double for either argument (taken as
// a constant), so that code mixing T and double compiles; ceres::Jet offers
// this only for pow, fmax, fmin and fdim. (pow and copysign have their own
// overloads with a double.) The call with two scalars is found by
// argument-dependent lookup when the template is used.
#define PROXNLP_INTERNAL_SCALAR_MIXED_BINARY(name) \
  template <typename S, EnableIfScalar<S> = 0>     \
  inline S name(const S& f, double g) {            \
    return name(f, S(g));                          \
  }                                                \
  template <typename S, EnableIfScalar<S> = 0>     \
  inline S name(double f, const S& g) {            \
    return name(S(f), g);                          \
  }
PROXNLP_INTERNAL_SCALAR_MIXED_BINARY(atan2)
PROXNLP_INTERNAL_SCALAR_MIXED_BINARY(hypot)
PROXNLP_INTERNAL_SCALAR_MIXED_BINARY(fmax)
PROXNLP_INTERNAL_SCALAR_MIXED_BINARY(fmin)
PROXNLP_INTERNAL_SCALAR_MIXED_BINARY(fdim)
#undef PROXNLP_INTERNAL_SCALAR_MIXED_BINARY

// ---------------------------------------------------------------------------
// What Ceres functors need of a scalar type besides its functions.

// The body of std::numeric_limits<S>: the limits of double, as constants.
template <typename S>
struct SecondOrderScalarLimits {
 private:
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

  static S min() noexcept { return S((Limits::min)()); }
  static S max() noexcept { return S((Limits::max)()); }
  static S lowest() noexcept { return S(Limits::lowest()); }
  static S epsilon() noexcept { return S(Limits::epsilon()); }
  static S round_error() noexcept { return S(Limits::round_error()); }
  static S infinity() noexcept { return S(Limits::infinity()); }
  static S quiet_NaN() noexcept { return S(Limits::quiet_NaN()); }
  static S signaling_NaN() noexcept { return S(Limits::signaling_NaN()); }
  static S denorm_min() noexcept { return S(Limits::denorm_min()); }
};

// The body of Eigen::NumTraits<S>, so that S can be the scalar of Eigen
// matrices, quaternions and maps, as functors written for Ceres use them
// (Eigen::Map<const Quaternion<T>>). kMulCost: relative cost of a product.
template <typename S, int kMulCost>
struct SecondOrderScalarNumTraits {
  using Real = S;
  using NonInteger = S;
  using Nested = S;
  using Literal = S;

  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 1,
    MulCost = kMulCost,
  };

  static S epsilon() { return S(Eigen::NumTraits<double>::epsilon()); }
  static S dummy_precision() { return S(1e-12); }
  static S highest() { return S(Eigen::NumTraits<double>::highest()); }
  static S lowest() { return S(Eigen::NumTraits<double>::lowest()); }
  static S infinity() { return S(Eigen::NumTraits<double>::infinity()); }
  static S quiet_NaN() { return S(Eigen::NumTraits<double>::quiet_NaN()); }
  static int digits10() { return Eigen::NumTraits<double>::digits10(); }
  static int digits() { return Eigen::NumTraits<double>::digits(); }
  static int min_exponent() { return Eigen::NumTraits<double>::min_exponent(); }
  static int max_exponent() { return Eigen::NumTraits<double>::max_exponent(); }
};

}  // namespace internal
}  // namespace proxnlp

#endif  // PROXNLP_INTERNAL_SCALAR_MATH_H_
