// The optimal control problem a unicycle MPC solves at every tick, as one
// proxnlp::Problem that is built once and re-solved: only the values of its
// constant blocks (the measured state, the control applied last) and of the
// tracked target positions change from tick to tick, never its structure.
//
// With N intervals, knots x_0 … x_N and controls u_0 … u_{N−1}:
//
//   minimise   ½ Σ_{k=1}^{N} q_k ‖p_k − p*(t + k dt)‖² + ½ Σ_{k<N} ‖u_k‖²_R
//   subject to x_{k+1} − F(x_k, u_k) = 0                 (3N equalities)
//              r² − ‖p_k − c‖² ≤ 0,  k = 1 … N           (N inequalities)
//              −Δ ≤ u_k − u_{k−1} ≤ Δ,  u_{−1} = applied  (2N box rows)
//              u_min ≤ u_k ≤ u_max                        (parameter bounds)
//              x_0 = measured state                       (constant block)
//
// with F the RK2 step of unicycle_model.h, p_k the position part of x_k, p*
// the target, q_k = q for k < N and q_N at the end of the horizon.
//
// The tracking and effort terms are Ceres residual blocks (linear, so the
// Gauss–Newton matrix is their exact Hessian); the constraints are
// proxnlp::AutoDiffFunctions, whose exact Hessians enter under EXACT.

#ifndef PROXNLP_BENCHMARKS_MPC_UNICYCLE_MPC_PROBLEM_H_
#define PROXNLP_BENCHMARKS_MPC_UNICYCLE_MPC_PROBLEM_H_

#include <algorithm>
#include <cmath>
#include <vector>

#include "ceres/autodiff_cost_function.h"
#include "ceres/problem.h"
#include "mpc/unicycle_model.h"
#include "proxnlp/proxnlp.h"

namespace proxnlp::benchmarks {

struct UnicycleMpcWeights {
  int num_intervals = 30;
  // q for the knots inside the horizon and q_N for its last knot: the end
  // weight keeps the prediction heading for the target rather than slowing
  // down as the horizon runs out.
  double position_weight = 1.0;
  double terminal_position_weight = 10.0;
  // R = diag(speed_weight, turn_rate_weight): small, so that tracking wins,
  // but nonzero, so that the controls are unique where the target is
  // unreachable within the horizon.
  double speed_weight = 1e-2;
  double turn_rate_weight = 1e-2;
};

namespace internal {

// √q (p_k − p*): reads the target through a pointer so that it can move
// without rebuilding the residual block.
struct PositionError {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = sqrt_weight * (x[0] - target[0]);
    r[1] = sqrt_weight * (x[1] - target[1]);
    return true;
  }
  const double* target;
  double sqrt_weight;
};

struct ControlEffort {
  template <typename T>
  bool operator()(const T* u, T* r) const {
    r[0] = sqrt_speed_weight * u[0];
    r[1] = sqrt_turn_rate_weight * u[1];
    return true;
  }
  double sqrt_speed_weight;
  double sqrt_turn_rate_weight;
};

// x_{k+1} − F(x_k, u_k).
struct ShootingDefect {
  template <typename T>
  bool operator()(const T* x, const T* u, const T* x_next, T* c) const {
    T predicted[3];
    UnicycleStep(time_step, x, u, predicted);
    for (int i = 0; i < 3; ++i) c[i] = x_next[i] - predicted[i];
    return true;
  }
  double time_step;
};

// r² − ‖p − c‖² ≤ 0: outside the disc.
struct ObstacleClearance {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    const T dx = x[0] - obstacle.center_x;
    const T dy = x[1] - obstacle.center_y;
    c[0] = obstacle.radius * obstacle.radius - (dx * dx + dy * dy);
    return true;
  }
  DiscObstacle obstacle;
};

// u_k − u_{k−1}, kept in a box.
struct ControlChange {
  template <typename T>
  bool operator()(const T* u, const T* u_before, T* c) const {
    c[0] = u[0] - u_before[0];
    c[1] = u[1] - u_before[1];
    return true;
  }
};

}  // namespace internal

