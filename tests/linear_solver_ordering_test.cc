// SPARSE_SCHUR's elimination group: found automatically and reported in the
// Summary, or given by Solver::Options::linear_solver_ordering as Ceres's
// linear_solver_ordering.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ceres/ceres.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proxnlp/proxnlp.h"

namespace proxnlp {
namespace {

using ::testing::HasSubstr;

// A point seen by a camera (translations only: r = p − c − offset).
struct Sighting {
  template <typename T>
  bool operator()(const T* camera, const T* point, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = point[i] - camera[i] - T(offset[i]);
    return true;
  }
  double offset[3];
};

// ‖a − b‖² = 4.
struct CameraDistance {
  template <typename T>
  bool operator()(const T* a, const T* b, T* c) const {
    c[0] = (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
           (a[2] - b[2]) * (a[2] - b[2]) - T(4.0);
    return true;
  }
};

// Three cameras (the first constant) and kNumPoints points, every point seen
// by every camera, and the distance of cameras 1 and 2 fixed: large enough
// for AUTO to leave the dense solver.
class OrderingTest : public ::testing::Test {
 protected:
  static constexpr int kNumCameras = 3;
  static constexpr int kNumPoints = 80;

  void SetUp() override {
    cameras_.assign(kNumCameras, std::vector<double>(3, 0.0));
    cameras_[2][0] = 1.0;
    points_.assign(kNumPoints, std::vector<double>(3, 0.0));
    for (int p = 0; p < kNumPoints; ++p) {
      for (int c = 0; c < kNumCameras; ++c) {
        auto* sighting = new Sighting{{0.01 * p, 0.2 * c, 0.05 * (p + c)}};
        ceres_problem_.AddResidualBlock(
            new ceres::AutoDiffCostFunction<Sighting, 3, 3, 3>(sighting),
            nullptr, cameras_[c].data(), points_[p].data());
      }
    }
    ceres_problem_.SetParameterBlockConstant(cameras_[0].data());
    problem_ = std::make_unique<Problem>(&ceres_problem_);
    problem_->AddEqualityConstraintBlock(
        new AutoDiffFunction<CameraDistance, 1, 3, 3>(new CameraDistance),
        {cameras_[1].data(), cameras_[2].data()});
  }

  std::vector<double> State() const {
    std::vector<double> state;
    for (const auto& v : cameras_) state.insert(state.end(), v.begin(), v.end());
    for (const auto& v : points_) state.insert(state.end(), v.begin(), v.end());
    return state;
  }
  void SetState(const std::vector<double>& state) {
    size_t k = 0;
    for (auto& v : cameras_) {
      for (double& value : v) value = state[k++];
    }
    for (auto& v : points_) {
      for (double& value : v) value = state[k++];
    }
  }

  // Points in group 0, cameras in group 1.
  std::shared_ptr<ceres::ParameterBlockOrdering> PointsFirst() {
    auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
    for (auto& point : points_) ordering->AddElementToGroup(point.data(), 0);
    for (auto& camera : cameras_) ordering->AddElementToGroup(camera.data(), 1);
    return ordering;
  }

