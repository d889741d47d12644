//===- OpCases.h - Case labels of the op groups -----------------*- C++ -*-===//
//
// Switches that must handle every op have no default: a new op is then a
// -Wswitch error wherever it lacks a case. Where a switch treats a group of
// ops alike (the make and get ops a back end resolves to elements, the
// geometric ops lower-to-scalar removes, the IK loops), these lists name
// the group. They follow Ops.def's properties (Move, Geometric, Iterative);
// the unit test Ops.CaseGroupsMatchTheProperties fails when an op with one
// of them is missing here or one without it is listed.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_IR_OPCASES_H
#define ILK_IR_OPCASES_H

/// The ops with property Move.
#define ILK_MOVE_OP_CASES                                                      \
  case OpKind::JStateGet:                                                      \
  case OpKind::JStateMake:                                                     \
  case OpKind::Vec3Make:                                                       \
  case OpKind::Vec3Get:                                                        \
  case OpKind::Rot3Make:                                                       \
  case OpKind::Rot3Get:                                                        \
  case OpKind::PoseMake:                                                       \
  case OpKind::PoseRot:                                                        \
  case OpKind::PosePos:                                                        \
  case OpKind::TwistMake:                                                      \
  case OpKind::TwistAng:                                                       \
  case OpKind::TwistLin:                                                       \
  case OpKind::AccelMake:                                                      \
  case OpKind::AccelAng:                                                       \
  case OpKind::AccelLin:                                                       \
  case OpKind::JacMake:                                                        \
  case OpKind::JacGet:                                                         \
  case OpKind::ForceAng:                                                       \
  case OpKind::ForceLin

/// The ops with property Geometric.
#define ILK_GEOMETRIC_OP_CASES                                                 \
  case OpKind::PoseJoint:                                                      \
  case OpKind::PoseCompose:                                                    \
  case OpKind::PoseInverse:                                                    \
  case OpKind::JacCol:                                                         \
  case OpKind::TwistJoint:                                                     \
  case OpKind::TwistTransport:                                                 \
  case OpKind::TwistRotate:                                                    \
  case OpKind::TwistAdd:                                                       \
  case OpKind::TwistNeg:                                                       \
  case OpKind::TwistSum:                                                       \
  case OpKind::AccelJoint:                                                     \
  case OpKind::AccelTransport:                                                 \
  case OpKind::AccelRotate:                                                    \
  case OpKind::AccelAdd:                                                       \
  case OpKind::InertiaApply:                                                   \
  case OpKind::InertiaTransport:                                               \
  case OpKind::InertiaAdd:                                                     \
  case OpKind::ForceInertial:                                                  \
  case OpKind::ForceTransport:                                                 \
  case OpKind::ForceAdd:                                                       \
  case OpKind::ForceJoint

/// The ik.* ops, property Iterative.
#define ILK_IK_OP_CASES                                                        \
  case OpKind::IKVel:                                                          \
  case OpKind::IKVelLin:                                                       \
  case OpKind::IKVelAng:                                                       \
  case OpKind::IKPos:                                                          \
  case OpKind::IKPosLin:                                                       \
  case OpKind::IKPosAng

#endif // ILK_IR_OPCASES_H