class UnicycleMpcProblem {
 public:
  UnicycleMpcProblem(const UnicycleScenario& scenario,
                     const UnicycleMpcWeights& weights)
      : scenario_(scenario),
        n_(weights.num_intervals),
        states_(3 * (n_ + 1), 0.0),
        controls_(2 * n_, 0.0),
        applied_(2, 0.0),
        targets_(2 * (n_ + 1), 0.0) {
    const UnicycleLimits& limits = scenario.limits;
    ceres::Problem* objective = problem_.objective();
    objective->AddParameterBlock(state(0), 3);
    objective->SetParameterBlockConstant(state(0));
    objective->AddParameterBlock(applied_.data(), 2);
    objective->SetParameterBlockConstant(applied_.data());
    for (int k = 1; k <= n_; ++k) {
      const double weight = k < n_ ? weights.position_weight
                                   : weights.terminal_position_weight;
      objective->AddResidualBlock(
          new ceres::AutoDiffCostFunction<internal::PositionError, 2, 3>(
              new internal::PositionError{&targets_[2 * k],
                                          std::sqrt(weight)}),
          nullptr, state(k));
    }
    for (int k = 0; k < n_; ++k) {
      objective->AddResidualBlock(
          new ceres::AutoDiffCostFunction<internal::ControlEffort, 2, 2>(
              new internal::ControlEffort{std::sqrt(weights.speed_weight),
                                          std::sqrt(weights.turn_rate_weight)}),
          nullptr, control(k));
      objective->SetParameterLowerBound(control(k), 0, limits.min_speed);
      objective->SetParameterUpperBound(control(k), 0, limits.max_speed);
      objective->SetParameterLowerBound(control(k), 1, -limits.max_turn_rate);
      objective->SetParameterUpperBound(control(k), 1, limits.max_turn_rate);
    }
    const std::vector<double> max_change = {limits.max_speed_change,
                                            limits.max_turn_rate_change};
    const std::vector<double> min_change = {-max_change[0], -max_change[1]};
    for (int k = 0; k < n_; ++k) {
      defects_.push_back(problem_.AddEqualityConstraintBlock(
          new AutoDiffFunction<internal::ShootingDefect, 3, 3, 2, 3>(
              new internal::ShootingDefect{limits.time_step}),
          state(k), control(k), state(k + 1)));
      clearances_.push_back(problem_.AddInequalityConstraintBlock(
          new AutoDiffFunction<internal::ObstacleClearance, 1, 3>(
              new internal::ObstacleClearance{scenario.obstacle}),
          state(k + 1)));
      changes_.push_back(problem_.AddConstraintBlock(
          new AutoDiffFunction<internal::ControlChange, 2, 2, 2>(
              new internal::ControlChange),
          new BoxSet(min_change, max_change), control(k),
          k == 0 ? applied_.data() : control(k - 1)));
    }
  }

  UnicycleMpcProblem(const UnicycleMpcProblem&) = delete;
  UnicycleMpcProblem& operator=(const UnicycleMpcProblem&) = delete;

  // The data of one tick: the measured state becomes x_0, the control the
  // plant holds bounds the change of u_0, and the targets are those of the
  // horizon starting at the plant's time.
  void SetMeasurement(const UnicyclePlant& plant) {
    std::copy(plant.state, plant.state + 3, state(0));
    std::copy(plant.applied, plant.applied + 2, applied_.data());
    for (int k = 0; k <= n_; ++k) {
      scenario_.TargetPosition(
          plant.time + k * scenario_.limits.time_step, &targets_[2 * k]);
    }
  }

