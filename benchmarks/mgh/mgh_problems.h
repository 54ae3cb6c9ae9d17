// The ten bound-constrained Moré–Garbow–Hillstrom least-squares problems of
// Ceres's examples/more_garbow_hillstrom.cc, written here from the published
// formulations:
//
//   J. J. Moré, B. S. Garbow, K. E. Hillstrom, "Testing Unconstrained
//   Optimization Software", ACM TOMS 7(1):17–41, 1981 (residuals, x0);
//   D. M. Gay, "A trust region approach to linearly constrained
//   optimization", LNM 1066, 1984 (the bounds and the constrained optima,
//   as tabulated by A. Neumaier, www.mat.univie.ac.at/~neum/glopt/bounds.html;
//   the boxes are those of Ceres's example, which cites that table).
//
// Each problem is a struct with static data and a Ceres residual functor,
// f(x) = Σ r_i(x)² (the optima are values of f, i.e. twice Ceres's cost).
#ifndef PROXNLP_BENCHMARKS_MGH_MGH_PROBLEMS_H_
#define PROXNLP_BENCHMARKS_MGH_MGH_PROBLEMS_H_

#include <array>
#include <cmath>
#include <tuple>

namespace proxnlp_mgh {

inline constexpr double kPi = 3.14159265358979323846;

// MGH 3: Powell badly scaled function.
struct PowellBadlyScaled {
  static constexpr int kNumber = 3;
  static constexpr const char* kName = "Powell badly scaled";
  static constexpr int kNumParameters = 2;
  static constexpr int kNumResiduals = 2;
  static constexpr std::array<double, 2> kStart = {0.0, 1.0};
  static constexpr std::array<double, 2> kLower = {0.0, 1.0};
  static constexpr std::array<double, 2> kUpper = {1.0, 9.0};
  static constexpr double kOptimum = 0.15125900e-9;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = 1e4 * x[0] * x[1] - 1.0;
    r[1] = exp(-x[0]) + exp(-x[1]) - 1.0001;
    return true;
  }
};

// MGH 4: Brown badly scaled function.
struct BrownBadlyScaled {
  static constexpr int kNumber = 4;
  static constexpr const char* kName = "Brown badly scaled";
  static constexpr int kNumParameters = 2;
  static constexpr int kNumResiduals = 3;
  static constexpr std::array<double, 2> kStart = {1.0, 1.0};
  static constexpr std::array<double, 2> kLower = {0.0, 3e-5};
  static constexpr std::array<double, 2> kUpper = {1e6, 100.0};
  static constexpr double kOptimum = 0.78400000e3;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - 1e6;
    r[1] = x[1] - 2e-6;
    r[2] = x[0] * x[1] - 2.0;
    return true;
  }
};

// MGH 5: Beale function, r_i = y_i − x1 (1 − x2^i).
struct Beale {
  static constexpr int kNumber = 5;
  static constexpr const char* kName = "Beale";
  static constexpr int kNumParameters = 2;
  static constexpr int kNumResiduals = 3;
  static constexpr std::array<double, 2> kStart = {1.0, 1.0};
  static constexpr std::array<double, 2> kLower = {0.6, 0.5};
  static constexpr std::array<double, 2> kUpper = {10.0, 100.0};
  static constexpr double kOptimum = 0.0;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    const double y[3] = {1.5, 2.25, 2.625};
    T power = x[1];
    for (int i = 0; i < 3; ++i) {
      r[i] = y[i] - x[0] * (1.0 - power);
      power = power * x[1];
    }
    return true;
  }
};

// MGH 7: helical valley function; θ is the angle of (x1, x2) over 2π, as
// the paper defines it (arctan(x2/x1), plus ½ for x1 < 0).
struct HelicalValley {
  static constexpr int kNumber = 7;
  static constexpr const char* kName = "Helical valley";
  static constexpr int kNumParameters = 3;
  static constexpr int kNumResiduals = 3;
  static constexpr std::array<double, 3> kStart = {-1.0, 0.0, 0.0};
  static constexpr std::array<double, 3> kLower = {-100.0, -1.0, -1.0};
  static constexpr std::array<double, 3> kUpper = {0.8, 1.0, 1.0};
  static constexpr double kOptimum = 0.99042212;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    T theta = atan(x[1] / x[0]) / (2.0 * kPi);
    if (x[0] < 0.0) theta = theta + 0.5;
    r[0] = 10.0 * (x[2] - 10.0 * theta);
    r[1] = 10.0 * (sqrt(x[0] * x[0] + x[1] * x[1]) - 1.0);
    r[2] = x[2];
    return true;
  }
};

