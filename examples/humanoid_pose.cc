// proxnlp example: pose generation for a humanoid, with the cost and the
// constraints of the "Pose generation on Talos" experiment of the ProxNLP
// paper (a yoga "tree" pose: standing on the right foot, the left foot raised
// against the right knee, the hands joined in front of the chest).
//
// The robot is a simplified humanoid with Talos's proportions, described in
// this file as a tree of revolute joints (examples/kinematic_tree.h) on a
// free-flying pelvis:
//
//   pelvis (base, SE(3))                       lengths in metres
//   ├─ torso: yaw (z), pitch (y)               shoulders 0.35 above the torso
//   │   ├─ left/right arm (7):                 joint, at y = ±0.2
//   │   │    shoulder pitch (y), roll (x), yaw (z),
//   │   │    elbow (y) 0.30 below the shoulder, forearm yaw (z),
//   │   │    wrist pitch (y) 0.27 below the elbow, wrist roll (x);
//   │   │    gripper frame 0.12 below the wrist
//   ├─ left/right leg (6): hip yaw (z) at (0, ±0.085, −0.1), hip roll (x),
//   │    hip pitch (y), knee (y) 0.38 below the hip, ankle pitch (y) 0.325
//   │    below the knee, ankle roll (x); sole frame 0.107 below the ankle
//
// At zero angles every frame is parallel to the pelvis (x forward, y left,
// z up): legs straight, arms hanging. Every joint has limits in the spirit of
// Talos's (knees and elbows bend one way, the torso leans forward more than
// back, ...), as parameter bounds.
//
// Configuration q: the pelvis pose (SE3Manifold block of 7), then one block of
// angles per limb (torso 2, legs 6 each, arms 7 each): 35 numbers, 34 degrees
// of freedom. With q₀ the starting posture (knees slightly bent, forearms
// forward, both soles on the ground), the cost is the paper's
//
//   J(q) = 0.1 ‖q ⊖ q₀‖²                                  (posture)
//        + 2.5 ‖R_base(q) ⊖ R_base(q₀)‖²                  (pelvis upright)
//        + 10 ‖p_lg(q) − p_rg(q) − d‖²,  d = (0, 0.03, 0)  (hands together)
//        + 2 ‖(p_le,y(q), p_re,y(q)) − (y_e, −y_e)‖²        (elbows out)
//        + ‖R_lg(q) ⊖ R₀‖² + ‖R_rg(q) ⊖ R₁‖²                (hand orientations)
//
// where R ⊖ R' = Log(R'ᵀR) (the rotation vector) and, on the pelvis, q ⊖ q₀
// is (t − t₀, Log(R₀ᵀR)), the distance of R³ × SO(3). The robot has Talos's
// size, so the paper's numbers are kept, except the elbow target: the paper's
// ±2 m is four times Talos's reach, and with it the elbow term (weight 2,
// residual ≈ 1.5 m) dominates J and twists the whole body to push the elbows
// out; y_e is scaled to 0.5 m, the reach of an upper arm held out sideways
// (shoulder at ±0.2, upper arm 0.3). R₀ = R₁ = RotY(π)
// turns the grippers to point up with the palms facing each other.
//
// The constraints:
//   - right foot flat on the ground: p_rf,z = 0 and the sole's z axis
//     vertical ((R_rf)₁₃ = (R_rf)₂₃ = 0): 3 equalities;
//   - left foot raised: p_lf,z ≥ 0.4, p_lf,x, p_lf,y ∈ [−0.05, 0.1], and its
//     orientation fixed to R_lf, the sole's orientation in a tree-pose leg
//     posture (kTreePoseLeftLeg, within the limits, so R_lf is reachable):
//     a BoxSet of 6 outputs, 3 of them equalities;
//   - right gripper: p_rg,y ≤ 0, p_rg,z ∈ [−1.1, 1.2]: a BoxSet of 2.
//
// The costs are least-squares residual blocks of a ceres::Problem
// (ceres::AutoDiffCostFunction, Gauss–Newton curvature); the constraints are
// proxnlp::AutoDiffFunction blocks (exact constraint Hessians).
//
// The program exits nonzero unless the solve converges and the constraints,
// recomputed from the forward kinematics in plain double at the solution,
// hold within 1e-5, and the cost recomputed independently matches the
// solver's. With --plot_dir=D it draws the pose (front and side views) into
// D/humanoid_pose.png.
//
// Usage: humanoid_pose [--plot_dir=docs/images] [--minimizer_progress]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/autodiff_cost_function.h"
#include "ceres/problem.h"
#include "ceres/rotation.h"
#include "gflags/gflags.h"
#include "kinematic_tree.h"
#include "plotting.h"
#include "proxnlp/proxnlp.h"

