#include "subproblem_stall.h"

namespace proxnlp::internal {

bool SubproblemStall::Update(double stationarity, double omega) {
  if (max_num_stalled_iterations_ <= 0) return false;
  if (!(stationarity >= kImprovement * best_)) {
    best_ = stationarity;
    num_stalled_ = 0;
    return false;
  }
  ++num_stalled_;
  return num_stalled_ >= max_num_stalled_iterations_ &&
         stationarity <= kOmegaRatio * omega;
}

}  // namespace proxnlp::internal