// MGH 9: Gaussian function, r_i = x1 exp(−x2 (t_i − x3)²/2) − y_i,
// t_i = (8 − i)/2.
struct Gaussian {
  static constexpr int kNumber = 9;
  static constexpr const char* kName = "Gaussian";
  static constexpr int kNumParameters = 3;
  static constexpr int kNumResiduals = 15;
  static constexpr std::array<double, 3> kStart = {0.4, 1.0, 0.0};
  static constexpr std::array<double, 3> kLower = {0.398, 1.0, -0.5};
  static constexpr std::array<double, 3> kUpper = {4.2, 2.0, 0.1};
  static constexpr double kOptimum = 0.11279300e-7;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    // y_i for i = 1..8; the data are symmetric, y_{16−i} = y_i.
    const double y[8] = {0.0009, 0.0044, 0.0175, 0.0540,
                         0.1295, 0.2420, 0.3521, 0.3989};
    for (int i = 1; i <= 15; ++i) {
      const double t = (8.0 - i) / 2.0;
      const T d = t - x[2];
      r[i - 1] = x[0] * exp(-0.5 * x[1] * d * d) - y[i <= 8 ? i - 1 : 15 - i];
    }
    return true;
  }
};

// MGH 11: Gulf research and development function,
// r_i = exp(−|y_i − x2|^x3 / x1) − t_i, t_i = i/100,
// y_i = 25 + (−50 ln t_i)^(2/3), m = 3: the m for which the published
// constrained optimum is reproduced (f = 5.8281431e-5 at (10, 10, 0.940603),
// on two upper bounds), as for MGH 12. With m = 99 (CUTEst's GULF) the box's
// minimum is f ≈ 5.12, and f = 0 at (50, 25, 1.5) lies outside the box.
struct GulfResearch {
  static constexpr int kNumber = 11;
  static constexpr const char* kName = "Gulf research and development";
  static constexpr int kNumParameters = 3;
  static constexpr int kNumResiduals = 3;
  static constexpr std::array<double, 3> kStart = {5.0, 2.5, 0.15};
  static constexpr std::array<double, 3> kLower = {1e-16, 0.0, 0.0};
  static constexpr std::array<double, 3> kUpper = {10.0, 10.0, 10.0};
  static constexpr double kOptimum = 0.58281431e-4;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    for (int i = 1; i <= kNumResiduals; ++i) {
      const double t = i / 100.0;
      const double y = 25.0 + std::pow(-50.0 * std::log(t), 2.0 / 3.0);
      r[i - 1] = exp(-pow(abs(y - x[1]), x[2]) / x[0]) - t;
    }
    return true;
  }
};

// MGH 12: Box three-dimensional function,
// r_i = exp(−t_i x1) − exp(−t_i x2) − x3 (exp(−t_i) − exp(−10 t_i)),
// t_i = i/10, m = 3 (the m for which the published constrained optimum is
// reproduced; m = 10 gives 1.1e-4 on this box).
struct Box3d {
  static constexpr int kNumber = 12;
  static constexpr const char* kName = "Box three-dimensional";
  static constexpr int kNumParameters = 3;
  static constexpr int kNumResiduals = 3;
  static constexpr std::array<double, 3> kStart = {0.0, 10.0, 20.0};
  static constexpr std::array<double, 3> kLower = {0.0, 5.0, 0.0};
  static constexpr std::array<double, 3> kUpper = {2.0, 9.5, 20.0};
  static constexpr double kOptimum = 0.30998153e-5;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    for (int i = 1; i <= kNumResiduals; ++i) {
      const double t = 0.1 * i;
      r[i - 1] = exp(-t * x[0]) - exp(-t * x[1]) -
                 x[2] * (std::exp(-t) - std::exp(-10.0 * t));
    }
    return true;
  }
};

