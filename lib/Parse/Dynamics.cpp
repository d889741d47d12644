//===- Dynamics.cpp - Rigid-body dynamics written as ILK ops --------------===//
//
// Featherstone's algorithms (Rigid Body Dynamics Algorithms, 2008) in body
// coordinates, unrolled over the tree of moving joints:
//
//  - bodies: one per moving joint, its frame the joint's child link frame;
//    links hanging by fixed joints are merged into the body they hang from
//    (their inertias moved by the parallel-axis rule, at generation time);
//  - spatial vectors are [angular; linear] (motion: w, v of the body origin;
//    force: moment about the body origin, force), as ILK's twists;
//  - a rigid body's spatial inertia is (m, h = m c, I_o), I_o the rotational
//    inertia about the body origin: closed under moving and adding, with no
//    division by the mass (massless links are common in URDFs);
//  - gravity is a fictitious acceleration -g of the base (RNEA's usual
//    trick), so ID, the bias and the gravity are one recursion with some
//    inputs known to be zero, which the scalar folding removes.
//
//===----------------------------------------------------------------------===//
#include "ilk/Parse/Dynamics.h"

#include "ilk/IR/Builder.h"
#include "ilk/Parse/ScalarBuilder.h"
#include "ilk/Support/ErrorHandling.h"

#include <array>

using namespace ilk;
using namespace ilk::sym;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

/// A rigid body's spatial inertia about a frame's origin, in its axes.
struct SI {
  double M = 0;
  Vector3d H = Vector3d::Zero(); ///< m c
  Matrix3d Io = Matrix3d::Zero();
};

/// \p I of a frame moved to the frame in which that one has pose (R, P).
SI moved(const SI &I, const RigidPose &X) {
  auto Skew = [](const Vector3d &V) {
    Matrix3d K;
    K << 0, -V(2), V(1), V(2), 0, -V(0), -V(1), V(0), 0;
    return K;
  };
  SI Out;
  Out.M = I.M;
  Vector3d Hr = X.R * I.H;
  Out.H = Hr + I.M * X.P;
  Matrix3d P = Skew(X.P), Hx = Skew(Hr);
  Out.Io = X.R * I.Io * X.R.transpose() - I.M * P * P - P * Hx - Hx * P;
  return Out;
}

SI added(const SI &A, const SI &B) {
  return {A.M + B.M, A.H + B.H, A.Io + B.Io};
}

/// One moving joint and the body it moves.
struct Body {
  int Joint = -1;     ///< the model joint moving it
  int Parent = -1;    ///< index of the parent body, -1: the base
  unsigned Coord = 0; ///< its joint coordinate
  /// The joint's position is Scale * q[Coord] + Offset (mimic joints).
  double Scale = 1, Offset = 0;
  RigidPose Tree; ///< joint frame relative to the parent body frame
  Vector3d Axis;  ///< unit, in the joint (and body) frame
  bool Revolute = true;
  SI Inertia; ///< of the body and what it carries, body frame
};

struct Tree {
  std::vector<Body> Bodies; ///< parents first (depth first)
  SI BaseInertia;           ///< what moves with the base (floating, CoM)
  bool HasMimic = false;    ///< two bodies share a coordinate
};

/// Walks the links rigidly attached to \p Link (by fixed joints), adding
/// their inertias, moved into the frame whose pose relative to the body
/// frame is \p X, to \p Into, and collecting the moving joints below with
/// their pose relative to the body frame.
void collect(const RobotModel &RM, int Link, const RigidPose &X, SI &Into,
             std::vector<std::pair<int, RigidPose>> &Moving) {
  const ilk::Link &L = RM.Links[size_t(Link)];
  LinkInertia LI = getLinkInertia(L);
  SI Own;
  Own.M = LI.Mass;
  Own.H = LI.Mass * LI.CoM;
  Own.Io =
      LI.AboutCoM - LI.Mass * (LI.CoM * LI.CoM.transpose() -
                               LI.CoM.squaredNorm() * Matrix3d::Identity());
  Into = added(Into, moved(Own, X));
  for (int JI : L.ChildJoints) {
    const ModelJoint &J = RM.Joints[size_t(JI)];
    RigidPose XJ;
    XJ.R = X.R * J.Origin.R;
    XJ.P = X.P + X.R * J.Origin.P;
    if (J.Kind == ModelJointKind::Fixed)
      collect(RM, J.Child, XJ, Into, Moving);
    else
      Moving.push_back({JI, XJ});
  }
}

