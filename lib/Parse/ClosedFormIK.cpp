//===- ClosedFormIK.cpp - Closed-form IK written as ILK ops ---------------===//
//
// The decompositions follow IK-Geo (Elias & Wen, 2022): canonical
// subproblems on the product-of-exponentials form of the chain,
//
//   R = R(h1, t1) ... R(hn, tn) R0,  p = o1 + R1 (o2 - o1) + ... ,
//
// with every axis h_i and axis point o_i in reference coordinates at angle 0
// (any point of an axis will do, so intersecting axes share one). Each
// subproblem is written here once, over symbolic scalars that fold while
// the program is built: geometry known at generation time costs nothing,
// and a free joint's angle (7-DoF arms) simply makes the later axes
// symbolic.
//
//===----------------------------------------------------------------------===//
#include "ilk/Parse/ClosedFormIK.h"

#include "ilk/IR/Builder.h"
#include "ilk/IR/Geometry.h"
#include "ilk/Parse/ScalarBuilder.h"
#include "ilk/Support/ErrorHandling.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <array>
#include <cmath>

using namespace ilk;
using namespace ilk::sym;
using Eigen::Matrix3d;
using Eigen::Vector3d;

static constexpr double Pi = 3.14159265358979323846;

//===----------------------------------------------------------------------===//
// Classification
//===----------------------------------------------------------------------===//

namespace {
/// A chain's axes at one angle of its free joint, the free joint removed.
struct Lines {
  std::vector<Vector3d> H, O;
  Vector3d ToolP;
};
} // namespace

static Matrix3d rotation(const Vector3d &K, double T) {
  return Eigen::AngleAxisd(T, K).toRotationMatrix();
}

/// The axes of \p C with its free joint (if any) at angle \p T.
static Lines linesAt(const ClosedFormChain &C, double T) {
  Lines L;
  Matrix3d R = Matrix3d::Identity();
  Vector3d Pf = Vector3d::Zero();
  for (size_t I = 0; I < C.Joints.size(); ++I) {
    const ClosedFormJoint &J = C.Joints[I];
    if (int(I) == C.Free) {
      R = rotation(J.Axis, T);
      Pf = J.Point;
      continue;
    }
    L.H.push_back(R * J.Axis);
    L.O.push_back(Pf + R * (J.Point - Pf));
  }
  L.ToolP = Pf + R * (C.Tool.P - Pf);
  return L;
}

static bool parallel(const Vector3d &A, const Vector3d &B) {
  return A.cross(B).norm() <= ClosedFormTolerance;
}

/// The point nearest to all of \p Hs/\p Os in the least-squares sense.
static Vector3d commonPoint(const std::vector<Vector3d> &Hs,
                            const std::vector<Vector3d> &Os) {
  Matrix3d A = Matrix3d::Zero();
  Vector3d B = Vector3d::Zero();
  for (size_t I = 0; I < Hs.size(); ++I) {
    Matrix3d P = Matrix3d::Identity() - Hs[I] * Hs[I].transpose();
    A += P;
    B += P * Os[I];
  }
  return A.ldlt().solve(B);
}

static bool intersect(const Lines &L, std::initializer_list<unsigned> Is,
                      Vector3d *At = nullptr) {
  std::vector<Vector3d> Hs, Os;
  for (unsigned I : Is) {
    Hs.push_back(L.H[I]);
    Os.push_back(L.O[I]);
  }
  // Lines through one point: some two of them are not parallel (a wrist's
  // first and last axes may coincide at angle 0).
  bool Crossing = false;
  for (size_t I = 0; I < Hs.size(); ++I)
    for (size_t J = I + 1; J < Hs.size(); ++J)
      Crossing |= !parallel(Hs[I], Hs[J]);
  if (!Crossing)
    return false;
  Vector3d P = commonPoint(Hs, Os);
  for (size_t I = 0; I < Hs.size(); ++I)
    if ((P - Os[I] - Hs[I] * Hs[I].dot(P - Os[I])).norm() > ClosedFormTolerance)
      return false;
  if (At)
    *At = P;
  return true;
}

