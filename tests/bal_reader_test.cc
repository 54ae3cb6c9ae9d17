// The BAL reader of benchmarks/bundle_adjustment on a tiny file written
// here, and on malformed ones.

#include "bundle_adjustment/bal_reader.h"

#include <cstdio>
#include <fstream>
#include <string>

#include "gtest/gtest.h"

namespace proxnlp::benchmarks {
namespace {

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(BalReader, ReadsATinyProblem) {
  const std::string path = WriteFile("tiny.bal",
                                     "2 3 4\n"
                                     "0 0 -1.5 2.25\n"
                                     "1 0 3e-1 -4\n"
                                     "1 1 5 6\n"
                                     "0 2 7 8\n"
                                     "0.1 0.2 0.3 1 2 3 500 -0.1 0.01\n"
                                     "0.4 0.5 0.6 4 5 6 600 -0.2 0.02\n"
                                     "1 2 3\n4 5 6\n7 8 9\n");
  BalProblem problem;
  std::string error;
  ASSERT_TRUE(ReadBalProblem(path, &problem, &error)) << error;
  EXPECT_EQ(problem.num_cameras, 2);
  EXPECT_EQ(problem.num_points, 3);
  ASSERT_EQ(problem.observations.size(), 4u);
  EXPECT_EQ(problem.observations[1].camera, 1);
  EXPECT_EQ(problem.observations[1].point, 0);
  EXPECT_DOUBLE_EQ(problem.observations[1].x, 0.3);
  EXPECT_DOUBLE_EQ(problem.observations[1].y, -4.0);
  ASSERT_EQ(problem.cameras.size(), 18u);
  EXPECT_DOUBLE_EQ(problem.cameras[9 + 6], 600.0);
  ASSERT_EQ(problem.points.size(), 9u);
  EXPECT_DOUBLE_EQ(problem.points[8], 9.0);
  std::remove(path.c_str());
}

TEST(BalReader, RejectsAnIndexOutOfRange) {
  const std::string path =
      WriteFile("bad_index.bal", "1 1 1\n0 1 0 0\n0 0 0 0 0 0 1 0 0\n0 0 0\n");
  BalProblem problem;
  std::string error;
  EXPECT_FALSE(ReadBalProblem(path, &problem, &error));
  EXPECT_NE(error.find("out of range"), std::string::npos) << error;
  std::remove(path.c_str());
}

TEST(BalReader, RejectsATruncatedFile) {
  const std::string path =
      WriteFile("truncated.bal", "1 1 1\n0 0 1 2\n0 0 0 0 0 0 1\n");
  BalProblem problem;
  std::string error;
  EXPECT_FALSE(ReadBalProblem(path, &problem, &error));
  EXPECT_NE(error.find("camera parameters"), std::string::npos) << error;
  std::remove(path.c_str());
}

TEST(BalReader, RejectsAMissingFile) {
  BalProblem problem;
  std::string error;
  EXPECT_FALSE(ReadBalProblem("/nonexistent/x.bal", &problem, &error));
}

}  // namespace
}  // namespace proxnlp::benchmarks
