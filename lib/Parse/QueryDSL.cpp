//===- QueryDSL.cpp - The query language of the seed ----------------------===//
//
//   query    ::= (('Robot' | 'Model') ID)? ('Frames' '{' ID (',' ID)* '}')?
//   solver* solver   ::= 'FK' ID '{' output* '}'
//              | ('IKpos' | 'IKvel') ID '{' 'vect' ':'
//              ('linear'|'angular'|'pose')
//                                          'frames' ':' pair
//              ('method' ':' ('numeric'|'analytic'))? ('free' ':' ID)? '}'
//   output   ::= ('pose' | 'velocity' | 'acceleration' | 'Jacobian' |
//   'jacobian')
//                ':' pair
//   pair     ::= ID 'wrt' ID ('in' ID)?
//   solver   ::= ('ID' | 'FD' | 'Gravity' | 'Bias' | 'MassMatrix' | 'CoM') ID
//                '{' ('gravity' ':' '(' num ',' num ',' num ')')? '}'
//
// Beyond the original: `acceleration`, the `in C` coordinate frame, outputs
// and solvers in any order, and an optional Frames block.
//
//===----------------------------------------------------------------------===//
#include "TextLexer.h"
#include "ilk/Parse/Query.h"
#include "ilk/Support/ErrorHandling.h"
#include "ilk/Support/Format.h"

#include <cmath>
#include <cstdlib>

using namespace ilk;

namespace {
class QueryParser {
public:
  QueryParser(SourceMgr &SM, DiagEngine &Diags, uint32_t File, size_t Begin,
              size_t End)
      : Diags(Diags), Lex(SM, Diags, File, Begin, End) {}
  std::optional<Query> run();

private:
  const TextToken &cur() { return Lex.cur(); }
  bool fail(const std::string &Msg) {
    if (cur().K != TextToken::Error)
      Diags.error(Lex.loc()) << Msg;
    return false;
  }
  bool expected(const std::string &What) {
    return fail("expected " + What + ", found " + Lex.describe(cur()));
  }
  bool expectPunct(char C) {
    if (!cur().is(C))
      return expected(std::string("'") + C + "'");
    Lex.consume();
    return true;
  }
  bool name(FrameRef &R, const char *What) {
    if (cur().K != TextToken::Ident && cur().K != TextToken::String)
      return expected(What);
    R.Name = std::string(cur().Text);
    R.Loc = Lex.loc();
    Lex.consume();
    return true;
  }
  bool keyword(const std::vector<std::string> &Valid, std::string &Out,
               const char *Ctx);
  bool pair(FramePair &P);
  bool number(double &Out);
  bool dynamics(SolverSpec &S);
  bool solver(Query &Q);

  DiagEngine &Diags;
  TextLexer Lex;
};
} // namespace

bool QueryParser::keyword(const std::vector<std::string> &Valid,
                          std::string &Out, const char *Ctx) {
  if (cur().K == TextToken::Ident)
    for (const std::string &V : Valid)
      if (cur().Text == V) {
        Out = V;
        Lex.consume();
        return true;
      }
  std::string List;
  for (size_t I = 0; I < Valid.size(); ++I)
    List +=
        (I ? (I + 1 == Valid.size() ? " or '" : ", '") : "'") + Valid[I] + "'";
  std::string Msg =
      "expected " + List + " " + Ctx + ", found " + Lex.describe(cur());
  if (cur().K == TextToken::Ident) {
    std::string Near = closestMatch(cur().Text, Valid);
    if (!Near.empty())
      Msg += "; did you mean '" + Near + "'?";
  }
  return fail(Msg);
}

bool QueryParser::pair(FramePair &P) {
  P.Loc = Lex.loc();
  std::string W;
  if (!name(P.Target, "a target frame") ||
      !keyword({"wrt"}, W, "between the target and the reference frames") ||
      !name(P.Ref, "a reference frame"))
    return false;
  if (cur().isIdent("in")) {
    Lex.consume();
    if (!name(P.Coord, "a coordinate frame after 'in'"))
      return false;
  }
  return true;
}

