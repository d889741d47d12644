//===- LowerToScalar.cpp - Geometric ops to scalar arithmetic -------------===//
//
// Every value of an aggregate type gets scalar components:
//   pose   12: rotation row-major (9), then position (3)
//   rot3 9, vec3 3, twist/accel/force 6 ([angular; linear]), jstate N,
//   jac<N> 6N, column by column, inertia 10 (its literal: m, h, the
//   rotational inertia's upper triangle).
// Each geometric op is expanded into f64 arithmetic on the components of its
// operands; joint angles become one `sin` and one `cos` each (CSE merges the
// repeats). Aggregates are rebuilt with *.make ops only where a value leaves
// the scalar world: at `return`, and as operands of ops this pass does not
// lower. The expansion is deliberately naive (a full 3x3 product per
// composition); constant-fold, canonicalize and cse remove every product
// with 0 or +-1 and every repeated term.
//
//===----------------------------------------------------------------------===//
#include "ilk/IR/Builder.h"
#include "ilk/IR/IK.h"
#include "ilk/Passes/Pass.h"
#include "ilk/Passes/ScalarIdentities.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/PtrMap.h"

#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <tuple>
#include <unordered_map>

using namespace ilk;

namespace {

using Comps = std::vector<Value *>;

Comps slice(const Comps &C, size_t From, size_t N);
Comps concat(Comps A, const Comps &B);

class ScalarLowering {
public:
  ScalarLowering(Module &M, const FrameGraph &G, Function &F)
      : M(M), G(G), R(F) {}
  bool run();

private:
  // Scalar builders. They apply the scalar identities (ScalarIdentities.h,
  // shared with constant-fold) and reuse an identical earlier op right away
  // (the rule of cse), so the naive expansion never materializes the many
  // ops the cleanup would delete: that keeps large robots fast.
  Value *emit(OpKind K, std::vector<Value *> Ops);
  Value *cst(double V);
  Value *mul(Value *A, Value *B) { return emit(OpKind::Mul, {A, B}); }
  Value *add(Value *A, Value *B) { return emit(OpKind::Add, {A, B}); }
  Value *sub(Value *A, Value *B) { return emit(OpKind::Sub, {A, B}); }
  Value *neg(Value *A) { return emit(OpKind::Neg, {A}); }
  /// a x b
  Comps cross(const Comps &A, const Comps &B);
  /// R * v, R row-major (9), v 3
  Comps matVec(const Comps &Rm, const Comps &V, bool Transposed = false);
  /// A * B, both row-major 3x3
  Comps matMat(const Comps &A, const Comps &B);
  Comps addV(const Comps &A, const Comps &B);
  Comps negV(const Comps &A);
  Comps scaleV(Value *S, const Comps &A);
  Comps sub3(const Comps &A, const Comps &B);
  Value *dot(const Comps &A, const Comps &B);
  Comps transpose(const Comps &Rm);
  /// The full row-major 3x3 rotational inertia of inertia components.
  Comps symmetric(const Comps &I);
  /// Inertia (components) times motion: [I w + h x v; m v - h x w].
  Comps inertiaTimes(const Comps &I, const Comps &M);

  /// The components of any value (extracting them from values this pass
  /// did not expand).
  Comps components(Value *V);
  /// A value of V's aggregate type built from its components.
  Value *materialize(Value *V);
  Value *build(const Type &T, const Comps &C);

  bool lower(Op &O, Comps &Out);
  const Joint &joint(const Op &O) { return M.getJointOf(O); }
  bool forward(const Op &O) { return G.isForwardJointOp(O); }
  /// The joint's position s * q[c] + o, or rate s * qd[c].
  Value *jointScalar(const Joint &J, Value *State, bool WithOffset);

