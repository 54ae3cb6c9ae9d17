// Tests of BuildProgram: the flat view of a proxnlp::Problem that the solver
// works on (variable order and offsets, manifold sizes, constant blocks,
// parameter bounds as constraint rows, rejected LocalParameterizations).

#include "program.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ceres/autodiff_cost_function.h"
#include "ceres/autodiff_manifold.h"
#include "ceres/manifold.h"
#include "ceres/problem.h"
#include "ceres/product_manifold.h"
#include "ceres/sphere_manifold.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "problem_impl.h"
#include "proxnlp/autodiff_function.h"
#include "proxnlp/problem.h"
#include "proxnlp/solver.h"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#include "ceres/local_parameterization.h"
#pragma GCC diagnostic pop

namespace proxnlp::internal {
namespace {

using ::testing::HasSubstr;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// r = sum of the block's coordinates (one residual, any block size); the
// values do not matter here, only the structure.
template <int N>
struct Sum {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = T(0.0);
    for (int i = 0; i < N; ++i) r[0] += x[i];
    return true;
  }
};

template <int N0, int N1>
struct Sum2 {
  template <typename T>
  bool operator()(const T* x, const T* y, T* r) const {
    r[0] = T(0.0);
    for (int i = 0; i < N0; ++i) r[0] += x[i];
    for (int i = 0; i < N1; ++i) r[0] += y[i] * y[i];
    return true;
  }
};

template <int N>
ceres::CostFunction* SumFunction() {
  return new ceres::AutoDiffCostFunction<Sum<N>, 1, N>(new Sum<N>);
}

template <int N0, int N1>
ceres::CostFunction* Sum2Function() {
  return new ceres::AutoDiffCostFunction<Sum2<N0, N1>, 1, N0, N1>(
      new Sum2<N0, N1>);
}

// Two outputs, for constraint blocks whose row count matters.
template <int N>
struct TwoOutputs {
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0];
    c[1] = x[N - 1] * x[0];
    return true;
  }
};

template <int N>
ceres::CostFunction* TwoOutputFunction() {
  return new AutoDiffFunction<TwoOutputs<N>, 2, N>(new TwoOutputs<N>);
}

// The unit circle in R² parameterised by an angle increment: a Manifold
// written as an AutoDiffManifold functor.
struct CirclePlus {
  template <typename T>
  bool Plus(const T* x, const T* delta, T* x_plus_delta) const {
    using std::cos;
    using std::sin;
    x_plus_delta[0] = cos(delta[0]) * x[0] - sin(delta[0]) * x[1];
    x_plus_delta[1] = sin(delta[0]) * x[0] + cos(delta[0]) * x[1];
    return true;
  }
  template <typename T>
  bool Minus(const T* y, const T* x, T* y_minus_x) const {
    using std::atan2;
    y_minus_x[0] = atan2(x[0] * y[1] - x[1] * y[0], x[0] * y[0] + x[1] * y[1]);
    return true;
  }
};

const VariableBlock* FindVariable(const Program& program, const double* values) {
  for (const VariableBlock& variable : program.variables) {
    if (variable.user_values == values) return &variable;
  }
  return nullptr;
}

// Checks that the variables are contiguous in both the ambient and the
// tangent state vectors, in program order.
void ExpectContiguousOffsets(const Program& program) {
  int ambient = 0, tangent = 0;
  for (size_t v = 0; v < program.variables.size(); ++v) {
    EXPECT_EQ(program.variables[v].ambient_offset, ambient) << "variable " << v;
    EXPECT_EQ(program.variables[v].tangent_offset, tangent) << "variable " << v;
    ambient += program.variables[v].ambient_size;
    tangent += program.variables[v].tangent_size;
  }
  EXPECT_EQ(program.num_ambient, ambient);
  EXPECT_EQ(program.num_tangent, tangent);
}

