// Big-noise starts for the pose-graph benchmark: the start a SLAM front end
// with poor odometry would give. The datasets' own starts are mostly close
// to their solutions; a solver's globalisation shows on starts that are not
// (the "big noise" sphere of the literature is made the same way).

#ifndef PROXNLP_BENCHMARKS_POSE_GRAPH_NOISY_START_H_
#define PROXNLP_BENCHMARKS_POSE_GRAPH_NOISY_START_H_

#include <cstdint>

#include "g2o_reader.h"

namespace proxnlp::benchmarks {

struct StartNoise {
  // Standard deviation of the angle of each step's rotation error
  // (radians; about a uniformly random axis in 3D).
  double rotation_sigma = 0.0;
  // Standard deviation of each coordinate of each step's translation error,
  // relative to the step's length.
  double translation_sigma = 0.0;
  uint64_t seed = 1;
};

// Replaces the start by the odometry of the given start chained from pose 0
// with errors: pose i+1 = pose i ∘ (noise ∘ (pose i⁻¹ pose i+1)), so the
// errors accumulate along the chain as drift does. Pose 0 (the gauge) is
// kept; the edges are not changed. Deterministic for a seed.
void ChainNoisyOdometry(const StartNoise& noise, PoseGraph2d* graph);
void ChainNoisyOdometry(const StartNoise& noise, PoseGraph3d* graph);

}  // namespace proxnlp::benchmarks

#endif  // PROXNLP_BENCHMARKS_POSE_GRAPH_NOISY_START_H_
