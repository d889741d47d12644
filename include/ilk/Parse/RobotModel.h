//===- RobotModel.h - A robot's links, joints and frames --------*- C++ -*-===//
//
// What the front ends produce (KinDSL, URDF) and the lowering and exporters
// read: a kinematic tree of links connected by joints, with user frames on
// links and inertia kept for the exporters. Conventions:
//  - a joint's origin is the pose of its joint frame relative to the parent
//    link frame; the joint moves the child link frame about/along its axis,
//    expressed in the joint frame; at position 0 the two frames coincide;
//  - a user frame's pose is relative to its link frame.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_PARSE_ROBOTMODEL_H
#define ILK_PARSE_ROBOTMODEL_H

#include "ilk/Support/Diagnostics.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ilk {

/// A rigid transform: the pose of a frame relative to another.
struct RigidPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d P = Eigen::Vector3d::Zero();
};

/// T(t) * Rx(rx) * Ry(ry) * Rz(rz): KinDSL's translation then intrinsic X-Y-Z
/// rotations, with exact values at multiples of pi/2.
RigidPose poseFromKinDSL(const double T[3], const double R[3]);
/// URDF `origin xyz rpy`: extrinsic roll-pitch-yaw, R = Rz(y) Ry(p) Rx(r).
RigidPose poseFromURDF(const double Xyz[3], const double Rpy[3]);
/// The inverses: angles (rx, ry, rz) with R = Rx Ry Rz, and (roll, pitch,
/// yaw) with R = Rz Ry Rx. At gimbal lock the last angle is 0.
Eigen::Vector3d kinDSLAnglesOf(const Eigen::Matrix3d &R);
Eigen::Vector3d urdfRpyOf(const Eigen::Matrix3d &R);

struct InertiaSpec {
  bool Present = false;
  double Mass = 0;
  Eigen::Vector3d CoM = Eigen::Vector3d::Zero();
  /// KinDSL moments: Ix, Iy, Iz and the products Ixy, Ixz, Iyz (the inertia
  /// tensor's off-diagonal elements with opposite sign), in RefFrame (empty:
  /// the link frame) about its origin.
  double Ix = 0, Iy = 0, Iz = 0, Ixy = 0, Ixz = 0, Iyz = 0;
  std::string RefFrame;
  Location Loc;
  Location MassLoc; ///< where the mass is written, if known
  /// MJCF: MuJoCo computes this body's inertia from its geoms (no
  /// <inertial>, or inertiafromgeom="true"), which ILK does not; the
  /// dynamics refuse it (docs/Dynamics.md). Loc says where.
  bool FromGeoms = false;
};

struct Link;
/// The body of a link: its mass, centre of mass (link coordinates) and
/// rotational inertia about the centre of mass (link coordinates), from the
/// front end's InertiaSpec, whatever its reference frame (a link without
/// one: all zero).
struct LinkInertia {
  double Mass = 0;
  Eigen::Vector3d CoM = Eigen::Vector3d::Zero();
  Eigen::Matrix3d AboutCoM = Eigen::Matrix3d::Zero();
};
LinkInertia getLinkInertia(const Link &L);
/// The InertiaSpec (KinDSL's convention, link frame) of a body of mass
/// \p Mass whose inertia tensor about its centre of mass is \p AboutCoM in
/// the axes of \p Frame, the frame at the centre of mass (URDF's and MJCF's
/// <inertial>), written at \p L.
InertiaSpec inertiaFromCoMFrame(double Mass, const RigidPose &Frame,
                                const Eigen::Matrix3d &AboutCoM, Location L);

struct UserFrame {
  std::string Name;
  RigidPose Pose; ///< relative to the link frame
  Location Loc;
};

struct Link {
  std::string Name;
  int Id = 0; ///< the numbering scheme: 0 for the base
  Location Loc;
  InertiaSpec Inertia;
  std::vector<UserFrame> Frames;
  int ParentJoint = -1;
  std::vector<int> ChildJoints;
};

enum class ModelJointKind { Revolute, Prismatic, Fixed };

