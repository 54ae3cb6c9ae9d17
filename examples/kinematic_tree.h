// Forward kinematics of a tree of revolute joints on a free-flying base, for
// the legged-robot examples (humanoid_pose, quadruped_contact). Everything is
// templated on the scalar T, so that the same code runs in the constraint
// and cost functors (with ceres::Jet or proxnlp's second-order jets) and in
// plain double for the checks and the plots.
//
// Model: the base is a rigid body with pose X_base = (R, t) read from an
// SE3Manifold parameter block (t, then the quaternion x, y, z, w). Joint j
// has a parent (another joint, or the base), an origin o_j in the parent's
// frame and a unit axis a_j; its frame is
//
//   X_j = X_parent(j) ∘ Trans(o_j) ∘ Rot(a_j, θ_j),
//
// so at θ = 0 every frame is parallel to the base frame (the description
// needs no fixed rotations). The angles θ_j live in the caller's parameter
// blocks ("limbs"): joint j reads blocks[block_j][index_j], so a functor that
// sees only some limbs passes only those pointers. Frames (feet, grippers,
// elbows) are fixed offsets and rotations in a joint's frame. Each joint moves
// a link with a mass and a centre of mass given in the joint's frame; the base
// has its own.
//
// Header-only so that each example stays one translation unit.

#ifndef PROXNLP_EXAMPLES_KINEMATIC_TREE_H_
#define PROXNLP_EXAMPLES_KINEMATIC_TREE_H_

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "ceres/cost_function.h"

namespace proxnlp::examples {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

/// A rigid transform x ↦ R x + t.
template <typename T>
struct Transform {
  /// R: the frame's axes in the parent (world) frame.
  Matrix3<T> rotation = Matrix3<T>::Identity();
  /// t: the frame's origin in the parent (world) frame.
  Vector3<T> translation = Vector3<T>::Zero();

  /// Composition: (this ∘ other)(x) = this(other(x)).
  Transform operator*(const Transform& other) const {
    Transform product;
    product.rotation = rotation * other.rotation;
    product.translation = rotation * other.translation + translation;
    return product;
  }
  /// The image R x + t of a point.
  Vector3<T> operator*(const Vector3<T>& point) const {
    return rotation * point + translation;
  }
};

/// The pose stored in an SE3Manifold block: translation, then a quaternion in
/// Eigen's order (x, y, z, w). The rotation formula is divided by |q|², so it
/// is that of q/|q| also for the ambient directions that leave the sphere.
template <typename T>
Transform<T> PoseFromSe3Block(const T* x) {
  const T& qx = x[3];
  const T& qy = x[4];
  const T& qz = x[5];
  const T& qw = x[6];
  const T s = T(2.0) / (qx * qx + qy * qy + qz * qz + qw * qw);
  Transform<T> pose;
  pose.rotation << T(1.0) - s * (qy * qy + qz * qz), s * (qx * qy - qz * qw),
      s * (qx * qz + qy * qw),  //
      s * (qx * qy + qz * qw), T(1.0) - s * (qx * qx + qz * qz),
      s * (qy * qz - qx * qw),  //
      s * (qx * qz - qy * qw), s * (qy * qz + qx * qw),
      T(1.0) - s * (qx * qx + qy * qy);
  pose.translation << x[0], x[1], x[2];
  return pose;
}

/// Rotation by `angle` about the unit vector `axis` (Rodrigues' formula).
template <typename T>
Matrix3<T> AxisRotation(const Eigen::Vector3d& axis, const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle);
  const T s = sin(angle);
  const T one_minus_c = T(1.0) - c;
  Matrix3<T> rotation;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      rotation(i, j) = one_minus_c * (axis[i] * axis[j]);
    }
    rotation(i, i) += c;
  }
  rotation(0, 1) -= s * axis[2];
  rotation(1, 0) += s * axis[2];
  rotation(0, 2) += s * axis[1];
  rotation(2, 0) -= s * axis[1];
  rotation(1, 2) -= s * axis[0];
  rotation(2, 1) += s * axis[0];
  return rotation;
}

/// One revolute joint and the link it moves.
struct Joint {
  /// For reading and debugging only.
  std::string name;
  /// Index of the parent joint; -1 for the base.
  int parent = -1;
  /// Position of the joint in the parent's frame.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  /// Unit rotation axis, in the joint's frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// The angle is blocks[block][index].
  int block = 0;
  /// See block.
  int index = 0;
  /// Joint limits (radians), for the parameter bounds; infinite if none.
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  /// Mass (kg) and centre of mass (joint frame) of the link the joint moves.
  double mass = 0.0;
  /// See mass.
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
};

/// A frame fixed to a joint's link (a foot sole, a gripper, an elbow).
struct Frame {
  /// For reading and debugging only.
  std::string name;
  /// The joint whose link carries the frame.
  int joint = -1;
  /// Origin of the frame in the joint's frame.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  /// Axes of the frame in the joint's frame.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

/// A tree of revolute joints on a free-flying base.
class KinematicTree {
 public:
  /// An empty tree: a base of the given mass and centre of mass (base frame).
  KinematicTree(double base_mass, const Eigen::Vector3d& base_centre_of_mass)
      : base_mass_(base_mass), base_centre_of_mass_(base_centre_of_mass) {}