DEFINE_string(plot_dir, "",
              "If set, write the pose tables and humanoid_pose.png here.");
DEFINE_bool(minimizer_progress, false, "Print one row per solver iteration.");
DEFINE_int32(max_num_iterations, 200, "Iteration limit of the solve.");
DEFINE_double(rho, 0.0, "Primal proximal weight (Solver::Options::rho).");
DEFINE_double(mu_init, 1e-2, "Initial penalty (Solver::Options::mu_init).");

namespace {

using proxnlp::examples::Frame;
using proxnlp::examples::Joint;
using proxnlp::examples::KinematicTree;
using proxnlp::examples::Matrix3;
using proxnlp::examples::PoseFromSe3Block;
using proxnlp::examples::Transform;
using proxnlp::examples::Vector3;

// Tolerance of the independent checks at the solution.
constexpr double kCheckTolerance = 1e-5;
constexpr double kPi = 3.14159265358979323846;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// [model]
// The limbs: one parameter block of joint angles each.
enum Limb { kTorso = 0, kLeftLeg, kRightLeg, kLeftArm, kRightArm, kNumLimbs };
constexpr int kLimbSizes[kNumLimbs] = {2, 6, 6, 7, 7};
constexpr int kLegSize = 6;
constexpr int kArmSize = 7;

// Paper's numbers (metres, radians).
const Eigen::Vector3d kGripperOffset(0.0, 0.03, 0.0);  // d
constexpr double kElbowTargetY = 0.5;  // the paper's 2, scaled (see top)
constexpr double kLeftFootMinHeight = 0.4;
constexpr double kLeftFootBoxLower = -0.05;
constexpr double kLeftFootBoxUpper = 0.1;
constexpr double kRightGripperMinZ = -1.1;
constexpr double kRightGripperMaxZ = 1.2;

// Weights of J.
constexpr double kPostureWeight = 0.1;
constexpr double kBaseOrientationWeight = 2.5;
constexpr double kGripperDistanceWeight = 10.0;
constexpr double kElbowWeight = 2.0;
constexpr double kHandOrientationWeight = 1.0;

Eigen::Matrix3d RotY(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

// Target orientations of the grippers: pointing up (their −z axis is the
// pointing direction), palms facing each other.
Eigen::Matrix3d LeftGripperTarget() { return RotY(kPi); }
Eigen::Matrix3d RightGripperTarget() { return RotY(kPi); }

// The left leg of a tree pose (hip turned out and rolled out, thigh raised,
// knee folded), within the joint limits: the left sole's target orientation
// is the one this leg posture gives with the pelvis upright, so that it is
// reachable.
const double kTreePoseLeftLeg[kLegSize] = {0.9, 0.5, -1.4, 2.4, 0.0, 0.0};

// The simplified humanoid and the frames the problem refers to.
struct Humanoid {
  KinematicTree tree{0.0, Eigen::Vector3d::Zero()};  // masses are not used
  int sole[2] = {-1, -1};                            // [0] left, [1] right
  int gripper[2] = {-1, -1};
  int elbow[2] = {-1, -1};
  Eigen::Matrix3d left_sole_target = Eigen::Matrix3d::Identity();
};

Humanoid MakeHumanoid() {
  Humanoid robot;
  KinematicTree& tree = robot.tree;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  // A joint with limits [lower, upper] on the left side; on the right side
  // (s = −1) roll and yaw limits are mirrored, pitch limits kept.
  auto add = [&tree](const char* name, int parent, Eigen::Vector3d origin,
                     Eigen::Vector3d axis, int block, int index, double s,
                     double lower, double upper) {
    Joint joint;
    joint.name = name;
    joint.parent = parent;
    joint.origin = origin;
    joint.axis = axis;
    joint.block = block;
    joint.index = index;
    const bool mirrored = s < 0.0 && axis.y() == 0.0;
    joint.lower = mirrored ? -upper : lower;
    joint.upper = mirrored ? -lower : upper;
    return tree.AddJoint(joint);
  };
  auto frame = [&tree](const char* name, int joint, Eigen::Vector3d offset) {
    Frame f;
    f.name = name;
    f.joint = joint;
    f.offset = offset;
    return tree.AddFrame(f);
  };

  // Limits in the spirit of Talos's (radians): the torso leans forward more
  // than back, knees and elbows bend one way, hips and ankles roll a little.
  const int torso_yaw =
      add("torso_yaw", -1, {0, 0, 0.1}, z, kTorso, 0, 1, -1.3, 1.3);
  const int torso_pitch =
      add("torso_pitch", torso_yaw, {0, 0, 0}, y, kTorso, 1, 1, -0.26, 0.73);
  frame("head", torso_pitch, {0, 0, 0.55});

  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;  // left is +y
    const int leg = side == 0 ? kLeftLeg : kRightLeg;
    int j = add("hip_yaw", -1, {0, s * 0.085, -0.1}, z, leg, 0, s, -0.35, 1.57);
    j = add("hip_roll", j, {0, 0, 0}, x, leg, 1, s, -0.52, 0.52);
    j = add("hip_pitch", j, {0, 0, 0}, y, leg, 2, s, -2.1, 0.7);
    j = add("knee", j, {0, 0, -0.38}, y, leg, 3, s, 0.0, 2.62);
    j = add("ankle_pitch", j, {0, 0, -0.325}, y, leg, 4, s, -1.27, 0.68);
    j = add("ankle_roll", j, {0, 0, 0}, x, leg, 5, s, -0.52, 0.52);
    robot.sole[side] = frame("sole", j, {0, 0, -0.107});
    frame("toe", j, {0.15, 0, -0.107});
    frame("heel", j, {-0.07, 0, -0.107});

    const int arm = side == 0 ? kLeftArm : kRightArm;
    j = add("shoulder_pitch", torso_pitch, {0, s * 0.2, 0.35}, y, arm, 0, s,
            -3.0, 0.5);
    j = add("shoulder_roll", j, {0, 0, 0}, x, arm, 1, s, 0.0, 2.8);
    j = add("arm_yaw", j, {0, 0, 0}, z, arm, 2, s, -2.4, 2.4);
    j = add("elbow", j, {0, 0, -0.3}, y, arm, 3, s, -2.2, 0.0);
    robot.elbow[side] = frame("elbow", j, {0, 0, 0});
    j = add("forearm_yaw", j, {0, 0, 0}, z, arm, 4, s, -2.5, 2.5);
    j = add("wrist_pitch", j, {0, 0, -0.27}, y, arm, 5, s, -1.4, 1.4);
    j = add("wrist_roll", j, {0, 0, 0}, x, arm, 6, s, -0.7, 0.7);
    robot.gripper[side] = frame("gripper", j, {0, 0, -0.12});
  }

  const double* blocks[kNumLimbs] = {};
  blocks[kLeftLeg] = kTreePoseLeftLeg;
  robot.left_sole_target =
      tree.FramePose(robot.sole[0], Transform<double>(), blocks).rotation;
  return robot;
}
// [model]

// The configuration: the pelvis pose and one block per limb, as plain arrays
// that the ceres::Problem points into.
struct Configuration {
  double base[7] = {0, 0, 0, 0, 0, 0, 1};
  std::vector<double> limbs[kNumLimbs];