Tree buildTree(const RobotModel &RM) {
  Tree T;
  std::vector<std::pair<int, RigidPose>> Moving;
  collect(RM, 0, RigidPose(), T.BaseInertia, Moving);
  // Depth first: each body's subtree follows it.
  std::vector<std::pair<int, std::pair<int, RigidPose>>> Stack;
  for (auto It = Moving.rbegin(); It != Moving.rend(); ++It)
    Stack.push_back({-1, *It});
  while (!Stack.empty()) {
    auto [Parent, JX] = Stack.back();
    Stack.pop_back();
    const ModelJoint &J = RM.Joints[size_t(JX.first)];
    Body B;
    B.Joint = JX.first;
    B.Parent = Parent;
    // A mimic joint moves by its leader's coordinate.
    int Lead = JX.first;
    while (RM.Joints[size_t(Lead)].MimicOf >= 0) {
      const ModelJoint &M = RM.Joints[size_t(Lead)];
      B.Offset = B.Scale * M.MimicOffset + B.Offset;
      B.Scale *= M.MimicMultiplier;
      Lead = M.MimicOf;
    }
    B.Coord = unsigned(RM.Joints[size_t(Lead)].Coord);
    T.HasMimic |= Lead != JX.first;
    B.Tree = JX.second;
    B.Axis = J.Axis.normalized();
    B.Revolute = J.Kind == ModelJointKind::Revolute;
    std::vector<std::pair<int, RigidPose>> Below;
    collect(RM, J.Child, RigidPose(), B.Inertia, Below);
    int Me = int(T.Bodies.size());
    T.Bodies.push_back(B);
    for (auto It = Below.rbegin(); It != Below.rend(); ++It)
      Stack.push_back({Me, *It});
  }
  return T;
}

class DynBuilder : public ScalarBuilder {
public:
  DynBuilder(Function &F, Location L, const Tree &T, const DynamicsFrames &Fr,
             unsigned NumCoords, bool Floating)
      : ScalarBuilder(F, L), T(T), Fr(Fr), NB(Floating ? 6 : 0),
        NT(NB + NumCoords) {}

  /// A component of an aggregate argument (OpKind \p K, e.g. pose.rot).
  Value *part(OpKind K, Type Ty, Value *V) {
    return F.append(makeOp(K, Ty, {V}, L))->getResult();
  }
  /// Each body's pose relative to its parent body as scalars: rotation
  /// (row-major) and origin (the centre of mass).
  void poses(Value *Q) {
    for (const Body &B : T.Bodies) {
      M3 R;
      V3 P;
      M3 R0;
      for (int I = 0; I < 9; ++I)
        R0[I] = c(B.Tree.R(I / 3, I % 3));
      V3 P0 = cv(B.Tree.P);
      S X = add(mul(c(B.Scale), element(Q, B.Coord)), c(B.Offset));
      V3 A = cv(B.Axis);
      if (B.Revolute) {
        // Rodrigues: c 1 + s [a]x + (1 - c) a a^T.
        S Co = cos(X), Si = sin(X), Vc = sub(c(1), Co);
        M3 Rj;
        for (int I = 0; I < 3; ++I)
          for (int J = 0; J < 3; ++J) {
            S E = mul(mul(A[I], A[J]), Vc);
            if (I == J)
              E = add(E, Co);
            else {
              // [a]x (i, j) = -eps_ijk a_k.
              int K = 3 - I - J;
              double Sign = (J == (I + 1) % 3) ? -1 : 1;
              E = add(E, mul(c(Sign), mul(A[K], Si)));
            }
            Rj[I * 3 + J] = E;
          }
        R = matMat(R0, Rj);
        P = P0;
      } else {
        R = R0;
        P = addV(P0, matVec(R0, scale(X, A)));
      }
      Rs.push_back(R);
      Ps.push_back(P);
    }
  }

  // The recursions are written in ILK's spatial ops (twists, accelerations,
  // forces, inertias; docs/LangRef.md), which lower-to-scalar expands and
  // the scalar passes fold: body i's frame is its joint's successor, its
  // parent's the parent body's (or the base's).

