// Tests of EqualitySet, NegativeOrthantSet and BoxSet.

#include "proxnlp/constraint_set.h"

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace proxnlp {
namespace {

using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::HasSubstr;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> Project(const ConstraintSet& set,
                            const std::vector<double>& z) {
  std::vector<double> projection(z.size(), -12345.0);
  set.Project(z.data(), static_cast<int>(z.size()), projection.data());
  return projection;
}

std::vector<double> Normal(const ConstraintSet& set,
                           const std::vector<double>& z) {
  std::vector<double> normal(z.size(), -12345.0);
  set.ProjectOnNormalCone(z.data(), static_cast<int>(z.size()), normal.data());
  return normal;
}

std::vector<bool> Active(const ConstraintSet& set,
                         const std::vector<double>& z) {
  std::unique_ptr<bool[]> active(new bool[z.size()]);
  set.ComputeActiveSet(z.data(), static_cast<int>(z.size()), active.get());
  return std::vector<bool>(active.get(), active.get() + z.size());
}

// --- Projections on examples -------------------------------------------------

TEST(EqualitySet, ProjectsOnZeroAndNormalIsIdentity) {
  EqualitySet set;
  const std::vector<double> z = {1.5, -2.0, 0.0};
  EXPECT_THAT(Project(set, z), ElementsAre(0.0, 0.0, 0.0));
  EXPECT_THAT(Normal(set, z), ElementsAre(1.5, -2.0, 0.0));
  EXPECT_TRUE(set.IsEquality());
  EXPECT_EQ(set.Name(), "EqualitySet");
}

TEST(NegativeOrthantSet, ProjectsOnExamples) {
  NegativeOrthantSet set;
  const std::vector<double> z = {2.5, -1.0, 0.0, -0.0, 1e-300};
  EXPECT_THAT(Project(set, z), ElementsAre(0.0, -1.0, 0.0, 0.0, 0.0));
  EXPECT_THAT(Normal(set, z), ElementsAre(2.5, 0.0, 0.0, 0.0, 1e-300));
  EXPECT_FALSE(set.IsEquality());
  EXPECT_EQ(set.Name(), "NegativeOrthantSet");
}

TEST(NegativeOrthantSet, PassesNaNThrough) {
  NegativeOrthantSet set;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(Project(set, {nan})[0]));
}

TEST(BoxSet, ProjectsOnExamples) {
  BoxSet set({-1.0, 0.0, -kInf, 2.0, -kInf}, {1.0, kInf, 3.0, 2.0, kInf});
  const std::vector<double> z = {-4.0, -0.5, 7.0, 1.0, -1e300};
  EXPECT_THAT(Project(set, z), ElementsAre(-1.0, 0.0, 3.0, 2.0, -1e300));
  EXPECT_THAT(Normal(set, z), ElementsAre(-3.0, -0.5, 4.0, -1.0, 0.0));

  const std::vector<double> inside = {0.25, 5.0, -9.0, 2.0, 0.0};
  EXPECT_THAT(Project(set, inside), ElementsAreArray(inside));
  EXPECT_THAT(Normal(set, inside), ElementsAre(0.0, 0.0, 0.0, 0.0, 0.0));
  EXPECT_FALSE(set.IsEquality());
  EXPECT_EQ(set.Name(), "BoxSet");
}

// --- Properties on random points ---------------------------------------------

// Draws points around the boundaries, so both sides of every bound occur.
std::vector<double> RandomPoint(std::mt19937* rng, int size) {
  std::uniform_real_distribution<double> uniform(-5.0, 5.0);
  std::vector<double> z(size);
  for (double& value : z) value = uniform(*rng);
  return z;
}

// A random point of the box (or orthant when `box` is null).
std::vector<double> RandomPointIn(std::mt19937* rng, const BoxSet* box,
                                  int size) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> y(size);
  for (int i = 0; i < size; ++i) {
    double lower = box ? box->lower()[i] : -kInf;
    double upper = box ? box->upper()[i] : 0.0;
    if (!std::isfinite(lower)) lower = std::min(upper, 0.0) - 10.0;
    if (!std::isfinite(upper)) upper = std::max(lower, 0.0) + 10.0;
    y[i] = lower + unit(*rng) * (upper - lower);
  }
  return y;
}

