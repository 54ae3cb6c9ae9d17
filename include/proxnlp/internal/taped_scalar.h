// proxnlp: a scalar type that records the operations of a function on a tape,
// and the tape's exact weighted Hessian by forward-over-reverse sweeps.
//
// TapedScalar is the T that DynamicAutoDiffFunction passes to a functor
// written for ceres::DynamicAutoDiffCostFunction when it evaluates Hessians.
// It carries only a value and the index of the tape node that made it; every
// operation on it appends one node with the partial derivatives of that
// operation (first and second, from the tables of scalar_math.h) to the tape
// active in the thread. HessianTape::WeightedHessian then runs, for each group
// of kDirections input coordinates, one forward sweep of tangents and one
// reverse sweep of adjoints and their tangents (second-order adjoints), which
// gives those columns of ∇²(Σ_k w_k c_k) exactly. The cost is
// O(operations × inputs), against O(operations × inputs²) for forward over
// forward mode (SecondOrderJet), and the function is called once, however
// many inputs it has.
//
// Like SecondOrderJet it converts implicitly from double, compares with double
// (on the value), works as the scalar of Eigen types, and supports every
// function ceres::Jet supports with the same conventions at non-smooth points
// (declared in namespace ceres too, by second_order_scalars.h); the Hessian
// is that of the branch the function took at the point.
//
// The operations are small inline functions that call into the library only
// to append a node, so that a functor instantiated with TapedScalar is cheap
// to compile: TapedScalar is one type, not a template.

#ifndef PROXNLP_INTERNAL_TAPED_SCALAR_H_
#define PROXNLP_INTERNAL_TAPED_SCALAR_H_

#include <cmath>
#include <limits>
#include <ostream>
#include <vector>

#include "Eigen/Core"
#include "proxnlp/internal/scalar_math.h"

namespace proxnlp {
namespace internal {

class HessianTape;

// A value and, when it depends on the inputs of the active tape, its node
// there. Plain data, like ceres::Jet: `a` is the value.
struct TapedScalar {
  // The constant 0.
  TapedScalar() : a(0.0), index(-1) {}
  // The constant `value`; implicit, as for SecondOrderJet.
  TapedScalar(double value)
      : a(value), index(-1) {}  // NOLINT(runtime/explicit)
  // The value of tape node `node`.
  TapedScalar(double value, int node) : a(value), index(node) {}

  TapedScalar& operator+=(const TapedScalar& g);
  TapedScalar& operator-=(const TapedScalar& g);
  TapedScalar& operator*=(const TapedScalar& g);
  TapedScalar& operator/=(const TapedScalar& g);
  TapedScalar& operator+=(double s);
  TapedScalar& operator-=(double s);
  TapedScalar& operator*=(double s);
  TapedScalar& operator/=(double s);

  double a;
  // Node on the active tape, or −1 for a constant.
  int index;
};

template <>
struct IsSecondOrderScalar<TapedScalar> : std::true_type {};

// The operations of one evaluation of a function of num_inputs() variables.
// Not thread-safe itself; each thread records on its own tape.
class HessianTape {
 public:
  // Directions per forward-over-reverse sweep.
  static constexpr int kDirections = 8;

  HessianTape();
  ~HessianTape();
  HessianTape(const HessianTape&) = delete;
  HessianTape& operator=(const HessianTape&) = delete;

  // While a Recording lives, operations on TapedScalars in this thread are
  // recorded on its tape; the tape active before is restored after.
  class Recording {
   public:
    explicit Recording(HessianTape* tape);
    ~Recording();
    Recording(const Recording&) = delete;
    Recording& operator=(const Recording&) = delete;

   private:
    HessianTape* previous_;
  };

  // A new independent variable at `value`. Inputs come before any operation.
  TapedScalar AddInput(double value);
  int num_inputs() const { return num_inputs_; }
  int num_operations() const {
    return static_cast<int>(nodes_.size()) - num_inputs_;
  }

  // hessian = Σ_k weights[k] ∇²outputs[k] with respect to the inputs: dense,
  // row-major, symmetric, num_inputs() × num_inputs(). Outputs that are
  // constants contribute nothing. False when an entry is not finite.
  bool WeightedHessian(const TapedScalar* outputs, const double* weights,
                       int num_outputs, double* hessian) const;