  Module &M;
  const FrameGraph &G;
  BodyRewriter R;
  Location Loc;
  PtrMap<Value, Comps> Comp;
  PtrMap<Value, Value *> Built;
  std::unordered_map<uint64_t, Value *> Consts; ///< by bit pattern
  struct KeyHash {
    size_t operator()(const std::tuple<int, Value *, Value *> &K) const {
      return std::hash<const void *>()(std::get<1>(K)) * 31 +
             std::hash<const void *>()(std::get<2>(K)) * 7 +
             size_t(std::get<0>(K));
    }
  };
  std::unordered_map<std::tuple<int, Value *, Value *>, Value *, KeyHash> Seen;
};

} // namespace

Value *ScalarLowering::cst(double V) {
  uint64_t Bits;
  std::memcpy(&Bits, &V, sizeof Bits);
  Value *&C = Consts[Bits];
  if (!C)
    C = R.insert(makeConst(V, Loc));
  return C;
}

Value *ScalarLowering::emit(OpKind K, std::vector<Value *> Ops) {
  ScalarSimplification S =
      simplifyScalarOp(K, Ops[0], Ops.size() > 1 ? Ops[1] : nullptr);
  switch (S.K) {
  case ScalarSimplification::None:
    break;
  case ScalarSimplification::Constant:
    return cst(S.Number);
  case ScalarSimplification::Operand:
    return S.V;
  case ScalarSimplification::NegatedOperand:
    return emit(OpKind::Neg, {S.V});
  }
  Value *X = Ops[0], *Y = Ops.size() > 1 ? Ops[1] : nullptr;
  if ((K == OpKind::Mul || K == OpKind::Add) && std::less<Value *>()(Y, X))
    std::swap(X, Y); // commutative: one key for both orders
  Value *&Slot = Seen[{int(K), X, Y}];
  if (!Slot)
    Slot = R.insert(makeOp(K, Type::f64(), std::move(Ops), Loc));
  return Slot;
}

static bool isAggregate(const Type &T) { return !T.isF64(); }

Comps ScalarLowering::sub3(const Comps &A, const Comps &B) {
  return {sub(A[0], B[0]), sub(A[1], B[1]), sub(A[2], B[2])};
}

Value *ScalarLowering::dot(const Comps &A, const Comps &B) {
  return add(add(mul(A[0], B[0]), mul(A[1], B[1])), mul(A[2], B[2]));
}

Comps ScalarLowering::transpose(const Comps &Rm) {
  Comps T(9);
  for (int I = 0; I < 9; ++I)
    T[I] = Rm[3 * (I % 3) + I / 3];
  return T;
}

Comps ScalarLowering::symmetric(const Comps &I) {
  return {I[4], I[5], I[6], I[5], I[7], I[8], I[6], I[8], I[9]};
}

Comps ScalarLowering::inertiaTimes(const Comps &I, const Comps &M) {
  Comps H = {I[1], I[2], I[3]}, W = slice(M, 0, 3), V = slice(M, 3, 3);
  return concat(addV(matVec(symmetric(I), W), cross(H, V)),
                sub3(scaleV(I[0], V), cross(H, W)));
}

Comps ScalarLowering::cross(const Comps &A, const Comps &B) {
  return {sub(mul(A[1], B[2]), mul(A[2], B[1])),
          sub(mul(A[2], B[0]), mul(A[0], B[2])),
          sub(mul(A[0], B[1]), mul(A[1], B[0]))};
}

Comps ScalarLowering::matVec(const Comps &Rm, const Comps &V, bool T) {
  Comps Out;
  for (int I = 0; I < 3; ++I) {
    auto E = [&](int K) { return T ? Rm[3 * K + I] : Rm[3 * I + K]; };
    Out.push_back(add(add(mul(E(0), V[0]), mul(E(1), V[1])), mul(E(2), V[2])));
  }
  return Out;
}

Comps ScalarLowering::matMat(const Comps &A, const Comps &B) {
  Comps Out;
  for (int I = 0; I < 3; ++I)
    for (int J = 0; J < 3; ++J)
      Out.push_back(add(add(mul(A[3 * I], B[J]), mul(A[3 * I + 1], B[3 + J])),
                        mul(A[3 * I + 2], B[6 + J])));
  return Out;
}