std::string ClosedFormPlan::describe() const {
  return describeFamily() +
         (Reversed ? ", counted from the target (the chain reversed)" : "");
}

std::string ClosedFormPlan::describeFamily() const {
  switch (K) {
  case Position3Parallel:
    return "3R position, axes 2 and 3 parallel";
  case Position3Intersecting:
    return "3R position, axes 1 and 2 intersecting";
  case SphericalWristParallel:
    return "6R spherical wrist (axes 4, 5, 6 intersect), axes 2 and 3 "
           "parallel";
  case SphericalWristIntersecting:
    return "6R spherical wrist (axes 4, 5, 6 intersect), axes 1 and 2 "
           "intersecting";
  case ThreeParallel:
    return "6R with axes 2, 3, 4 parallel and axes 5, 6 intersecting (UR "
           "family)";
  }
  ilk_unreachable("a family without a description");
}

/// Which position family the first three lines of \p L are in, if any;
/// \p W is the point the position is of.
static std::optional<bool> position3(const Lines &L, const Vector3d &W,
                                     std::string &Why) {
  // The third joint must move W, or nothing decides its angle.
  auto Moves = [&](unsigned I, const Vector3d &P) {
    return (P - L.O[I] - L.H[I] * L.H[I].dot(P - L.O[I])).norm() >
           ClosedFormTolerance;
  };
  if (!Moves(2, W)) {
    Why = "the point to place lies on axis 3";
    return std::nullopt;
  }
  // Intersecting first: with a free joint between axes 2 and 3 they may be
  // parallel at one of its angles only.
  if (intersect(L, {0, 1}))
    return false;
  if (parallel(L.H[1], L.H[2]) && !parallel(L.H[0], L.H[1]))
    return true;
  Why = "axes 2 and 3 are not parallel and axes 1 and 2 do not intersect";
  return std::nullopt;
}

/// The chain from the target back to the reference, in the target's
/// coordinates at angle 0: T^-1 = T0^-1 R(hn, tn)^-1 ... R(h1, t1)^-1, each
/// inverse rotation conjugated by T0 being the rotation about the reversed
/// axis by the same angle.
static ClosedFormChain reversedChain(const ClosedFormChain &C) {
  ClosedFormChain R;
  R.Position = C.Position;
  Matrix3d Rt = C.Tool.R.transpose();
  for (size_t I = C.Joints.size(); I-- > 0;) {
    ClosedFormJoint J = C.Joints[I];
    J.Axis = -(Rt * J.Axis);
    J.Point = Rt * (J.Point - C.Tool.P);
    if (int(I) == C.Free)
      R.Free = int(R.Joints.size());
    R.Joints.push_back(J);
  }
  R.Tool.R = Rt;
  R.Tool.P = -(Rt * C.Tool.P);
  return R;
}

static std::optional<ClosedFormPlan> classifyOneWay(const ClosedFormChain &C,
                                                    std::string &Why);

std::optional<ClosedFormPlan> ilk::classifyClosedForm(const ClosedFormChain &C,
                                                      std::string &Why) {
  std::optional<ClosedFormPlan> P = classifyOneWay(C, Why);
  if (P || C.Position || C.Joints.size() - (C.Free >= 0 ? 1 : 0) != 6)
    return P;
  // A pose family may hold with the target's joints first.
  std::string WhyReversed;
  P = classifyOneWay(reversedChain(C), WhyReversed);
  if (P)
    P->Reversed = true;
  return P;
}