  // The result of an operation of one argument, φ(x), with φ's derivatives
  // at x.a (a constant when x is one or no tape is active).
  static TapedScalar Record(const TapedScalar& x, const UnaryDerivatives& d) {
    if (x.index < 0) return TapedScalar(d.value);
    return Append(x.index, -1, d.value, d.d1, 0.0, d.d2, 0.0, 0.0);
  }

  // The result of an operation of two arguments, φ(x, y).
  static TapedScalar Record(const TapedScalar& x, const TapedScalar& y,
                            const BinaryDerivatives& d) {
    if (y.index < 0) return Record(x, UnaryDerivatives{d.value, d.dx, d.dxx});
    if (x.index < 0) return Record(y, UnaryDerivatives{d.value, d.dy, d.dyy});
    return Append(x.index, y.index, d.value, d.dx, d.dy, d.dxx, d.dxy, d.dyy);
  }

 private:
  // φ of nodes p0 and p1 (−1: none) with gradient d0, d1 and Hessian
  // [[d00, d01], [d01, d11]].
  struct Node {
    int parent[2];
    double d[2];
    double dd[3];
    bool finite;  // all partial derivatives finite
  };

  static TapedScalar Append(int p0, int p1, double value, double d0, double d1,
                            double d00, double d01, double d11);