Comps ScalarLowering::addV(const Comps &A, const Comps &B) {
  Comps Out;
  for (size_t I = 0; I < A.size(); ++I)
    Out.push_back(add(A[I], B[I]));
  return Out;
}

Comps ScalarLowering::negV(const Comps &A) {
  Comps Out;
  for (Value *V : A)
    Out.push_back(neg(V));
  return Out;
}

Comps ScalarLowering::scaleV(Value *S, const Comps &A) {
  Comps Out;
  for (Value *V : A)
    Out.push_back(mul(S, V));
  return Out;
}

namespace {
Comps slice(const Comps &C, size_t From, size_t N) {
  return Comps(C.begin() + From, C.begin() + From + N);
}
Comps concat(Comps A, const Comps &B) {
  A.insert(A.end(), B.begin(), B.end());
  return A;
}
} // namespace

Comps ScalarLowering::components(Value *V) {
  if (const Comps *C = Comp.lookup(V))
    return *C;
  const Type &T = V->Ty;
  Comps C;
  auto Get = [&](OpKind K, Value *From, std::vector<int64_t> Ints) {
    auto O = makeOp(K, Type::f64(), {From}, Loc);
    O->Ints = std::move(Ints);
    return R.insert(std::move(O));
  };
  auto Sub = [&](OpKind K, Type Ty, Value *From, int64_t Ix = -1) {
    auto O = makeOp(K, Ty, {From}, Loc);
    if (Ix >= 0)
      O->Ints.push_back(Ix);
    return R.insert(std::move(O));
  };
  auto Rot = [&](Value *Rv) {
    for (int I = 0; I < 9; ++I)
      C.push_back(Get(OpKind::Rot3Get, Rv, {I / 3, I % 3}));
  };
  auto Vec = [&](Value *Vv) {
    for (int I = 0; I < 3; ++I)
      C.push_back(Get(OpKind::Vec3Get, Vv, {I}));
  };
  auto Six = [&](Value *Tw, bool Twist) {
    Vec(Sub(Twist ? OpKind::TwistAng : OpKind::AccelAng, Type::vec3(), Tw));
    Vec(Sub(Twist ? OpKind::TwistLin : OpKind::AccelLin, Type::vec3(), Tw));
  };
  switch (T.Kind) {
  case TypeKind::F64:
    C.push_back(V);
    break;
  case TypeKind::JState:
    for (unsigned I = 0; I < T.N; ++I)
      C.push_back(Get(OpKind::JStateGet, V, {I}));
    break;
  case TypeKind::Vec3:
    Vec(V);
    break;
  case TypeKind::Rot3:
    Rot(V);
    break;
  case TypeKind::Pose:
    Rot(Sub(OpKind::PoseRot, Type::rot3(), V));
    Vec(Sub(OpKind::PosePos, Type::vec3(), V));
    break;
  case TypeKind::Twist:
  case TypeKind::Accel:
    Six(V, T.isTwist());
    break;
  case TypeKind::Jac:
    for (unsigned I = 0; I < T.N; ++I)
      Six(Sub(OpKind::JacGet, Type::twist(T.Target, T.Ref, T.Point, T.Coord), V,
              I),
          true);
    break;
  case TypeKind::Force:
  case TypeKind::Inertia:
    // No function takes them, and this pass lowers every op making them.
    ilk_unreachable("a force or inertia this pass did not expand");
  }
  return Comp[V] = std::move(C);
}