  Configuration() {
    for (int l = 0; l < kNumLimbs; ++l) limbs[l].assign(kLimbSizes[l], 0.0);
  }
  // The limb pointers in the order of the Limb enum, for KinematicTree.
  std::vector<const double*> Blocks() const {
    std::vector<const double*> blocks(kNumLimbs);
    for (int l = 0; l < kNumLimbs; ++l) blocks[l] = limbs[l].data();
    return blocks;
  }
};

// q₀: knees slightly bent with the soles flat, arms a little apart with the
// forearms forward, pelvis upright at the height that puts the soles on z = 0.
Configuration StartingPosture(const Humanoid& robot) {
  Configuration q;
  for (int leg : {kLeftLeg, kRightLeg}) {
    q.limbs[leg] = {0.0, 0.0, -0.3, 0.6, -0.3, 0.0};
  }
  q.limbs[kLeftArm] = {0.0, 0.15, 0.0, -1.5, 0.0, 0.0, 0.0};
  q.limbs[kRightArm] = {0.0, -0.15, 0.0, -1.5, 0.0, 0.0, 0.0};
  const std::vector<const double*> blocks = q.Blocks();
  const Transform<double> sole = robot.tree.FramePose(
      robot.sole[1], PoseFromSe3Block(q.base), blocks.data());
  q.base[2] = -sole.translation.z();
  return q;
}

// The rotation vector Log(R) of a rotation matrix, for any scalar type
// (ceres::RotationMatrixToAngleAxis reads column-major storage, as Eigen's).
template <typename T>
Vector3<T> RotationLog(const Matrix3<T>& rotation) {
  Vector3<T> log;
  ceres::RotationMatrixToAngleAxis(rotation.data(), log.data());
  return log;
}

// [costs]
// sqrt(2w) e, so that the residual block's ½‖r‖² is the paper's w‖e‖².
double ResidualScale(double weight) { return std::sqrt(2.0 * weight); }

// The pelvis terms of J: posture 0.1 (‖t − t₀‖² + ‖Log(R₀ᵀR)‖²) and
// orientation 2.5 ‖Log(R₀ᵀR)‖². 9 residuals on the base block.
class BaseCost {
 public:
  explicit BaseCost(const double* base0) : start_(PoseFromSe3Block(base0)) {}