static std::optional<ClosedFormPlan> classifyOneWay(const ClosedFormChain &C,
                                                    std::string &Why) {
  unsigned N = unsigned(C.Joints.size()) - (C.Free >= 0 ? 1 : 0);
  // A free joint's angle changes the later axes: a property must hold at
  // every angle, so it is tested at a few.
  std::vector<Lines> Samples;
  for (double T : C.Free >= 0 ? std::vector<double>{0.0, 0.7, 2.1, -2.6}
                              : std::vector<double>{0.0})
    Samples.push_back(linesAt(C, T));
  auto All = [&](auto Test) {
    for (const Lines &L : Samples)
      if (!Test(L))
        return false;
    return true;
  };
  ClosedFormPlan P;
  std::string W;
  if (C.Position) {
    if (N != 3) {
      Why = "a closed-form position solver needs 3 revolute joints, the "
            "chain has " +
            std::to_string(N);
      return std::nullopt;
    }
    std::optional<bool> Par;
    bool Same = All([&](const Lines &L) {
      std::optional<bool> F = position3(L, L.ToolP, W);
      if (!F || (Par && *Par != *F))
        return false;
      Par = F;
      return true;
    });
    if (!Same) {
      Why = W.empty() ? "the axes' relations change with the free joint" : W;
      return std::nullopt;
    }
    P.K = *Par ? ClosedFormPlan::Position3Parallel
               : ClosedFormPlan::Position3Intersecting;
    P.NumSolutions = 4;
    return P;
  }
  if (N != 6) {
    Why = "a closed-form pose solver needs 6 revolute joints (7 with one of "
          "them free), the chain has " +
          std::to_string(N);
    return std::nullopt;
  }
  std::string WhyUR, WhySW;
  if (All([&](const Lines &L) {
        if (!parallel(L.H[1], L.H[2]) || !parallel(L.H[1], L.H[3])) {
          WhyUR = "axes 2, 3, 4 are not parallel";
          return false;
        }
        if (parallel(L.H[0], L.H[1]) || parallel(L.H[4], L.H[1])) {
          WhyUR = "axis 1 or axis 5 is parallel to axis 2";
          return false;
        }
        if (!intersect(L, {4, 5})) {
          WhyUR = "axes 5 and 6 do not intersect";
          return false;
        }
        return true;
      })) {
    P.K = ClosedFormPlan::ThreeParallel;
    P.NumSolutions = 8;
    return P;
  }
  std::optional<bool> Par;
  if (All([&](const Lines &L) {
        Vector3d Wc;
        if (!intersect(L, {3, 4, 5}, &Wc)) {
          WhySW = "axes 4, 5, 6 do not intersect";
          return false;
        }
        std::optional<bool> F = position3(L, Wc, WhySW);
        if (F && Par && *Par != *F)
          WhySW = "the relations of axes 1, 2, 3 change with the free joint";
        if (!F || (Par && *Par != *F))
          return false;
        Par = F;
        return true;
      })) {
    P.K = *Par ? ClosedFormPlan::SphericalWristParallel
               : ClosedFormPlan::SphericalWristIntersecting;
    P.NumSolutions = 8;
    return P;
  }
  Why = "not a spherical wrist (" + WhySW + ") and not the UR family (" +
        WhyUR + ")";
  return std::nullopt;
}

//===----------------------------------------------------------------------===//
// Symbolic scalars
//===----------------------------------------------------------------------===//

namespace {

/// Two angles of a subproblem and whether they are least-squares.
struct Pair {
  Ang A, B;
  S LS;
};

/// The scalar builder with IK-Geo's subproblems.
class Builder : public ScalarBuilder {
public:
  using ScalarBuilder::ScalarBuilder;

