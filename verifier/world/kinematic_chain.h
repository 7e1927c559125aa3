#pragma once
// The arm as a serial chain of URDF joints from the arm root link to the tip link, with forward
// kinematics and the geometric Jacobian an IK solver (e.g. damped least squares) builds on.
//
// A joint moves its child link relative to its parent as in URDF: child = parent * origin *
// motion(q), where motion is a rotation about `axis` by q radians (revolute, continuous) or a
// translation along `axis` by q metres (prismatic), `axis` in the joint frame. Fixed joints are
// kept in joints() (their origins matter) but take no variable; q holds one value per movable
// joint, root to tip.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace rcl::verifier {

enum class JointType : std::uint8_t { Fixed, Revolute, Continuous, Prismatic };

std::string_view toString(JointType type);

struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity(); // radians or metres
  double upper = std::numeric_limits<double>::infinity();
  double velocity = 0; // rad/s or m/s; 0 when the URDF gives none
  double effort = 0;
  bool contains(double q, double tolerance = 1e-9) const {
    return q >= lower - tolerance && q <= upper + tolerance;
  }
};

struct ChainJoint {
  std::string name;
  JointType type = JointType::Fixed;
  std::string parentLink;
  std::string childLink;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity(); // parent link -> joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();          // unit, in the joint frame
  JointLimits limits;                                       // continuous: unbounded
  int variable = -1;                                        // index into q, -1 for a fixed joint
  bool movable() const { return type != JointType::Fixed; }
};

class KinematicChain {
public:
  using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

  KinematicChain() = default;
  /// `joints` ordered root to tip, each joint's parent the previous one's child. Throws
  /// std::invalid_argument when they do not connect or an axis is zero.
  KinematicChain(std::string rootLink, std::string tipLink, std::vector<ChainJoint> joints);

  const std::string& rootLink() const { return rootLink_; }
  const std::string& tipLink() const { return tipLink_; }
  /// Every joint, fixed ones included, root to tip.
  const std::vector<ChainJoint>& joints() const { return joints_; }
  /// Number of movable joints: the size of q.
  int dof() const { return static_cast<int>(movable_.size()); }
  /// The movable joints in q order.
  const ChainJoint& variableJoint(int index) const { return joints_[movable_.at(index)]; }

  Eigen::VectorXd lowerLimits() const;
  Eigen::VectorXd upperLimits() const;
  bool withinLimits(const Eigen::VectorXd& q, double tolerance = 1e-9) const;
  Eigen::VectorXd clampToLimits(const Eigen::VectorXd& q) const;

  /// The tip link's pose in the root link's frame. Throws std::invalid_argument when q.size()
  /// is not dof().
  Eigen::Isometry3d fk(const Eigen::VectorXd& q) const;
  /// The geometric Jacobian at the tip origin, in the root frame: rows 0-2 linear velocity,
  /// rows 3-5 angular velocity; one column per movable joint.
  Jacobian jacobian(const Eigen::VectorXd& q) const;
  /// The child link pose of every joint (joints() order) in the root frame.
  std::vector<Eigen::Isometry3d> linkPoses(const Eigen::VectorXd& q) const;

private:
  // FK folds each run of fixed joints into the next movable joint's transform.
  struct Segment {
    Eigen::Isometry3d before; // previous movable joint's child -> this joint's frame
    Eigen::Vector3d axis;
    bool prismatic = false;
  };
  void checkSize(const Eigen::VectorXd& q) const;
  static Eigen::Isometry3d motion(const Eigen::Vector3d& axis, bool prismatic, double q);

  std::string rootLink_;
  std::string tipLink_;
  std::vector<ChainJoint> joints_;
  std::vector<std::size_t> movable_;
  std::vector<Segment> segments_;
  Eigen::Isometry3d tail_ = Eigen::Isometry3d::Identity(); // last movable joint's child -> tip
};

} // namespace rcl::verifier
