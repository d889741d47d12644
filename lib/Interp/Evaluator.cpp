//===- Evaluator.cpp - Numeric semantics of ILK ops -----------------------===//
#include "ilk/Interp/Evaluator.h"

#include "ilk/IR/Geometry.h"
#include "ilk/IR/IK.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/PtrMap.h"
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

using namespace ilk;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Evaluator::Evaluator(const Module &M)
    : M(M), G(std::make_unique<FrameGraph>(M)) {}

RtValue Evaluator::literalToValue(const Type &T,
                                  const std::vector<double> &Nums) {
  RtValue V(T.rows(), T.cols());
  if (T.isInertia())
    return inertiaFromLiteral(Nums.data());
  if (T.isPose()) {
    V.setIdentity();
    for (unsigned R = 0; R < 3; ++R)
      for (unsigned C = 0; C < 4; ++C)
        V(R, C) = Nums[R * 4 + C];
    return V;
  }
  for (unsigned R = 0; R < T.rows(); ++R)
    for (unsigned C = 0; C < T.cols(); ++C)
      V(R, C) = Nums[R * T.cols() + C];
  return V;
}

std::vector<double> Evaluator::valueToLiteral(const Type &T, const RtValue &V) {
  std::vector<double> Out;
  if (T.isInertia()) {
    Out.resize(10);
    inertiaToLiteral(V, Out.data());
    return Out;
  }
  unsigned Rows = T.isPose() ? 3 : T.rows();
  for (unsigned R = 0; R < Rows; ++R)
    for (unsigned C = 0; C < T.cols(); ++C)
      Out.push_back(V(R, C));
  return Out;
}

static Vector3d axisOf(const Joint &J) {
  return Vector3d(J.Axis[0], J.Axis[1], J.Axis[2]);
}