  Symbol bodyFrame(int I) const {
    return I < 0 ? Fr.Base : Fr.Child[size_t(T.Bodies[size_t(I)].Joint)];
  }
  Symbol jointFrame(unsigned I) const {
    return Fr.JointFrame[size_t(T.Bodies[I].Joint)];
  }
  Symbol jointSym(unsigned I) const {
    return Fr.Joint[size_t(T.Bodies[I].Joint)];
  }
  /// What the base's motion is relative to: the world, or the fixed base.
  Symbol root() const { return NB ? Fr.World : Fr.Base; }
  Value *emit(std::unique_ptr<Op> O) {
    return F.append(std::move(O))->getResult();
  }
  Value *op(OpKind K, Type Ty, std::vector<Value *> Ops, Symbol Sym = {}) {
    auto O = makeOp(K, Ty, std::move(Ops), L);
    O->Sym = Sym;
    return emit(std::move(O));
  }
  Value *inertiaConst(const SI &I, Symbol Body) {
    std::vector<double> Lit = {I.M,        I.H(0),     I.H(1),     I.H(2),
                               I.Io(0, 0), I.Io(0, 1), I.Io(0, 2), I.Io(1, 1),
                               I.Io(1, 2), I.Io(2, 2)};
    for (double X : Lit)
      NonFiniteInertia |= !std::isfinite(X);
    return emit(makeConst(Type::inertia(Body, Body, Body), Lit, L));
  }
  Type motionAt(TypeKind K, Symbol A, Symbol B, Symbol P) const {
    return Type::motion(K, A, B, P, P);
  }
  Value *zeroMotion(TypeKind K, Symbol A, Symbol B, Symbol P) {
    return emit(
        makeConst(motionAt(K, A, B, P), std::vector<double>(6, 0.0), L));
  }

  /// Each body's pose relative to its parent body and the reverse:
  /// pose.joint composed with the constant pose of its joint frame.
  void spatialPoses(Value *Q) {
    for (unsigned I = 0; I < T.Bodies.size(); ++I) {
      const Body &B = T.Bodies[I];
      Symbol P = bodyFrame(B.Parent), S = bodyFrame(int(I)), Jf = jointFrame(I),
             J = jointSym(I);
      auto Lit = [](const RigidPose &X) {
        std::vector<double> N;
        for (int R = 0; R < 3; ++R) {
          for (int C = 0; C < 3; ++C)
            N.push_back(X.R(R, C));
          N.push_back(X.P(R));
        }
        return N;
      };
      RigidPose Inv;
      Inv.R = B.Tree.R.transpose();
      Inv.P = -(Inv.R * B.Tree.P);
      Value *JfInP = emit(makeConst(Type::pose(Jf, P), Lit(B.Tree), L));
      Value *PInJf = emit(makeConst(Type::pose(P, Jf), Lit(Inv), L));
      Value *Down = op(OpKind::PoseJoint, Type::pose(S, Jf), {Q}, J);
      Value *Up = op(OpKind::PoseJoint, Type::pose(Jf, S), {Q}, J);
      XDown.push_back(op(OpKind::PoseCompose, Type::pose(S, P), {Down, JfInP}));
      XUp.push_back(op(OpKind::PoseCompose, Type::pose(P, S), {PInJf, Up}));
    }
  }

  /// The base's motion: a floating base's from ILK's base arguments (null:
  /// zero), classical as ILK's (the linear part R^T p'', docs/Frontend.md),
  /// and gravity as the fictitious acceleration -g of the base (RNEA's
  /// trick), in base coordinates.
  void spatialBase(const DynamicsArgs &A, const Vector3d &G) {
    Symbol Bs = Fr.Base, W = root();
    V0 = NB && A.BaseTwist ? A.BaseTwist
                           : zeroMotion(TypeKind::Twist, Bs, W, Bs);
    if (!NB) {
      std::vector<double> N = {0, 0, 0, -G(0), -G(1), -G(2)};
      A0 = emit(makeConst(motionAt(TypeKind::Accel, Bs, W, Bs), N, L));
      return;
    }
    if (!A.BasePose || G.isZero(0)) {
      A0 = A.BaseAccel ? A.BaseAccel : zeroMotion(TypeKind::Accel, Bs, W, Bs);
      return;
    }
    V3 Ang = {c(0), c(0), c(0)}, Lin = Ang;
    if (A.BaseAccel) {
      Ang = vec3Of(part(OpKind::AccelAng, Type::vec3(), A.BaseAccel));
      Lin = vec3Of(part(OpKind::AccelLin, Type::vec3(), A.BaseAccel));
    }
    Value *R = part(OpKind::PoseRot, Type::rot3(), A.BasePose);
    Lin = subV(Lin, matVec(rot3Of(R), cv(G), /*Transposed=*/true));
    A0 = op(OpKind::AccelMake, motionAt(TypeKind::Accel, Bs, W, Bs),
            {vec3(Ang), vec3(Lin)});
  }

