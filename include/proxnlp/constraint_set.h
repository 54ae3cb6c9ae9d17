/// \file
/// proxnlp: the constraint sets.
///
/// A ConstraintSet is the set C that a constraint block's outputs must lie in:
/// c(x) ∈ C. The solver needs three things of a set: the Euclidean projection
/// Π_C, the projection on the normal cone Π_N(z) = z − Π_C(z), and the active
/// set, i.e. the outputs where Π_N is locally the identity (so they take part
/// in the Newton step) as opposed to locally zero.
///
/// More generally a set stands for a closed convex function h of the block's
/// outputs, added to the objective: the indicator of C (0 on C, +∞ outside)
/// for a constraint, or a finite nonsmooth penalty (L1PenaltySet). The solver
/// then uses prox_{μh} in place of Π_C, z − prox_{μh}(z) in place of Π_N, and
/// the Jacobian of the latter, which need not be diagonal (a cone's is a dense
/// block). The methods for this (IsIndicator and below) default to the
/// indicator case, so a set of the first kind implements none of them.

#ifndef PROXNLP_CONSTRAINT_SET_H_
#define PROXNLP_CONSTRAINT_SET_H_

#include <string>
#include <vector>

namespace proxnlp {

/// Abstract constraint set. Sets are stateless after construction, so one set
/// may be shared by several constraint blocks (with DO_NOT_TAKE_OWNERSHIP in
/// Problem::Options, or owned once: Problem deletes each owned set once).
class ConstraintSet {
 public:
  virtual ~ConstraintSet();

  /// Short name used in reports and error messages, e.g. "EqualitySet".
  virtual std::string Name() const = 0;

  /// True if the set accepts a constraint function with `num_outputs` outputs.
  /// Otherwise fills `error` (when not null) with the rule broken.
  virtual bool IsCompatible(int num_outputs, std::string* error) const;

  /// True if C = {0}: every output is always active and has no sign condition.
  virtual bool IsEquality() const { return false; }

  /// True if D·z ∈ C ⟺ z ∈ C for every positive diagonal D (the zero set,
  /// an orthant): the solver may then rescale the block's outputs one by one
  /// (Solver::Options::Expert::constraint_scaling_max_gradient) without
  /// changing the problem. False (the default) keeps the block's outputs as
  /// they are.
  virtual bool IsInvariantUnderRowScaling() const { return false; }

  /// projection = Π_C(z), for z and projection of length `size`. May alias.
  /// For a penalty: the projection on the domain of h (see below).
  virtual void Project(const double* z, int size, double* projection) const = 0;

  /// normal = z − Π_C(z). May alias.
  virtual void ProjectOnNormalCone(const double* z, int size,
                                   double* normal) const;

  /// active[i] = true where Π_N is locally the identity at z (the output is on
  /// the boundary or outside C and takes part in the Newton system), false
  /// where Π_N is locally zero.
  virtual void ComputeActiveSet(const double* z, int size,
                                bool* active) const = 0;

  // --- Penalties and non-diagonal Jacobians ---------------------------------
  /// With h the function the set stands for (see the top of the file) and
  /// μ > 0 the solver's penalty parameter: the multiplier estimate is
  /// λ⁺ = (s − prox_{μh}(s))/μ, the gradient of the Moreau envelope of μh at
  /// the shifted constraints s, and the merit function contains the envelope's
  /// value h(prox_{μh}(s)) + ‖s − prox_{μh}(s)‖²/(2μ). For an indicator,
  /// prox_{μh} = Π_C for every μ and the value term is 0. For a penalty,
  /// Project must be the projection on the domain of h (where h is finite),
  /// so that ‖c − Π_C(c)‖ still measures the violation of what is a hard
  /// constraint (nothing, for L1PenaltySet). For an indicator the solver
  /// calls Project, ProjectOnNormalCone and ComputeActiveSet themselves, so
  /// only a penalty needs Prox and ComputeProxActiveSet.

  /// False for a penalty, whose value on its domain is not 0.
  virtual bool IsIndicator() const { return true; }

  /// h(y) for y in the domain of h (the solver passes y = prox_{μh}(s) or
  /// y = c(x)). 0 for an indicator.
  virtual double Penalty(const double* y, int size) const;

  /// prox = prox_{μh}(z) = argmin_y h(y) + ‖y − z‖²/(2μ). May alias. The
  /// default is Project: for an indicator μ does not matter.
  virtual void Prox(const double* z, int size, double mu, double* prox) const;

  /// active[i] = true where z ↦ z − prox_{μh}(z) is locally the identity in
  /// output i, false where it is locally constant. The default is
  /// ComputeActiveSet. Only used when HasDiagonalJacobian().
  virtual void ComputeProxActiveSet(const double* z, int size, double mu,
                                    bool* active) const;

  /// True if the Jacobian of z ↦ z − prox_{μh}(z) is diagonal (with 0/1
  /// entries, given by ComputeProxActiveSet) everywhere. False for sets that
  /// couple their outputs, such as a cone.
  virtual bool HasDiagonalJacobian() const { return true; }