bool QueryParser::number(double &Out) {
  bool Neg = false;
  if (cur().is('-')) {
    Neg = true;
    Lex.consume();
  }
  if (cur().K != TextToken::Number)
    return expected("a number");
  Out = std::strtod(std::string(cur().Text).c_str(), nullptr);
  if (!std::isfinite(Out) || std::fabs(Out) > 1e12)
    return fail("number out of range (at most 1e12 in magnitude)");
  if (Neg)
    Out = -Out;
  Lex.consume();
  return true;
}

bool QueryParser::dynamics(SolverSpec &S) {
  bool HasGravity = false;
  while (!cur().is('}')) {
    std::string K;
    if (!keyword({"gravity"}, K, "in a dynamics solver"))
      return false;
    if (HasGravity)
      return fail("duplicate 'gravity' in solver '" + S.Name + "'");
    HasGravity = true;
    S.GravityLoc = Lex.loc();
    if (!expectPunct(':') || !expectPunct('('))
      return false;
    for (int I = 0; I < 3; ++I)
      if ((I && !expectPunct(',')) || !number(S.Gravity[I]))
        return false;
    if (!expectPunct(')'))
      return false;
  }
  Lex.consume();
  return true;
}

bool QueryParser::solver(Query &Q) {
  SolverSpec S;
  std::string Kw;
  S.Loc = Lex.loc();
  if (!keyword({"FK", "IKpos", "IKvel", "ID", "FD", "Gravity", "Bias",
                "MassMatrix", "CoM"},
               Kw,
               Q.Solvers.empty() && !Q.HasFramesBlock && Q.Robot.empty()
                   ? "at the start of a query ('Robot', 'Frames' or a solver)"
                   : "to start a solver"))
    return false;
  FrameRef N;
  if (!name(N, "a solver name") || !expectPunct('{'))
    return false;
  S.Name = N.Name;
  S.Loc = N.Loc;
  for (DynamicsKind D : {DynamicsKind::Inverse, DynamicsKind::Gravity,
                         DynamicsKind::Bias, DynamicsKind::MassMatrix,
                         DynamicsKind::Forward, DynamicsKind::CentreOfMass})
    if (Kw == getDynamicsKeyword(D)) {
      S.K = SolverSpec::Dynamics;
      S.DynKind = D;
      if (!dynamics(S))
        return false;
      Q.Solvers.push_back(S);
      return true;
    }
  if (Kw == "FK") {
    while (!cur().is('}')) {
      SolverOutput O;
      std::string K;
      if (!keyword({"pose", "velocity", "acceleration", "Jacobian", "jacobian"},
                   K, "in an FK solver"))
        return false;
      O.K = K == "pose"           ? SolverOutput::Pose
            : K == "velocity"     ? SolverOutput::Velocity
            : K == "acceleration" ? SolverOutput::Acceleration
                                  : SolverOutput::Jacobian;
      if (!expectPunct(':') || !pair(O.Frames))
        return false;
      S.Outputs.push_back(O);
    }
    Lex.consume();
    Q.Solvers.push_back(S);
    return true;
  }
  S.K = SolverSpec::Inverse;
  S.IKLevel = Kw == "IKpos" ? SolverSpec::Position : SolverSpec::Velocity;
  bool HasVect = false, HasFrames = false, HasMethod = false, HasFree = false;
  while (!cur().is('}')) {
    std::string K;
    if (!keyword({"vect", "frames", "method", "free"}, K, "in an IK solver"))
      return false;
    if ((K == "vect" && HasVect) || (K == "frames" && HasFrames) ||
        (K == "method" && HasMethod) || (K == "free" && HasFree))
      return fail("duplicate '" + K + "' in IK solver '" + S.Name + "'");
    if (!expectPunct(':'))
      return false;
    if (K == "method") {
      std::string V;
      S.MethodLoc = Lex.loc();
      if (!keyword({"numeric", "analytic"}, V, "after 'method:'"))
        return false;
      S.IKMethod = V == "analytic" ? SolverSpec::Analytic : SolverSpec::Numeric;
      HasMethod = true;
    } else if (K == "free") {
      if (!name(S.FreeJoint, "a joint name"))
        return false;
      HasFree = true;
    } else if (K == "vect") {
      std::string V;
      if (!keyword({"linear", "angular", "pose"}, V, "after 'vect:'"))
        return false;
      S.IKSpace = V == "linear"    ? SolverSpec::Linear
                  : V == "angular" ? SolverSpec::Angular
                                   : SolverSpec::Full;
      HasVect = true;
    } else {
      if (!pair(S.IKFrames))
        return false;
      HasFrames = true;
    }
  }
  if (!HasVect || !HasFrames)
    return fail(std::string("IK solver '") + S.Name + "' needs '" +
                (HasVect ? "frames" : "vect") + "'");
  Lex.consume();
  Q.Solvers.push_back(S);
  return true;
}

