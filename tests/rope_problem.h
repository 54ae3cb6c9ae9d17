// A hanging rope for the tests of second derivatives of any CostFunction:
// num_points points in the plane, the two ends fixed at (0, 0) and
// (span, 0), each segment at most `segment_length` long (inequalities over
// two blocks), the total length equal to `total_length` (one equality over
// every block), and the potential energy Σ y_i of the points minimised
// (linear objective terms, so that all the curvature of the Lagrangian is
// the constraints'). The same constraints can be written as every kind of
// ceres::CostFunction, so that the solver's work can be compared by kind.

#ifndef PROXNLP_TESTS_ROPE_PROBLEM_H_
#define PROXNLP_TESTS_ROPE_PROBLEM_H_

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ceres/autodiff_cost_function.h"
#include "ceres/dynamic_autodiff_cost_function.h"
#include "ceres/dynamic_numeric_diff_cost_function.h"
#include "ceres/numeric_diff_cost_function.h"
#include "ceres/problem.h"
#include "ceres/sized_cost_function.h"
#include "proxnlp/autodiff_function.h"
#include "proxnlp/dynamic_autodiff_function.h"
#include "proxnlp/problem.h"
#include "proxnlp/solver.h"

namespace proxnlp::testing {

// c = ‖q − p‖² − ℓ² (≤ 0).
struct SegmentLength {
  template <typename T>
  bool operator()(const T* p, const T* q, T* c) const {
    const T dx = q[0] - p[0];
    const T dy = q[1] - p[1];
    c[0] = dx * dx + dy * dy - length * length;
    return true;
  }
  double length;
};

// c = Σ_i ‖p_{i+1} − p_i‖ − L over num_points blocks of 2: a functor for
// ceres::DynamicAutoDiffCostFunction.
struct TotalLength {
  template <typename T>
  bool operator()(T const* const* p, T* c) const {
    c[0] = T(-length);
    for (int i = 0; i + 1 < num_points; ++i) {
      const T dx = p[i + 1][0] - p[i][0];
      const T dy = p[i + 1][1] - p[i][1];
      c[0] += sqrt(dx * dx + dy * dy);
    }
    return true;
  }
  int num_points;
  double length;
};

// TotalLength for eight fixed-size blocks (AutoDiffFunction).
struct TotalLengthOfEight {
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, const T* p3,
                  const T* p4, const T* p5, const T* p6, const T* p7,
                  T* c) const {
    const T* p[] = {p0, p1, p2, p3, p4, p5, p6, p7};
    return TotalLength{8, length}(p, c);
  }
  double length;
};

// The segment constraint with hand-written derivatives.
class AnalyticSegmentLength final : public ceres::SizedCostFunction<1, 2, 2> {
 public:
  explicit AnalyticSegmentLength(double length) : length_(length) {}
  bool Evaluate(double const* const* x, double* c,
                double** jacobians) const override {
    const double dx = x[1][0] - x[0][0];
    const double dy = x[1][1] - x[0][1];
    c[0] = dx * dx + dy * dy - length_ * length_;
    if (jacobians == nullptr) return true;
    for (int b = 0; b < 2; ++b) {
      if (jacobians[b] == nullptr) continue;
      const double sign = b == 0 ? -2.0 : 2.0;
      jacobians[b][0] = sign * dx;
      jacobians[b][1] = sign * dy;
    }
    return true;
  }

 private:
  double length_;
};

// The total length with hand-written derivatives, over num_points blocks.
class AnalyticTotalLength final : public ceres::CostFunction {
 public:
  AnalyticTotalLength(int num_points, double length) : length_(length) {
    set_num_residuals(1);
    for (int i = 0; i < num_points; ++i) {
      mutable_parameter_block_sizes()->push_back(2);
    }
  }
  bool Evaluate(double const* const* x, double* c,
                double** jacobians) const override {
    const int n = static_cast<int>(parameter_block_sizes().size());
    if (jacobians != nullptr) {
      for (int i = 0; i < n; ++i) {
        if (jacobians[i] != nullptr) jacobians[i][0] = jacobians[i][1] = 0.0;
      }
    }
    c[0] = -length_;
    for (int i = 0; i + 1 < n; ++i) {
      const double dx = x[i + 1][0] - x[i][0];
      const double dy = x[i + 1][1] - x[i][1];
      const double norm = std::sqrt(dx * dx + dy * dy);
      c[0] += norm;
      if (jacobians == nullptr) continue;
      for (int b : {i, i + 1}) {
        if (jacobians[b] == nullptr) continue;
        const double sign = b == i ? -1.0 : 1.0;
        jacobians[b][0] += sign * dx / norm;
        jacobians[b][1] += sign * dy / norm;
      }
    }
    return true;
  }