  // Subproblems (IK-Geo's numbering).
  /// SP1: t with R(k, t) p1 = p2 (least squares when the projections on the
  /// plane of k differ; LS flags the degenerate p1 on the axis).
  std::pair<Ang, S> sp1(const V3 &P1, const V3 &P2, const V3 &K) {
    S Kp1 = dot(K, P1), Kp2 = dot(K, P2);
    Ang T = polar(dot(K, cross(P1, P2)), sub(dot(P1, P2), mul(Kp1, Kp2)));
    // Degenerate (every angle a solution) only within 1e-10 of the axis:
    // nearer, the angle is still well defined to ~1e-10 rad.
    S Perp = sub(dot(P1, P1), mul(Kp1, Kp1));
    return {T, lt(Perp, c(Tiny * Tiny))};
  }
  /// SP4: t with h . R(k, t) p = d: two solutions, least squares (the
  /// nearest) when there is none.
  Pair sp4(const V3 &H, const V3 &P, const V3 &K, S D) {
    S Kp = dot(K, P), Hk = dot(H, K);
    S Cc = mul(Hk, Kp);
    S A = sub(dot(H, P), Cc);
    S B = dot(H, cross(K, P));
    S R = sqrt(add(mul(A, A), mul(B, B)));
    S Deg = lt(R, c(Tiny * 1e-2));
    S Rs = select(Deg, c(1), R);
    S X = div(sub(D, Cc), Rs);
    S LS = orF(Deg, lt(c(1 + 1e-9), abs(X)));
    S Xc = clamp(X, -1, 1);
    // phi = atan2(B, A), alpha = acos(x): t = phi +- alpha.
    Ang Ph = {atan2(B, A), select(Deg, c(1), div(A, Rs)),
              select(Deg, c(0), div(B, Rs))};
    Ang Al = {select(Deg, c(0), acos(Xc)), select(Deg, c(1), Xc),
              select(Deg, c(0), sqrt(sub(c(1), mul(Xc, Xc))))};
    return {wrapped(sum(Ph, Al)), wrapped(difference(Ph, Al)), LS};
  }
  /// SP3: t with |R(k, t) p1 - p2| = d, given d^2.
  Pair sp3(const V3 &P1, const V3 &P2, const V3 &K, S D2) {
    S D = mul(c(0.5), sub(add(dot(P1, P1), dot(P2, P2)), D2));
    return sp4(P2, P1, K, D);
  }

  /// Lengths (m, or sines of angles) below which a subproblem is
  /// degenerate.
  static constexpr double Tiny = 1e-10;
};

/// One branch of a decomposition: joint angles of the chain (free joint
/// excluded) and whether any step was least-squares.
struct Branch {
  std::vector<Ang> T;
  S LS;
};

} // namespace

//===----------------------------------------------------------------------===//
// Decompositions
//===----------------------------------------------------------------------===//

namespace {
class Solver {
public:
  Solver(Builder &B, const ClosedFormChain &C, S FreeT) : B(B) {
    // The axes after a free joint turn with it about its axis.
    std::array<V3, 3> Rf; // columns of R(h_f, t_f)
    V3 Pf = {Builder::c(0), Builder::c(0), Builder::c(0)};
    bool AfterFree = false;
    V3 Hf;
    for (size_t I = 0; I < C.Joints.size(); ++I) {
      const ClosedFormJoint &J = C.Joints[I];
      if (int(I) == C.Free) {
        AfterFree = true;
        Hf = Builder::cv(J.Axis);
        Pf = Builder::cv(J.Point);
        for (int K = 0; K < 3; ++K) {
          V3 E = {Builder::c(K == 0), Builder::c(K == 1), Builder::c(K == 2)};
          Rf[K] = B.rot(Hf, B.angle(FreeT), E);
        }
        continue;
      }
      H.push_back(AfterFree ? turn(Rf, Builder::cv(J.Axis))
                            : Builder::cv(J.Axis));
      O.push_back(AfterFree
                      ? B.addV(Pf, turn(Rf, B.subV(Builder::cv(J.Point), Pf)))
                      : Builder::cv(J.Point));
    }
    ToolP = Builder::cv(C.Tool.P);
    for (int I = 0; I < 3; ++I)
      for (int J = 0; J < 3; ++J)
        ToolR[I * 3 + J] = Builder::c(C.Tool.R(I, J));
    if (AfterFree) {
      ToolP = B.addV(Pf, turn(Rf, B.subV(ToolP, Pf)));
      M3 R;
      for (int I = 0; I < 3; ++I)
        for (int J = 0; J < 3; ++J)
          R[I * 3 + J] = Rf[J][I];
      ToolR = B.matMat(R, ToolR);
    }
    // Points where axes meet, at the free joint's angle 0 (they are the
    // same point turned for any angle: classifyClosedForm checked it).
    Zero = linesAt(C, 0.0);
  }