  template <typename T>
  bool operator()(const T* base, T* r) const {
    const Transform<T> pose = PoseFromSe3Block(base);
    const Vector3<T> rotation_error = RotationLog<T>(
        start_.rotation.transpose().template cast<T>() * pose.rotation);
    const double posture = ResidualScale(kPostureWeight);
    const double orientation = ResidualScale(kBaseOrientationWeight);
    for (int i = 0; i < 3; ++i) {
      r[i] = posture * (pose.translation[i] - start_.translation[i]);
      r[3 + i] = posture * rotation_error[i];
      r[6 + i] = orientation * rotation_error[i];
    }
    return true;
  }

 private:
  Transform<double> start_;
};

// The arm terms of J: gripper distance (3), elbow y (2), hand orientations
// (3 + 3). 11 residuals on (base, torso, left arm, right arm).
class UpperBodyCost {
 public:
  explicit UpperBodyCost(const Humanoid* robot) : robot_(robot) {}

  template <typename T>
  bool operator()(const T* base, const T* torso, const T* left_arm,
                  const T* right_arm, T* r) const {
    const T* blocks[kNumLimbs] = {torso, nullptr, nullptr, left_arm, right_arm};
    const Transform<T> pelvis = PoseFromSe3Block(base);
    const KinematicTree& tree = robot_->tree;
    const Transform<T> left =
        tree.FramePose(robot_->gripper[0], pelvis, blocks);
    const Transform<T> right =
        tree.FramePose(robot_->gripper[1], pelvis, blocks);
    const T left_elbow_y =
        tree.FramePose(robot_->elbow[0], pelvis, blocks).translation.y();
    const T right_elbow_y =
        tree.FramePose(robot_->elbow[1], pelvis, blocks).translation.y();

    const Vector3<T> distance = left.translation - right.translation -
                                kGripperOffset.template cast<T>();
    const Vector3<T> left_error = RotationLog<T>(
        LeftGripperTarget().transpose().template cast<T>() * left.rotation);
    const Vector3<T> right_error = RotationLog<T>(
        RightGripperTarget().transpose().template cast<T>() * right.rotation);
    const double gripper = ResidualScale(kGripperDistanceWeight);
    const double elbow = ResidualScale(kElbowWeight);
    const double hand = ResidualScale(kHandOrientationWeight);
    for (int i = 0; i < 3; ++i) {
      r[i] = gripper * distance[i];
      r[5 + i] = hand * left_error[i];
      r[8 + i] = hand * right_error[i];
    }
    r[3] = elbow * (left_elbow_y - kElbowTargetY);
    r[4] = elbow * (right_elbow_y + kElbowTargetY);
    return true;
  }

 private:
  const Humanoid* robot_;
};
// [costs]

// [constraints]
// A sole's pose, for the two feet:
//   right: (p_z, R₁₃, R₂₃): on the ground (z = 0) and flat (its z axis
//          vertical); free in x, y and yaw;
//   left:  (p_z, p_x, p_y, Log(R_tᵀR)): the position for the BoxSet and the
//          rotation vector from the target orientation R_t, which must be 0.
// The rotation vector is zero only at R = R_t (three entries of R_tᵀR would
// also vanish at rotations by π, where a first attempt ended). The number of
// outputs is chosen per block (kNumOutputs = ceres::DYNAMIC), so both feet
// share one functor.
class SoleConstraint {
 public:
  SoleConstraint(const Humanoid* robot, int side, const Eigen::Matrix3d& target)
      : robot_(robot), side_(side), target_transpose_(target.transpose()) {}

  int num_outputs() const { return side_ == 0 ? 6 : 3; }