TEST(Program, VariablesInOrderOfFirstAppearance) {
  // Blocks inside one array, so that pointer order is x[0] < x[1] < ... and
  // differs from the order of first appearance.
  double x[4][4] = {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12},
                    {0, 0, 0, 1}};
  ceres::Problem ceres_problem;
  // Known to the ceres::Problem first, but used only by the objective term:
  // the last variable.
  ceres_problem.AddParameterBlock(x[0], 1);
  Problem problem(&ceres_problem);
  // Added before the residual blocks; still numbered after them.
  ASSERT_NE(problem.AddEqualityConstraintBlock(TwoOutputFunction<3>(), {x[2]}),
            nullptr);
  ceres_problem.AddResidualBlock(SumFunction<4>(), nullptr, x[3]);
  ceres_problem.SetManifold(x[3], new ceres::EigenQuaternionManifold);
  ceres_problem.AddResidualBlock(Sum2Function<2, 4>(), nullptr, x[1], x[3]);
  ASSERT_NE(problem.AddObjectiveTerm(Sum2Function<1, 2>(), {x[0], x[1]}),
            nullptr);
  // A second constraint block on known blocks adds no variable.
  ASSERT_NE(problem.AddInequalityConstraintBlock(Sum2Function<3, 2>(),
                                                 {x[2], x[1]}),
            nullptr);

  Program program;
  std::string error;
  ASSERT_TRUE(BuildProgram(&problem, &program, &error)) << error;
  EXPECT_TRUE(error.empty());
  ASSERT_EQ(program.variables.size(), 4u);
  // Residual blocks (x[3], then x[1]), constraint blocks (x[2]), objective
  // terms (x[0]).
  EXPECT_EQ(program.variables[0].user_values, x[3]);
  EXPECT_EQ(program.variables[1].user_values, x[1]);
  EXPECT_EQ(program.variables[2].user_values, x[2]);
  EXPECT_EQ(program.variables[3].user_values, x[0]);
  const int ambient_sizes[] = {4, 2, 3, 1};
  const int tangent_sizes[] = {3, 2, 3, 1};
  const int ambient_offsets[] = {0, 4, 6, 9};
  const int tangent_offsets[] = {0, 3, 5, 8};
  for (int v = 0; v < 4; ++v) {
    EXPECT_EQ(program.variables[v].ambient_size, ambient_sizes[v]) << v;
    EXPECT_EQ(program.variables[v].tangent_size, tangent_sizes[v]) << v;
    EXPECT_EQ(program.variables[v].ambient_offset, ambient_offsets[v]) << v;
    EXPECT_EQ(program.variables[v].tangent_offset, tangent_offsets[v]) << v;
  }
  EXPECT_EQ(program.num_ambient, 10);
  EXPECT_EQ(program.num_tangent, 9);
  EXPECT_EQ(program.variables[0].manifold, ceres_problem.GetManifold(x[3]));
  EXPECT_NE(program.variables[0].manifold, nullptr);

  // Function blocks refer to the variables by index, in their own order.
  ASSERT_EQ(program.residual_blocks.size(), 2u);
  ASSERT_EQ(program.residual_blocks[1].parameters.size(), 2u);
  EXPECT_EQ(program.residual_blocks[1].parameters[0].variable, 1);
  EXPECT_EQ(program.residual_blocks[1].parameters[1].variable, 0);
  EXPECT_EQ(program.residual_blocks[1].parameters[1].size, 4);
  EXPECT_EQ(program.num_residuals, 2);
  ASSERT_EQ(program.constraint_blocks.size(), 2u);
  EXPECT_EQ(program.constraint_blocks[0].kind, FunctionKind::kConstraint);
  EXPECT_EQ(program.constraint_blocks[0].row_offset, 0);
  EXPECT_EQ(program.constraint_blocks[0].num_rows, 2);
  EXPECT_EQ(program.constraint_blocks[1].row_offset, 2);
  EXPECT_EQ(program.constraint_blocks[1].parameters[0].variable, 2);
  EXPECT_EQ(program.constraint_blocks[1].parameters[1].variable, 1);
  EXPECT_EQ(program.num_constraints, 3);
  EXPECT_EQ(program.num_equality_constraints, 2);
  EXPECT_EQ(program.num_inequality_constraints, 1);
  EXPECT_EQ(program.num_bound_constraints, 0);
  EXPECT_EQ(program.num_user_constraint_blocks, 2);
  // AutoDiffFunction is found as a SecondOrderFunction, a plain
  // AutoDiffCostFunction is not.
  EXPECT_NE(program.constraint_blocks[0].second_order, nullptr);
  EXPECT_EQ(program.constraint_blocks[1].second_order, nullptr);
  ASSERT_EQ(program.objective_terms.size(), 1u);
  EXPECT_EQ(program.objective_terms[0].parameters[0].variable, 3);
  EXPECT_EQ(program.objective_terms[0].parameters[1].variable, 1);

  // Gather/Scatter follow the same offsets.
  std::vector<double> state(program.num_ambient);
  GatherState(program, state.data());
  EXPECT_EQ(state, (std::vector<double>{0, 0, 0, 1, 5, 6, 9, 10, 11, 1}));
  for (double& value : state) value += 100.0;
  ScatterState(program, state.data());
  EXPECT_EQ(x[3][3], 101.0);
  EXPECT_EQ(x[1][1], 106.0);
  EXPECT_EQ(x[2][2], 111.0);
  EXPECT_EQ(x[0][0], 101.0);
  // Coordinates outside every block are left alone.
  EXPECT_EQ(x[0][1], 2.0);
  EXPECT_EQ(x[1][2], 7.0);
  EXPECT_EQ(x[2][3], 12.0);
}