  /// The point of lines \p Is (intersecting), turned with the free joint.
  V3 meet(std::initializer_list<unsigned> Is) {
    std::vector<Vector3d> Hs, Os;
    for (unsigned I : Is) {
      Hs.push_back(Zero.H[I]);
      Os.push_back(Zero.O[I]);
    }
    Vector3d P = commonPoint(Hs, Os);
    // Written as O[i] + s h[i] along the first line, so that a free joint
    // before it turns it too.
    unsigned I0 = *Is.begin();
    double Along = Zero.H[I0].dot(P - Zero.O[I0]);
    return B.addV(O[I0], B.scale(Builder::c(Along), H[I0]));
  }

  /// Position of a point W (at angles 0) at \p P by joints 0..2: 4 branches.
  std::vector<Branch> position3(bool Parallel, const V3 &W, const V3 &P) {
    std::vector<Branch> Out;
    if (Parallel) {
      Pair T1 = B.sp4(H[1], B.subV(P, O[0]), B.negV(H[0]),
                      B.dot(H[1], B.subV(W, O[0])));
      for (const Ang &Th1 : {T1.A, T1.B}) {
        V3 V = B.subV(B.rot(B.negV(H[0]), Th1, B.subV(P, O[0])),
                      B.subV(O[1], O[0]));
        Pair T3 = B.sp3(B.subV(W, O[2]), B.subV(O[1], O[2]), H[2], B.dot(V, V));
        for (const Ang &Th3 : {T3.A, T3.B}) {
          V3 P1 = B.addV(B.subV(O[2], O[1]), B.rot(H[2], Th3, B.subV(W, O[2])));
          auto [Th2, LS2] = B.sp1(P1, V, H[1]);
          Out.push_back({{Th1, Th2, Th3}, B.orF(T1.LS, B.orF(T3.LS, LS2))});
        }
      }
      return Out;
    }
    V3 Sh = meet({0, 1});
    V3 PS = B.subV(P, Sh);
    Pair T3 = B.sp3(B.subV(W, O[2]), B.subV(Sh, O[2]), H[2], B.dot(PS, PS));
    for (const Ang &Th3 : {T3.A, T3.B}) {
      V3 U = B.addV(B.subV(O[2], Sh), B.rot(H[2], Th3, B.subV(W, O[2])));
      // SP2: R(-h1, t1) (p - S) = R(h2, t2) u.
      Pair T1 = B.sp4(H[1], PS, B.negV(H[0]), B.dot(H[1], U));
      for (const Ang &Th1 : {T1.A, T1.B}) {
        auto [Th2, LS2] = B.sp1(U, B.rot(B.negV(H[0]), Th1, PS), H[1]);
        Out.push_back({{Th1, Th2, Th3}, B.orF(T3.LS, B.orF(T1.LS, LS2))});
      }
    }
    return Out;
  }

  std::vector<Branch> solve(const ClosedFormPlan &Plan, const V3 &Pt,
                            const M3 *Rt) {
    switch (Plan.K) {
    case ClosedFormPlan::Position3Parallel:
    case ClosedFormPlan::Position3Intersecting:
      return position3(Plan.K == ClosedFormPlan::Position3Parallel, ToolP, Pt);
    case ClosedFormPlan::SphericalWristParallel:
    case ClosedFormPlan::SphericalWristIntersecting:
      return sphericalWrist(Plan.K == ClosedFormPlan::SphericalWristParallel,
                            Pt, *Rt);
    case ClosedFormPlan::ThreeParallel:
      return threeParallel(Pt, *Rt);
    }
    ilk_unreachable("a family without a decomposition");
  }

private:
  /// R x for R given by its columns.
  V3 turn(const std::array<V3, 3> &Cols, const V3 &X) {
    return B.addV(B.addV(B.scale(X[0], Cols[0]), B.scale(X[1], Cols[1])),
                  B.scale(X[2], Cols[2]));
  }
  /// R(h_i, -t) x.
  V3 back(unsigned I, const Ang &T, const V3 &X) {
    return B.rot(B.negV(H[I]), T, X);
  }

