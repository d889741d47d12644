//===- Type.cpp - ILK types -----------------------------------------------===//
#include "ilk/IR/Type.h"
#include "ilk/Support/ErrorHandling.h"

using namespace ilk;

const char *ilk::getTypeKindName(TypeKind K) {
  switch (K) {
  case TypeKind::F64:
    return "f64";
  case TypeKind::Vec3:
    return "vec3";
  case TypeKind::Rot3:
    return "rot3";
  case TypeKind::Pose:
    return "pose";
  case TypeKind::Twist:
    return "twist";
  case TypeKind::Accel:
    return "accel";
  case TypeKind::Jac:
    return "jac";
  case TypeKind::JState:
    return "jstate";
  case TypeKind::Force:
    return "force";
  case TypeKind::Inertia:
    return "inertia";
  }
  ilk_unreachable("a type kind without a name");
}

unsigned Type::rows() const {
  switch (Kind) {
  case TypeKind::F64:
    return 1;
  case TypeKind::Vec3:
  case TypeKind::Rot3:
    return 3;
  case TypeKind::Pose:
    return 4;
  case TypeKind::Twist:
  case TypeKind::Accel:
  case TypeKind::Jac:
  case TypeKind::Force:
  case TypeKind::Inertia:
    return 6;
  case TypeKind::JState:
    return N;
  }
  return 1;
}

unsigned Type::cols() const {
  switch (Kind) {
  case TypeKind::Rot3:
    return 3;
  case TypeKind::Pose:
    return 4;
  case TypeKind::Jac:
    return N;
  case TypeKind::Inertia:
    return 6;
  default:
    return 1;
  }
}

unsigned Type::numLiteralValues() const {
  // A pose literal lists the top three rows of its homogeneous matrix.
  if (Kind == TypeKind::Pose)
    return 12;
  // An inertia literal lists m, h = m c and the rotational inertia's upper
  // triangle (docs/LangRef.md).
  if (Kind == TypeKind::Inertia)
    return 10;
  return rows() * cols();
}

std::string ilk::typeToString(const Type &T, const SymbolTable &Syms) {
  auto Sym = [&](Symbol S) { return formatSymbol(Syms.str(S)); };
  std::string Out = getTypeKindName(T.Kind);
  switch (T.Kind) {
  case TypeKind::F64:
  case TypeKind::Vec3:
  case TypeKind::Rot3:
    return Out;
  case TypeKind::JState:
    return Out + "<" + std::to_string(T.N) + ">";
  case TypeKind::Pose:
    return Out + "<" + Sym(T.Target) + " wrt " + Sym(T.Ref) + ">";
  case TypeKind::Force:
    Out += "<" + Sym(T.Point);
    if (T.Coord != T.Point)
      Out += " in " + Sym(T.Coord);
    return Out + ">";
  case TypeKind::Inertia:
    Out += "<" + Sym(T.Target);
    if (T.Point != T.Target)
      Out += " at " + Sym(T.Point);
    if (T.Coord != T.Point)
      Out += " in " + Sym(T.Coord);
    return Out + ">";
  case TypeKind::Twist:
  case TypeKind::Accel:
  case TypeKind::Jac:
    break;
  }
  Out += "<";
  if (T.Kind == TypeKind::Jac)
    Out += std::to_string(T.N) + ", ";
  Out += Sym(T.Target) + " wrt " + Sym(T.Ref);
  if (T.Point != T.Target)
    Out += " at " + Sym(T.Point);
  if (T.Coord != T.Ref)
    Out += " in " + Sym(T.Coord);
  return Out + ">";
}
