//===- Type.h - ILK types ---------------------------------------*- C++ -*-===//
//
// ILK types are small values. Geometric types carry their meaning as frame
// symbols: pose<@A wrt @B> is the pose of frame A relative to frame B;
// twist/accel<@A wrt @B at @P in @C> is the motion of body A relative to body
// B, taken at the point of A that coincides with the origin of P, in the
// coordinates of C; jac<N, @A wrt @B at @P in @C> maps joint rates to such a
// twist. force<@P in @C> is a wrench about the origin of P in C axes, and
// inertia<@A at @P in @C> the spatial inertia of body A about the origin of
// P in C axes (rigid-body dynamics; values inside a function only). See
// docs/LangRef.md.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_IR_TYPE_H
#define ILK_IR_TYPE_H

#include "ilk/IR/Symbol.h"

#include <cstdint>
#include <string>

namespace ilk {

enum class TypeKind : uint8_t {
  F64,
  Vec3,
  Rot3,
  Pose,
  Twist,
  Accel,
  Jac,
  JState,
  Force,
  Inertia
};

struct Type {
  TypeKind Kind = TypeKind::F64;
  uint32_t N = 0; ///< columns of jac, size of jstate
  Symbol Target;  ///< A (not for force)
  Symbol Ref;     ///< B (not for force, inertia)
  Symbol Point;   ///< P (twist, accel, jac, force, inertia)
  Symbol Coord;   ///< C (twist, accel, jac, force, inertia)

  static Type f64() { return Type(); }
  static Type vec3() { return make(TypeKind::Vec3); }
  static Type rot3() { return make(TypeKind::Rot3); }
  static Type jstate(uint32_t N) {
    Type T = make(TypeKind::JState);
    T.N = N;
    return T;
  }
  static Type pose(Symbol A, Symbol B) {
    Type T = make(TypeKind::Pose);
    T.Target = A;
    T.Ref = B;
    return T;
  }
  static Type motion(TypeKind K, Symbol A, Symbol B, Symbol P, Symbol C) {
    Type T = make(K);
    T.Target = A;
    T.Ref = B;
    T.Point = P;
    T.Coord = C;
    return T;
  }
  static Type twist(Symbol A, Symbol B, Symbol P, Symbol C) {
    return motion(TypeKind::Twist, A, B, P, C);
  }
  static Type accel(Symbol A, Symbol B, Symbol P, Symbol C) {
    return motion(TypeKind::Accel, A, B, P, C);
  }
  static Type jac(uint32_t N, Symbol A, Symbol B, Symbol P, Symbol C) {
    Type T = motion(TypeKind::Jac, A, B, P, C);
    T.N = N;
    return T;
  }

  static Type force(Symbol P, Symbol C) {
    Type T = make(TypeKind::Force);
    T.Point = P;
    T.Coord = C;
    return T;
  }
  static Type inertia(Symbol A, Symbol P, Symbol C) {
    Type T = make(TypeKind::Inertia);
    T.Target = A;
    T.Point = P;
    T.Coord = C;
    return T;
  }

  bool isF64() const { return Kind == TypeKind::F64; }
  bool isPose() const { return Kind == TypeKind::Pose; }
  bool isTwist() const { return Kind == TypeKind::Twist; }
  bool isAccel() const { return Kind == TypeKind::Accel; }
  bool isJac() const { return Kind == TypeKind::Jac; }
  bool isJState() const { return Kind == TypeKind::JState; }
  bool isForce() const { return Kind == TypeKind::Force; }
  bool isInertia() const { return Kind == TypeKind::Inertia; }
  /// The dynamics types, which no function takes or returns.
  bool isSpatialDynamics() const { return isForce() || isInertia(); }
  /// Types whose values are 6D motion vectors or maps onto them.
  bool isMotion() const {
    return Kind == TypeKind::Twist || Kind == TypeKind::Accel ||
           Kind == TypeKind::Jac;
  }
  bool hasFrames() const {
    return isPose() || isMotion() || isSpatialDynamics();
  }

  /// Rows and columns of the value's matrix representation (see LangRef).
  unsigned rows() const;
  unsigned cols() const;
  /// Number of scalars a `const` of this type lists.
  unsigned numLiteralValues() const;

  bool operator==(const Type &O) const {
    return Kind == O.Kind && N == O.N && Target == O.Target && Ref == O.Ref &&
           Point == O.Point && Coord == O.Coord;
  }
  bool operator!=(const Type &O) const { return !(*this == O); }

private:
  static Type make(TypeKind K) {
    Type T;
    T.Kind = K;
    return T;
  }
};

/// The canonical text of a type (`at`/`in` are omitted when they equal the
/// target/reference).
std::string typeToString(const Type &T, const SymbolTable &Syms);
const char *getTypeKindName(TypeKind K);

} // namespace ilk

#endif // ILK_IR_TYPE_H
