// Tests of ToString for the public enums.

#include "proxnlp/types.h"

#include <string>

#include "gtest/gtest.h"

namespace proxnlp {
namespace {

TEST(ToString, TerminationType) {
  EXPECT_STREQ(ToString(TerminationType::CONVERGENCE), "CONVERGENCE");
  EXPECT_STREQ(ToString(TerminationType::NO_CONVERGENCE), "NO_CONVERGENCE");
  EXPECT_STREQ(ToString(TerminationType::INFEASIBLE), "INFEASIBLE");
  EXPECT_STREQ(ToString(TerminationType::FAILURE), "FAILURE");
  EXPECT_STREQ(ToString(TerminationType::USER_SUCCESS), "USER_SUCCESS");
  EXPECT_STREQ(ToString(TerminationType::USER_FAILURE), "USER_FAILURE");
}

TEST(ToString, HessianApproximation) {
  EXPECT_STREQ(ToString(HessianApproximation::GAUSS_NEWTON), "GAUSS_NEWTON");
  EXPECT_STREQ(ToString(HessianApproximation::EXACT), "EXACT");
  EXPECT_STREQ(ToString(HessianApproximation::BFGS), "BFGS");
}

TEST(ToString, LinearSolverType) {
  EXPECT_STREQ(ToString(LinearSolverType::AUTO), "AUTO");
  EXPECT_STREQ(ToString(LinearSolverType::DENSE_LDLT), "DENSE_LDLT");
  EXPECT_STREQ(ToString(LinearSolverType::SPARSE_LDLT), "SPARSE_LDLT");
}

TEST(ToString, ValueOutsideTheEnumIsUnknown) {
  EXPECT_STREQ(ToString(static_cast<TerminationType>(99)), "UNKNOWN");
  EXPECT_STREQ(ToString(static_cast<HessianApproximation>(-1)), "UNKNOWN");
  EXPECT_STREQ(ToString(static_cast<LinearSolverType>(42)), "UNKNOWN");
}

}  // namespace
}  // namespace proxnlp