  // The simple guess of a solve with no history: every knot at x_0, every
  // control 0 (which satisfies the dynamics exactly), multipliers 0.
  void ColdStart() {
    for (int k = 1; k <= n_; ++k) std::copy(state(0), state(0) + 3, state(k));
    std::fill(controls_.begin(), controls_.end(), 0.0);
    for (int k = 0; k < n_; ++k) {
      problem_.SetMultipliers(defects_[k], std::vector<double>(3, 0.0));
      problem_.SetMultipliers(clearances_[k], std::vector<double>(1, 0.0));
      problem_.SetMultipliers(changes_[k], std::vector<double>(2, 0.0));
    }
  }

  // The receding-horizon warm start: the last solution and its multipliers
  // moved one step earlier. The last control is repeated and the last knot
  // predicted with it, so that the tail satisfies the dynamics. Call it
  // before SetMeasurement, which then overwrites x_0 with the plant's state.
  void ShiftWarmStart() {
    for (int k = 1; k < n_; ++k) {
      std::copy(state(k + 1), state(k + 1) + 3, state(k));
    }
    for (int k = 0; k + 1 < n_; ++k) {
      std::copy(control(k + 1), control(k + 1) + 2, control(k));
    }
    UnicycleStep(scenario_.limits.time_step, state(n_ - 1), control(n_ - 1),
                 state(n_));
    ShiftMultipliers(&defects_);
    ShiftMultipliers(&clearances_);
    ShiftMultipliers(&changes_);
  }

  Problem* problem() { return &problem_; }
  int num_intervals() const { return n_; }
  double* state(int k) { return &states_[3 * k]; }
  const double* state(int k) const { return &states_[3 * k]; }
  double* control(int k) { return &controls_[2 * k]; }
  const double* control(int k) const { return &controls_[2 * k]; }
  const double* target(int k) const { return &targets_[2 * k]; }

  // Largest violation of any constraint at the current values (defects,
  // obstacle, control changes, control bounds), computed here in double
  // from the model rather than read from the solver.
  double MaxViolation() const {
    const UnicycleLimits& limits = scenario_.limits;
    double violation = 0.0;
    for (int k = 0; k < n_; ++k) {
      double predicted[3];
      UnicycleStep(limits.time_step, state(k), control(k), predicted);
      for (int i = 0; i < 3; ++i) {
        violation = std::max(violation, std::abs(state(k + 1)[i] - predicted[i]));
      }
      const double dx = state(k + 1)[0] - scenario_.obstacle.center_x;
      const double dy = state(k + 1)[1] - scenario_.obstacle.center_y;
      violation = std::max(violation, scenario_.obstacle.radius -
                                          std::sqrt(dx * dx + dy * dy));
      const double* before = k == 0 ? applied_.data() : control(k - 1);
      violation = std::max({violation,
                            std::abs(control(k)[0] - before[0]) -
                                limits.max_speed_change,
                            std::abs(control(k)[1] - before[1]) -
                                limits.max_turn_rate_change});
      violation = std::max({violation, limits.min_speed - control(k)[0],
                            control(k)[0] - limits.max_speed,
                            std::abs(control(k)[1]) - limits.max_turn_rate});
    }
    return violation;
  }

 private:
  void ShiftMultipliers(std::vector<ConstraintBlockId>* ids) {
    for (size_t k = 0; k + 1 < ids->size(); ++k) {
      problem_.SetMultipliers((*ids)[k], problem_.GetMultipliers((*ids)[k + 1]));
    }
  }

  const UnicycleScenario scenario_;
  const int n_;
  // Every parameter block lives in these vectors, which are sized once, so
  // the pointers the problem holds stay valid.
  std::vector<double> states_;
  std::vector<double> controls_;
  std::vector<double> applied_;
  std::vector<double> targets_;
  Problem problem_;
  std::vector<ConstraintBlockId> defects_;
  std::vector<ConstraintBlockId> clearances_;
  std::vector<ConstraintBlockId> changes_;
};

}  // namespace proxnlp::benchmarks

#endif  // PROXNLP_BENCHMARKS_MPC_UNICYCLE_MPC_PROBLEM_H_