TEST(Program, AmbientAndTangentSizesOfManifolds) {
  double euclidean[3] = {1, 2, 3};
  double eigen_quaternion[4] = {0, 0, 0, 1};
  double quaternion[4] = {1, 0, 0, 0};
  double pose[7] = {0, 0, 0, 1, 1, 2, 3};
  double sphere[3] = {0, 0, 1};
  double subset[4] = {1, 2, 3, 4};
  double circle[2] = {1, 0};
  double plain[5] = {1, 2, 3, 4, 5};

  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(SumFunction<3>(), nullptr, euclidean);
  ceres_problem.AddResidualBlock(SumFunction<4>(), nullptr, eigen_quaternion);
  ceres_problem.AddResidualBlock(SumFunction<4>(), nullptr, quaternion);
  ceres_problem.AddResidualBlock(SumFunction<7>(), nullptr, pose);
  ceres_problem.AddResidualBlock(SumFunction<3>(), nullptr, sphere);
  ceres_problem.AddResidualBlock(SumFunction<4>(), nullptr, subset);
  ceres_problem.AddResidualBlock(SumFunction<2>(), nullptr, circle);
  ceres_problem.AddResidualBlock(SumFunction<5>(), nullptr, plain);
  ceres_problem.SetManifold(euclidean, new ceres::EuclideanManifold<3>);
  ceres_problem.SetManifold(eigen_quaternion,
                            new ceres::EigenQuaternionManifold);
  ceres_problem.SetManifold(quaternion, new ceres::QuaternionManifold);
  ceres_problem.SetManifold(
      pose, new ceres::ProductManifold<ceres::EigenQuaternionManifold,
                                       ceres::EuclideanManifold<3>>);
  ceres_problem.SetManifold(sphere, new ceres::SphereManifold<3>);
  ceres_problem.SetManifold(subset, new ceres::SubsetManifold(4, {0, 2}));
  ceres_problem.SetManifold(
      circle, new ceres::AutoDiffManifold<CirclePlus, 2, 1>(new CirclePlus));
  Problem problem(&ceres_problem);

  Program program;
  std::string error;
  ASSERT_TRUE(BuildProgram(&problem, &program, &error)) << error;
  struct Expected {
    const double* values;
    int ambient;
    int tangent;
  };
  const Expected expected[] = {{euclidean, 3, 3}, {eigen_quaternion, 4, 3},
                               {quaternion, 4, 3}, {pose, 7, 6},
                               {sphere, 3, 2},     {subset, 4, 2},
                               {circle, 2, 1},     {plain, 5, 5}};
  ASSERT_EQ(program.variables.size(), 8u);
  for (int v = 0; v < 8; ++v) {
    const VariableBlock& variable = program.variables[v];
    EXPECT_EQ(variable.user_values, expected[v].values) << "variable " << v;
    EXPECT_EQ(variable.ambient_size, expected[v].ambient) << "variable " << v;
    EXPECT_EQ(variable.tangent_size, expected[v].tangent) << "variable " << v;
    EXPECT_EQ(variable.manifold, ceres_problem.GetManifold(expected[v].values))
        << "variable " << v;
  }
  EXPECT_EQ(program.variables[7].manifold, nullptr);
  ExpectContiguousOffsets(program);
  EXPECT_EQ(program.num_ambient, 3 + 4 + 4 + 7 + 3 + 4 + 2 + 5);
  EXPECT_EQ(program.num_tangent, 3 + 3 + 3 + 6 + 2 + 2 + 1 + 5);
}