struct NamedSet {
  std::string name;
  std::unique_ptr<ConstraintSet> set;
  const BoxSet* box;  // Null unless `set` is a BoxSet.
};

std::vector<NamedSet> SetsOfSize4() {
  std::vector<NamedSet> sets;
  sets.push_back({"equality", std::make_unique<EqualitySet>(), nullptr});
  sets.push_back({"orthant", std::make_unique<NegativeOrthantSet>(), nullptr});
  auto box =
      std::make_unique<BoxSet>(std::vector<double>{-1.0, 0.5, -kInf, 1.0},
                               std::vector<double>{2.0, kInf, -0.5, 1.0});
  const BoxSet* box_pointer = box.get();
  sets.push_back({"box", std::move(box), box_pointer});
  return sets;
}

TEST(ConstraintSet, ProjectionIsIdempotentAndNormalIsComplement) {
  std::mt19937 rng(17);
  for (const NamedSet& named : SetsOfSize4()) {
    SCOPED_TRACE(named.name);
    for (int trial = 0; trial < 200; ++trial) {
      const std::vector<double> z = RandomPoint(&rng, 4);
      const std::vector<double> p = Project(*named.set, z);
      EXPECT_EQ(Project(*named.set, p), p);
      const std::vector<double> n = Normal(*named.set, z);
      for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(n[i], z[i] - p[i]);
      }
    }
  }
}

// Π_C(z) is the nearest point of the convex set C iff z − Π_C(z) lies in the
// normal cone at Π_C(z): ⟨z − Π_C(z), y − Π_C(z)⟩ ≤ 0 for every y ∈ C.
TEST(ConstraintSet, NormalConeVariationalInequality) {
  std::mt19937 rng(29);
  for (const NamedSet& named : SetsOfSize4()) {
    SCOPED_TRACE(named.name);
    for (int trial = 0; trial < 200; ++trial) {
      const std::vector<double> z = RandomPoint(&rng, 4);
      const std::vector<double> p = Project(*named.set, z);
      const std::vector<double> n = Normal(*named.set, z);
      const std::vector<double> y = named.set->IsEquality()
                                        ? std::vector<double>(4, 0.0)
                                        : RandomPointIn(&rng, named.box, 4);
      double inner = 0.0;
      for (int i = 0; i < 4; ++i) inner += n[i] * (y[i] - p[i]);
      EXPECT_LE(inner, 1e-12);
    }
  }
}

// No point of C is closer to z than Π_C(z): checks Project itself, not only
// its consistency with the normal cone.
TEST(ConstraintSet, ProjectionIsNearestPoint) {
  std::mt19937 rng(31);
  for (const NamedSet& named : SetsOfSize4()) {
    if (named.set->IsEquality()) continue;
    SCOPED_TRACE(named.name);
    for (int trial = 0; trial < 200; ++trial) {
      const std::vector<double> z = RandomPoint(&rng, 4);
      const std::vector<double> p = Project(*named.set, z);
      const std::vector<double> y = RandomPointIn(&rng, named.box, 4);
      double distance_p = 0.0;
      double distance_y = 0.0;
      for (int i = 0; i < 4; ++i) {
        distance_p += (z[i] - p[i]) * (z[i] - p[i]);
        distance_y += (z[i] - y[i]) * (z[i] - y[i]);
      }
      EXPECT_LE(distance_p, distance_y);
    }
  }
}

// --- Active sets
// ---------------------------------------------------------------

TEST(EqualitySet, EveryOutputIsActive) {
  EqualitySet set;
  EXPECT_THAT(Active(set, {-3.0, 0.0, 8.0}), ElementsAre(true, true, true));
}