 private:
  double length_;
};

// y, the height of a point: the potential energy of a unit mass.
struct Height {
  template <typename T>
  bool operator()(const T* p, T* g) const {
    g[0] = p[1];
    return true;
  }
};

// How the constraints are written.
enum class RopeConstraints {
  kAutoDiffFunction,         // proxnlp::AutoDiffFunction (8 points only)
  kDynamicAutoDiffFunction,  // proxnlp::DynamicAutoDiffFunction
  kCeresAutoDiff,            // ceres::AutoDiffCostFunction (segments)
                             // and DynamicAutoDiffCostFunction (total)
  kCeresDynamicAutoDiff,     // ceres::DynamicAutoDiffCostFunction
  kNumericDiff,              // ceres::NumericDiffCostFunction and
                             // DynamicNumericDiffCostFunction
  kAnalytic,                 // hand-written derivatives
};

inline std::string ToString(RopeConstraints kind) {
  switch (kind) {
    case RopeConstraints::kAutoDiffFunction:
      return "AutoDiffFunction";
    case RopeConstraints::kDynamicAutoDiffFunction:
      return "DynamicAutoDiffFunction";
    case RopeConstraints::kCeresAutoDiff:
      return "CeresAutoDiff";
    case RopeConstraints::kCeresDynamicAutoDiff:
      return "CeresDynamicAutoDiff";
    case RopeConstraints::kNumericDiff:
      return "NumericDiff";
    case RopeConstraints::kAnalytic:
      return "Analytic";
  }
  return "?";
}

class Rope {
 public:
  // Segments of at most 1, total length 0.9 of their sum, ends 0.6 of the
  // total length apart; starts on a sine arc of the right total length.
  Rope(int num_points, RopeConstraints kind)
      : num_points_(num_points), points_(num_points, std::vector<double>(2)) {
    const int segments = num_points - 1;
    total_length_ = 0.9 * segments;
    const double span = 0.6 * total_length_;
    // The arc's depth, by bisection on its length.
    double shallow = 0.0, deep = total_length_;
    for (int iteration = 0; iteration < 100; ++iteration) {
      PlaceOnArc(span, 0.5 * (shallow + deep));
      (ArcLength() < total_length_ ? shallow : deep) = 0.5 * (shallow + deep);
    }
    std::vector<double*> all;
    for (auto& p : points_) all.push_back(p.data());
    for (int i = 0; i + 1 < num_points; ++i) {
      // 0.8 ≤ ‖p_{i+1} − p_i‖ ≤ 1, as 0.8² − 1 ≤ c ≤ 0.
      problem_.AddConstraintBlock(NewSegment(kind),
                                  new BoxSet({0.64 - 1.0}, {0.0}),
                                  {all[i], all[i + 1]});
    }
    problem_.AddEqualityConstraintBlock(NewTotal(kind), all);
    for (int i = 1; i + 1 < num_points; ++i) {
      problem_.AddObjectiveTerm(new AutoDiffFunction<Height, 1, 2>(new Height),
                                {all[i]});
    }
    problem_.objective()->SetParameterBlockConstant(all.front());
    problem_.objective()->SetParameterBlockConstant(all.back());
  }

  // The problem borrows the points.
  Rope(const Rope&) = delete;
  Rope& operator=(const Rope&) = delete;

  Problem* problem() { return &problem_; }
  const std::vector<std::vector<double>>& points() const { return points_; }