  template <typename T>
  bool operator()(const T* base, const T* leg, T* c) const {
    const T* blocks[kNumLimbs] = {nullptr, nullptr, nullptr, nullptr, nullptr};
    blocks[side_ == 0 ? kLeftLeg : kRightLeg] = leg;
    const Transform<T> sole = robot_->tree.FramePose(
        robot_->sole[side_], PoseFromSe3Block(base), blocks);
    c[0] = sole.translation.z();
    if (side_ == 1) {
      c[1] = sole.rotation(0, 2);
      c[2] = sole.rotation(1, 2);
      return true;
    }
    c[1] = sole.translation.x();
    c[2] = sole.translation.y();
    const Vector3<T> error =
        RotationLog<T>(target_transpose_.template cast<T>() * sole.rotation);
    for (int i = 0; i < 3; ++i) c[3 + i] = error[i];
    return true;
  }

 private:
  const Humanoid* robot_;
  int side_;
  Eigen::Matrix3d target_transpose_;
};

// The right gripper's (y, z), for the BoxSet y ≤ 0, z ∈ [−1.1, 1.2].
class RightGripperPosition {
 public:
  explicit RightGripperPosition(const Humanoid* robot) : robot_(robot) {}

  template <typename T>
  bool operator()(const T* base, const T* torso, const T* right_arm,
                  T* c) const {
    const T* blocks[kNumLimbs] = {torso, nullptr, nullptr, nullptr, right_arm};
    const Transform<T> gripper = robot_->tree.FramePose(
        robot_->gripper[1], PoseFromSe3Block(base), blocks);
    c[0] = gripper.translation.y();
    c[1] = gripper.translation.z();
    return true;
  }

 private:
  const Humanoid* robot_;
};
// [constraints]

// --- Independent checks --------------------------------------------------

// The rotation angle of R, from its quaternion (accurate near 0, unlike
// acos of the trace).
double RotationAngle(const Eigen::Matrix3d& rotation) {
  return Eigen::AngleAxisd(Eigen::Quaterniond(rotation).normalized()).angle();
}

// The terms of J(q), evaluated directly with Eigen in double (quaternion
// angles, not the functors' code), to compare with the solver's final cost
// (which sums the residual blocks) and to print.
struct CostTerms {
  double base_posture = 0.0;
  double limb_posture[kNumLimbs] = {};
  double base_orientation = 0.0;
  double gripper_distance = 0.0;
  double elbows = 0.0;
  double hand_orientations = 0.0;