TEST(NegativeOrthantSet, ActiveWhereNonNegative) {
  NegativeOrthantSet set;
  // z = 0 is active by convention (see constraint_set.cc).
  EXPECT_THAT(Active(set, {-1.0, 0.0, 2.0, -1e-300}),
              ElementsAre(false, true, true, false));
}

TEST(BoxSet, ActiveOnOrOutsideFiniteBounds) {
  BoxSet set({-1.0, -1.0, -1.0, -kInf, 2.0, -kInf},
             {1.0, 1.0, 1.0, kInf, 2.0, 0.0});
  EXPECT_THAT(Active(set, {-1.0, 0.5, 3.0, 1e300, 2.0, -7.0}),
              ElementsAre(true, false, true, false, true, false));
  EXPECT_THAT(Active(set, {-2.0, 1.0, -0.99, -1e300, -5.0, 0.0}),
              ElementsAre(true, true, false, false, true, true));
}

// Active means Π_N is locally the identity: moving z by a small h moves
// Π_N(z) by h exactly on active outputs, not at all on inactive ones.
TEST(ConstraintSet, ActiveSetMatchesLocalBehaviourOfNormalCone) {
  std::mt19937 rng(43);
  const double h = 1e-7;
  for (const NamedSet& named : SetsOfSize4()) {
    SCOPED_TRACE(named.name);
    for (int trial = 0; trial < 100; ++trial) {
      std::vector<double> z = RandomPoint(&rng, 4);
      const std::vector<bool> active = Active(*named.set, z);
      const std::vector<double> n = Normal(*named.set, z);
      for (int i = 0; i < 4; ++i) {
        std::vector<double> moved = z;
        // The point is almost surely not within h of a bound.
        moved[i] += h;
        const double change = Normal(*named.set, moved)[i] - n[i];
        if (active[i]) {
          EXPECT_NEAR(change, h, 1e-12);
        } else {
          EXPECT_EQ(change, 0.0);
        }
      }
    }
  }
}

// --- Compatibility
// -------------------------------------------------------------

TEST(ConstraintSet, NeedsAtLeastOneOutput) {
  EqualitySet equality;
  NegativeOrthantSet orthant;
  std::string error;
  EXPECT_TRUE(equality.IsCompatible(1, &error));
  EXPECT_TRUE(orthant.IsCompatible(7, &error));
  EXPECT_TRUE(error.empty());
  EXPECT_FALSE(equality.IsCompatible(0, &error));
  EXPECT_THAT(error, HasSubstr("EqualitySet"));
  EXPECT_THAT(error, HasSubstr("at least one output"));
  EXPECT_FALSE(orthant.IsCompatible(-2, &error));
  EXPECT_THAT(error, HasSubstr("NegativeOrthantSet"));
  EXPECT_FALSE(orthant.IsCompatible(0, nullptr));
}

TEST(BoxSet, CompatibleBounds) {
  BoxSet set({-kInf, 0.0, 1.0}, {kInf, 0.0, 2.0});
  std::string error;
  EXPECT_TRUE(set.IsCompatible(3, &error)) << error;
  EXPECT_TRUE(set.IsCompatible(3, nullptr));
}

TEST(BoxSet, RejectsSizeMismatchBetweenBounds) {
  BoxSet set({0.0, 0.0, 0.0}, {1.0, 1.0});
  std::string error;
  EXPECT_FALSE(set.IsCompatible(3, &error));
  EXPECT_EQ(error, "BoxSet: lower has 3 entries but upper has 2.");
  EXPECT_FALSE(set.IsCompatible(3, nullptr));
}

TEST(BoxSet, RejectsWrongNumberOfOutputs) {
  BoxSet set({0.0, 0.0}, {1.0, 1.0});
  std::string error;
  EXPECT_FALSE(set.IsCompatible(3, &error));
  EXPECT_EQ(error,
            "BoxSet: the bounds have 2 entries but the constraint function "
            "has 3 outputs.");
  EXPECT_FALSE(set.IsCompatible(0, &error));
  EXPECT_THAT(error, HasSubstr("at least one output"));
}