  /// The components of a force: [moment; force].
  std::array<S, 6> forceParts(Value *Fv) {
    std::array<S, 6> Out;
    V3 N = vec3Of(part(OpKind::ForceAng, Type::vec3(), Fv));
    V3 Fl = vec3Of(part(OpKind::ForceLin, Type::vec3(), Fv));
    for (unsigned K = 0; K < 3; ++K)
      Out[K] = N[K], Out[3 + K] = Fl[K];
    return Out;
  }
  S joint(unsigned I, Value *Fv) {
    return S{op(OpKind::ForceJoint, Type::f64(), {Fv}, jointSym(I)), 0};
  }

  /// RNEA: the joint forces for (qd, qdd) with the base's motion of
  /// spatialBase; Qd, Qdd null for zero. With a floating base the first six
  /// forces are the wrench on the base, [moment about its origin; force],
  /// base coordinates.
  std::vector<S> rnea(Value *Qd, Value *Qdd) {
    size_t N = T.Bodies.size();
    std::vector<Value *> V(N), A(N), Fo(N);
    for (unsigned I = 0; I < N; ++I) {
      const Body &B = T.Bodies[I];
      Symbol P = bodyFrame(B.Parent), Sb = bodyFrame(int(I)),
             Jf = jointFrame(I), W = root();
      Value *Vp = B.Parent < 0 ? V0 : V[size_t(B.Parent)];
      Value *Ap = B.Parent < 0 ? A0 : A[size_t(B.Parent)];
      Value *Vt = op(OpKind::TwistTransport,
                     motionAt(TypeKind::Twist, P, W, Sb), {XUp[I], Vp});
      Value *At = op(OpKind::AccelTransport,
                     motionAt(TypeKind::Accel, P, W, Sb), {XUp[I], Ap, Vp});
      Value *Vj =
          Qd ? op(OpKind::TwistJoint, motionAt(TypeKind::Twist, Sb, Jf, Sb),
                  {Qd}, jointSym(I))
             : zeroMotion(TypeKind::Twist, Sb, Jf, Sb);
      Value *Aj =
          Qdd ? op(OpKind::AccelJoint, motionAt(TypeKind::Accel, Sb, Jf, Sb),
                   {Qdd}, jointSym(I))
              : zeroMotion(TypeKind::Accel, Sb, Jf, Sb);
      V[I] =
          op(OpKind::TwistAdd, motionAt(TypeKind::Twist, Sb, W, Sb), {Vj, Vt});
      A[I] = op(OpKind::AccelAdd, motionAt(TypeKind::Accel, Sb, W, Sb),
                {Aj, At, Vj, Vt});
      Fo[I] = op(OpKind::ForceInertial, Type::force(Sb, Sb),
                 {inertiaConst(B.Inertia, Sb), A[I], V[I]});
    }
    std::vector<S> Tau(NT, c(0));
    Value *F0 = nullptr;
    if (NB)
      F0 = op(OpKind::ForceInertial, Type::force(Fr.Base, Fr.Base),
              {inertiaConst(T.BaseInertia, Fr.Base), A0, V0});
    for (unsigned I = unsigned(N); I-- > 0;) {
      const Body &B = T.Bodies[I];
      // A coordinate's force: the joint forces it drives, each times the
      // rate at which it drives them (force.joint's scale: virtual work).
      unsigned C = NB + B.Coord;
      Tau[C] = add(Tau[C], joint(I, Fo[I]));
      if (B.Parent < 0 && !NB)
        continue;
      Symbol P = bodyFrame(B.Parent);
      Value *Up =
          op(OpKind::ForceTransport, Type::force(P, P), {XDown[I], Fo[I]});
      Value *&Into = B.Parent >= 0 ? Fo[size_t(B.Parent)] : F0;
      Into = op(OpKind::ForceAdd, Type::force(P, P), {Into, Up});
    }
    if (NB) {
      std::array<S, 6> W = forceParts(F0);
      for (unsigned K = 0; K < 6; ++K)
        Tau[K] = W[K];
    }
    return Tau;
  }