  std::vector<std::vector<double>> cameras_;
  std::vector<std::vector<double>> points_;
  ceres::Problem ceres_problem_;
  std::unique_ptr<Problem> problem_;
};

double MaxDifference(const std::vector<double>& a,
                     const std::vector<double>& b) {
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

// Without an ordering the group is found, and reported, by the solver.
TEST_F(OrderingTest, TheAutomaticGroupIsReportedInTheSummary) {
  for (const LinearSolverType type :
       {LinearSolverType::SPARSE_SCHUR, LinearSolverType::SPARSE_CHOLESKY}) {
    SCOPED_TRACE(ToString(type));
    Solver::Options options;
    options.linear_solver_type = type;
    Solver::Summary summary;
    Solve(options, problem_.get(), &summary);
    ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
        << summary.message;
    const bool schur = type == LinearSolverType::SPARSE_SCHUR;
    // The points are the group; the cameras share them and the constraint.
    EXPECT_EQ(summary.num_eliminated_blocks, schur ? kNumPoints : 0);
    EXPECT_EQ(summary.num_eliminated_parameters, schur ? 3 * kNumPoints : 0);
    EXPECT_EQ(summary.FullReport().find("Eliminated blocks") !=
                  std::string::npos,
              schur);
    double distance2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      distance2 += (cameras_[1][i] - cameras_[2][i]) *
                   (cameras_[1][i] - cameras_[2][i]);
    }
    EXPECT_NEAR(distance2, 4.0, 1e-6);
  }
}

TEST_F(OrderingTest, PointsFirstEliminatesThePointsAndMatchesAutomatic) {
  const std::vector<double> start = State();
  Solver::Options options;
  options.linear_solver_type = LinearSolverType::SPARSE_SCHUR;
  options.primal_tolerance = options.dual_tolerance = 1e-10;
  Solver::Summary automatic;
  Solve(options, problem_.get(), &automatic);
  ASSERT_EQ(automatic.termination_type, TerminationType::CONVERGENCE)
      << automatic.message;
  const std::vector<double> solution = State();

  SetState(start);
  options.linear_solver_ordering = PointsFirst();
  Solver::Summary given;
  Solve(options, problem_.get(), &given);
  ASSERT_EQ(given.termination_type, TerminationType::CONVERGENCE)
      << given.message;
  EXPECT_EQ(given.num_eliminated_blocks, kNumPoints);
  EXPECT_EQ(given.num_eliminated_parameters, 3 * kNumPoints);
  EXPECT_LT(MaxDifference(State(), solution), 1e-8);
}

TEST_F(OrderingTest, CamerasFirstEliminatesTheCamerasThatShareNothing) {
  // Without the distance constraint the two free cameras share no block:
  // they can be the group, and the points the reduced system.
  ceres::Problem ceres_problem;
  std::vector<std::vector<double>> cameras(kNumCameras,
                                           std::vector<double>(3, 0.0));
  std::vector<std::vector<double>> points(kNumPoints,
                                          std::vector<double>(3, 0.0));
  for (int p = 0; p < kNumPoints; ++p) {
    for (int c = 0; c < kNumCameras; ++c) {
      auto* sighting = new Sighting{{0.01 * p, 0.2 * c, 0.05 * (p + c)}};
      ceres_problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<Sighting, 3, 3, 3>(sighting),
          nullptr, cameras[c].data(), points[p].data());
    }
  }
  ceres_problem.SetParameterBlockConstant(cameras[0].data());
  Problem problem(&ceres_problem);
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  for (auto& camera : cameras) ordering->AddElementToGroup(camera.data(), 0);
  for (auto& point : points) ordering->AddElementToGroup(point.data(), 1);
  Solver::Options options;
  options.linear_solver_ordering = ordering;  // under AUTO
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  ASSERT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.message;
  EXPECT_EQ(summary.linear_solver_type_used, LinearSolverType::SPARSE_SCHUR);
  // Camera 0 is constant: skipped.
  EXPECT_EQ(summary.num_eliminated_blocks, 2);
  EXPECT_EQ(summary.num_eliminated_parameters, 6);
  // The least-squares solution: with camera 0 fixed at 0, each point sits
  // at the mean of its three sightings' predictions.
  for (int p = 0; p < kNumPoints; ++p) {
    double predicted = 0.0;
    for (int c = 0; c < kNumCameras; ++c) {
      predicted += cameras[c][0] + 0.01 * p;
    }
    EXPECT_NEAR(points[p][0], predicted / kNumCameras, 1e-8);
  }
}

TEST_F(OrderingTest, BlocksSharingAConstraintCannotBeEliminatedTogether) {
  const std::vector<double> start = State();
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  ordering->AddElementToGroup(cameras_[1].data(), 0);
  ordering->AddElementToGroup(cameras_[2].data(), 0);
  for (auto& point : points_) ordering->AddElementToGroup(point.data(), 1);
  Solver::Options options;
  options.linear_solver_ordering = ordering;
  Solver::Summary summary;
  Solve(options, problem_.get(), &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message, HasSubstr("linear_solver_ordering"));
  EXPECT_THAT(summary.message, HasSubstr("constraint block #1"));
  EXPECT_THAT(summary.message, HasSubstr("must not share"));
  EXPECT_EQ(State(), start);  // the user's values are left as they were

  // Corrected, the same Problem solves.
  options.linear_solver_ordering = PointsFirst();
  Solve(options, problem_.get(), &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.message;
}

TEST_F(OrderingTest, ABlockOutsideTheProblemIsNamed) {
  double stranger[3] = {0.0, 0.0, 0.0};
  auto ordering = PointsFirst();
  ordering->AddElementToGroup(stranger, 0);
  Solver::Options options;
  options.linear_solver_type = LinearSolverType::SPARSE_SCHUR;
  options.linear_solver_ordering = ordering;
  Solver::Summary summary;
  Solve(options, problem_.get(), &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message, HasSubstr("not a parameter block"));
}

TEST_F(OrderingTest, OtherLinearSolversIgnoreIt) {
  Solver::Options options;
  options.linear_solver_type = LinearSolverType::SPARSE_CHOLESKY;
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  ordering->AddElementToGroup(cameras_[1].data(), 0);
  ordering->AddElementToGroup(cameras_[2].data(), 0);
  options.linear_solver_ordering = ordering;  // invalid for Schur
  Solver::Summary summary;
  Solve(options, problem_.get(), &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::CONVERGENCE)
      << summary.message;
  EXPECT_EQ(summary.num_eliminated_blocks, 0);
}

}  // namespace
}  // namespace proxnlp
