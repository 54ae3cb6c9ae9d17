#include "bundle_adjustment/bal_reader.h"

#include <fstream>
#include <string>

namespace proxnlp::benchmarks {

bool ReadBalProblem(const std::string& path, BalProblem* problem,
                    std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot open " + path;
    return false;
  }
  int num_observations = 0;
  if (!(in >> problem->num_cameras >> problem->num_points >>
        num_observations) ||
      problem->num_cameras < 0 || problem->num_points < 0 ||
      num_observations < 0) {
    *error = path + ": bad header";
    return false;
  }
  problem->observations.resize(num_observations);
  for (int k = 0; k < num_observations; ++k) {
    BalObservation& o = problem->observations[k];
    if (!(in >> o.camera >> o.point >> o.x >> o.y)) {
      *error = path + ": observation " + std::to_string(k) + " is incomplete";
      return false;
    }
    if (o.camera < 0 || o.camera >= problem->num_cameras || o.point < 0 ||
        o.point >= problem->num_points) {
      *error = path + ": observation " + std::to_string(k) +
               " refers to a camera or point out of range";
      return false;
    }
  }
  problem->cameras.resize(9 * static_cast<size_t>(problem->num_cameras));
  for (double& value : problem->cameras) {
    if (!(in >> value)) {
      *error = path + ": camera parameters are incomplete";
      return false;
    }
  }
  problem->points.resize(3 * static_cast<size_t>(problem->num_points));
  for (double& value : problem->points) {
    if (!(in >> value)) {
      *error = path + ": point parameters are incomplete";
      return false;
    }
  }
  return true;
}

}  // namespace proxnlp::benchmarks