struct ModelJoint {
  std::string Name;
  ModelJointKind Kind = ModelJointKind::Revolute;
  Location Loc;
  int Parent = -1, Child = -1; ///< link indices
  RigidPose Origin;            ///< joint frame relative to the parent link
  Eigen::Vector3d Axis = Eigen::Vector3d::UnitZ(); ///< unit, joint frame
  bool HasLimits = false;
  double Lower = 0, Upper = 0, Velocity = 0, Effort = 0;
  /// Mimic joints (URDF): q = Multiplier * q[MimicOf] + Offset.
  int MimicOf = -1;
  double MimicMultiplier = 1, MimicOffset = 0;
  /// Index in the joint-state vector; -1 for fixed and mimic joints.
  int Coord = -1;
};

/// A named frame of the model, as queries name it.
struct ModelFrame {
  enum Kind { LinkFrame, JointFrame, User } K;
  std::string Name;
  std::vector<std::string> Aliases; ///< other accepted spellings
  int Link = -1;                    ///< link of a link or user frame
  int Joint = -1;                   ///< joint of a joint frame
  int UserIndex = -1;               ///< index in Links[Link].Frames
  Location Loc;
};

/// ILK's numeric range for the numbers of a model: lengths (translations,
/// centres of mass, prismatic limits), angles, mimic multipliers and offsets
/// and masses lie within +-MaxModelValue. Kinematic constants are sums of
/// products of at most one such number with unit-bounded factors, so within
/// this range no compile-time value overflows (a model with translations of
/// 1e308 made lower-to-scalar fold to infinity).
constexpr double MaxModelValue = 1e12;

struct RobotModel {
  enum class Format { KinDSL, URDF, MJCF };
  std::string Name;
  Location Loc;
  Format Source = Format::KinDSL;
  /// A floating base: a free joint moves the base (Links[0]) relative to a
  /// fixed world frame, named WorldName (URDF: the root link the floating
  /// joint hangs from; else "world"). The free joint is FloatingJointName
  /// (URDF: that joint; else "<base>_floating"), written at FloatingLoc.
  bool FloatingBase = false;
  std::string WorldName = "world", FloatingJointName;
  Location FloatingLoc;
  /// Makes the base float (--floating-base): a no-op if it already does.
  void setFloatingBase();
  /// FloatingJointName, or "<base>_floating" when the source names none.
  std::string getFloatingJointName() const;
  std::vector<Link> Links; ///< Links[0] is the base (root)
  std::vector<ModelJoint> Joints;
  std::vector<ModelFrame> Frames; ///< filled by computeFrames()

private:
  unsigned NumDofs = 0;
  /// Spellings dropped as aliases because they were ambiguous: (spelling,
  /// frame that would have had it).
  std::vector<std::pair<std::string, int>> Shadowed;

public:
  int findLink(const std::string &N) const;
  int findJoint(const std::string &N) const;
  /// Number of joint-state coordinates (computed by computeFrames, which
  /// every front end calls last).
  unsigned getNumDofs() const;
  /// Joints in coordinate order (the layout of q).
  std::vector<int> getCoordJoints() const;
  /// Names every frame: KinDSL models name link and joint frames `fr_<x>`
  /// (bare names accepted too), URDF models by the bare link and joint names
  /// (`fr_<x>` accepted); a joint frame whose name is taken becomes
  /// `j_<joint>`, then `j_<joint>_2`, ... until it is unique. Reports user
  /// frames whose names collide. Also counts the coordinates.
  bool computeFrames(DiagEngine *Diags);
  /// Reports, located, every number outside +-MaxModelValue and every
  /// inertia that is not physically valid (a warning: it is dropped, the
  /// kinematics do not use it). False on errors.
  bool checkValues(DiagEngine &Diags);
  /// Looks up a frame by name or alias; -1 if none.
  int findFrame(const std::string &N) const;
  /// When \p N could mean several frames (a name that is also another
  /// frame's bare spelling, or a spelling two frames share), those frames,
  /// the one findFrame picks first; else empty.
  std::vector<int> findAmbiguous(const std::string &N) const;
  /// Every accepted frame spelling, for suggestions.
  std::vector<std::string> getFrameSpellings() const;
};

} // namespace ilk

#endif // ILK_PARSE_ROBOTMODEL_H