void Evaluator::evalOp(const Op &O, const std::vector<const RtValue *> &Ops,
                       RtValue &Res) const {
  const Type &T = O.getType();
  auto S = [&](unsigned I) { return (*Ops[I])(0, 0); };
  auto V3 = [&](unsigned I) -> Vector3d { return Ops[I]->col(0).head<3>(); };
  auto Rot = [&](unsigned I) -> Matrix3d {
    return Ops[I]->topLeftCorner<3, 3>();
  };
  auto Pos = [&](unsigned I) -> Vector3d { return Ops[I]->block<3, 1>(0, 3); };
  auto Ang = [&](unsigned I) -> Vector3d { return Ops[I]->col(0).head<3>(); };
  auto Lin = [&](unsigned I) -> Vector3d { return Ops[I]->col(0).tail<3>(); };
  auto Scalar = [&](double X) {
    Res.resize(1, 1);
    Res(0, 0) = X;
  };
  auto Six = [&](const Vector3d &A, const Vector3d &L) {
    Res.resize(6, 1);
    Res.col(0).head<3>() = A;
    Res.col(0).tail<3>() = L;
  };
  auto PoseOf = [&](const Matrix3d &R, const Vector3d &P) {
    Res.setIdentity(4, 4);
    Res.topLeftCorner<3, 3>() = R;
    Res.block<3, 1>(0, 3) = P;
  };
  auto Coord = [&](const Joint &J, unsigned Operand) {
    ILK_ASSERT(J.Coord < Ops[Operand]->rows(), "a jstate of the wrong size");
    return (*Ops[Operand])(J.Coord, 0);
  };

  switch (O.Kind) {
  case OpKind::Const:
    Res = literalToValue(T, O.Nums);
    return;
  case OpKind::Add:
    Scalar(S(0) + S(1));
    return;
  case OpKind::Sub:
    Scalar(S(0) - S(1));
    return;
  case OpKind::Mul:
    Scalar(S(0) * S(1));
    return;
  case OpKind::Div:
    Scalar(S(0) / S(1));
    return;
  case OpKind::Neg:
    Scalar(-S(0));
    return;
  case OpKind::Sin:
    Scalar(exactSin(S(0)));
    return;
  case OpKind::Cos:
    Scalar(exactCos(S(0)));
    return;
  case OpKind::Sqrt:
    Scalar(std::sqrt(S(0)));
    return;
  case OpKind::Atan2:
    Scalar(std::atan2(S(0), S(1)));
    return;
  case OpKind::Acos: // NaN outside [-1, 1], as in C
    Scalar(std::acos(S(0)));
    return;
  case OpKind::Floor:
    Scalar(std::floor(S(0)));
    return;
  case OpKind::Lt:
    Scalar(S(0) < S(1) ? 1.0 : 0.0);
    return;
  case OpKind::Select:
    Scalar(S(0) != 0.0 ? S(1) : S(2));
    return;
  case OpKind::JStateGet:
  case OpKind::Vec3Get:
  case OpKind::JacGet: {
    unsigned I = O.getIndex();
    ILK_ASSERT(I < (O.Kind == OpKind::JacGet ? Ops[0]->cols() : Ops[0]->rows()),
               "an index out of range (unverified)");
    if (O.Kind == OpKind::JacGet)
      Res = Ops[0]->col(I);
    else
      Scalar((*Ops[0])(I, 0));
    return;
  }
  case OpKind::JStateMake:
  case OpKind::Vec3Make:
    Res.resize(Ops.size(), 1);
    for (size_t I = 0; I < Ops.size(); ++I)
      Res(I, 0) = S(I);
    return;
  case OpKind::Rot3Make:
    Res.resize(3, 3);
    for (unsigned I = 0; I < 9; ++I)
      Res(I / 3, I % 3) = S(I);
    return;
  case OpKind::Rot3Get:
    Scalar((*Ops[0])(O.getRow(), O.getColumn()));
    return;
  case OpKind::PoseMake:
    PoseOf(Rot(0), V3(1));
    return;
  case OpKind::PoseRot:
    Res = Rot(0);
    return;
  case OpKind::PosePos:
    Res = Pos(0);
    return;
  case OpKind::TwistMake:
  case OpKind::AccelMake:
    Six(V3(0), V3(1));
    return;
  case OpKind::TwistAng:
  case OpKind::AccelAng:
  case OpKind::ForceAng:
    Res = Ang(0);
    return;
  case OpKind::ForceLin:
  case OpKind::TwistLin:
  case OpKind::AccelLin:
    Res = Lin(0);
    return;
  case OpKind::JacMake:
    Res.resize(6, Ops.size());
    for (size_t I = 0; I < Ops.size(); ++I)
      Res.col(I) = Ops[I]->col(0);
    return;

  case OpKind::PoseJoint: {
    const Joint *J = &M.getJointOf(O);
    double Q = J->Scale * Coord(*J, 0) + J->Offset;
    Matrix3d R = Matrix3d::Identity();
    Vector3d P = Vector3d::Zero();
    if (J->Kind == JointKind::Revolute) {
      // Rodrigues as c I + s [a]x + (1 - c) a a^T, the form lower-to-scalar
      // and the runtime use (the axis is unit only within the verifier's
      // 1e-9, and I + s K + (1 - c) K^2 differs from it by (1 - c)(1 - |a|^2)),
      // with exact trigonometry, so axis-aligned zero angles stay exact.
      Vector3d A = axisOf(*J);
      double C = exactCos(Q), Sn = exactSin(Q);
      Matrix3d K;
      K << 0, -A.z(), A.y(), A.z(), 0, -A.x(), -A.y(), A.x(), 0;
      R = C * Matrix3d::Identity() + Sn * K + (1 - C) * (A * A.transpose());
    } else {
      P = axisOf(*J) * Q;
    }
    if (G->isForwardJointOp(O))
      PoseOf(R, P);
    else
      PoseOf(R.transpose(), -(R.transpose() * P));
    return;
  }
  case OpKind::PoseCompose:
    Res = (*Ops[1]) * (*Ops[0]);
    return;
  case OpKind::PoseInverse: {
    Matrix3d R = Rot(0).transpose();
    PoseOf(R, -(R * Pos(0)));
    return;
  }
  case OpKind::JacCol: {
    const Joint *J = &M.getJointOf(O);
    double K = double(O.getPolarity()) * J->Scale;
    Vector3d Z = Rot(0) * axisOf(*J);
    if (J->Kind == JointKind::Revolute)
      Six(K * Z, K * Z.cross(Pos(1) - Pos(0)));
    else
      Six(Vector3d::Zero(), K * Z);
    return;
  }
  case OpKind::TwistJoint:
  case OpKind::AccelJoint: {
    const Joint *J = &M.getJointOf(O);
    double Rate = Coord(*J, 0) * J->Scale;
    if (!G->isForwardJointOp(O))
      Rate = -Rate;
    Vector3d A = axisOf(*J) * Rate;
    if (J->Kind == JointKind::Revolute)
      Six(A, Vector3d::Zero());
    else
      Six(Vector3d::Zero(), A);
    return;
  }
  case OpKind::TwistTransport: {
    Matrix3d R = Rot(0);
    Vector3d W = R * Ang(1);
    Six(W, R * Lin(1) + Pos(0).cross(W));
    return;
  }
  case OpKind::TwistRotate:
  case OpKind::AccelRotate:
    Six(Rot(0) * Ang(1), Rot(0) * Lin(1));
    return;
  case OpKind::TwistAdd:
  case OpKind::TwistSum:
    Res = *Ops[0] + *Ops[1];
    return;
  case OpKind::TwistNeg:
    Res = -*Ops[0];
    return;
  case OpKind::AccelTransport: {
    Matrix3d R = Rot(0);
    Vector3d Rv = -Pos(0); // from the old point to the new one, new coords
    Vector3d Alpha = R * Ang(1);
    Vector3d W = R * Ang(2);
    Six(Alpha, R * Lin(1) + Alpha.cross(Rv) + W.cross(W.cross(Rv)));
    return;
  }
  case OpKind::AccelAdd: {
    Vector3d W1 = Ang(2), W2 = Ang(3);
    Six(Ang(0) + Ang(1) + W2.cross(W1),
        Lin(0) + Lin(1) + 2.0 * W2.cross(Lin(2)));
    return;
  }
  case OpKind::InertiaApply:
    Res = *Ops[0] * *Ops[1];
    return;
  case OpKind::InertiaTransport: {
    // X* I X^-1 with X* the force transform of the pose (Featherstone's
    // I_D = X*_{C->D} I_C X_{D->C}).
    Eigen::Matrix<double, 6, 6> X = Eigen::Matrix<double, 6, 6>::Zero();
    Matrix3d R = Rot(0), P;
    Vector3d p = Pos(0);
    P << 0, -p(2), p(1), p(2), 0, -p(0), -p(1), p(0), 0;
    X.topLeftCorner<3, 3>() = R;
    X.topRightCorner<3, 3>() = P * R;
    X.bottomRightCorner<3, 3>() = R;
    // The force transform is X; the motion transform's inverse is X^T.
    Res = X * *Ops[1] * X.transpose();
    return;
  }
  case OpKind::InertiaAdd:
  case OpKind::ForceAdd:
    Res = *Ops[0] + *Ops[1];
    return;
  case OpKind::ForceInertial: {
    const RtValue &I = *Ops[0];
    Vector3d W = Ang(2), V = Lin(2);
    Eigen::Matrix<double, 6, 1> Tw, Sp;
    Tw << W, V;
    // The spatial acceleration of the classical one: the linear part less
    // w x v.
    Sp << Ang(1), Lin(1) - W.cross(V);
    Eigen::Matrix<double, 6, 1> H = I * Tw;
    Vector3d N = H.head<3>(), Fl = H.tail<3>();
    Eigen::Matrix<double, 6, 1> Out = I * Sp;
    Out.head<3>() += W.cross(N) + V.cross(Fl);
    Out.tail<3>() += W.cross(Fl);
    Res = Out;
    return;
  }
  case OpKind::ForceTransport: {
    Vector3d Fl = Rot(0) * Lin(1);
    Six(Rot(0) * Ang(1) + Pos(0).cross(Fl), Fl);
    return;
  }
  case OpKind::ForceJoint: {
    const Joint &J = M.getJointOf(O);
    Vector3d A = axisOf(J);
    return Scalar(J.Scale *
                  A.dot(J.Kind == JointKind::Revolute ? Ang(0) : Lin(0)));
  }
  ILK_IK_OP_CASES:
    evalIK(O, Ops, Res);
    return;
  case OpKind::Return:
    ilk_unreachable("'return' has no value; FunctionEvaluator takes it");
  }
  ilk_unreachable("an op kind the evaluator does not handle");
}

