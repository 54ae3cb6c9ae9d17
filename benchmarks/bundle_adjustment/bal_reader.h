// Reader of the BAL text format (Agarwal et al., "Bundle adjustment in the
// large"): a header "num_cameras num_points num_observations", then one line
// "camera point x y" per observation, then 9 numbers per camera (angle-axis
// rotation, translation, focal length, k1, k2: Snavely's model) and 3 per
// point, whitespace-separated.

#ifndef PROXNLP_BENCHMARKS_BUNDLE_ADJUSTMENT_BAL_READER_H_
#define PROXNLP_BENCHMARKS_BUNDLE_ADJUSTMENT_BAL_READER_H_

#include <string>
#include <vector>

namespace proxnlp::benchmarks {

struct BalObservation {
  int camera = 0;
  int point = 0;
  double x = 0.0;
  double y = 0.0;
};

struct BalProblem {
  int num_cameras = 0;
  int num_points = 0;
  std::vector<BalObservation> observations;
  std::vector<double> cameras;  // 9 per camera
  std::vector<double> points;   // 3 per point
};

// False, with `error` naming what is wrong (missing numbers, an index out of
// range), when the file cannot be read as a BAL problem.
bool ReadBalProblem(const std::string& path, BalProblem* problem,
                    std::string* error);

}  // namespace proxnlp::benchmarks

#endif  // PROXNLP_BENCHMARKS_BUNDLE_ADJUSTMENT_BAL_READER_H_