TEST(Program, ConstantBlocksAreNotVariables) {
  double a[2] = {1, 2};
  double constant[3] = {3, 4, 5};
  double all_fixed[3] = {6, 7, 8};
  double b[1] = {9};
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(Sum2Function<2, 3>(), nullptr, a, constant);
  ceres_problem.AddResidualBlock(Sum2Function<3, 1>(), nullptr, all_fixed, b);
  ceres_problem.SetParameterBlockConstant(constant);
  ceres_problem.SetManifold(all_fixed, new ceres::SubsetManifold(3, {0, 1, 2}));
  Problem problem(&ceres_problem);
  // Constant blocks may also appear in constraint blocks and objective terms.
  ASSERT_NE(problem.AddInequalityConstraintBlock(Sum2Function<3, 1>(),
                                                 {constant, b}),
            nullptr);
  ASSERT_NE(problem.AddObjectiveTerm(Sum2Function<3, 2>(), {all_fixed, a}),
            nullptr);

  Program program;
  std::string error;
  ASSERT_TRUE(BuildProgram(&problem, &program, &error)) << error;
  ASSERT_EQ(program.variables.size(), 2u);
  EXPECT_EQ(program.variables[0].user_values, a);
  EXPECT_EQ(program.variables[1].user_values, b);
  EXPECT_EQ(program.variables[1].ambient_offset, 2);
  EXPECT_EQ(program.variables[1].tangent_offset, 2);
  EXPECT_EQ(program.num_ambient, 3);
  EXPECT_EQ(program.num_tangent, 3);
  EXPECT_EQ(FindVariable(program, constant), nullptr);
  EXPECT_EQ(FindVariable(program, all_fixed), nullptr);

  // The constants are read from the user's memory.
  const FunctionParameter& p0 = program.residual_blocks[0].parameters[1];
  EXPECT_EQ(p0.variable, -1);
  EXPECT_EQ(p0.constant_values, constant);
  EXPECT_EQ(p0.size, 3);
  const FunctionParameter& p1 = program.residual_blocks[1].parameters[0];
  EXPECT_EQ(p1.variable, -1);
  EXPECT_EQ(p1.constant_values, all_fixed);
  EXPECT_EQ(p1.size, 3);
  EXPECT_EQ(program.residual_blocks[1].parameters[1].variable, 1);
  EXPECT_EQ(program.constraint_blocks[0].parameters[0].constant_values,
            constant);
  EXPECT_EQ(program.constraint_blocks[0].parameters[1].variable, 1);
  EXPECT_EQ(program.objective_terms[0].parameters[0].constant_values,
            all_fixed);
  EXPECT_EQ(program.objective_terms[0].parameters[1].variable, 0);
}