  /// CRBA: the joint-space inertia matrix, row-major by coordinate.
  std::vector<S> crba() {
    size_t N = T.Bodies.size();
    std::vector<Value *> C(N);
    for (unsigned I = 0; I < N; ++I)
      C[I] = inertiaConst(T.Bodies[I].Inertia, bodyFrame(int(I)));
    Value *Cb = NB ? inertiaConst(T.BaseInertia, Fr.Base) : nullptr;
    // Composite inertias, leaves first.
    for (unsigned I = unsigned(N); I-- > 0;) {
      int P = T.Bodies[I].Parent;
      if (P < 0 && !NB)
        continue;
      Symbol Pf = bodyFrame(P);
      Value *&Into = P >= 0 ? C[size_t(P)] : Cb;
      Value *Moved =
          op(OpKind::InertiaTransport, Type::inertia(bodyFrame(int(I)), Pf, Pf),
             {XDown[I], C[I]});
      Into = op(OpKind::InertiaAdd, Into->Ty, {Into, Moved});
    }
    size_t NC = NT;
    std::vector<S> M(NC * NC, c(0));
    auto Add = [&](unsigned A, unsigned B, S E) {
      M[A * NC + B] = add(M[A * NC + B], E);
    };
    if (NB) {
      // The base's block: the whole robot's composite inertia applied to
      // the unit body twists.
      for (unsigned K = 0; K < 6; ++K) {
        std::vector<double> E(6, 0.0);
        E[K] = 1;
        Value *Ek = emit(makeConst(
            motionAt(TypeKind::Twist, Fr.Base, Fr.World, Fr.Base), E, L));
        std::array<S, 6> Col = forceParts(
            op(OpKind::InertiaApply, Type::force(Fr.Base, Fr.Base), {Cb, Ek}));
        for (unsigned R = 0; R < 6; ++R)
          Add(R, K, Col[R]);
      }
    }
    for (unsigned I = 0; I < N; ++I) {
      const Body &B = T.Bodies[I];
      Symbol Sb = bodyFrame(int(I));
      // F = I^c_i S_i with S_i the joint's unit motion.
      std::vector<double> Unit(6, 0.0);
      for (unsigned K = 0; K < 3; ++K)
        Unit[(B.Revolute ? 0 : 3) + K] = B.Axis(K);
      Value *Si = emit(
          makeConst(motionAt(TypeKind::Twist, Sb, jointFrame(I), Sb), Unit, L));
      Value *Fi = op(OpKind::InertiaApply, Type::force(Sb, Sb), {C[I], Si});
      unsigned CB = NB + B.Coord;
      Add(CB, CB, mul(c(B.Scale), joint(I, Fi)));
      unsigned J = I;
      while (T.Bodies[J].Parent >= 0 || NB) {
        int P = T.Bodies[J].Parent;
        Symbol Pf = bodyFrame(P);
        Fi = op(OpKind::ForceTransport, Type::force(Pf, Pf), {XDown[J], Fi});
        if (P < 0) {
          // The base's rows: the force in base coordinates.
          std::array<S, 6> W = forceParts(Fi);
          for (unsigned K = 0; K < 6; ++K) {
            S E = mul(c(B.Scale), W[K]);
            Add(K, CB, E);
            Add(CB, K, E);
          }
          break;
        }
        J = unsigned(P);
        S E = mul(c(B.Scale), joint(J, Fi));
        Add(CB, NB + T.Bodies[J].Coord, E);
        Add(NB + T.Bodies[J].Coord, CB, E);
      }
    }
    return M;
  }