  std::vector<Node> nodes_;
  int num_inputs_ = 0;
};

// ---------------------------------------------------------------------------
// Arithmetic.

inline TapedScalar operator+(const TapedScalar& f) { return f; }

inline TapedScalar operator-(const TapedScalar& f) {
  return HessianTape::Record(f, UnaryDerivatives{-f.a, -1.0, 0.0});
}

inline TapedScalar operator+(const TapedScalar& f, const TapedScalar& g) {
  return HessianTape::Record(f, g, {f.a + g.a, 1.0, 1.0, 0.0, 0.0, 0.0});
}

inline TapedScalar operator-(const TapedScalar& f, const TapedScalar& g) {
  return HessianTape::Record(f, g, {f.a - g.a, 1.0, -1.0, 0.0, 0.0, 0.0});
}

inline TapedScalar operator*(const TapedScalar& f, const TapedScalar& g) {
  return HessianTape::Record(f, g, {f.a * g.a, g.a, f.a, 0.0, 1.0, 0.0});
}

// q = f/g: ∂q/∂f = 1/g, ∂q/∂g = −q/g, ∂²q/∂f∂g = −1/g², ∂²q/∂g² = 2q/g².
inline TapedScalar operator/(const TapedScalar& f, const TapedScalar& g) {
  const double inverse = 1.0 / g.a;
  const double q = f.a / g.a;
  return HessianTape::Record(f, g,
                             {q, inverse, -q * inverse, 0.0, -inverse * inverse,
                              2.0 * q * inverse * inverse});
}

inline TapedScalar operator+(const TapedScalar& f, double s) {
  return HessianTape::Record(f, UnaryDerivatives{f.a + s, 1.0, 0.0});
}
inline TapedScalar operator+(double s, const TapedScalar& f) { return f + s; }
inline TapedScalar operator-(const TapedScalar& f, double s) {
  return HessianTape::Record(f, UnaryDerivatives{f.a - s, 1.0, 0.0});
}
inline TapedScalar operator-(double s, const TapedScalar& f) {
  return HessianTape::Record(f, UnaryDerivatives{s - f.a, -1.0, 0.0});
}
inline TapedScalar operator*(const TapedScalar& f, double s) {
  return HessianTape::Record(f, UnaryDerivatives{f.a * s, s, 0.0});
}
inline TapedScalar operator*(double s, const TapedScalar& f) { return f * s; }
inline TapedScalar operator/(const TapedScalar& f, double s) {
  return HessianTape::Record(f, UnaryDerivatives{f.a / s, 1.0 / s, 0.0});
}
inline TapedScalar operator/(double s, const TapedScalar& g) {
  return HessianTape::Record(g, ReciprocalDerivatives(s, g.a));
}

inline TapedScalar& TapedScalar::operator+=(const TapedScalar& g) {
  return *this = *this + g;
}
inline TapedScalar& TapedScalar::operator-=(const TapedScalar& g) {
  return *this = *this - g;
}
inline TapedScalar& TapedScalar::operator*=(const TapedScalar& g) {
  return *this = *this * g;
}
inline TapedScalar& TapedScalar::operator/=(const TapedScalar& g) {
  return *this = *this / g;
}
inline TapedScalar& TapedScalar::operator+=(double s) {
  return *this = *this + s;
}
inline TapedScalar& TapedScalar::operator-=(double s) {
  return *this = *this - s;
}
inline TapedScalar& TapedScalar::operator*=(double s) {
  return *this = *this * s;
}
inline TapedScalar& TapedScalar::operator/=(double s) {
  return *this = *this / s;
}

// ---------------------------------------------------------------------------
// Elementary functions (comparisons, classification and ordering are the
// templates of scalar_math.h).

#define PROXNLP_INTERNAL_TAPED_SCALAR_UNARY(name, Name)    \
  inline TapedScalar name(const TapedScalar& f) {          \
    return HessianTape::Record(f, Name##Derivatives(f.a)); \
  }
PROXNLP_INTERNAL_SMOOTH_UNARY_FUNCTIONS(PROXNLP_INTERNAL_TAPED_SCALAR_UNARY)
#undef PROXNLP_INTERNAL_TAPED_SCALAR_UNARY

// sgn(x) x; the sign of zero decides at x = ±0, as in ceres::Jet.
inline TapedScalar abs(const TapedScalar& f) {
  const double sign = std::copysign(1.0, f.a);
  return HessianTape::Record(f, UnaryDerivatives{f.a * sign, sign, 0.0});
}
inline TapedScalar fabs(const TapedScalar& f) { return abs(f); }

// Piecewise constant: zero derivatives.
inline TapedScalar floor(const TapedScalar& f) {
  return TapedScalar(std::floor(f.a));
}
inline TapedScalar ceil(const TapedScalar& f) {
  return TapedScalar(std::ceil(f.a));
}

inline TapedScalar BesselJn(int n, const TapedScalar& f) {
  return HessianTape::Record(f, BesselJnDerivatives(n, f.a));
}
inline TapedScalar BesselJ0(const TapedScalar& f) { return BesselJn(0, f); }
inline TapedScalar BesselJ1(const TapedScalar& f) { return BesselJn(1, f); }

inline TapedScalar atan2(const TapedScalar& y, const TapedScalar& x) {
  return HessianTape::Record(y, x, Atan2Derivatives(y.a, x.a));
}

inline TapedScalar hypot(const TapedScalar& x, const TapedScalar& y) {
  return HessianTape::Record(x, y, HypotDerivatives(x.a, y.a));
}

inline TapedScalar hypot(const TapedScalar& x, const TapedScalar& y,
                         const TapedScalar& z) {
  return HessianTape::Record(x * x + y * y + z * z,
                             Hypot3Derivatives(x.a, y.a, z.a));
}

// x y + z, the value rounded once, like std::fma.
inline TapedScalar fma(const TapedScalar& x, const TapedScalar& y,
                       const TapedScalar& z) {
  TapedScalar r = x * y + z;
  r.a = std::fma(x.a, y.a, z.a);
  return r;
}

inline TapedScalar lerp(const TapedScalar& a, const TapedScalar& b,
                        const TapedScalar& t) {
  return a + t * (b - a);
}

inline TapedScalar midpoint(const TapedScalar& a, const TapedScalar& b) {
  return 0.5 * (a + b);
}

// NaN is treated as missing data, as in std::fmax and std::fmin.
inline TapedScalar fmax(const TapedScalar& f, const TapedScalar& g) {
  return (std::isnan(g.a) || f.a > g.a) ? f : g;
}

inline TapedScalar fmin(const TapedScalar& f, const TapedScalar& g) {
  return (std::isnan(f.a) || g.a < f.a) ? g : f;
}

inline TapedScalar fdim(const TapedScalar& f, const TapedScalar& g) {
  if (std::isnan(f.a) || std::isnan(g.a)) {
    return TapedScalar(std::numeric_limits<double>::quiet_NaN());
  }
  return f.a > g.a ? f - g : TapedScalar();
}

// sgn(g) |f|; at g = 0 all derivatives are NaN, as in ceres::Jet.
inline TapedScalar copysign(const TapedScalar& f, double g) {
  const double sign = std::copysign(1.0, f.a) * std::copysign(1.0, g);
  return HessianTape::Record(f, UnaryDerivatives{f.a * sign, sign, 0.0});
}
inline TapedScalar copysign(const TapedScalar& f, const TapedScalar& g) {
  if (std::fpclassify(g.a) != FP_ZERO) return copysign(f, g.a);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return HessianTape::Record(
      f, g, {std::copysign(f.a, g.a), nan, nan, nan, nan, nan});
}
inline TapedScalar copysign(double f, const TapedScalar& g) {
  return copysign(TapedScalar(f), g);
}

// f^g, with the special cases of SecondOrderJet (and ceres::Jet): only the
// value exists for f < 0 and integer g, along directions that move g.
inline TapedScalar pow(const TapedScalar& f, double g) {
  return HessianTape::Record(f, PowConstantExponentDerivatives(f.a, g));
}

inline TapedScalar pow(double f, const TapedScalar& g) {
  if (std::fpclassify(f) == FP_ZERO && g.a > 0.0) return TapedScalar(0.0);
  if (f < 0.0 && g.a == std::floor(g.a)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return HessianTape::Record(g, UnaryDerivatives{std::pow(f, g.a), nan, nan});
  }
  return HessianTape::Record(g, PowConstantBaseDerivatives(f, g.a));
}

inline TapedScalar pow(const TapedScalar& f, const TapedScalar& g) {
  if (std::fpclassify(f.a) == FP_ZERO && g.a >= 1.0) {
    // As SecondOrderJet: differentiable in f, with the mixed derivative −∞
    // at g = 1 (counted only where both f and g move).
    const bool one = g.a == 1.0;
    const double dxx = one ? 0.0 : g.a * (g.a - 1.0) * std::pow(f.a, g.a - 2.0);
    const double dxy = one ? -std::numeric_limits<double>::infinity() : 0.0;
    return HessianTape::Record(
        f, g, {one ? f.a : 0.0, one ? 1.0 : 0.0, 0.0, dxx, dxy, 0.0});
  }
  if (f.a < 0.0 && g.a == std::floor(g.a)) {
    const UnaryDerivatives d = PowConstantExponentDerivatives(f.a, g.a);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return HessianTape::Record(f, g, {d.value, d.d1, nan, d.d2, nan, nan});
  }
  return HessianTape::Record(f, g, PowDerivatives(f.a, g.a));
}

// Prints the value and the node.
inline std::ostream& operator<<(std::ostream& s, const TapedScalar& f) {
  return s << "[" << f.a << " ; node " << f.index << "]";
}

}  // namespace internal
}  // namespace proxnlp

namespace std {
template <>
struct numeric_limits<proxnlp::internal::TapedScalar>
    : proxnlp::internal::SecondOrderScalarLimits<
          proxnlp::internal::TapedScalar> {};
}  // namespace std

namespace Eigen {

template <>
struct NumTraits<proxnlp::internal::TapedScalar>
    : proxnlp::internal::SecondOrderScalarNumTraits<
          proxnlp::internal::TapedScalar, 2> {};

// Mixed scalar–double matrix expressions (2.0 * q.vec()) use the
// scalar–double operators above.
template <typename BinaryOp>
struct ScalarBinaryOpTraits<proxnlp::internal::TapedScalar, double, BinaryOp> {
  using ReturnType = proxnlp::internal::TapedScalar;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, proxnlp::internal::TapedScalar, BinaryOp> {
  using ReturnType = proxnlp::internal::TapedScalar;
};

}  // namespace Eigen

#endif  // PROXNLP_INTERNAL_TAPED_SCALAR_H_