TEST(Program, ParameterBoundsBecomeBoxRowsAfterTheConstraintBlocks) {
  double y[4] = {0.5, 0.5, 0.5, 0.5};
  double z[2] = {1, 1};
  double free_block[3] = {0, 0, 0};
  double w[3] = {2, 2, 2};
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(SumFunction<3>(), nullptr, free_block);
  ceres_problem.AddResidualBlock(SumFunction<4>(), nullptr, y);
  ceres_problem.AddResidualBlock(SumFunction<2>(), nullptr, z);
  Problem problem(&ceres_problem);
  ASSERT_NE(problem.AddEqualityConstraintBlock(TwoOutputFunction<4>(), {y}),
            nullptr);
  ASSERT_NE(problem.AddInequalityConstraintBlock(TwoOutputFunction<3>(), {w}),
            nullptr);
  // y: both bounds on 0; upper only on 2; lower only on 3; coordinate 1
  // explicitly ±infinity, which is no bound at all.
  ceres_problem.SetParameterLowerBound(y, 0, -1.0);
  ceres_problem.SetParameterUpperBound(y, 0, 2.0);
  ceres_problem.SetParameterLowerBound(y, 1, -kInfinity);
  ceres_problem.SetParameterUpperBound(y, 1, kInfinity);
  ceres_problem.SetParameterUpperBound(y, 2, 3.0);
  ceres_problem.SetParameterLowerBound(y, 3, 0.25);
  // z: an equality through equal bounds on coordinate 1; Ceres's own "no
  // bound" (±max double) on coordinate 0.
  ceres_problem.SetParameterLowerBound(z, 0,
                                       -std::numeric_limits<double>::max());
  ceres_problem.SetParameterLowerBound(z, 1, 4.0);
  ceres_problem.SetParameterUpperBound(z, 1, 4.0);
  // w was registered by the constraint block: bounds work on it too.
  ceres_problem.SetParameterUpperBound(w, 2, 7.0);

  Program program;
  std::string error;
  ASSERT_TRUE(BuildProgram(&problem, &program, &error)) << error;
  ASSERT_EQ(program.variables.size(), 4u);  // free_block, y, z, w
  EXPECT_EQ(program.variables[3].user_values, w);
  ASSERT_EQ(program.constraint_blocks.size(), 5u);
  EXPECT_EQ(program.num_user_constraint_blocks, 2);
  EXPECT_EQ(program.num_constraints, 2 + 2 + 3 + 1 + 1);
  EXPECT_EQ(program.num_bound_constraints, 5);
  EXPECT_EQ(program.num_equality_constraints, 2);
  EXPECT_EQ(program.num_inequality_constraints, 2);

  struct ExpectedBound {
    const double* values;
    int variable;
    int row_offset;
    std::vector<int> coordinates;
    std::vector<double> lower;
    std::vector<double> upper;
  };
  // One block per bounded variable, in variable order, rows after the two
  // constraint blocks' four rows. free_block has no bounds and no block.
  const ExpectedBound expected[] = {
      {y, 1, 4, {0, 2, 3}, {-1.0, -kInfinity, 0.25}, {2.0, 3.0, kInfinity}},
      {z, 2, 7, {1}, {4.0}, {4.0}},
      {w, 3, 8, {2}, {-kInfinity}, {7.0}},
  };
  for (int i = 0; i < 3; ++i) {
    const FunctionBlock& block = program.constraint_blocks[2 + i];
    SCOPED_TRACE("bound block " + std::to_string(i));
    EXPECT_EQ(block.kind, FunctionKind::kBound);
    EXPECT_EQ(block.function, nullptr);
    EXPECT_EQ(block.row_offset, expected[i].row_offset);
    EXPECT_EQ(block.num_rows,
              static_cast<int>(expected[i].coordinates.size()));
    EXPECT_EQ(block.bounded_coordinates, expected[i].coordinates);
    ASSERT_EQ(block.parameters.size(), 1u);
    EXPECT_EQ(block.parameters[0].variable, expected[i].variable);
    EXPECT_EQ(program.variables[block.parameters[0].variable].user_values,
              expected[i].values);
    const auto* box = dynamic_cast<const BoxSet*>(block.set);
    ASSERT_NE(box, nullptr);
    EXPECT_EQ(box->lower(), expected[i].lower);
    EXPECT_EQ(box->upper(), expected[i].upper);
    EXPECT_TRUE(box->IsCompatible(block.num_rows, nullptr));
  }
}

TEST(Program, InconsistentBoundsAreAnErrorNamingTheBlock) {
  double y[2] = {0, 0};
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(SumFunction<2>(), nullptr, y);
  ceres_problem.SetParameterLowerBound(y, 1, 3.0);
  ceres_problem.SetParameterUpperBound(y, 1, 2.0);
  Problem problem(&ceres_problem);
  Program program;
  std::string error;
  EXPECT_FALSE(BuildProgram(&problem, &program, &error));
  EXPECT_THAT(error, HasSubstr("first used by residual block #1"));
  EXPECT_THAT(error, HasSubstr("lower bound 3 > upper bound 2 at coordinate 1"));
}