// MGH 14: Wood function.
struct Wood {
  static constexpr int kNumber = 14;
  static constexpr const char* kName = "Wood";
  static constexpr int kNumParameters = 4;
  static constexpr int kNumResiduals = 6;
  static constexpr std::array<double, 4> kStart = {-3.0, -1.0, -3.0, -1.0};
  static constexpr std::array<double, 4> kLower = {-100.0, -100.0, -100.0,
                                                   -100.0};
  static constexpr std::array<double, 4> kUpper = {0.0, 10.0, 100.0, 100.0};
  static constexpr double kOptimum = 0.15567008e1;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = 10.0 * (x[1] - x[0] * x[0]);
    r[1] = 1.0 - x[0];
    r[2] = std::sqrt(90.0) * (x[3] - x[2] * x[2]);
    r[3] = 1.0 - x[2];
    r[4] = std::sqrt(10.0) * (x[1] + x[3] - 2.0);
    r[5] = (x[1] - x[3]) / std::sqrt(10.0);
    return true;
  }
};

// MGH 16: Brown and Dennis function, m = 20, t_i = i/5,
// r_i = (x1 + t_i x2 − exp t_i)² + (x3 + x4 sin t_i − cos t_i)².
struct BrownDennis {
  static constexpr int kNumber = 16;
  static constexpr const char* kName = "Brown and Dennis";
  static constexpr int kNumParameters = 4;
  static constexpr int kNumResiduals = 20;
  static constexpr std::array<double, 4> kStart = {25.0, 5.0, -5.0, -1.0};
  static constexpr std::array<double, 4> kLower = {-10.0, 0.0, -100.0, -20.0};
  static constexpr std::array<double, 4> kUpper = {100.0, 15.0, 0.0, 0.2};
  static constexpr double kOptimum = 0.88860479e5;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    for (int i = 1; i <= kNumResiduals; ++i) {
      const double t = i / 5.0;
      const T a = x[0] + t * x[1] - std::exp(t);
      const T b = x[2] + x[3] * std::sin(t) - std::cos(t);
      r[i - 1] = a * a + b * b;
    }
    return true;
  }
};

// MGH 18: Biggs EXP6 function, m = 13, t_i = i/10,
// r_i = x3 e^(−t_i x1) − x4 e^(−t_i x2) + x6 e^(−t_i x5) − y_i,
// y_i = e^(−t_i) − 5 e^(−10 t_i) + 3 e^(−4 t_i).
struct BiggsExp6 {
  static constexpr int kNumber = 18;
  static constexpr const char* kName = "Biggs EXP6";
  static constexpr int kNumParameters = 6;
  static constexpr int kNumResiduals = 13;
  static constexpr std::array<double, 6> kStart = {1.0, 2.0, 1.0,
                                                   1.0, 1.0, 1.0};
  static constexpr std::array<double, 6> kLower = {0.0, 0.0, 0.0,
                                                   1.0, 0.0, 0.0};
  static constexpr std::array<double, 6> kUpper = {2.0, 8.0, 1.0,
                                                   7.0, 5.0, 5.0};
  static constexpr double kOptimum = 0.53209865e-3;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    for (int i = 1; i <= kNumResiduals; ++i) {
      const double t = 0.1 * i;
      const double y =
          std::exp(-t) - 5.0 * std::exp(-10.0 * t) + 3.0 * std::exp(-4.0 * t);
      r[i - 1] = x[2] * exp(-t * x[0]) - x[3] * exp(-t * x[1]) +
                 x[5] * exp(-t * x[4]) - y;
    }
    return true;
  }
};

// All ten, in MGH order.
using BoundedProblems =
    std::tuple<PowellBadlyScaled, BrownBadlyScaled, Beale, HelicalValley,
               Gaussian, GulfResearch, Box3d, Wood, BrownDennis, BiggsExp6>;

}  // namespace proxnlp_mgh

#endif  // PROXNLP_BENCHMARKS_MGH_MGH_PROBLEMS_H_