  std::vector<Branch> sphericalWrist(bool Parallel, const V3 &Pt,
                                     const M3 &Rt) {
    M3 R06 = B.matMat(Rt, ToolR, /*TransposeB=*/true);
    V3 W = meet({3, 4, 5});
    V3 PW = B.subV(Pt, B.matVec(R06, B.subV(ToolP, W)));
    V3 Y = B.matVec(R06, H[5]);
    V3 Pp = B.cross(H[4], H[5]); // not 0: axes 5 and 6 are not parallel
    V3 Z = B.matVec(R06, Pp);
    std::vector<Branch> Out;
    for (const Branch &Pos : position3(Parallel, W, PW)) {
      // R36 x = R3^T R2^T R1^T R06 x.
      V3 Vh = back(2, Pos.T[2], back(1, Pos.T[1], back(0, Pos.T[0], Y)));
      V3 Vp = back(2, Pos.T[2], back(1, Pos.T[1], back(0, Pos.T[0], Z)));
      // SP2: R(-h4, t4) R36 h6 = R(h5, t5) h6.
      Pair T4 = B.sp4(H[4], Vh, B.negV(H[3]), B.dot(H[4], H[5]));
      for (const Ang &Th4 : {T4.A, T4.B}) {
        auto [Th5, LS5] = B.sp1(H[5], back(3, Th4, Vh), H[4]);
        auto [Th6, LS6] = B.sp1(Pp, back(4, Th5, back(3, Th4, Vp)), H[5]);
        Branch Br = Pos;
        Br.T.push_back(Th4);
        Br.T.push_back(Th5);
        Br.T.push_back(Th6);
        Br.LS = B.orF(Pos.LS, B.orF(T4.LS, B.orF(LS5, LS6)));
        Out.push_back(Br);
      }
    }
    return Out;
  }

  std::vector<Branch> threeParallel(const V3 &Pt, const M3 &Rt) {
    M3 R06 = B.matMat(Rt, ToolR, /*TransposeB=*/true);
    V3 P56 = meet({4, 5});
    V3 P06 = B.subV(Pt, B.matVec(R06, B.subV(ToolP, P56)));
    // Axes 3 and 4 are axis 2 or its reverse.
    S S3 = Builder::c(Zero.H[1].dot(Zero.H[2]) > 0 ? 1 : -1),
      S4 = Builder::c(Zero.H[1].dot(Zero.H[3]) > 0 ? 1 : -1);
    V3 X = B.cross(H[1], H[0]); // perpendicular to axis 2, not 0
    std::vector<Branch> Out;
    Pair T1 = B.sp4(H[1], B.subV(P06, O[0]), B.negV(H[0]),
                    B.dot(H[1], B.subV(P56, O[0])));
    for (const Ang &Th1 : {T1.A, T1.B}) {
      V3 R1h2 = B.rot(H[0], Th1, H[1]);
      Pair T5 = B.sp4(H[1], H[5], H[4], B.dot(R1h2, B.matVec(R06, H[5])));
      for (const Ang &Th5 : {T5.A, T5.B}) {
        auto [Th6, LS6] = B.sp1(B.matVec(R06, R1h2, /*Transposed=*/true),
                                back(4, Th5, H[1]), H[5]);
        V3 Y = back(0, Th1, B.matVec(R06, back(5, Th6, back(4, Th5, X))));
        auto [Th234, LS234] = B.sp1(X, Y, H[1]);
        V3 D =
            B.subV(B.subV(back(0, Th1, B.subV(P06, O[0])), B.subV(O[1], O[0])),
                   B.rot(H[1], Th234, B.subV(P56, O[3])));
        Pair T3 =
            B.sp3(B.subV(O[3], O[2]), B.subV(O[1], O[2]), H[2], B.dot(D, D));
        for (const Ang &Th3 : {T3.A, T3.B}) {
          V3 P1 =
              B.addV(B.subV(O[2], O[1]), B.rot(H[2], Th3, B.subV(O[3], O[2])));
          auto [Th2, LS2] = B.sp1(P1, D, H[1]);
          Ang D23 = B.difference(B.difference(Th234, Th2),
                                 S3.C < 0 ? B.negate(Th3) : Th3);
          Ang Th4 = B.wrapped(S4.C < 0 ? B.negate(D23) : D23);
          Branch Br;
          Br.T = {Th1, Th2, Th3, Th4, Th5, Th6};
          Br.LS = B.orF(B.orF(T1.LS, T5.LS),
                        B.orF(B.orF(LS6, LS234), B.orF(T3.LS, LS2)));
          Out.push_back(Br);
        }
      }
    }
    return Out;
  }