TEST(Program, BlocksFirstSeenInConstraintsOrTermsJoinTheCeresProblem) {
  double q[4] = {0, 0, 0, 1};
  double u[2] = {1, 2};
  double v[3] = {1, 2, 3};
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(SumFunction<2>(), nullptr, u);
  Problem problem(&ceres_problem);
  ASSERT_NE(problem.AddEqualityConstraintBlock(TwoOutputFunction<4>(), {q}),
            nullptr);
  ASSERT_NE(problem.AddObjectiveTerm(SumFunction<3>(), {v}), nullptr);
  ASSERT_TRUE(ceres_problem.HasParameterBlock(q));
  ASSERT_TRUE(ceres_problem.HasParameterBlock(v));
  EXPECT_EQ(ceres_problem.ParameterBlockSize(q), 4);
  EXPECT_EQ(ceres_problem.ParameterBlockSize(v), 3);
  // An owned ceres::Problem behaves the same.
  Problem owned;
  ASSERT_NE(owned.AddObjectiveTerm(SumFunction<3>(), {v}), nullptr);
  EXPECT_TRUE(owned.objective()->HasParameterBlock(v));

  // Manifolds and constancy set afterwards are honoured.
  ceres_problem.SetManifold(q, new ceres::EigenQuaternionManifold);
  ceres_problem.SetManifold(v, new ceres::SubsetManifold(3, {1}));
  Program program;
  std::string error;
  ASSERT_TRUE(BuildProgram(&problem, &program, &error)) << error;
  ASSERT_EQ(program.variables.size(), 3u);
  EXPECT_EQ(program.variables[1].user_values, q);
  EXPECT_EQ(program.variables[1].ambient_size, 4);
  EXPECT_EQ(program.variables[1].tangent_size, 3);
  EXPECT_EQ(program.variables[1].manifold, ceres_problem.GetManifold(q));
  EXPECT_EQ(program.variables[2].user_values, v);
  EXPECT_EQ(program.variables[2].tangent_size, 2);
  ExpectContiguousOffsets(program);

  ceres_problem.SetParameterBlockConstant(v);
  Program constant_program;
  ASSERT_TRUE(BuildProgram(&problem, &constant_program, &error)) << error;
  EXPECT_EQ(constant_program.variables.size(), 2u);
  EXPECT_EQ(FindVariable(constant_program, v), nullptr);
  EXPECT_EQ(constant_program.objective_terms[0].parameters[0].constant_values,
            v);
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
void SetQuaternionParameterization(ceres::Problem* problem, double* q) {
  problem->SetParameterization(q, new ceres::QuaternionParameterization);
}
#pragma GCC diagnostic pop

// r = q − target, so that a solver that ran would move q.
struct QuaternionToTarget {
  template <typename T>
  bool operator()(const T* q, T* r) const {
    const double target[4] = {0.5, 0.5, 0.5, 0.5};
    for (int i = 0; i < 4; ++i) r[i] = q[i] - target[i];
    return true;
  }
};

TEST(Program, LocalParameterizationIsRejected) {
  double q[4] = {1, 0, 0, 0};
  double u[2] = {3, 4};
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(SumFunction<2>(), nullptr, u);
  ceres_problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<QuaternionToTarget, 4, 4>(
          new QuaternionToTarget),
      nullptr, q);
  SetQuaternionParameterization(&ceres_problem, q);
  Problem problem(&ceres_problem);

  Program program;
  std::string error;
  EXPECT_FALSE(BuildProgram(&problem, &program, &error));
  EXPECT_THAT(error, HasSubstr("LocalParameterization"));
  EXPECT_THAT(error, HasSubstr("residual block #2"));

  Solver::Options options;
  Solver::Summary summary;
  Solve(options, &problem, &summary);
  EXPECT_EQ(summary.termination_type, TerminationType::FAILURE);
  EXPECT_THAT(summary.message, HasSubstr("LocalParameterization"));
  EXPECT_FALSE(summary.IsSolutionUsable());
  // Nothing was written back.
  EXPECT_EQ(q[0], 1.0);
  EXPECT_EQ(q[1], 0.0);
  EXPECT_EQ(q[2], 0.0);
  EXPECT_EQ(q[3], 0.0);
  EXPECT_EQ(u[0], 3.0);
  EXPECT_EQ(u[1], 4.0);
}

}  // namespace
}  // namespace proxnlp::internal
