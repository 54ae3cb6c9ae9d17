#include "noisy_start.h"

#include <cmath>
#include <random>
#include <vector>

namespace proxnlp::benchmarks {
namespace {

// The relative poses of consecutive poses of the given start.
template <typename PoseType>
std::vector<PoseType> Steps(const std::vector<PoseType>& poses) {
  std::vector<PoseType> steps;
  for (size_t i = 0; i + 1 < poses.size(); ++i) {
    steps.push_back(Compose(Inverse(poses[i]), poses[i + 1]));
  }
  return steps;
}

}  // namespace

void ChainNoisyOdometry(const StartNoise& noise, PoseGraph2d* graph) {
  std::mt19937_64 random(noise.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const std::vector<Pose2d> steps = Steps(graph->poses);
  for (size_t i = 0; i < steps.size(); ++i) {
    Pose2d step = steps[i];
    const double length = std::hypot(step.x, step.y);
    step.x += noise.translation_sigma * length * normal(random);
    step.y += noise.translation_sigma * length * normal(random);
    step.theta += noise.rotation_sigma * normal(random);
    graph->poses[i + 1] = Compose(graph->poses[i], step);
  }
}

void ChainNoisyOdometry(const StartNoise& noise, PoseGraph3d* graph) {
  std::mt19937_64 random(noise.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const std::vector<Pose3d> steps = Steps(graph->poses);
  for (size_t i = 0; i < steps.size(); ++i) {
    Pose3d step = steps[i];
    const double length = step.p.norm();
    for (int k = 0; k < 3; ++k) {
      step.p[k] += noise.translation_sigma * length * normal(random);
    }
    Eigen::Vector3d axis(normal(random), normal(random), normal(random));
    if (axis.norm() > 0.0) axis.normalize();
    const double angle = noise.rotation_sigma * normal(random);
    step.q = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)) * step.q)
                 .normalized();
    graph->poses[i + 1] = Compose(graph->poses[i], step);
  }
}

}  // namespace proxnlp::benchmarks