  /// qdd with M qdd = tau - bias, by Featherstone's LTDL factorization of
  /// M = L^T D L, L unit lower triangular. Over the coordinates in body
  /// order (parents first), L has the tree's sparsity: only a coordinate's
  /// ancestors. With mimic joints M has no such pattern; the coordinates
  /// then form a chain in their own order, which makes L dense.
  /// Empty, with \p Singular the coordinate, when a pivot is a constant
  /// not above 0 (a joint that moves no mass: M is singular).
  std::vector<S> forward(std::vector<S> M, const std::vector<S> &Rhs,
                         int &Singular) {
    size_t NC = NT;
    std::vector<unsigned> Ord;
    std::vector<int> Par;
    // A floating base's six coordinates come first, as a chain (its block
    // is dense); the bodies below hang from its last.
    for (unsigned I = 0; I < (T.HasMimic ? NC : NB); ++I) {
      Ord.push_back(I);
      Par.push_back(int(I) - 1);
    }
    if (!T.HasMimic)
      for (const Body &B : T.Bodies) {
        Ord.push_back(NB + B.Coord);
        Par.push_back(B.Parent >= 0 ? int(NB) + B.Parent : int(NB) - 1);
      }
    auto At = [&](unsigned I, unsigned J) -> S & {
      return M[Ord[I] * NC + Ord[J]];
    };
    auto P = [&](int I) { return Par[size_t(I)]; };
    for (int K = int(NC); K-- > 0;) {
      unsigned UK = unsigned(K);
      if (At(UK, UK).isConst() && !(At(UK, UK).C > 0)) {
        Singular = int(Ord[UK]);
        return {};
      }
      for (int I = P(K); I >= 0; I = P(I)) {
        S A = div(At(UK, unsigned(I)), At(UK, UK));
        for (int J = I; J >= 0; J = P(J))
          At(unsigned(I), unsigned(J)) =
              sub(At(unsigned(I), unsigned(J)), mul(A, At(UK, unsigned(J))));
        At(UK, unsigned(I)) = A;
      }
    }
    std::vector<S> X(NC);
    for (unsigned I = 0; I < NC; ++I)
      X[I] = Rhs[Ord[I]];
    // L^T y = b, then D z = y, then L x = z.
    for (int I = int(NC); I-- > 0;)
      for (int J = P(I); J >= 0; J = P(J))
        X[unsigned(J)] = sub(X[unsigned(J)],
                             mul(At(unsigned(I), unsigned(J)), X[unsigned(I)]));
    for (unsigned I = 0; I < NC; ++I)
      X[I] = div(X[I], At(I, I));
    for (unsigned I = 0; I < NC; ++I)
      for (int J = P(int(I)); J >= 0; J = P(J))
        X[I] = sub(X[I], mul(At(I, unsigned(J)), X[unsigned(J)]));
    std::vector<S> Out(NC);
    for (unsigned I = 0; I < NC; ++I)
      Out[Ord[I]] = X[I];
    return Out;
  }

  /// The centre of mass (base coordinates; the world's with a floating
  /// base, from \p BasePose) and its Jacobian, row-major 3 x (NB + n):
  /// d com / dt = J [base_twist; qd]. Empty when the robot has no mass.
  std::pair<V3, std::vector<S>> centreOfMass(Value *BasePose) {
    size_t N = T.Bodies.size();
    // Each body's pose in base coordinates, and first moments m c.
    std::vector<M3> R0(N);
    std::vector<V3> P0(N), Sub(N);
    std::vector<double> MSub(N);
    for (unsigned I = 0; I < N; ++I) {
      int P = T.Bodies[I].Parent;
      R0[I] = P < 0 ? Rs[I] : matMat(R0[size_t(P)], Rs[I]);
      P0[I] = P < 0 ? Ps[I] : addV(P0[size_t(P)], matVec(R0[size_t(P)], Ps[I]));
      const SI &In = T.Bodies[I].Inertia;
      Sub[I] = addV(scale(c(In.M), P0[I]), matVec(R0[I], cv(In.H)));
      MSub[I] = In.M;
    }
    V3 Total = cv(T.BaseInertia.H);
    double Mass = T.BaseInertia.M;
    for (unsigned I = unsigned(N); I-- > 0;) {
      int P = T.Bodies[I].Parent;
      if (P >= 0) {
        Sub[size_t(P)] = addV(Sub[size_t(P)], Sub[I]);
        MSub[size_t(P)] += MSub[I];
      } else {
        Total = addV(Total, Sub[I]);
        Mass += MSub[I];
      }
    }
    if (!(Mass > 0))
      return {};
    S Inv = c(1 / Mass);
    V3 Com = scale(Inv, Total);
    std::vector<S> J(3 * NT, c(0));
    auto Add = [&](unsigned Col, const V3 &V) {
      for (unsigned R = 0; R < 3; ++R)
        J[R * NT + Col] = add(J[R * NT + Col], V[R]);
    };
    for (unsigned I = 0; I < N; ++I) {
      const Body &B = T.Bodies[I];
      V3 A = matVec(R0[I], cv(B.Axis));
      // A moving subtree drags its centre of mass along.
      V3 Col = B.Revolute ? cross(A, subV(Sub[I], scale(c(MSub[I]), P0[I])))
                          : scale(c(MSub[I]), A);
      Add(NB + B.Coord, scale(mul(c(B.Scale), Inv), Col));
    }
    if (!NB)
      return {Com, J};
    // The world's: p_b + R_b com, turned by the base's motion too.
    M3 Rb = rot3Of(part(OpKind::PoseRot, Type::rot3(), BasePose));
    V3 Pb = vec3Of(part(OpKind::PosePos, Type::vec3(), BasePose));
    for (unsigned K = 0; K < 3; ++K) {
      V3 E = {c(K == 0), c(K == 1), c(K == 2)};
      Add(K, cross(E, Com)); // w_b x com
      Add(3 + K, E);         // v_b
    }
    std::vector<S> Jw(3 * NT);
    for (unsigned Col = 0; Col < NT; ++Col) {
      V3 V = matVec(Rb, {J[Col], J[NT + Col], J[2 * NT + Col]});
      for (unsigned Row = 0; Row < 3; ++Row)
        Jw[Row * NT + Col] = V[Row];
    }
    return {addV(Pb, matVec(Rb, Com)), Jw};
  }

