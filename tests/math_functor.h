// MathFunctor: one output φ(u(x), w(x)) for every math function and
// operator a second-order scalar type must support, for the tests of
// AutoDiffFunction (SecondOrderJet) and DynamicAutoDiffFunction
// (TapedScalar), which check the same cases.

#ifndef PROXNLP_TESTS_MATH_FUNCTOR_H_
#define PROXNLP_TESTS_MATH_FUNCTOR_H_

#include "ceres/jet.h"

namespace proxnlp::testing {

enum class Math {
  kSqrt,
  kCbrt,
  kExp,
  kExpm1,
  kExp2,
  kLog,
  kLog10,
  kLog2,
  kLog1p,
  kSin,
  kCos,
  kTan,
  kAsin,
  kAcos,
  kAtan,
  kSinh,
  kCosh,
  kTanh,
  kErf,
  kErfc,
  kNorm,
  kAbs,
  kBesselJ0,
  kBesselJ1,
  kBesselJn,
  kPowJetDouble,
  kPowJetTwo,
  kPowDoubleJet,
  kPowJetJet,
  kAtan2,
  kAtan2JetDouble,
  kAtan2DoubleJet,
  kHypot,
  kHypot3,
  kFmax,
  kFmin,
  kFdim,
  kCopysign,
  kFma,
  kDivide,
  kDoubleOverJet,
  kCompoundAssignment,
  kMixedArithmetic,
  kCount
};

// φ(u(x), w(x)) for smooth u, w in (0.2, 0.6) with non-trivial Hessians, so
// that each case exercises both terms of the chain rule. Functions are called
// qualified with ceres::, as Ceres users may write them.
struct MathFunctor {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    const T u = 0.3 + 0.1 * x[0] + 0.05 * x[0] * x[1];
    const T w = 0.45 - 0.05 * x[1] * x[1] + 0.02 * x[0];
    switch (which) {
      case Math::kSqrt:
        c[0] = ceres::sqrt(u);
        break;
      case Math::kCbrt:
        c[0] = ceres::cbrt(u);
        break;
      case Math::kExp:
        c[0] = ceres::exp(u);
        break;
      case Math::kExpm1:
        c[0] = ceres::expm1(u);
        break;
      case Math::kExp2:
        c[0] = ceres::exp2(u);
        break;
      case Math::kLog:
        c[0] = ceres::log(u);
        break;
      case Math::kLog10:
        c[0] = ceres::log10(u);
        break;
      case Math::kLog2:
        c[0] = ceres::log2(u);
        break;
      case Math::kLog1p:
        c[0] = ceres::log1p(u);
        break;
      case Math::kSin:
        c[0] = ceres::sin(u);
        break;
      case Math::kCos:
        c[0] = ceres::cos(u);
        break;
      case Math::kTan:
        c[0] = ceres::tan(u);
        break;
      case Math::kAsin:
        c[0] = ceres::asin(u);
        break;
      case Math::kAcos:
        c[0] = ceres::acos(u);
        break;
      case Math::kAtan:
        c[0] = ceres::atan(u);
        break;
      case Math::kSinh:
        c[0] = ceres::sinh(u);
        break;
      case Math::kCosh:
        c[0] = ceres::cosh(u);
        break;
      case Math::kTanh:
        c[0] = ceres::tanh(u);
        break;
      case Math::kErf:
        c[0] = ceres::erf(u);
        break;
      case Math::kErfc:
        c[0] = ceres::erfc(u);
        break;
      case Math::kNorm:
        c[0] = ceres::norm(u);
        break;
      case Math::kAbs:
        c[0] = ceres::abs(u - 1.0);
        break;
      case Math::kBesselJ0:
        c[0] = ceres::BesselJ0(T(4.0) * u);
        break;
      case Math::kBesselJ1:
        c[0] = ceres::BesselJ1(T(4.0) * u);
        break;
      case Math::kBesselJn:
        c[0] = ceres::BesselJn(3, T(4.0) * u);
        break;
      case Math::kPowJetDouble:
        c[0] = ceres::pow(u, 2.5);
        break;
      case Math::kPowJetTwo:
        c[0] = ceres::pow(u, 2.0);
        break;
      case Math::kPowDoubleJet:
        c[0] = ceres::pow(2.5, u);
        break;
      case Math::kPowJetJet:
        c[0] = ceres::pow(u, w);
        break;
      case Math::kAtan2:
        c[0] = ceres::atan2(u, w - 0.8);
        break;
      case Math::kAtan2JetDouble:
        c[0] = ceres::atan2(u, T(-0.7));
        break;
      case Math::kAtan2DoubleJet:
        c[0] = ceres::atan2(T(0.7), u);
        break;
      case Math::kHypot:
        c[0] = ceres::hypot(u, w);
        break;
      case Math::kHypot3:
        c[0] = ceres::hypot(u, w, u * w);
        break;
      case Math::kFmax:
        c[0] = ceres::fmax(u * u, w);
        break;
      case Math::kFmin:
        c[0] = ceres::fmin(u * u, w);
        break;
      case Math::kFdim:
        c[0] = ceres::fdim(w, u * u);
        break;
      case Math::kCopysign:
        c[0] = ceres::copysign(u * w, T(-1.0));
        break;
      case Math::kFma:
        c[0] = ceres::fma(u, w, u * u);
        break;
      case Math::kDivide:
        c[0] = u / w;
        break;
      case Math::kDoubleOverJet:
        c[0] = 2.0 / u - u / 3.0;
        break;
      case Math::kCompoundAssignment: {
        T r = u;
        r *= w;
        r /= u + 1.0;
        r += w;
        r -= 0.5 * u;
        r *= 3.0;
        r /= 2.0;
        c[0] = r;
        break;
      }
      case Math::kMixedArithmetic:
        c[0] = (1.0 - u) * (w + 2.0) - (u - 3.0) / 4.0 + (-u) * (+w);
        break;
      case Math::kCount:
        return false;
    }
    return true;
  }
  Math which;
};

}  // namespace proxnlp::testing

#endif  // PROXNLP_TESTS_MATH_FUNCTOR_H_
