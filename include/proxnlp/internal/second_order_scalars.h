// proxnlp: the two second-order scalar types, SecondOrderJet (forward over
// forward mode, AutoDiffFunction) and TapedScalar (forward over reverse
// mode, DynamicAutoDiffFunction), with their math functions also declared in
// namespace ceres.
//
// Functors written for Ceres may call math functions qualified with ceres::
// (ceres::sqrt(x), ceres::pow(x, 2.0), ceres::isfinite(x)). A
// using-declaration makes visible only the overloads declared before it, and
// repeating it later does not add the newer ones, so the declarations are
// made once, here, after both types' overloads: every header that hands a
// functor one of these types includes this one. Only names that ceres/jet.h
// already declares for double are added, so that unqualified calls on
// doubles inside namespace ceres still find std's.

#ifndef PROXNLP_INTERNAL_SECOND_ORDER_SCALARS_H_
#define PROXNLP_INTERNAL_SECOND_ORDER_SCALARS_H_

#include "proxnlp/internal/second_order_jet.h"
#include "proxnlp/internal/taped_scalar.h"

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

#endif  // PROXNLP_INTERNAL_SECOND_ORDER_SCALARS_H_