  Builder &B;
  std::vector<V3> H, O;
  V3 ToolP;
  M3 ToolR;
  Lines Zero;
};
} // namespace

/// Tolerance of the joint-limit test (rad or m): a solution on a limit is
/// inside.
static constexpr double LimitTolerance = 1e-9;

ClosedFormResult ilk::buildClosedFormIK(Module &M, Function &F,
                                        const ClosedFormChain &C,
                                        const ClosedFormPlan &P, Value *Pos,
                                        Value *Rot, Value *FreeAngle,
                                        Location L) {
  Builder B(F, L);
  V3 Pt = B.vec3Of(Pos);
  M3 Rt;
  if (Rot)
    Rt = B.rot3Of(Rot);
  S FreeQ, FreeT;
  if (C.Free >= 0) {
    const Joint &J = M.Joints[C.Joints[size_t(C.Free)].Joint];
    FreeQ = S{FreeAngle, 0};
    FreeT = B.add(B.mul(Builder::c(J.Scale), FreeQ), Builder::c(J.Offset));
  }
  // A reversed family solves the inverse target on the reversed chain, whose
  // joints are the same joints, with the same angles, in reverse order.
  ClosedFormChain Rev;
  if (P.Reversed) {
    Rev = reversedChain(C);
    M3 Ri;
    for (int I = 0; I < 3; ++I)
      for (int J = 0; J < 3; ++J)
        Ri[I * 3 + J] = Rt[J * 3 + I];
    V3 Pi = B.negV(B.matVec(Ri, Pt));
    Rt = Ri;
    Pt = Pi;
  }
  const ClosedFormChain &Cs = P.Reversed ? Rev : C;
  Solver Sv(B, Cs, FreeT);
  std::vector<Branch> Br = Sv.solve(P, Pt, Rot ? &Rt : nullptr);
  ILK_ASSERT(Br.size() == P.NumSolutions, "a family's branch count");

  unsigned Dofs = M.getNumDofs();
  std::vector<Value *> Sol, Kinds;
  S Count = Builder::c(0);
  for (const Branch &Bn : Br) {
    std::vector<S> Q(Dofs, Builder::c(0));
    S Out = Builder::c(0);
    unsigned K = 0;
    for (size_t I = 0; I < Cs.Joints.size(); ++I) {
      const Joint &J = M.Joints[Cs.Joints[I].Joint];
      if (int(I) == Cs.Free) {
        Q[J.Coord] = FreeQ;
        continue;
      }
      // q = (t - offset) / scale: within the limits as it is, else the
      // least equivalent above the lower limit.
      S X =
          B.div(B.sub(Bn.T[K++].T, Builder::c(J.Offset)), Builder::c(J.Scale));
      // Angles come in (-pi, pi]: limits holding that range need no test.
      double QA = (-Pi - J.Offset) / J.Scale, QB = (Pi - J.Offset) / J.Scale;
      bool Within = J.Lower - LimitTolerance <= std::min(QA, QB) &&
                    std::max(QA, QB) <= J.Upper + LimitTolerance;
      if (J.HasLimits && !Within) {
        double Period = 2 * Pi / std::abs(J.Scale);
        S Lo = Builder::c(J.Lower - LimitTolerance),
          Hi = Builder::c(J.Upper + LimitTolerance);
        S Up =
            B.add(X, B.mul(Builder::c(Period),
                           B.floor(B.div(B.sub(Lo, X), Builder::c(Period)))));
        Up = B.select(B.lt(Up, Lo), B.add(Up, Builder::c(Period)), Up);
        X = B.select(B.orF(B.lt(X, Lo), B.lt(Hi, X)), Up, X);
        Out = B.orF(Out, B.lt(Hi, X));
      }
      Q[J.Coord] = X;
    }
    S Kind = B.select(Out, Builder::c(2),
                      B.select(Bn.LS, Builder::c(1), Builder::c(0)));
    Count = B.add(Count, B.lt(Kind, Builder::c(0.5)));
    for (S X : Q)
      Sol.push_back(B.val(X));
    Kinds.push_back(B.val(Kind));
  }
  ClosedFormResult R;
  R.Solutions = F.append(makeOp(OpKind::JStateMake,
                                Type::jstate(uint32_t(Sol.size())), Sol, L))
                    ->getResult();
  R.Kinds = F.append(makeOp(OpKind::JStateMake,
                            Type::jstate(uint32_t(Kinds.size())), Kinds, L))
                ->getResult();
  R.Count = B.val(Count);
  return R;
}