  double Total() const {
    double total = base_posture + base_orientation + gripper_distance + elbows +
                   hand_orientations;
    for (double limb : limb_posture) total += limb;
    return total;
  }
  void Print() const {
    std::printf(
        "J terms: posture base %.4f torso %.4f legs %.4f %.4f arms "
        "%.4f %.4f; base orientation %.4f; grippers %.4f; elbows "
        "%.4f; hands %.4f\n",
        base_posture, limb_posture[kTorso], limb_posture[kLeftLeg],
        limb_posture[kRightLeg], limb_posture[kLeftArm],
        limb_posture[kRightArm], base_orientation, gripper_distance, elbows,
        hand_orientations);
  }
};

CostTerms PaperCost(const Humanoid& robot, const Configuration& q,
                    const Configuration& q0) {
  const std::vector<const double*> blocks = q.Blocks();
  const Transform<double> base = PoseFromSe3Block(q.base);
  const Transform<double> base0 = PoseFromSe3Block(q0.base);
  auto squared_angle = [](const Eigen::Matrix3d& r) {
    const double angle = RotationAngle(r);
    return angle * angle;
  };
  CostTerms terms;
  const double base_rotation =
      squared_angle(base0.rotation.transpose() * base.rotation);
  terms.base_posture =
      kPostureWeight *
      ((base.translation - base0.translation).squaredNorm() + base_rotation);
  for (int l = 0; l < kNumLimbs; ++l) {
    for (int i = 0; i < kLimbSizes[l]; ++i) {
      terms.limb_posture[l] +=
          kPostureWeight * std::pow(q.limbs[l][i] - q0.limbs[l][i], 2);
    }
  }
  const KinematicTree& tree = robot.tree;
  const Transform<double> lg =
      tree.FramePose(robot.gripper[0], base, blocks.data());
  const Transform<double> rg =
      tree.FramePose(robot.gripper[1], base, blocks.data());
  const double le_y =
      tree.FramePose(robot.elbow[0], base, blocks.data()).translation.y();
  const double re_y =
      tree.FramePose(robot.elbow[1], base, blocks.data()).translation.y();
  terms.base_orientation = kBaseOrientationWeight * base_rotation;
  terms.gripper_distance =
      kGripperDistanceWeight *
      (lg.translation - rg.translation - kGripperOffset).squaredNorm();
  terms.elbows = kElbowWeight * (std::pow(le_y - kElbowTargetY, 2) +
                                 std::pow(re_y + kElbowTargetY, 2));
  terms.hand_orientations =
      kHandOrientationWeight *
      (squared_angle(LeftGripperTarget().transpose() * lg.rotation) +
       squared_angle(RightGripperTarget().transpose() * rg.rotation));
  return terms;
}

// Every constraint recomputed from the kinematics in double; prints the
// values and returns false (saying which) if one is violated.
bool CheckSolution(const Humanoid& robot, const Configuration& q) {
  const std::vector<const double*> blocks = q.Blocks();
  const Transform<double> base = PoseFromSe3Block(q.base);
  const KinematicTree& tree = robot.tree;
  const Transform<double> lf =
      tree.FramePose(robot.sole[0], base, blocks.data());
  const Transform<double> rf =
      tree.FramePose(robot.sole[1], base, blocks.data());
  const Transform<double> rg =
      tree.FramePose(robot.gripper[1], base, blocks.data());

  // Right sole: on z = 0, its z axis vertical (angle to the world z axis).
  const double right_tilt =
      std::atan2(rf.rotation.col(2).head<2>().norm(), rf.rotation(2, 2));
  // Left sole: above 0.4, inside the xy box, at its target orientation.
  const double left_orientation_error =
      RotationAngle(robot.left_sole_target.transpose() * lf.rotation);
  const double left_box_violation =
      std::max({kLeftFootBoxLower - lf.translation.x(),
                lf.translation.x() - kLeftFootBoxUpper,
                kLeftFootBoxLower - lf.translation.y(),
                lf.translation.y() - kLeftFootBoxUpper, 0.0});
  const double gripper_violation =
      std::max({rg.translation.y(), kRightGripperMinZ - rg.translation.z(),
                rg.translation.z() - kRightGripperMaxZ, 0.0});
  double bound_violation = 0.0;
  for (const Joint& joint : tree.joints()) {
    const double angle = q.limbs[joint.block][joint.index];
    bound_violation =
        std::max({bound_violation, joint.lower - angle, angle - joint.upper});
  }

  std::printf("right sole: p = (%.4f, %.4f, %.2e), tilt %.2e rad\n",
              rf.translation.x(), rf.translation.y(), rf.translation.z(),
              right_tilt);
  std::printf(
      "left sole:  p = (%.4f, %.4f, %.4f), orientation error %.2e "
      "rad\n",
      lf.translation.x(), lf.translation.y(), lf.translation.z(),
      left_orientation_error);
  std::printf("pelvis: p = (%.4f, %.4f, %.4f), rotation angle %.4f rad\n",
              base.translation.x(), base.translation.y(), base.translation.z(),
              RotationAngle(base.rotation));
  std::printf("right gripper: p = (%.4f, %.4f, %.4f)\n", rg.translation.x(),
              rg.translation.y(), rg.translation.z());

  struct Check {
    const char* what;
    double violation;
  };
  const Check checks[] = {
      {"right sole height |z|", std::abs(rf.translation.z())},
      {"right sole tilt", right_tilt},
      {"left sole height 0.4 - z",
       std::max(kLeftFootMinHeight - lf.translation.z(), 0.0)},
      {"left sole xy box", left_box_violation},
      {"left sole orientation", left_orientation_error},
      {"right gripper bounds", gripper_violation},
      {"joint limits", bound_violation},
  };
  bool ok = true;
  for (const Check& check : checks) {
    if (!(check.violation <= kCheckTolerance)) {
      std::printf("FAILED: %s violated by %.3e\n", check.what, check.violation);
      ok = false;
    }
  }
  return ok;
}

// --- Plots -------------------------------------------------------------------

std::vector<std::vector<double>> SegmentRows(const Humanoid& robot,
                                             const Configuration& q) {
  const std::vector<const double*> blocks = q.Blocks();
  std::vector<std::vector<double>> rows;
  for (const auto& segment :
       robot.tree.Segments(PoseFromSe3Block(q.base), blocks.data())) {
    rows.push_back({segment[0].x(), segment[0].y(), segment[0].z(),
                    segment[1].x(), segment[1].y(), segment[1].z()});
  }
  return rows;
}

// Front (y–z) and side (x–z) views of the start and the solution, with the
// ground, the left foot's box and the right gripper's height bound.
void Plot(const std::string& dir, const Humanoid& robot,
          const Configuration& start, const Configuration& solution) {
  const std::string header = "x1 y1 z1 x2 y2 z2";
  if (!proxnlp::examples::WriteTable(dir + "/humanoid_pose_start.txt", header,
                                     SegmentRows(robot, start)) ||
      !proxnlp::examples::WriteTable(dir + "/humanoid_pose_solution.txt",
                                     header, SegmentRows(robot, solution))) {
    return;
  }
  const std::vector<const double*> blocks = solution.Blocks();
  const Transform<double> base = PoseFromSe3Block(solution.base);
  std::vector<std::vector<double>> points;
  for (int f : {robot.sole[0], robot.sole[1], robot.gripper[0],
                robot.gripper[1], robot.elbow[0], robot.elbow[1]}) {
    const Eigen::Vector3d p =
        robot.tree.FramePose(f, base, blocks.data()).translation;
    points.push_back({p.x(), p.y(), p.z()});
  }
  if (!proxnlp::examples::WriteTable(dir + "/humanoid_pose_points.txt",
                                     "x y z (soles, grippers, elbows)",
                                     points)) {
    return;
  }
  char box[512];
  std::snprintf(box, sizeof(box),
                "set object 1 rect from first %g, first %g to first %g, "
                "graph 1 fc rgb '#2ca02c' fs transparent solid 0.15 border "
                "lc rgb '#2ca02c'\n",
                kLeftFootBoxLower, kLeftFootMinHeight, kLeftFootBoxUpper);
  const std::string common =
      "set size ratio -1\nset grid\nset key top left\n"
      "set yrange [-0.05:1.75]\n"
      "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lw 2 "
      "lc rgb '#8c564b'\n"
      "set arrow 2 from graph 0, first 1.2 to graph 1, first 1.2 nohead dt 2 "
      "lc rgb '#d62728'\n";
  std::string script =
      "set terminal pngcairo size 900,600 font ',10'\n"
      "set output 'humanoid_pose.png'\n"
      "set multiplot layout 1,2 title 'humanoid pose: start (grey) and "
      "solution (blue)'\n" +
      common + box +
      "set title 'front view'\nset xlabel 'y (m)'\nset ylabel 'z (m)'\n"
      "set autoscale x\nset offsets 0.15, 0.15, 0, 0\nset xtics 0.2\n"
      "plot 'humanoid_pose_start.txt' using 2:3:($5-$2):($6-$3) with vectors "
      "nohead lw 2 lc rgb '#bbbbbb' title 'start q_0', "
      "'humanoid_pose_solution.txt' using 2:3:($5-$2):($6-$3) with vectors "
      "nohead lw 3 lc rgb '#1f5fbf' title 'solution', "
      "'humanoid_pose_points.txt' using 2:3 with points pt 7 ps 0.8 lc rgb "
      "'#d62728' title 'soles, grippers, elbows', "
      "NaN with boxes fs solid 0.3 lc rgb '#2ca02c' title 'left sole box', "
      "NaN with lines dt 2 lc rgb '#d62728' title 'right gripper z <= 1.2'\n"
      "unset object 1\n" +
      std::string(box) +
      "set title 'side view'\nset xlabel 'x (m)'\nunset ylabel\n"

      "plot 'humanoid_pose_start.txt' using 1:3:($4-$1):($6-$3) with vectors "
      "nohead lw 2 lc rgb '#bbbbbb' notitle, "
      "'humanoid_pose_solution.txt' using 1:3:($4-$1):($6-$3) with vectors "
      "nohead lw 3 lc rgb '#1f5fbf' notitle, "
      "'humanoid_pose_points.txt' using 1:3 with points pt 7 ps 0.8 lc rgb "
      "'#d62728' notitle\n"
      "unset multiplot\n";
  proxnlp::examples::RunGnuplot(dir, "humanoid_pose", script);
}

}  // namespace

