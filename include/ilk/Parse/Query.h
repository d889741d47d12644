//===- Query.h - What solvers to generate -----------------------*- C++ -*-===//
//
// A query names a robot and lists solvers: forward ("sweeping") solvers with
// pose, velocity, acceleration and Jacobian outputs of frame pairs, and
// inverse kinematics solvers. Two syntaxes produce it: the query language of
// the seed (`.dtdsl`) and the YAML format of the newer generator; see
// docs/Frontend.md.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_PARSE_QUERY_H
#define ILK_PARSE_QUERY_H

#include "ilk/Support/Diagnostics.h"

#include <optional>
#include <string>
#include <vector>

namespace ilk {

struct FrameRef {
  std::string Name; ///< as written
  Location Loc;
};

struct FramePair {
  FrameRef Target, Ref;
  /// Coordinate frame (`in C`); empty means the default.
  FrameRef Coord;
  /// The default coordinate frame is the target instead of the reference
  /// (YAML velocities of the original generator).
  bool DefaultCoordIsTarget = false;
  /// A YAML `cframe` that names no frame (kept for the warning).
  std::string UnusedCoord;
  Location Loc;
};

struct SolverOutput {
  enum Kind { Pose, Velocity, Acceleration, Jacobian } K;
  FramePair Frames;
  /// Made by the default query, not asked for: a Jacobian no joint gives
  /// columns is left out, and a constant pose is not warned about.
  bool Implicit = false;
};

/// Rigid-body dynamics solvers (docs/Dynamics.md).
enum class DynamicsKind {
  Inverse,
  Gravity,
  Bias,
  MassMatrix,
  Forward,
  CentreOfMass
};

struct SolverSpec {
  enum Kind { Forward, Inverse, Dynamics } K = Forward;
  std::string Name;
  Location Loc;
  std::vector<SolverOutput> Outputs; ///< forward solvers
  enum Level { Velocity, Position } IKLevel = Position;
  enum Space { Linear, Angular, Full } IKSpace = Full;
  FramePair IKFrames; ///< inverse solvers
  /// Position IK: the numeric solver, or the closed form (docs/IK.md).
  enum Method { Numeric, Analytic } IKMethod = Numeric;
  Location MethodLoc;
  /// A closed form's joint given as an input (7-DoF arms); empty: none.
  FrameRef FreeJoint;
  /// Dynamics solvers: which, and the gravity acceleration in the base
  /// link's coordinates (m/s^2).
  DynamicsKind DynKind = DynamicsKind::Inverse;
  double Gravity[3] = {0, 0, -9.81};
  Location GravityLoc;
};

struct Query {
  std::string Robot;
  Location RobotLoc;
  bool HasFramesBlock = false;
  std::vector<FrameRef> DeclaredFrames;
  std::vector<SolverSpec> Solvers;
};

/// Each parser reads bytes [Begin, End) of the file (--split-input-file).
/// Parses the query language of the seed (.dtdsl).
std::optional<Query> parseQueryDSL(SourceMgr &SM, DiagEngine &Diags,
                                   uint32_t File, size_t Begin = 0,
                                   size_t End = std::string::npos);
/// Parses a YAML query.
std::optional<Query> parseQueryYAML(SourceMgr &SM, DiagEngine &Diags,
                                    uint32_t File, size_t Begin = 0,
                                    size_t End = std::string::npos);
/// Picks the syntax from the file name (.yaml/.yml) or the first word.
std::optional<Query> parseQuery(SourceMgr &SM, DiagEngine &Diags, uint32_t File,
                                size_t Begin = 0,
                                size_t End = std::string::npos);

const char *getOutputKindName(SolverOutput::Kind K);
/// The seed query language's keyword of a dynamics solver ("ID", ...).
const char *getDynamicsKeyword(DynamicsKind K);

} // namespace ilk

#endif // ILK_PARSE_QUERY_H