TEST(BoxSet, RejectsNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::string error;
  EXPECT_FALSE(BoxSet({0.0, nan}, {1.0, 1.0}).IsCompatible(2, &error));
  EXPECT_EQ(error, "BoxSet: lower[1] is NaN.");
  EXPECT_FALSE(BoxSet({0.0, 0.0}, {nan, 1.0}).IsCompatible(2, &error));
  EXPECT_EQ(error, "BoxSet: upper[0] is NaN.");
}

TEST(BoxSet, RejectsLowerAboveUpper) {
  BoxSet set({0.0, 0.0, 3.0}, {1.0, 1.0, 1.0});
  std::string error;
  EXPECT_FALSE(set.IsCompatible(3, &error));
  EXPECT_EQ(error, "BoxSet: lower[2] = 3 > upper[2] = 1.");
}

TEST(BoxSet, RejectsEmptyInfiniteBounds) {
  std::string error;
  EXPECT_FALSE(BoxSet({kInf}, {kInf}).IsCompatible(1, &error));
  EXPECT_THAT(error, HasSubstr("lower[0] = inf"));
  EXPECT_FALSE(BoxSet({-kInf}, {-kInf}).IsCompatible(1, &error));
  EXPECT_THAT(error, HasSubstr("upper[0] = -inf"));
}

// --- Aliasing
// ------------------------------------------------------------------

TEST(ConstraintSet, ProjectAndNormalMayWorkInPlace) {
  std::mt19937 rng(5);
  for (const NamedSet& named : SetsOfSize4()) {
    SCOPED_TRACE(named.name);
    const std::vector<double> z = RandomPoint(&rng, 4);
    std::vector<double> in_place = z;
    named.set->Project(in_place.data(), 4, in_place.data());
    EXPECT_EQ(in_place, Project(*named.set, z));
    in_place = z;
    named.set->ProjectOnNormalCone(in_place.data(), 4, in_place.data());
    EXPECT_EQ(in_place, Normal(*named.set, z));
  }
}

// A set that is not componentwise: projection on the half-line spanned by
// (1, 1, ...), i.e. onto {t·1 : t ≥ 0}. Every output of Π depends on all of
// z, so the base-class ProjectOnNormalCone must not overwrite z before
// Project has read it.
class RayOfOnes : public ConstraintSet {
 public:
  std::string Name() const override { return "RayOfOnes"; }
  void Project(const double* z, int size, double* projection) const override {
    double mean = 0.0;
    for (int i = 0; i < size; ++i) mean += z[i];
    mean = std::max(mean / size, 0.0);
    for (int i = 0; i < size; ++i) projection[i] = mean;
  }
  void ComputeActiveSet(const double*, int size, bool* active) const override {
    for (int i = 0; i < size; ++i) active[i] = true;
  }
};

TEST(ConstraintSet, DefaultNormalConeHandlesAliasingForCoupledSets) {
  RayOfOnes set;
  for (int size : {3, 40}) {  // Both sides of the small-buffer size.
    SCOPED_TRACE(size);
    std::vector<double> z(size);
    for (int i = 0; i < size; ++i) z[i] = i;  // Mean (size − 1) / 2.
    const double mean = (size - 1) / 2.0;
    std::vector<double> separate(size);
    set.ProjectOnNormalCone(z.data(), size, separate.data());
    std::vector<double> in_place = z;
    set.ProjectOnNormalCone(in_place.data(), size, in_place.data());
    for (int i = 0; i < size; ++i) {
      EXPECT_DOUBLE_EQ(separate[i], i - mean);
    }
    EXPECT_EQ(in_place, separate);
  }
}

TEST(ConstraintSet, DefaultIsCompatible) {
  RayOfOnes set;
  std::string error;
  EXPECT_TRUE(set.IsCompatible(2, &error));
  EXPECT_FALSE(set.IsCompatible(0, &error));
  EXPECT_EQ(error,
            "RayOfOnes: a constraint function needs at least one output, but "
            "it has 0.");
}

}  // namespace
}  // namespace proxnlp