  /// jacobian = ∂(z − prox_{μh}(z))/∂z at z, size × size, row-major. It must
  /// be symmetric with eigenvalues in [0, 1] (true for the Jacobian of a
  /// proximal residual of a convex h). Where it does not exist (a kink), any
  /// element of the generalised Jacobian will do; like ComputeActiveSet, the
  /// sets below pick the one from outside C. The default is the diagonal
  /// matrix of ComputeProxActiveSet.
  virtual void ComputeNormalConeJacobian(const double* z, int size, double mu,
                                         double* jacobian) const;
};

/// c(x) = 0.
class EqualitySet final : public ConstraintSet {
 public:
  std::string Name() const override { return "EqualitySet"; }
  bool IsEquality() const override { return true; }
  bool IsInvariantUnderRowScaling() const override { return true; }
  void Project(const double* z, int size, double* projection) const override;
  void ProjectOnNormalCone(const double* z, int size,
                           double* normal) const override;
  void ComputeActiveSet(const double* z, int size, bool* active) const override;
};

/// c(x) <= 0, componentwise.
class NegativeOrthantSet final : public ConstraintSet {
 public:
  std::string Name() const override { return "NegativeOrthantSet"; }
  bool IsInvariantUnderRowScaling() const override { return true; }
  void Project(const double* z, int size, double* projection) const override;
  void ComputeActiveSet(const double* z, int size, bool* active) const override;
};

/// lower <= c(x) <= upper, componentwise. Entries may be ±infinity
/// (std::numeric_limits<double>::infinity()); lower[i] == upper[i] makes output
/// i an equality. The constraint function must have lower.size() outputs.
class BoxSet final : public ConstraintSet {
 public:
  /// Invalid bounds (sizes differ, lower > upper, NaN) are not fatal here: they
  /// make IsCompatible fail, so the block is rejected with a message.
  BoxSet(std::vector<double> lower, std::vector<double> upper);

  std::string Name() const override { return "BoxSet"; }
  bool IsCompatible(int num_outputs, std::string* error) const override;
  void Project(const double* z, int size, double* projection) const override;
  void ComputeActiveSet(const double* z, int size, bool* active) const override;

  /// The lower bounds given at construction.
  const std::vector<double>& lower() const { return lower_; }
  /// The upper bounds given at construction.
  const std::vector<double>& upper() const { return upper_; }

 private:
  std::vector<double> lower_;
  std::vector<double> upper_;
};

/// h(c) = w‖c‖₁ = w Σ|c_i| added to the objective, w > 0 (1 by default): a
/// nonsmooth penalty, not a constraint, handled through its proximal operator
/// (soft thresholding at μw) as in ProxNLP. Every c is feasible (Project is
/// the identity, the violation is 0). At a solution the block's multipliers
/// satisfy λ ∈ w∂‖c‖₁: λ_i = w sign(c_i) where c_i ≠ 0, λ_i ∈ [−w, w] where
/// c_i = 0, which is how the penalty makes outputs exactly zero. Solver
/// reports (Summary::final_cost, IterationSummary::cost) include w‖c‖₁.
class L1PenaltySet final : public ConstraintSet {
 public:
  /// A weight that is not positive and finite makes IsCompatible fail.
  explicit L1PenaltySet(double weight = 1.0) : weight_(weight) {}

  std::string Name() const override { return "L1PenaltySet"; }
  bool IsCompatible(int num_outputs, std::string* error) const override;
  /// The identity: h is finite everywhere.
  void Project(const double* z, int size, double* projection) const override;
  /// All false: Π_N = z − Π_C(z) is identically 0.
  void ComputeActiveSet(const double* z, int size, bool* active) const override;

  bool IsIndicator() const override { return false; }
  double Penalty(const double* y, int size) const override;
  /// Soft thresholding: sign(z_i) max(|z_i| − μw, 0).
  void Prox(const double* z, int size, double mu, double* prox) const override;
  /// |z_i| <= μw, where z − prox_{μh}(z) = z (the prox is 0); beyond, the
  /// residual is the constant ±μw.
  void ComputeProxActiveSet(const double* z, int size, double mu,
                            bool* active) const override;

  /// The weight w given at construction.
  double weight() const { return weight_; }

 private:
  double weight_;
};

/// ‖(c₁, …, c_{k−1})‖₂ <= c₀: the second-order (Lorentz) cone of dimension k,
/// axis first. A friction cone ‖f_t‖ <= μ_f f_n is c = (μ_f f_n, f_t). The
/// projection has a closed form; the Jacobian of Π_N is a dense k × k block
/// outside the cone and its polar, so HasDiagonalJacobian() is false. At a
/// solution the block's multipliers lie in the normal cone of K at c, i.e. in
/// the polar cone −K (‖(λ₁, …, λ_{k−1})‖ <= −λ₀) and orthogonal to c.
class SecondOrderConeSet final : public ConstraintSet {
 public:
  std::string Name() const override { return "SecondOrderConeSet"; }
  /// z itself inside, 0 in the polar cone ‖u‖ <= −t, and otherwise
  /// ((t + ‖u‖)/2)(1, u/‖u‖) for z = (t, u).
  void Project(const double* z, int size, double* projection) const override;
  /// All true unless z is strictly inside (‖u‖ < t), where Π_N is locally 0:
  /// the cone's outputs enter the Newton system together.
  void ComputeActiveSet(const double* z, int size, bool* active) const override;

  bool HasDiagonalJacobian() const override { return false; }
  /// 0 strictly inside, I in the polar cone (the apex z = 0 included), and
  /// otherwise, with ū = u/‖u‖, n = (1, −ū)/√2 and β = (1 − t/‖u‖)/2 ∈ (0, 1):
  /// n nᵀ + β (0 ⊕ (I − ū ūᵀ)). On the boundary (‖u‖ = t > 0) this gives
  /// n nᵀ, the limit from outside. μ does not matter.
  void ComputeNormalConeJacobian(const double* z, int size, double mu,
                                 double* jacobian) const override;
};

}  // namespace proxnlp

#endif  // PROXNLP_CONSTRAINT_SET_H_
