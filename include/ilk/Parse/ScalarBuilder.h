//===- ScalarBuilder.h - Scalars that fold as ops are built -----*- C++ -*-===//
//
// Generators that write a computation straight into f64 ops (closed-form IK,
// rigid-body dynamics) do it over symbolic scalars: a value is a constant or
// an ILK value, and arithmetic on constants folds while the program is built,
// so geometry and inertia known at generation time cost nothing at run time.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_PARSE_SCALARBUILDER_H
#define ILK_PARSE_SCALARBUILDER_H

#include "ilk/IR/Builder.h"
#include "ilk/IR/Geometry.h"
#include "ilk/Support/ErrorHandling.h"

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

namespace ilk {
namespace sym {

/// A scalar of the program being built: a constant or an ILK value.
struct S {
  Value *V = nullptr;
  double C = 0;
  bool isConst() const { return !V; }
  bool is(double X) const { return !V && C == X; }
};
using V3 = std::array<S, 3>;
using M3 = std::array<S, 9>; ///< row-major

/// An angle with its cosine and sine: closed-form IK finds all three
/// without calling sin or cos (their cost was most of a solve).
struct Ang {
  S T, C, Sn;
};

/// Appends f64 ops to a function, folding constants and the identities
/// x + 0, x * 1, x * 0, -(-x) as it goes.
class ScalarBuilder {
public:
  ScalarBuilder(Function &F, Location L) : F(F), L(L) {}

  static S c(double X) { return S{nullptr, X}; }
  Value *val(S X) {
    if (X.V)
      return X.V;
    // ILK constants are finite: a generator checks nonFinite() and reports
    // instead of handing on invalid IR.
    NonFinite |= !std::isfinite(X.C);
    return F.append(makeConst(X.C, L))->getResult();
  }
  /// Element \p I of a joint state, or of a vec3.
  S element(Value *V, unsigned I) {
    ILK_ASSERT(V->Ty.isJState() || V->Ty.Kind == TypeKind::Vec3,
               "an element of a joint state or vec3");
    auto O = makeOp(V->Ty.isJState() ? OpKind::JStateGet : OpKind::Vec3Get,
                    Type::f64(), {V}, L);
    O->Ints = {int64_t(I)};
    return S{F.append(std::move(O))->getResult(), 0};
  }
  V3 vec3Of(Value *V) { return {element(V, 0), element(V, 1), element(V, 2)}; }
  /// The elements of a rot3, row-major.
  M3 rot3Of(Value *V) {
    M3 Out;
    for (int I = 0; I < 9; ++I) {
      auto O = makeOp(OpKind::Rot3Get, Type::f64(), {V}, L);
      O->Ints = {I / 3, I % 3};
      Out[size_t(I)] = S{F.append(std::move(O))->getResult(), 0};
    }
    return Out;
  }

  /// Whether a constant that folded to an infinity or NaN was emitted.
  bool nonFinite() const { return NonFinite; }
  S emit(OpKind K, std::vector<S> A) {
    std::vector<Value *> Ops;
    for (S X : A)
      Ops.push_back(val(X));
    return S{F.append(makeOp(K, Type::f64(), Ops, L))->getResult(), 0};
  }

  S add(S A, S B) {
    if (A.isConst() && B.isConst())
      return c(A.C + B.C);
    if (A.is(0))
      return B;
    if (B.is(0))
      return A;
    return emit(OpKind::Add, {A, B});
  }
  S sub(S A, S B) {
    if (A.isConst() && B.isConst())
      return c(A.C - B.C);
    if (B.is(0))
      return A;
    if (A.is(0))
      return neg(B);
    return emit(OpKind::Sub, {A, B});
  }
  S mul(S A, S B) {
    if (A.isConst() && B.isConst())
      return c(A.C * B.C);
    if (A.is(0) || B.is(0))
      return c(0);
    if (A.is(1))
      return B;
    if (B.is(1))
      return A;
    if (A.is(-1))
      return neg(B);
    if (B.is(-1))
      return neg(A);
    return emit(OpKind::Mul, {A, B});
  }
  S div(S A, S B) {
    if (A.isConst() && B.isConst())
      return c(A.C / B.C);
    if (B.is(1))
      return A;
    if (A.is(0))
      return c(0);
    return emit(OpKind::Div, {A, B});
  }
  S neg(S A) {
    if (A.isConst())
      return c(-A.C);
    if (A.V->Def && A.V->Def->Kind == OpKind::Neg)
      return S{A.V->Def->Operands[0], 0};
    return emit(OpKind::Neg, {A});
  }
  S sqrt(S A) {
    return A.isConst() ? c(std::sqrt(A.C)) : emit(OpKind::Sqrt, {A});
  }
  S atan2(S Y, S X) {
    return Y.isConst() && X.isConst() ? c(std::atan2(Y.C, X.C))
                                      : emit(OpKind::Atan2, {Y, X});
  }
  S acos(S A) {
    return A.isConst() ? c(std::acos(A.C)) : emit(OpKind::Acos, {A});
  }
  S sin(S A) { return A.isConst() ? c(exactSin(A.C)) : emit(OpKind::Sin, {A}); }
  S cos(S A) { return A.isConst() ? c(exactCos(A.C)) : emit(OpKind::Cos, {A}); }
  S floor(S A) {
    return A.isConst() ? c(std::floor(A.C)) : emit(OpKind::Floor, {A});
  }
  /// The equivalent of \p X modulo \p P nearest to \p Ref.
  S nearestEquivalent(S X, S Ref, double P) {
    return add(X, mul(c(P), floor(add(div(sub(Ref, X), c(P)), c(0.5)))));
  }
  S lt(S A, S B) {
    if (A.isConst() && B.isConst())
      return c(A.C < B.C ? 1 : 0);
    return emit(OpKind::Lt, {A, B});
  }
  S select(S Cond, S A, S B) {
    if (Cond.isConst())
      return Cond.C != 0 ? A : B;
    if (A.V == B.V && (A.V || A.C == B.C))
      return A;
    return emit(OpKind::Select, {Cond, A, B});
  }
  /// 1 if either is not 0 (both are 0 or 1).
  S orF(S A, S B) { return select(A, c(1), B); }
  S abs(S A) { return select(lt(A, c(0)), neg(A), A); }
  S clamp(S X, double Lo, double Hi) {
    return select(lt(c(Hi), X), c(Hi), select(lt(X, c(Lo)), c(Lo), X));
  }
  /// An angle in (-3pi, 3pi) brought into (-pi, pi]: T - 2pi k with k the
  /// difference of two comparisons, not selections, which scalar C compiles
  /// to branches that random targets mispredict. Equal to the bit to
  /// T -/+ 2pi or T (T - 2pi (-1) is T + 2pi exactly, T - 0 is T).
  S wrap(S T) {
    S K = sub(lt(c(Pi_), T), lt(T, c(-Pi_)));
    return sub(T, mul(c(2 * Pi_), K));
  }