  Value *vec3(const V3 &X) {
    return F
        .append(makeOp(OpKind::Vec3Make, Type::vec3(),
                       {val(X[0]), val(X[1]), val(X[2])}, L))
        ->getResult();
  }

  Value *jstate(const std::vector<S> &Xs) {
    std::vector<Value *> Vs;
    for (S X : Xs)
      Vs.push_back(val(X));
    return F
        .append(makeOp(OpKind::JStateMake, Type::jstate(uint32_t(Vs.size())),
                       Vs, L))
        ->getResult();
  }

  bool nonFiniteInertia() const { return NonFiniteInertia; }

private:
  const Tree &T;
  const DynamicsFrames &Fr;
  unsigned NB, NT; ///< the floating base's coordinates (0 or 6), all
  Value *V0 = nullptr, *A0 = nullptr; ///< the base's motion (spatialBase)
  std::vector<Value *> XUp, XDown;    ///< parent wrt body, body wrt parent
  bool NonFiniteInertia = false;
  std::vector<M3> Rs; ///< poses(): the centre of mass's
  std::vector<V3> Ps;
};

} // namespace

bool ilk::checkDynamics(const RobotModel &RM, std::string &Why,
                        Location &Where) {
  for (const Link &L : RM.Links)
    if (L.Inertia.FromGeoms) {
      Why = "MuJoCo computes the inertia of body '" + L.Name +
            "' from its geoms, which ILK does not; give the body an "
            "<inertial> (and inertiafromgeom=\"auto\" or \"false\")";
      Where = L.Inertia.Loc;
      return false;
    }
  if (RM.getNumDofs() == 0) {
    Why = "the model has no joint coordinates";
    Where = RM.Loc;
    return false;
  }
  return true;
}

/// Whether a coordinate moves nothing: every body it drives carries no
/// mass or inertia, nor does anything below it (with \p Floating, whether
/// the robot has no mass: the coordinate -1).
static int masslessCoordinate(const Tree &T, bool Floating) {
  size_t N = T.Bodies.size();
  std::vector<bool> Empty(N, true);
  auto IsZero = [](const SI &I) {
    return I.M == 0 && I.H.isZero(0) && I.Io.isZero(0);
  };
  bool All = IsZero(T.BaseInertia);
  for (size_t I = N; I-- > 0;) {
    Empty[I] = Empty[I] && IsZero(T.Bodies[I].Inertia);
    All = All && Empty[I];
    if (T.Bodies[I].Parent >= 0 && !Empty[I])
      Empty[size_t(T.Bodies[I].Parent)] = false;
  }
  if (Floating && All)
    return -1;
  std::vector<int> Moving; // per coordinate: bodies with mass below
  for (size_t I = 0; I < N; ++I) {
    unsigned C = T.Bodies[I].Coord;
    if (Moving.size() <= C)
      Moving.resize(C + 1, 0);
    Moving[C] += !Empty[I];
  }
  for (size_t C = 0; C < Moving.size(); ++C)
    if (!Moving[C])
      return int(C);
  return -2;
}