std::optional<Query> QueryParser::run() {
  Query Q;
  if (cur().K == TextToken::Eof) {
    fail("expected a solver ('FK', 'IKpos', 'IKvel', 'ID', ...), found end "
         "of input "
         "(empty query)");
    return std::nullopt;
  }
  // The robot's name is optional: without it, the model's.
  if (cur().isIdent("Robot") || cur().isIdent("Model")) {
    Lex.consume();
    FrameRef R;
    if (!name(R, "a robot name"))
      return std::nullopt;
    Q.Robot = R.Name;
    Q.RobotLoc = R.Loc;
  }
  if (cur().isIdent("Frames")) {
    Lex.consume();
    Q.HasFramesBlock = true;
    if (!expectPunct('{'))
      return std::nullopt;
    while (true) {
      FrameRef F;
      if (!name(F, "a frame name"))
        return std::nullopt;
      Q.DeclaredFrames.push_back(F);
      if (cur().is(',')) {
        Lex.consume();
        continue;
      }
      if (!expectPunct('}'))
        return std::nullopt;
      break;
    }
  }
  while (cur().K != TextToken::Eof)
    if (!solver(Q))
      return std::nullopt;
  return Q;
}

std::optional<Query> ilk::parseQueryDSL(SourceMgr &SM, DiagEngine &Diags,
                                        uint32_t File, size_t Begin,
                                        size_t End) {
  return QueryParser(SM, Diags, File, Begin, End).run();
}

const char *ilk::getOutputKindName(SolverOutput::Kind K) {
  switch (K) {
  case SolverOutput::Pose:
    return "pose";
  case SolverOutput::Velocity:
    return "velocity";
  case SolverOutput::Acceleration:
    return "acceleration";
  case SolverOutput::Jacobian:
    return "Jacobian";
  }
  ilk_unreachable("a solver output kind without a name");
}

const char *ilk::getDynamicsKeyword(DynamicsKind K) {
  switch (K) {
  case DynamicsKind::Inverse:
    return "ID";
  case DynamicsKind::Gravity:
    return "Gravity";
  case DynamicsKind::Bias:
    return "Bias";
  case DynamicsKind::MassMatrix:
    return "MassMatrix";
  case DynamicsKind::Forward:
    return "FD";
  case DynamicsKind::CentreOfMass:
    return "CoM";
  }
  ilk_unreachable("a dynamics kind without a keyword");
}

std::optional<Query> ilk::parseQuery(SourceMgr &SM, DiagEngine &Diags,
                                     uint32_t File, size_t Begin, size_t End) {
  const std::string &Name = SM.getFileName(File);
  auto EndsWith = [&](const char *S) { return endsWith(Name, S); };
  if (EndsWith(".yaml") || EndsWith(".yml"))
    return parseQueryYAML(SM, Diags, File, Begin, End);
  if (EndsWith(".dtdsl") || EndsWith(".query"))
    return parseQueryDSL(SM, Diags, File, Begin, End);
  // Sniff: a YAML query starts with `robot:` (after comments).
  const std::string *T = SM.getText(File);
  size_t P = Begin;
  while (T && P < std::min(End, T->size())) {
    P = T->find_first_not_of(" \t\r\n", P);
    if (P == std::string::npos)
      break;
    if ((*T)[P] == '#') {
      P = T->find('\n', P);
      continue;
    }
    if (T->compare(P, 6, "robot:") == 0 || T->compare(P, 8, "solvers:") == 0 ||
        T->compare(P, 3, "---") == 0)
      return parseQueryYAML(SM, Diags, File, Begin, End);
    break;
  }
  return parseQueryDSL(SM, Diags, File, Begin, End);
}