  /// Adds a joint; its parent must already be in the tree. Returns its index.
  int AddJoint(const Joint& joint) {
    joints_.push_back(joint);
    return static_cast<int>(joints_.size()) - 1;
  }
  /// Adds a frame on an existing joint. Returns its index.
  int AddFrame(const Frame& frame) {
    frames_.push_back(frame);
    return static_cast<int>(frames_.size()) - 1;
  }

  /// The joints, parents before children.
  const std::vector<Joint>& joints() const { return joints_; }
  /// The frames, in the order they were added.
  const std::vector<Frame>& frames() const { return frames_; }

  /// Base mass plus the mass of every link.
  double TotalMass() const {
    double mass = base_mass_;
    for (const Joint& joint : joints_) mass += joint.mass;
    return mass;
  }

  /// World pose of joint j's frame. Walks the chain from the base, reading
  /// only the blocks of the joints on it.
  template <typename T>
  Transform<T> JointPose(int j, const Transform<T>& base,
                         const T* const* blocks) const {
    if (j < 0) return base;
    const Joint& joint = joints_[j];
    return JointPose(joint.parent, base, blocks) * Local<T>(joint, blocks);
  }

  /// World pose of a frame.
  template <typename T>
  Transform<T> FramePose(int f, const Transform<T>& base,
                         const T* const* blocks) const {
    const Frame& frame = frames_[f];
    Transform<T> local;
    local.rotation = frame.rotation.template cast<T>();
    local.translation = frame.offset.template cast<T>();
    return JointPose(frame.joint, base, blocks) * local;
  }

  /// World poses of all joints, in one pass (parents come first).
  template <typename T>
  std::vector<Transform<T>> JointPoses(const Transform<T>& base,
                                       const T* const* blocks) const {
    std::vector<Transform<T>> poses(joints_.size());
    for (size_t j = 0; j < joints_.size(); ++j) {
      const Joint& joint = joints_[j];
      const Transform<T>& parent =
          joint.parent < 0 ? base : poses[joint.parent];
      poses[j] = parent * Local<T>(joint, blocks);
    }
    return poses;
  }

  /// Centre of mass of the whole robot in the world, from the joint poses of
  /// JointPoses().
  template <typename T>
  Vector3<T> CentreOfMass(const Transform<T>& base,
                          const std::vector<Transform<T>>& poses) const {
    Vector3<T> moment = base * base_centre_of_mass_.template cast<T>();
    moment *= T(base_mass_);
    for (size_t j = 0; j < joints_.size(); ++j) {
      moment += (poses[j] * joints_[j].centre_of_mass.template cast<T>()) *
                T(joints_[j].mass);
    }
    return moment / T(TotalMass());
  }

  /// The stick figure: one segment per joint (from its parent's origin) and
  /// per frame (from its joint's origin), in the world, for plots.
  std::vector<std::array<Eigen::Vector3d, 2>> Segments(
      const Transform<double>& base, const double* const* blocks) const {
    const std::vector<Transform<double>> poses = JointPoses(base, blocks);
    auto origin = [&](int j) {
      return j < 0 ? base.translation : poses[j].translation;
    };
    std::vector<std::array<Eigen::Vector3d, 2>> segments;
    for (size_t j = 0; j < joints_.size(); ++j) {
      segments.push_back({origin(joints_[j].parent), poses[j].translation});
    }
    for (const Frame& frame : frames_) {
      segments.push_back(
          {origin(frame.joint), poses[frame.joint] * frame.offset});
    }
    return segments;
  }

 private:
  // Trans(o_j) ∘ Rot(a_j, θ_j).
  template <typename T>
  static Transform<T> Local(const Joint& joint, const T* const* blocks) {
    Transform<T> local;
    local.rotation = AxisRotation(joint.axis, blocks[joint.block][joint.index]);
    local.translation = joint.origin.template cast<T>();
    return local;
  }

  double base_mass_;
  Eigen::Vector3d base_centre_of_mass_;
  std::vector<Joint> joints_;
  std::vector<Frame> frames_;
};

/// r = s (x − x₀) on one parameter block: a posture or magnitude residual,
/// so that ½‖r‖² = ½ s² ‖x − x₀‖². Linear, so its Jacobian s I is written by
/// hand (no autodiff instantiation for a residual this simple).
class ScaledDifference final : public ceres::CostFunction {
 public:
  /// r = scale (x − reference), with x a block of reference.size() numbers.
  ScaledDifference(std::vector<double> reference, double scale)
      : reference_(std::move(reference)), scale_(scale) {
    set_num_residuals(static_cast<int>(reference_.size()));
    mutable_parameter_block_sizes()->push_back(
        static_cast<int>(reference_.size()));
  }

  /// The residuals and, if asked for, the Jacobian scale · I (row-major).
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int n = static_cast<int>(reference_.size());
    for (int i = 0; i < n; ++i) {
      residuals[i] = scale_ * (parameters[0][i] - reference_[i]);
    }
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int i = 0; i < n * n; ++i) jacobians[0][i] = 0.0;
      for (int i = 0; i < n; ++i) jacobians[0][i * n + i] = scale_;
    }
    return true;
  }

 private:
  std::vector<double> reference_;
  double scale_;
};

}  // namespace proxnlp::examples

#endif  // PROXNLP_EXAMPLES_KINEMATIC_TREE_H_