std::vector<RtValue>
Evaluator::evalFunction(const Function &F,
                        const std::vector<RtValue> &Args) const {
  std::vector<RtValue> Outputs;
  FunctionEvaluator(*this, F).run(Args, Outputs);
  return Outputs;
}

FunctionEvaluator::FunctionEvaluator(const Evaluator &E, const Function &F)
    : E(E), F(F), Slots(F.Args.size() + F.Body.size()),
      SlotValue(Slots.size(), nullptr) {
  PtrMap<Value, int> Slot(Slots.size());
  for (size_t I = 0; I < F.Args.size(); ++I) {
    Slot[F.Args[I].get()] = int(I);
    SlotValue[I] = F.Args[I].get();
  }
  OperandSlots.reserve(F.Body.size());
  for (size_t I = 0; I < F.Body.size(); ++I) {
    const Op &O = *F.Body[I];
    std::vector<int> Ops;
    for (const Value *V : O.Operands) {
      const int *S = Slot.lookup(V);
      Ops.push_back(S ? *S : -1);
    }
    OperandSlots.push_back(std::move(Ops));
    Slot[&O.Result] = int(F.Args.size() + I);
    SlotValue[F.Args.size() + I] = &O.Result;
  }
}

const RtValue *FunctionEvaluator::valueOf(const Value *V) const {
  for (size_t I = 0; I < SlotValue.size(); ++I)
    if (SlotValue[I] == V)
      return &Slots[I];
  return nullptr;
}

void FunctionEvaluator::run(const std::vector<RtValue> &Args,
                            std::vector<RtValue> &Outputs) {
  size_t NA = F.Args.size();
  ILK_ASSERT(Args.size() == NA, "evaluated with the wrong number of arguments");
  for (size_t I = 0; I < NA; ++I) {
    ILK_ASSERT(Args[I].rows() == F.Args[I]->Ty.rows() &&
                   Args[I].cols() == F.Args[I]->Ty.cols(),
               "an argument value of the wrong shape");
    Slots[I] = Args[I];
  }
  for (size_t I = 0; I < F.Body.size(); ++I) {
    const Op &O = *F.Body[I];
    In.clear();
    for (int S : OperandSlots[I]) {
      ILK_ASSERT(S >= 0, "use of a value that is not defined (unverified)");
      In.push_back(&Slots[S]);
    }
    if (O.Kind == OpKind::Return) {
      Outputs.clear();
      for (const RtValue *V : In)
        Outputs.push_back(*V);
      return;
    }
    // Written in place: an op's slot is never one of its operands'.
    E.evalOp(O, In, Slots[NA + I]);
  }
  ilk_unreachable("a verified function ends with 'return'");
}