int main(int argc, char** argv) {
  gflags::ParseCommandLineFlags(&argc, &argv, true);

  const Humanoid robot = MakeHumanoid();
  const Configuration start = StartingPosture(robot);
  Configuration q = start;  // the solve starts from q₀

  // [problem]
  ceres::Problem objective;
  objective.AddParameterBlock(q.base, 7, new proxnlp::SE3Manifold);
  for (int l = 0; l < kNumLimbs; ++l) {
    objective.AddParameterBlock(q.limbs[l].data(), kLimbSizes[l]);
  }
  // Posture of the limbs: 0.1‖θ − θ₀‖², linear residuals.
  for (int l = 0; l < kNumLimbs; ++l) {
    objective.AddResidualBlock(
        new proxnlp::examples::ScaledDifference(start.limbs[l],
                                                ResidualScale(kPostureWeight)),
        nullptr, q.limbs[l].data());
  }
  objective.AddResidualBlock(
      new proxnlp::AutoDiffFunction<BaseCost, 9, 7>(new BaseCost(start.base)),
      nullptr, q.base);
  objective.AddResidualBlock(
      new proxnlp::AutoDiffFunction<UpperBodyCost, 11, 7, 2, kArmSize,
                                    kArmSize>(new UpperBodyCost(&robot)),
      nullptr, q.base, q.limbs[kTorso].data(), q.limbs[kLeftArm].data(),
      q.limbs[kRightArm].data());
  // Joint limits as parameter bounds: constraints of the problem too.
  for (const Joint& joint : robot.tree.joints()) {
    double* block = q.limbs[joint.block].data();
    objective.SetParameterLowerBound(block, joint.index, joint.lower);
    objective.SetParameterUpperBound(block, joint.index, joint.upper);
  }

  proxnlp::Problem problem(&objective);
  using SoleFunction =
      proxnlp::AutoDiffFunction<SoleConstraint, ceres::DYNAMIC, 7, kLegSize>;
  auto* right_sole =
      new SoleConstraint(&robot, /*side=*/1, Eigen::Matrix3d::Identity());
  problem.AddEqualityConstraintBlock(
      new SoleFunction(right_sole, right_sole->num_outputs()), q.base,
      q.limbs[kRightLeg].data());
  auto* left_sole =
      new SoleConstraint(&robot, /*side=*/0, robot.left_sole_target);
  problem.AddConstraintBlock(
      new SoleFunction(left_sole, left_sole->num_outputs()),
      new proxnlp::BoxSet(
          {kLeftFootMinHeight, kLeftFootBoxLower, kLeftFootBoxLower, 0.0, 0.0,
           0.0},
          {kInfinity, kLeftFootBoxUpper, kLeftFootBoxUpper, 0.0, 0.0, 0.0}),
      q.base, q.limbs[kLeftLeg].data());
  problem.AddConstraintBlock(
      new proxnlp::AutoDiffFunction<RightGripperPosition, 2, 7, 2, kArmSize>(
          new RightGripperPosition(&robot)),
      new proxnlp::BoxSet({-kInfinity, kRightGripperMinZ},
                          {0.0, kRightGripperMaxZ}),
      q.base, q.limbs[kTorso].data(), q.limbs[kRightArm].data());
  // [problem]

  // [solve]
  proxnlp::Solver::Options options;
  options.max_num_iterations = FLAGS_max_num_iterations;
  options.minimizer_progress_to_stdout = FLAGS_minimizer_progress;
  options.rho = FLAGS_rho;
  options.mu_init = FLAGS_mu_init;
  proxnlp::Solver::Summary summary;
  proxnlp::Solve(options, &problem, &summary);
  std::cout << summary.FullReport() << "\n";
  // [solve]

  bool ok = true;
  if (summary.termination_type != proxnlp::TerminationType::CONVERGENCE) {
    std::printf("FAILED: the solve did not converge (%s)\n",
                summary.message.c_str());
    ok = false;
  }
  const CostTerms terms = PaperCost(robot, q, start);
  terms.Print();
  const double cost = terms.Total();
  std::printf("J(q) recomputed = %.10f, solver final cost = %.10f\n", cost,
              summary.final_cost);
  if (!(std::abs(cost - summary.final_cost) <=
        1e-8 * std::max(1.0, std::abs(cost)))) {
    std::printf("FAILED: the recomputed cost differs from the solver's\n");
    ok = false;
  }
  if (summary.IsSolutionUsable() && !CheckSolution(robot, q)) ok = false;

  if (!FLAGS_plot_dir.empty()) Plot(FLAGS_plot_dir, robot, start, q);
  std::printf("%s: %d iterations, %.3f s\n", ok ? "OK" : "FAILED",
              summary.num_iterations, summary.total_time_in_seconds);
  return ok ? 0 : 1;
}