  // Points at x = span t, y = −depth sin(πt), t = i / (num_points − 1).
  void PlaceOnArc(double span, double depth) {
    for (int i = 0; i < num_points_; ++i) {
      const double t = static_cast<double>(i) / (num_points_ - 1);
      points_[i][0] = span * t;
      points_[i][1] = -depth * std::sin(M_PI * t);
    }
  }

  double ArcLength() const {
    double length = 0.0;
    for (int i = 0; i + 1 < num_points_; ++i) {
      length += std::hypot(points_[i + 1][0] - points_[i][0],
                           points_[i + 1][1] - points_[i][1]);
    }
    return length;
  }

  // Largest violation of the constraints at the current points.
  double MaxViolation() const {
    double violation = 0.0;
    double total = -total_length_;
    for (int i = 0; i + 1 < num_points_; ++i) {
      const double length = std::hypot(points_[i + 1][0] - points_[i][0],
                                       points_[i + 1][1] - points_[i][1]);
      total += length;
      violation = std::max(violation, length * length - 1.0);
    }
    return std::max(violation, std::abs(total));
  }

 private:
  ceres::CostFunction* NewSegment(RopeConstraints kind) const {
    const SegmentLength segment{1.0};
    switch (kind) {
      case RopeConstraints::kAutoDiffFunction:
        return new AutoDiffFunction<SegmentLength, 1, 2, 2>(
            new SegmentLength(segment));
      case RopeConstraints::kCeresAutoDiff:
        return new ceres::AutoDiffCostFunction<SegmentLength, 1, 2, 2>(
            new SegmentLength(segment));
      case RopeConstraints::kNumericDiff:
        return new ceres::NumericDiffCostFunction<SegmentLength, ceres::CENTRAL,
                                                  1, 2, 2>(
            new SegmentLength(segment));
      case RopeConstraints::kAnalytic:
        return new AnalyticSegmentLength(1.0);
      case RopeConstraints::kDynamicAutoDiffFunction:
        return WithBlocks(new DynamicAutoDiffFunction<Pair>(new Pair{segment}),
                          2);
      case RopeConstraints::kCeresDynamicAutoDiff:
        return WithBlocks(
            new ceres::DynamicAutoDiffCostFunction<Pair>(new Pair{segment}), 2);
    }
    return nullptr;
  }

  ceres::CostFunction* NewTotal(RopeConstraints kind) const {
    const TotalLength total{num_points_, total_length_};
    switch (kind) {
      case RopeConstraints::kAutoDiffFunction:
        if (num_points_ != 8) return nullptr;
        return new AutoDiffFunction<TotalLengthOfEight, 1, 2, 2, 2, 2, 2, 2, 2,
                                    2>(new TotalLengthOfEight{total_length_});
      case RopeConstraints::kDynamicAutoDiffFunction:
        return WithBlocks(
            new DynamicAutoDiffFunction<TotalLength>(new TotalLength(total)),
            num_points_);
      case RopeConstraints::kCeresAutoDiff:
      case RopeConstraints::kCeresDynamicAutoDiff:
        return WithBlocks(new ceres::DynamicAutoDiffCostFunction<TotalLength>(
                              new TotalLength(total)),
                          num_points_);
      case RopeConstraints::kNumericDiff:
        return WithBlocks(
            new ceres::DynamicNumericDiffCostFunction<TotalLength>(
                new TotalLength(total)),
            num_points_);
      case RopeConstraints::kAnalytic:
        return new AnalyticTotalLength(num_points_, total_length_);
    }
    return nullptr;
  }

  // SegmentLength as a functor of two dynamic blocks.
  struct Pair {
    template <typename T>
    bool operator()(T const* const* p, T* c) const {
      return segment(p[0], p[1], c);
    }
    SegmentLength segment;
  };

  template <typename Function>
  static Function* WithBlocks(Function* function, int num_blocks) {
    for (int i = 0; i < num_blocks; ++i) function->AddParameterBlock(2);
    function->SetNumResiduals(1);
    return function;
  }

  int num_points_;
  double total_length_;
  std::vector<std::vector<double>> points_;
  Problem problem_;
};

}  // namespace proxnlp::testing

#endif  // PROXNLP_TESTS_ROPE_PROBLEM_H_