Value *ScalarLowering::build(const Type &T, const Comps &C) {
  auto Make = [&](OpKind K, Type Ty, std::vector<Value *> Ops) {
    return R.insert(makeOp(K, Ty, std::move(Ops), Loc));
  };
  auto Vec = [&](const Comps &X) {
    return Make(OpKind::Vec3Make, Type::vec3(), X);
  };
  switch (T.Kind) {
  case TypeKind::F64:
    return C[0];
  case TypeKind::Vec3:
    return Vec(C);
  case TypeKind::Rot3:
    return Make(OpKind::Rot3Make, Type::rot3(), C);
  case TypeKind::JState:
    return Make(OpKind::JStateMake, T, C);
  case TypeKind::Pose:
    return Make(OpKind::PoseMake, T,
                {Make(OpKind::Rot3Make, Type::rot3(), slice(C, 0, 9)),
                 Vec(slice(C, 9, 3))});
  case TypeKind::Twist:
  case TypeKind::Accel:
    return Make(T.isTwist() ? OpKind::TwistMake : OpKind::AccelMake, T,
                {Vec(slice(C, 0, 3)), Vec(slice(C, 3, 3))});
  case TypeKind::Jac: {
    Type Col = Type::twist(T.Target, T.Ref, T.Point, T.Coord);
    std::vector<Value *> Cols;
    for (unsigned I = 0; I < T.N; ++I)
      Cols.push_back(build(Col, slice(C, 6 * I, 6)));
    return Make(OpKind::JacMake, T, Cols);
  }
  case TypeKind::Force:
  case TypeKind::Inertia:
    // Only ops this pass lowers read them: none is rebuilt.
    ilk_unreachable("a force or inertia leaving the scalar world");
  }
  return nullptr;
}

Value *ScalarLowering::materialize(Value *V) {
  if (!isAggregate(V->Ty) || (!V->Def && !Comp.count(V)))
    return V;
  if (Value **B = Built.lookup(V))
    return *B;
  const Comps *C = Comp.lookup(V);
  if (!C)
    return V; // a value this pass kept as an aggregate
  Value *Out = build(V->Ty, *C);
  Out->Name = V->Name;
  Built[V] = Out;
  return Out;
}

Value *ScalarLowering::jointScalar(const Joint &J, Value *State,
                                   bool WithOffset) {
  Value *X = components(State)[J.Coord];
  if (J.Scale != 1.0)
    X = mul(cst(J.Scale), X);
  if (WithOffset && J.Offset != 0.0)
    X = add(X, cst(J.Offset));
  return X;
}

