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

/// A spatial motion or force vector: [angular; linear].
struct SV {
  V3 A, L;
};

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
  DynBuilder(Function &F, Location L, const Tree &T, unsigned NumCoords,
             bool Floating)
      : ScalarBuilder(F, L), T(T), NB(Floating ? 6 : 0), NT(NB + NumCoords) {}

  /// A component of an aggregate argument (OpKind \p K, e.g. pose.rot).
  Value *part(OpKind K, Type Ty, Value *V) {
    return F.append(makeOp(K, Ty, {V}, L))->getResult();
  }
  /// A floating base's motion in body coordinates: its body twist, and its
  /// spatial acceleration less gravity, from ILK's base arguments (null:
  /// zero). ILK's base_accel is [dw/dt; R^T p''] (docs/Frontend.md); the
  /// spatial acceleration's linear part is R^T p'' - w x v.
  void baseMotion(const DynamicsArgs &A, const Vector3d &G) {
    V3 Z = {c(0), c(0), c(0)};
    V0 = {Z, Z};
    A0 = {Z, cv(-G)};
    if (!NB)
      return;
    if (A.BaseTwist)
      V0 = {vec3Of(part(OpKind::TwistAng, Type::vec3(), A.BaseTwist)),
            vec3Of(part(OpKind::TwistLin, Type::vec3(), A.BaseTwist))};
    SV Ab{Z, Z};
    if (A.BaseAccel)
      Ab = {vec3Of(part(OpKind::AccelAng, Type::vec3(), A.BaseAccel)),
            vec3Of(part(OpKind::AccelLin, Type::vec3(), A.BaseAccel))};
    Ab.L = subV(Ab.L, cross(V0.A, V0.L));
    V3 Gb = Z;
    if (A.BasePose) {
      Value *R = part(OpKind::PoseRot, Type::rot3(), A.BasePose);
      Gb = matVec(rot3Of(R), cv(G), /*Transposed=*/true);
    }
    A0 = {Ab.A, subV(Ab.L, Gb)};
  }

  /// Each body's pose relative to its parent body: rotation (row-major)
  /// and origin.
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

  /// The motion subspace of a body: [a; 0] or [0; a], times \p K.
  SV subspace(const Body &B, S K) {
    V3 A = scale(K, cv(B.Axis)), Z = {c(0), c(0), c(0)};
    return B.Revolute ? SV{A, Z} : SV{Z, A};
  }
  /// S^T f.
  S project(const Body &B, const SV &F) {
    return dot(cv(B.Axis), B.Revolute ? F.A : F.L);
  }
  /// A motion of the parent body in body \p I's coordinates.
  SV motionIn(unsigned I, const SV &M) {
    const M3 &R = Rs[I];
    V3 W = matVec(R, M.A, /*Transposed=*/true);
    V3 V = matVec(R, addV(M.L, cross(M.A, Ps[I])), /*Transposed=*/true);
    return {W, V};
  }
  /// A force of body \p I in its parent's coordinates.
  SV forceOut(unsigned I, const SV &F) {
    V3 Fr = matVec(Rs[I], F.L);
    return {addV(matVec(Rs[I], F.A), cross(Ps[I], Fr)), Fr};
  }
  SV addS(const SV &X, const SV &Y) { return {addV(X.A, Y.A), addV(X.L, Y.L)}; }
  /// v x m (motion cross product).
  SV crossM(const SV &V, const SV &M) {
    return {cross(V.A, M.A), addV(cross(V.A, M.L), cross(V.L, M.A))};
  }
  /// v x* f (force cross product).
  SV crossF(const SV &V, const SV &F) {
    return {addV(cross(V.A, F.A), cross(V.L, F.L)), cross(V.A, F.L)};
  }
  /// I m.
  SV inertiaTimes(const SI &I, const SV &M) {
    V3 H = cv(I.H);
    M3 Io;
    for (int K = 0; K < 9; ++K)
      Io[K] = c(I.Io(K / 3, K % 3));
    // n = I_o w + h x v, f = m v - h x w.
    return {addV(matVec(Io, M.A), cross(H, M.L)),
            subV(scale(c(I.M), M.L), cross(H, M.A))};
  }

  /// RNEA: the joint forces for (qd, qdd) with gravity \p G; Qd, Qdd null
  /// for zero.
  /// The base's motion is baseMotion's (its acceleration with gravity's
  /// fictitious -g); with a floating base the first six forces are the
  /// wrench on the base, [moment about its origin; force], base coordinates.
  std::vector<S> rnea(Value *Qd, Value *Qdd) {
    size_t N = T.Bodies.size();
    std::vector<SV> V(N), A(N), Fo(N);
    for (unsigned I = 0; I < N; ++I) {
      const Body &B = T.Bodies[I];
      int P = B.Parent;
      S Qdi = Qd ? mul(c(B.Scale), element(Qd, B.Coord)) : c(0);
      S Qddi = Qdd ? mul(c(B.Scale), element(Qdd, B.Coord)) : c(0);
      SV Vj = subspace(B, Qdi);
      V[I] = addS(motionIn(I, P < 0 ? V0 : V[size_t(P)]), Vj);
      A[I] =
          addS(addS(motionIn(I, P < 0 ? A0 : A[size_t(P)]), subspace(B, Qddi)),
               crossM(V[I], Vj));
      Fo[I] = addS(inertiaTimes(B.Inertia, A[I]),
                   crossF(V[I], inertiaTimes(B.Inertia, V[I])));
    }
    std::vector<S> Tau(NT, c(0));
    SV F0{};
    if (NB)
      F0 = addS(inertiaTimes(T.BaseInertia, A0),
                crossF(V0, inertiaTimes(T.BaseInertia, V0)));
    for (unsigned I = unsigned(N); I-- > 0;) {
      const Body &B = T.Bodies[I];
      // A coordinate's force: the joint forces it drives, each times the
      // rate at which it drives them (virtual work).
      unsigned C = NB + B.Coord;
      Tau[C] = add(Tau[C], mul(c(B.Scale), project(B, Fo[I])));
      if (B.Parent >= 0)
        Fo[size_t(B.Parent)] = addS(Fo[size_t(B.Parent)], forceOut(I, Fo[I]));
      else if (NB)
        F0 = addS(F0, forceOut(I, Fo[I]));
    }
    for (unsigned K = 0; K < NB; ++K)
      Tau[K] = K < 3 ? F0.A[K] : F0.L[K - 3];
    return Tau;
  }

  /// CRBA: the joint-space inertia matrix, row-major by coordinate.
  std::vector<S> crba() {
    size_t N = T.Bodies.size();
    // Composite inertias are symbolic (they depend on q): (m, h, I_o) with
    // m constant.
    struct CI {
      double M;
      V3 H;
      M3 Io;
    };
    std::vector<CI> C(N + 1); // C[N]: the base (a floating one)
    C[N].M = T.BaseInertia.M;
    C[N].H = cv(T.BaseInertia.H);
    for (int K = 0; K < 9; ++K)
      C[N].Io[K] = c(T.BaseInertia.Io(K / 3, K % 3));
    for (unsigned I = 0; I < N; ++I) {
      const SI &In = T.Bodies[I].Inertia;
      C[I].M = In.M;
      C[I].H = cv(In.H);
      for (int K = 0; K < 9; ++K)
        C[I].Io[K] = c(In.Io(K / 3, K % 3));
    }
    for (unsigned I = unsigned(N); I-- > 0;) {
      int P = T.Bodies[I].Parent;
      if (P < 0 && !NB)
        continue;
      if (P < 0)
        P = int(N);
      // Moved into the parent's frame (see moved()).
      const M3 &R = Rs[I];
      const V3 &X = Ps[I];
      V3 Hr = matVec(R, C[I].H);
      M3 RIo = matMat(matMat(R, C[I].Io), R, /*TransposeB=*/true);
      CI &Q = C[size_t(P)];
      Q.M += C[I].M;
      Q.H = addV(Q.H, addV(Hr, scale(c(C[I].M), X)));
      // - m [p]^2 - [p][h] - [h][p] = m (|p|^2 1 - p p^T)
      //   + (2 p.h) 1 - p h^T - h p^T.
      S Pp = dot(X, X), Ph = dot(X, Hr);
      for (int A = 0; A < 3; ++A)
        for (int B = 0; B < 3; ++B) {
          S E = add(RIo[A * 3 + B], sub(mul(c(C[I].M), A == B ? Pp : c(0)),
                                        mul(c(C[I].M), mul(X[A], X[B]))));
          E = sub(E, add(mul(X[A], Hr[B]), mul(Hr[A], X[B])));
          if (A == B)
            E = add(E, mul(c(2), Ph));
          Q.Io[A * 3 + B] = add(Q.Io[A * 3 + B], E);
        }
    }
    // M = J^T M_joints J with J the coordinates' rates to the joints'.
    size_t NC = NT;
    std::vector<S> M(NC * NC, c(0));
    auto Add = [&](unsigned A, unsigned B, S E) {
      M[A * NC + B] = add(M[A * NC + B], E);
    };
    if (NB) {
      // The base's block: the whole robot's composite inertia,
      // [[I_o, [h]x], [[h]x^T, m 1]].
      const CI &Cb = C[N];
      for (unsigned A = 0; A < 3; ++A)
        for (unsigned B = 0; B < 3; ++B) {
          Add(A, B, Cb.Io[A * 3 + B]);
          if (A == B)
            Add(3 + A, 3 + B, c(Cb.M));
          // [h]x (a, b) = -eps_abk h_k.
          if (A != B) {
            unsigned K = 3 - A - B;
            S E = B == (A + 1) % 3 ? neg(Cb.H[K]) : Cb.H[K];
            Add(A, 3 + B, E);
            Add(3 + B, A, E);
          }
        }
    }
    for (unsigned I = 0; I < N; ++I) {
      const Body &B = T.Bodies[I];
      // F = I^c_i S_i.
      SV Fi;
      V3 A = cv(B.Axis);
      const CI &Ci = C[I];
      if (B.Revolute)
        Fi = {matVec(Ci.Io, A), negV(cross(Ci.H, A))};
      else
        Fi = {cross(Ci.H, A), scale(c(Ci.M), A)};
      unsigned CB = NB + B.Coord;
      Add(CB, CB, mul(c(B.Scale * B.Scale), project(B, Fi)));
      unsigned J = I;
      while (T.Bodies[J].Parent >= 0) {
        Fi = forceOut(J, Fi);
        J = unsigned(T.Bodies[J].Parent);
        const Body &BJ = T.Bodies[J];
        S E = mul(c(B.Scale * BJ.Scale), project(BJ, Fi));
        Add(CB, NB + BJ.Coord, E);
        Add(NB + BJ.Coord, CB, E);
      }
      if (NB) {
        // The base's rows: the force in base coordinates.
        Fi = forceOut(J, Fi);
        for (unsigned K = 0; K < 6; ++K) {
          S E = mul(c(B.Scale), K < 3 ? Fi.A[K] : Fi.L[K - 3]);
          Add(K, CB, E);
          Add(CB, K, E);
        }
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

private:
  const Tree &T;
  unsigned NB, NT; ///< the floating base's coordinates (0 or 6), all
  SV V0, A0;       ///< the base's motion (baseMotion)
  std::vector<M3> Rs;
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

Value *ilk::buildDynamics(Function &F, const RobotModel &RM, DynamicsKind K,
                          const Vector3d &Gravity, const DynamicsArgs &A,
                          Location L, std::string &Why) {
  Tree T = buildTree(RM);
  DynBuilder B(F, L, T, RM.getNumDofs(), RM.FloatingBase);
  B.poses(A.Q);
  unsigned NB = RM.FloatingBase ? 6 : 0;
  // Gravity, the bias and the right-hand side of FD have no acceleration.
  DynamicsArgs Still = A;
  Still.BaseAccel = nullptr;
  B.baseMotion(K == DynamicsKind::Inverse ? A : Still,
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
  if (B.nonFinite()) {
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
  DynBuilder B(F, L, T, RM.getNumDofs(), RM.FloatingBase);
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
