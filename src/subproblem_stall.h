// Detects a subproblem that its Newton steps no longer solve: its
// stationarity measure has hovered just above the inner tolerance ω for
// several iterations without falling. The outer loop then treats the
// subproblem as solved as well as it can be, so that the BCL update (new
// multipliers, or a smaller μ) changes the merit, instead of repeating steps
// that do not get below ω.

#ifndef PROXNLP_SRC_SUBPROBLEM_STALL_H_
#define PROXNLP_SRC_SUBPROBLEM_STALL_H_

#include <limits>

namespace proxnlp::internal {

class SubproblemStall {
 public:
  // With max_num_stalled_iterations = 0 Update never reports a stall.
  explicit SubproblemStall(int max_num_stalled_iterations)
      : max_num_stalled_iterations_(max_num_stalled_iterations) {}

  bool enabled() const { return max_num_stalled_iterations_ > 0; }

  // A new subproblem (μ or λ_e changed): forgets the last one's measures.
  void Reset() {
    best_ = std::numeric_limits<double>::infinity();
    num_stalled_ = 0;
  }

  // Once per iteration, with the subproblem's stationarity measure at the
  // iterate and its tolerance ω. True when the measure has not fallen below
  // kImprovement × its best value for max_num_stalled_iterations
  // iterations in a row and is within kOmegaRatio × ω.
  bool Update(double stationarity, double omega);

  // The measure must fall by this factor to count as progress...
  static constexpr double kImprovement = 0.5;
  // ...and a stall is declared only this close to ω: far from it the
  // subproblem is not nearly solved, and an outer update there would judge
  // the multipliers on a point the steps are still moving.
  static constexpr double kOmegaRatio = 2.0;

 private:
  const int max_num_stalled_iterations_;
  double best_ = std::numeric_limits<double>::infinity();
  int num_stalled_ = 0;
};

}  // namespace proxnlp::internal

#endif  // PROXNLP_SRC_SUBPROBLEM_STALL_H_