bool ScalarLowering::lower(Op &O, Comps &Out) {
  const Type &T = O.getType();
  auto C = [&](unsigned I) { return components(O.Operands[I]); };
  auto Rot = [&](unsigned I) { return slice(C(I), 0, 9); };
  auto Pos = [&](unsigned I) { return slice(C(I), 9, 3); };
  auto Ang = [&](unsigned I) { return slice(C(I), 0, 3); };
  auto Lin = [&](unsigned I) { return slice(C(I), 3, 3); };
  auto Pose = [&](const Comps &Rm, const Comps &P) { Out = concat(Rm, P); };
  auto Six = [&](const Comps &A, const Comps &L) { Out = concat(A, L); };
  auto Zero3 = [&]() { return Comps{cst(0), cst(0), cst(0)}; };

  switch (O.Kind) {
  case OpKind::Const: {
    if (!isAggregate(T))
      return false;
    if (T.isPose()) {
      Comps Rm, P;
      for (int I = 0; I < 3; ++I) {
        for (int J = 0; J < 3; ++J)
          Rm.push_back(cst(O.Nums[4 * I + J]));
        P.push_back(cst(O.Nums[4 * I + 3]));
      }
      Pose(Rm, P);
      return true;
    }
    if (T.isJac()) { // literal rows are row-major, components column-major
      for (unsigned Col = 0; Col < T.N; ++Col)
        for (unsigned Row = 0; Row < 6; ++Row)
          Out.push_back(cst(O.Nums[Row * T.N + Col]));
      return true;
    }
    for (double V : O.Nums)
      Out.push_back(cst(V));
    return true;
  }
  case OpKind::JStateMake:
  case OpKind::Vec3Make:
  case OpKind::Rot3Make:
    for (size_t I = 0; I < O.Operands.size(); ++I)
      Out.push_back(components(O.Operands[I])[0]);
    return true;
  case OpKind::PoseMake:
    Pose(C(0), C(1));
    return true;
  case OpKind::TwistMake:
  case OpKind::AccelMake:
    Six(C(0), C(1));
    return true;
  case OpKind::JacMake:
    for (size_t I = 0; I < O.Operands.size(); ++I)
      Out = concat(Out, C(I));
    return true;
  case OpKind::JStateGet:
  case OpKind::Vec3Get:
    Out.push_back(C(0)[O.getIndex()]);
    return true;
  case OpKind::Rot3Get:
    Out.push_back(C(0)[3 * O.getRow() + O.getColumn()]);
    return true;
  case OpKind::PoseRot:
    Out = Rot(0);
    return true;
  case OpKind::PosePos:
    Out = Pos(0);
    return true;
  case OpKind::TwistAng:
  case OpKind::AccelAng:
  case OpKind::ForceAng:
    Out = Ang(0);
    return true;
  case OpKind::TwistLin:
  case OpKind::AccelLin:
  case OpKind::ForceLin:
    Out = Lin(0);
    return true;
  case OpKind::JacGet:
    Out = slice(C(0), 6 * O.getIndex(), 6);
    return true;

  case OpKind::PoseJoint: {
    const Joint &J = joint(O);
    const double *A = J.Axis;
    Value *Q = jointScalar(J, O.Operands[0], true);
    Comps Rm(9), P;
    if (J.Kind == JointKind::Prismatic) {
      for (int I = 0; I < 9; ++I)
        Rm[I] = cst(I % 4 == 0 ? 1 : 0);
      for (int I = 0; I < 3; ++I)
        P.push_back(mul(cst(A[I]), Q));
    } else {
      Value *Cq = emit(OpKind::Cos, {Q}), *Sq = emit(OpKind::Sin, {Q});
      // Only an axis that is exactly a coordinate axis: the verifier accepts
      // axes whose norm is 1 within 1e-9, so [0, 1, 1e-5] has a component
      // of exactly 1 and a small one that must not be dropped.
      int Aligned = -1;
      for (int I = 0; I < 3; ++I)
        if (std::fabs(A[I]) == 1.0 && A[(I + 1) % 3] == 0.0 &&
            A[(I + 2) % 3] == 0.0)
          Aligned = I;
      if (Aligned >= 0) {
        // An elementary rotation: no (1 - c) terms that folding cannot
        // cancel.
        int K = Aligned, I = (K + 1) % 3, Jx = (K + 2) % 3;
        Value *S = A[K] > 0 ? Sq : neg(Sq);
        Value *Z = cst(0);
        for (int X = 0; X < 9; ++X)
          Rm[X] = Z;
        Rm[3 * K + K] = cst(1);
        Rm[3 * I + I] = Cq;
        Rm[3 * Jx + Jx] = Cq;
        Rm[3 * Jx + I] = S;
        Rm[3 * I + Jx] = neg(S);
      } else {
        // Rodrigues: c I + s [a]x + (1 - c) a a^T.
        Value *OneMinusC = sub(cst(1), Cq);
        const double Sk[9] = {0, -A[2], A[1], A[2], 0, -A[0], -A[1], A[0], 0};
        for (int I = 0; I < 3; ++I)
          for (int Jx = 0; Jx < 3; ++Jx) {
            Value *E = mul(OneMinusC, cst(A[I] * A[Jx]));
            if (I == Jx)
              E = add(E, Cq);
            else
              E = add(E, mul(Sq, cst(Sk[3 * I + Jx])));
            Rm[3 * I + Jx] = E;
          }
      }
      P = Zero3();
    }
    if (forward(O)) {
      Pose(Rm, P);
    } else {
      Comps Rt(9);
      for (int I = 0; I < 9; ++I)
        Rt[I] = Rm[3 * (I % 3) + I / 3];
      Pose(Rt, negV(matVec(Rt, P)));
    }
    return true;
  }
  case OpKind::PoseCompose:
    // C_H_A = C_H_B * B_H_A: operand 1 on the left.
    Pose(matMat(Rot(1), Rot(0)), addV(matVec(Rot(1), Pos(0)), Pos(1)));
    return true;
  case OpKind::PoseInverse: {
    Comps Rm = Rot(0), Rt(9);
    for (int I = 0; I < 9; ++I)
      Rt[I] = Rm[3 * (I % 3) + I / 3];
    Pose(Rt, negV(matVec(Rt, Pos(0))));
    return true;
  }
  case OpKind::JacCol: {
    const Joint &J = joint(O);
    Value *K = cst(double(O.getPolarity()) * J.Scale);
    Comps Axis = {cst(J.Axis[0]), cst(J.Axis[1]), cst(J.Axis[2])};
    Comps Z = scaleV(K, matVec(Rot(0), Axis));
    if (J.Kind == JointKind::Revolute) {
      Comps D;
      for (int I = 0; I < 3; ++I)
        D.push_back(sub(Pos(1)[I], Pos(0)[I]));
      Six(Z, cross(Z, D));
    } else {
      Six(Zero3(), Z);
    }
    return true;
  }
  case OpKind::TwistJoint:
  case OpKind::AccelJoint: {
    const Joint &J = joint(O);
    Value *Rate = jointScalar(J, O.Operands[0], false);
    if (!forward(O))
      Rate = neg(Rate);
    Comps A = {mul(cst(J.Axis[0]), Rate), mul(cst(J.Axis[1]), Rate),
               mul(cst(J.Axis[2]), Rate)};
    if (J.Kind == JointKind::Revolute)
      Six(A, Zero3());
    else
      Six(Zero3(), A);
    return true;
  }
  case OpKind::TwistTransport: {
    Comps W = matVec(Rot(0), Ang(1));
    Six(W, addV(matVec(Rot(0), Lin(1)), cross(Pos(0), W)));
    return true;
  }
  case OpKind::TwistRotate:
  case OpKind::AccelRotate:
    Six(matVec(Rot(0), Ang(1)), matVec(Rot(0), Lin(1)));
    return true;
  case OpKind::TwistAdd:
  case OpKind::TwistSum:
    Out = addV(C(0), C(1));
    return true;
  case OpKind::TwistNeg:
    Out = negV(C(0));
    return true;
  case OpKind::AccelTransport: {
    Comps Rv = negV(Pos(0));
    Comps Alpha = matVec(Rot(0), Ang(1));
    Comps W = matVec(Rot(0), Ang(2));
    Comps L = addV(addV(matVec(Rot(0), Lin(1)), cross(Alpha, Rv)),
                   cross(W, cross(W, Rv)));
    Six(Alpha, L);
    return true;
  }
  case OpKind::AccelAdd: {
    Comps W1 = Ang(2), W2 = Ang(3);
    Comps A = addV(addV(Ang(0), Ang(1)), cross(W2, W1));
    Comps L = addV(addV(Lin(0), Lin(1)), scaleV(cst(2), cross(W2, Lin(2))));
    Six(A, L);
    return true;
  }
  case OpKind::InertiaApply:
    Out = inertiaTimes(C(0), C(1));
    return true;
  case OpKind::InertiaTransport: {
    // m' = m, h' = R h + m p, I' = R I R^T - m [p]^2 - [p][Rh] - [Rh][p]
    //   = R I R^T + m (|p|^2 1 - p p^T) + 2 (p . Rh) 1 - p (Rh)^T - Rh p^T.
    Comps I = C(1), Rm = Rot(0), P = Pos(0);
    Value *Mass = I[0];
    Comps Hr = matVec(Rm, slice(I, 1, 3));
    Comps Full = symmetric(I);
    Comps RI = matMat(matMat(Rm, Full), transpose(Rm));
    Value *Pp = dot(P, P), *Ph = dot(P, Hr);
    Out = {Mass};
    Out = concat(Out, addV(Hr, scaleV(Mass, P)));
    for (int A = 0; A < 3; ++A)
      for (int B = A; B < 3; ++B) {
        Value *E = add(RI[3 * A + B], sub(mul(Mass, A == B ? Pp : cst(0)),
                                          mul(Mass, mul(P[A], P[B]))));
        E = sub(E, add(mul(P[A], Hr[B]), mul(Hr[A], P[B])));
        if (A == B)
          E = add(E, mul(cst(2), Ph));
        Out.push_back(E);
      }
    return true;
  }
  case OpKind::InertiaAdd:
  case OpKind::ForceAdd: {
    Comps X = C(0), Y = C(1);
    for (size_t I = 0; I < X.size(); ++I)
      Out.push_back(add(X[I], Y[I]));
    return true;
  }
  case OpKind::ForceInertial: {
    // I a^ + v x* (I v), a^ = [alpha; a - w x v] the spatial acceleration.
    Comps I = C(0), V = C(2);
    Comps W = slice(V, 0, 3), Vl = slice(V, 3, 3);
    Comps Sp = concat(Ang(1), sub3(Lin(1), cross(W, Vl)));
    Comps H = inertiaTimes(I, V);
    Comps N = slice(H, 0, 3), Fl = slice(H, 3, 3);
    Comps F = inertiaTimes(I, Sp);
    Six(addV(slice(F, 0, 3), addV(cross(W, N), cross(Vl, Fl))),
        addV(slice(F, 3, 3), cross(W, Fl)));
    return true;
  }
  case OpKind::ForceTransport: {
    Comps Fl = matVec(Rot(0), Lin(1));
    Six(addV(matVec(Rot(0), Ang(1)), cross(Pos(0), Fl)), Fl);
    return true;
  }
  case OpKind::ForceJoint: {
    const Joint &J = joint(O);
    Comps X = J.Kind == JointKind::Revolute ? Ang(0) : Lin(0);
    Comps Axis = {cst(J.Axis[0]), cst(J.Axis[1]), cst(J.Axis[2])};
    Value *P = dot(Axis, X);
    Out.push_back(J.Scale == 1.0 ? P : mul(cst(J.Scale), P));
    return true;
  }
  // Scalars stay; anything else is kept with its operands rebuilt.
  case OpKind::Add:
  case OpKind::Sub:
  case OpKind::Mul:
  case OpKind::Div:
  case OpKind::Neg:
  case OpKind::Sin:
  case OpKind::Cos:
  case OpKind::Sqrt:
  case OpKind::Atan2:
  case OpKind::Acos:
  case OpKind::Floor:
  case OpKind::Lt:
  case OpKind::Select:
  case OpKind::Return:
  // Iterative solvers stay calls; their operands are rebuilt for them.
  ILK_IK_OP_CASES:
    return false;
  }
  return false;
}