  // Vectors.
  static V3 cv(const Eigen::Vector3d &X) { return {c(X(0)), c(X(1)), c(X(2))}; }
  S dot(const V3 &A, const V3 &B) {
    return add(add(mul(A[0], B[0]), mul(A[1], B[1])), mul(A[2], B[2]));
  }
  V3 cross(const V3 &A, const V3 &B) {
    return {sub(mul(A[1], B[2]), mul(A[2], B[1])),
            sub(mul(A[2], B[0]), mul(A[0], B[2])),
            sub(mul(A[0], B[1]), mul(A[1], B[0]))};
  }
  V3 addV(const V3 &A, const V3 &B) {
    return {add(A[0], B[0]), add(A[1], B[1]), add(A[2], B[2])};
  }
  V3 subV(const V3 &A, const V3 &B) {
    return {sub(A[0], B[0]), sub(A[1], B[1]), sub(A[2], B[2])};
  }
  V3 scale(S K, const V3 &A) {
    return {mul(K, A[0]), mul(K, A[1]), mul(K, A[2])};
  }
  V3 negV(const V3 &A) { return {neg(A[0]), neg(A[1]), neg(A[2])}; }
  V3 matVec(const M3 &R, const V3 &X, bool Transposed = false) {
    V3 Out;
    for (int I = 0; I < 3; ++I) {
      auto E = [&](int J) { return Transposed ? R[J * 3 + I] : R[I * 3 + J]; };
      Out[I] = add(add(mul(E(0), X[0]), mul(E(1), X[1])), mul(E(2), X[2]));
    }
    return Out;
  }
  M3 matMat(const M3 &A, const M3 &B, bool TransposeB = false) {
    M3 Out;
    for (int I = 0; I < 3; ++I)
      for (int J = 0; J < 3; ++J) {
        auto Bk = [&](int K) {
          return TransposeB ? B[J * 3 + K] : B[K * 3 + J];
        };
        Out[I * 3 + J] =
            add(add(mul(A[I * 3], Bk(0)), mul(A[I * 3 + 1], Bk(1))),
                mul(A[I * 3 + 2], Bk(2)));
      }
    return Out;
  }
  Ang angle(S T) { return {T, cos(T), sin(T)}; }
  /// atan2(y, x) with its cosine and sine (1 and 0 at the origin).
  Ang polar(S Y, S X) {
    S R = sqrt(add(mul(X, X), mul(Y, Y)));
    S Zero = lt(R, c(1e-300));
    S Rs = select(Zero, c(1), R);
    return {atan2(Y, X), select(Zero, c(1), div(X, Rs)),
            select(Zero, c(0), div(Y, Rs))};
  }
  /// a + b and a - b.
  Ang sum(const Ang &A, const Ang &B) {
    return {add(A.T, B.T), sub(mul(A.C, B.C), mul(A.Sn, B.Sn)),
            add(mul(A.Sn, B.C), mul(A.C, B.Sn))};
  }
  Ang difference(const Ang &A, const Ang &B) {
    return {sub(A.T, B.T), add(mul(A.C, B.C), mul(A.Sn, B.Sn)),
            sub(mul(A.Sn, B.C), mul(A.C, B.Sn))};
  }
  Ang negate(const Ang &A) { return {neg(A.T), A.C, neg(A.Sn)}; }
  /// The same angle brought into (-pi, pi].
  Ang wrapped(const Ang &A) { return {wrap(A.T), A.C, A.Sn}; }
  /// R(k, t) x by Rodrigues' formula.
  V3 rot(const V3 &K, const Ang &T, const V3 &X) {
    S Co = T.C, Si = T.Sn;
    V3 KxX = cross(K, X);
    S KX = mul(dot(K, X), sub(c(1), Co));
    V3 Out;
    for (int I = 0; I < 3; ++I)
      Out[I] = add(add(mul(X[I], Co), mul(KxX[I], Si)), mul(K[I], KX));
    return Out;
  }

protected:
  static constexpr double Pi_ = 3.14159265358979323846;
  Function &F;
  Location L;
  bool NonFinite = false;
};

} // namespace sym
} // namespace ilk

#endif // ILK_PARSE_SCALARBUILDER_H
