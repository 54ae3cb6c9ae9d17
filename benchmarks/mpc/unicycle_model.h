// The unicycle of the receding-horizon benchmark and of examples/mpc_unicycle:
// its discrete model (what the controller predicts with), the plant (what the
// closed loop integrates), and the scenario (a target moving on a circle, an
// obstacle between it and the robot's start).
//
// State x = (p_x, p_y, θ), control u = (v, ω):
//
//   ṗ_x = v cos θ,   ṗ_y = v sin θ,   θ̇ = ω.
//
// The model is one explicit-midpoint (RK2) step with u held over the step.
// The plant integrates the same equations exactly (circular arcs), so the
// controller sees a small model error, as a real one does, and a shifted
// previous solution is never exactly feasible for the next tick.
//
// Header-only: the example includes it without linking the benchmarks.

#ifndef PROXNLP_BENCHMARKS_MPC_UNICYCLE_MODEL_H_
#define PROXNLP_BENCHMARKS_MPC_UNICYCLE_MODEL_H_

#include <cmath>

namespace proxnlp::benchmarks {

struct UnicycleLimits {
  // Seconds per step of the model, of the plant and of the control loop.
  double time_step = 0.1;
  // Box on the controls.
  double min_speed = -0.5;
  double max_speed = 1.0;
  double max_turn_rate = 1.5;
  // Largest change of each control from one step to the next (an
  // acceleration limit: 1 m/s² and 4 rad/s² at 0.1 s).
  double max_speed_change = 0.1;
  double max_turn_rate_change = 0.4;
};

// x_next = F(x, u): one explicit-midpoint step of length dt. θ is linear in
// time for a constant ω, so the midpoint heading is exact; the error is in
// treating the path as straight at that heading.
template <typename T>
void UnicycleStep(double dt, const T* x, const T* u, T* next) {
  using std::cos;
  using std::sin;
  const T mid_heading = x[2] + (0.5 * dt) * u[1];
  next[0] = x[0] + dt * u[0] * cos(mid_heading);
  next[1] = x[1] + dt * u[0] * sin(mid_heading);
  next[2] = x[2] + dt * u[1];
}

// The plant: the exact flow of the unicycle over dt with u held (an arc of
// radius v/ω, or a straight segment when ω is negligible).
inline void UnicyclePlantStep(double dt, const double* x, const double* u,
                              double* next) {
  const double v = u[0];
  const double w = u[1];
  const double heading = x[2] + dt * w;
  if (std::abs(w) < 1e-9) {
    next[0] = x[0] + dt * v * std::cos(x[2]);
    next[1] = x[1] + dt * v * std::sin(x[2]);
  } else {
    next[0] = x[0] + v / w * (std::sin(heading) - std::sin(x[2]));
    next[1] = x[1] - v / w * (std::cos(heading) - std::cos(x[2]));
  }
  next[2] = heading;
}

// A disc the robot's knots must stay out of.
struct DiscObstacle {
  double center_x = -2.2;
  double center_y = -2.35;
  double radius = 0.5;
};

// Everything the closed loop needs besides the controller's weights.
struct UnicycleScenario {
  UnicycleLimits limits;
  DiscObstacle obstacle;
  // The robot starts at rest at this state.
  double start[3] = {-4.0, -2.5, 0.0};
  // The target runs counter-clockwise on a circle: position at time t is
  // center + radius (cos(phase + rate t), sin(phase + rate t)), a speed of
  // radius · rate = 0.5 m/s, half the robot's top speed.
  double target_center_x = 0.0;
  double target_center_y = 0.0;
  double target_radius = 2.0;
  double target_phase = -M_PI / 2.0;
  double target_rate = 0.25;
  // Control ticks of the closed loop.
  int num_ticks = 100;

  void TargetPosition(double t, double* p) const {
    const double angle = target_phase + target_rate * t;
    p[0] = target_center_x + target_radius * std::cos(angle);
    p[1] = target_center_y + target_radius * std::sin(angle);
  }
};

// The plant's side of the closed loop: its state, the control applied last
// (the controller's rate limits refer to it) and the time.
struct UnicyclePlant {
  explicit UnicyclePlant(const UnicycleScenario& scenario)
      : time_step(scenario.limits.time_step) {
    for (int i = 0; i < 3; ++i) state[i] = scenario.start[i];
  }

  // Holds u for one tick.
  void Apply(const double* u) {
    double next[3];
    UnicyclePlantStep(time_step, state, u, next);
    for (int i = 0; i < 3; ++i) state[i] = next[i];
    applied[0] = u[0];
    applied[1] = u[1];
    time += time_step;
  }

  double time_step;
  double state[3];
  double applied[2] = {0.0, 0.0};
  double time = 0.0;
};

}  // namespace proxnlp::benchmarks

#endif  // PROXNLP_BENCHMARKS_MPC_UNICYCLE_MODEL_H_