std::pair<Value *, Value *> ilk::buildNearestSolution(Module &M, Function &F,
                                                      const ClosedFormResult &R,
                                                      unsigned NumSolutions,
                                                      Value *QRef, Location L) {
  Builder B(F, L);
  unsigned Dofs = M.getNumDofs();
  auto Get = [&](Value *V, unsigned I) { return B.element(V, I); };
  std::vector<S> Ref(Dofs);
  for (unsigned I = 0; I < Dofs; ++I)
    Ref[I] = Get(QRef, I);
  // The joint (one per coordinate) that gives a coordinate its period.
  std::vector<const Joint *> Of(Dofs, nullptr);
  for (const Joint &J : M.Joints)
    if (!J.isFree() && J.Kind == JointKind::Revolute && !Of[J.Coord])
      Of[J.Coord] = &J;
  std::vector<S> Best;
  S BestKey, BestKind;
  for (unsigned K = 0; K < NumSolutions; ++K) {
    S Kind = Get(R.Kinds, K);
    std::vector<S> Q(Dofs);
    S Cost = Builder::c(0);
    for (unsigned I = 0; I < Dofs; ++I) {
      S X = Get(R.Solutions, K * Dofs + I);
      const Joint *J = Of[I];
      if (J) {
        // The equivalent nearest to the reference; within the limits, the
        // nearest one inside them (the next one over), or the solution.
        double Period = 2 * Pi / std::abs(J->Scale);
        S Y = B.nearestEquivalent(X, Ref[I], Period);
        if (J->HasLimits) {
          S Lo = Builder::c(J->Lower - LimitTolerance),
            Hi = Builder::c(J->Upper + LimitTolerance);
          Y = B.select(B.lt(Hi, Y), B.sub(Y, Builder::c(Period)),
                       B.select(B.lt(Y, Lo), B.add(Y, Builder::c(Period)), Y));
          Y = B.select(B.orF(B.lt(Y, Lo), B.lt(Hi, Y)), X, Y);
        }
        X = Y;
      }
      Q[I] = X;
      S D = B.sub(X, Ref[I]);
      Cost = B.add(Cost, B.mul(D, D));
    }
    // Exact solutions first, then least-squares ones; never one outside
    // the limits.
    S Key = B.add(B.mul(Kind, Builder::c(1e10)), Cost);
    if (K == 0) {
      Best = Q;
      BestKey = Key;
      BestKind = Kind;
      continue;
    }
    S Take = B.lt(Key, BestKey);
    for (unsigned I = 0; I < Dofs; ++I)
      Best[I] = B.select(Take, Q[I], Best[I]);
    BestKey = B.select(Take, Key, BestKey);
    BestKind = B.select(Take, Kind, BestKind);
  }
  S None = B.lt(Builder::c(1.5), BestKind);
  std::vector<Value *> Out;
  for (unsigned I = 0; I < Dofs; ++I)
    Out.push_back(B.val(B.select(None, Ref[I], Best[I])));
  Value *Q = F.append(makeOp(OpKind::JStateMake, Type::jstate(Dofs), Out, L))
                 ->getResult();
  return {Q, B.val(BestKind)};
}