Value *ilk::buildDynamics(Function &F, const RobotModel &RM,
                          const DynamicsFrames &Fr, DynamicsKind K,
                          const Vector3d &Gravity, const DynamicsArgs &A,
                          Location L, std::string &Why) {
  Tree T = buildTree(RM);
  if (K == DynamicsKind::Forward) {
    int C = masslessCoordinate(T, RM.FloatingBase);
    if (C != -2) {
      Why = "the mass matrix is singular: the robot has no mass";
      for (const ModelJoint &J : RM.Joints)
        if (C >= 0 && J.Coord == C)
          Why = "joint '" + J.Name +
                "' moves no mass or inertia along its axis, so the mass "
                "matrix is singular and forward dynamics undefined (give its "
                "links inertia)";
      return nullptr;
    }
  }
  DynBuilder B(F, L, T, Fr, RM.getNumDofs(), RM.FloatingBase);
  B.spatialPoses(A.Q);
  unsigned NB = RM.FloatingBase ? 6 : 0;
  // Gravity, the bias and the right-hand side of FD have no acceleration.
  DynamicsArgs Still = A;
  Still.BaseAccel = nullptr;
  B.spatialBase(K == DynamicsKind::Inverse ? A : Still,
                K == DynamicsKind::MassMatrix ? Vector3d::Zero() : Gravity);
  Value *R = nullptr;
  switch (K) {
  case DynamicsKind::Inverse:
    R = B.jstate(B.rnea(A.Qd, A.In));
    break;
  case DynamicsKind::Gravity:
    R = B.jstate(B.rnea(nullptr, nullptr));
    break;
  case DynamicsKind::Bias:
    R = B.jstate(B.rnea(A.Qd, nullptr));
    break;
  case DynamicsKind::MassMatrix:
    R = B.jstate(B.crba());
    break;
  case DynamicsKind::CentreOfMass:
    ilk_unreachable("the centre of mass is buildCentreOfMass's");
  case DynamicsKind::Forward: {
    // ID is affine in (base_accel, qdd) with slope M, so the solve gives
    // base_accel in ILK's convention directly.
    std::vector<S> Bias = B.rnea(A.Qd, nullptr);
    std::vector<S> Rhs(Bias.size());
    for (unsigned I = 0; I < Bias.size(); ++I)
      Rhs[I] = B.sub(B.element(A.In, I), Bias[I]);
    int Singular = -1;
    std::vector<S> Qdd = B.forward(B.crba(), Rhs, Singular);
    if (Singular >= 0) {
      Why = "the mass matrix is singular: ";
      if (Singular < int(NB))
        Why += "the robot has no mass";
      for (const ModelJoint &J : RM.Joints)
        if (J.Coord >= 0 && unsigned(J.Coord) + NB == unsigned(Singular))
          Why = "joint '" + J.Name +
                "' moves no mass or inertia along its axis, so the mass "
                "matrix is singular and forward dynamics undefined (give its "
                "links inertia)";
      return nullptr;
    }
    R = B.jstate(Qdd);
    break;
  }
  }
  // Extreme inertias (within ILK's value range) can overflow a folded
  // product, or a near-singular pivot a quotient.
  if (B.nonFinite() || B.nonFiniteInertia()) {
    Why = "a constant of the model's dynamics is not finite (its masses, "
          "inertias and lengths overflow double precision, or a pivot of "
          "the mass matrix underflows)";
    return nullptr;
  }
  return R;
}

std::pair<Value *, Value *>
ilk::buildCentreOfMass(Function &F, const RobotModel &RM, const DynamicsArgs &A,
                       Location L, std::string &Why) {
  Tree T = buildTree(RM);
  DynamicsFrames None;
  DynBuilder B(F, L, T, None, RM.getNumDofs(), RM.FloatingBase);
  B.poses(A.Q);
  auto [Com, J] = B.centreOfMass(A.BasePose);
  if (J.empty()) {
    Why = "the robot has no mass: its links have no inertia";
    return {nullptr, nullptr};
  }
  Value *C = B.vec3(Com), *Jv = B.jstate(J);
  if (B.nonFinite()) {
    Why = "a constant of the centre of mass is not finite";
    return {nullptr, nullptr};
  }
  return {C, Jv};
}