bool ScalarLowering::run() {
  // A function without geometric ops is lowered already; leaving it alone
  // keeps the pipeline idempotent.
  bool Geometric = false;
  for (size_t I = 0; I < R.size(); ++I)
    Geometric |= hasProp(R.peek(I).Kind, OpProp::Geometric);
  if (!Geometric) {
    R.keepAll();
    return false;
  }
  bool Changed = false;
  for (size_t I = 0; I < R.size(); ++I) {
    std::unique_ptr<Op> O = R.take(I);
    Loc = O->Loc;
    Comps Out;
    if (lower(*O, Out)) {
      if (O->getType().isF64()) {
        R.replace(std::move(O), Out[0]);
      } else {
        Comp[&O->Result] = Out;
        R.drop(std::move(O));
      }
      Changed = true;
      continue;
    }
    // Kept ops see aggregates rebuilt from components.
    for (Value *&V : O->Operands)
      if (isAggregate(V->Ty))
        V = materialize(V);
    R.keep(std::move(O));
  }
  R.finish();
  return Changed;
}

namespace {
class LowerToScalar : public Pass {
public:
  const char *getName() const override { return "lower-to-scalar"; }
  bool run(Module &M, DiagEngine &) override {
    bool Changed = false;
    const FrameGraph G(M); // the pass adds ops, never frames
    for (auto &F : M.Functions)
      Changed |= ScalarLowering(M, G, *F).run();
    return Changed;
  }
};
} // namespace

std::unique_ptr<Pass> ilk::createLowerToScalarPass() {
  return std::make_unique<LowerToScalar>();
}
