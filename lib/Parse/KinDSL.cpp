//===- KinDSL.cpp - Reading KinDSL robot models ---------------------------===//
//
// Grammar (the union of both original dialects; blocks in any order):
//   robot     ::= 'Robot' ID '{' (base | link | joint)* '}'
//   base      ::= 'RobotBase' ID 'floating'? '{' linkitem* '}'
//   link      ::= 'link' ID '{' linkitem* '}'
//   linkitem  ::= 'id' '=' INT | inertia | 'children' '{' (ID 'via' ID)* '}'
//               | 'frames' ('{' (ID '{' rototrasl '}')* '}')+
//   inertia   ::= ('inertia_properties' | 'inertia_params') '{'
//                 ('mass' '=' value | 'CoM' '=' vec3
//                  | ('Ix'|'Iy'|'Iz'|'Ixy'|'Ixz'|'Iyz') '=' value
//                  | 'ref_frame' '=' ID)* '}'
//   joint     ::= ('r_joint' | 'p_joint') ID '{'
//                 ('id' '=' INT)? 'ref_frame' '{' rototrasl '}' '}'
//   rototrasl ::= 'translation' '=' vec3 'rotation' '=' vec3   (either order)
//   vec3      ::= '(' value ',' value ',' value ')'
//   value     ::= ('-'|'+')? factor (('*'|'/')? factor)*
//   factor    ::= NUMBER | PI | ID ('[' sign? NUMBER ']')?
//               | '<' ID ('=' sign? NUMBER)? '>'
// where PI is any capitalization of "pi", an ID factor is a parameter (with
// an optional default), `<n=v>` defines and `<n>` uses a named constant, and
// juxtaposition multiplies ("2.0 PI"). An identifier followed by '=' ends a
// value, so `mass = 1.0 CoM = (...)` reads as intended.
//
//===----------------------------------------------------------------------===//
#include "ilk/Parse/KinDSL.h"
#include "TextLexer.h"
#include "ilk/Parse/RobotModelBuilder.h"
#include "ilk/Parse/YAMLText.h"
#include "ilk/Support/Format.h"

#include <cmath>
#include <sstream>
#include <unordered_map>
#include <yaml-cpp/yaml.h>

using namespace ilk;

bool ilk::addParamAssignment(const std::string &Text, ParamSet &P,
                             std::string &Err) {
  size_t Eq = Text.find('=');
  if (Eq == std::string::npos || Eq == 0 || !isIdentifier(Text.substr(0, Eq))) {
    Err = "--param needs name=value, not '" + Text + "'";
    return false;
  }
  auto V = parseDouble(Text.substr(Eq + 1));
  if (!V) {
    Err = "value of parameter '" + Text.substr(0, Eq) + "' " +
          (isOutOfRangeNumber(Text.substr(Eq + 1))
               ? "is out of range (beyond +-1.8e308)"
               : "is not a number") +
          ": '" + Text.substr(Eq + 1) + "'";
    return false;
  }
  P.Values[Text.substr(0, Eq)] = *V;
  P.Origin[Text.substr(0, Eq)] = "--param " + Text;
  return true;
}

bool ilk::loadParamFile(const std::string &Path, ParamSet &P, SourceMgr &SM,
                        DiagEngine &Diags) {
  std::string Err;
  auto File = SM.addFile(Path, Err);
  if (!File) {
    Diags.error(Location()) << Err;
    return false;
  }
  const std::string &Text = *SM.getText(*File);
  YAML::Node Root;
  if (!parseYAML(Text, *File, 0, "invalid parameter file", Diags, Root))
    return false;
  auto At = [&](const YAML::Node &N) {
    return Location{*File, uint32_t(N.Mark().line + 1),
                    uint32_t(N.Mark().column + 1)};
  };
  if (!Root.IsMap()) {
    Diags.error(Location{*File, 1, 1})
        << "a parameter file is a mapping of parameter names to numbers";
    return false;
  }
  bool Ok = true;
  for (const auto &KV : Root) {
    std::string Name = KV.first.IsScalar() ? KV.first.Scalar() : "";
    std::optional<double> V;
    if (KV.second.IsScalar())
      V = parseDouble(KV.second.Scalar());
    if (!isIdentifier(Name)) {
      Diags.error(At(KV.first))
          << "expected 'name: number', where the name is an identifier";
      Ok = false;
      continue;
    }
    if (!V) {
      auto E = Diags.error(At(KV.second));
      E << "value of parameter '" << Name << "' ";
      if (!KV.second.IsScalar())
        E << "must be a number, not a "
          << (KV.second.IsMap() ? "mapping" : "list");
      else if (isOutOfRangeNumber(KV.second.Scalar()))
        E << "is out of range (beyond +-1.8e308): '" << KV.second.Scalar()
          << "'";
      else
        E << "is not a number: '" << KV.second.Scalar() << "'";
      Ok = false;
      continue;
    }
    P.Values[Name] = *V;
    P.Origin[Name] = Path;
  }
  return Ok;
}

namespace {

/// A value as written; evaluated once the whole file is read, so named
/// constants may be used before they are defined.
struct Factor {
  enum Kind { Num, Pi, Param, ConstUse, ConstDef } K;
  double V = 0;
  std::string Name;
  bool HasDefault = false;
  bool Divide = false;
  Location Loc;
};
struct Expr {
  bool Neg = false;
  std::vector<Factor> Fs;
  Location Loc;
};
struct Vec3Expr {
  Expr E[3];
  Location Loc;
};

struct RawInertia {
  bool Present = false;
  Location Loc;
  std::optional<Expr> Mass;
  std::optional<Vec3Expr> CoM;
  std::optional<Expr> Moments[6]; // Ix Iy Iz Ixy Ixz Iyz
  std::string RefFrame;
  Location RefLoc;
};
struct RawFrame {
  std::string Name;
  Location Loc;
  Vec3Expr T, R;
};
struct RawChild {
  std::string Link, Joint;
  Location LinkLoc, JointLoc;
};
struct RawLink {
  std::string Name;
  Location Loc;
  bool IsBase = false, Floating = false;
  Location FloatingLoc;
  bool HasId = false;
  int64_t Id = 0;
  Location IdLoc;
  RawInertia Inertia;
  std::vector<RawChild> Children;
  std::vector<RawFrame> Frames;
};
struct RawJoint {
  std::string Name;
  Location Loc;
  bool Prismatic = false;
  bool HasRef = false;
  Vec3Expr T, R;
};

class KinDSLParser {
public:
  KinDSLParser(SourceMgr &SM, DiagEngine &Diags, uint32_t File,
               const ParamSet &P, size_t Begin, size_t End)
      : Diags(Diags), Lex(SM, Diags, File, Begin, End), Params(P) {}

  std::optional<RobotModel> run();

private:
  const TextToken &cur() { return Lex.cur(); }
  Location loc() { return Lex.loc(); }
  bool fail(const std::string &Msg) {
    if (cur().K != TextToken::Error)
      Diags.error(loc()) << Msg;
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
  bool expectKeyword(const char *K) {
    if (!cur().isIdent(K))
      return expected(std::string("'") + K + "'");
    Lex.consume();
    return true;
  }
  bool ident(std::string &Out, Location &L, const char *What) {
    if (cur().K != TextToken::Ident)
      return expected(What);
    Out = std::string(cur().Text);
    L = loc();
    Lex.consume();
    return true;
  }
  /// Reports an unexpected keyword with the closest valid one.
  bool unexpectedItem(const std::vector<std::string> &Valid, const char *Ctx);

  bool parseRobot();
  bool parseLinkBody(RawLink &L);
  bool parseInertia(RawInertia &I);
  bool parseFrames(RawLink &L);
  bool parseJoint(bool Prismatic);
  bool parseRotoTrasl(Vec3Expr &T, Vec3Expr &R);
  bool parseVec3(Vec3Expr &V);
  bool parseValue(Expr &E);
  bool parseSignedNumber(double &V);

  bool evaluate(const Expr &E, double &Out);
  bool evalVec3(const Vec3Expr &V, double Out[3]);
  bool collectConstants();
  bool build(RobotModel &M);

  DiagEngine &Diags;
  TextLexer Lex;
  const ParamSet &Params;
  std::string Name;
  Location RobotLoc;
  std::vector<RawLink> Links;
  std::vector<RawJoint> Joints;
  std::vector<Expr *> AllExprs;
  std::unordered_map<std::string, std::pair<double, Location>> Constants;
  std::unordered_map<std::string, std::pair<double, Location>> Defaults;
  std::vector<std::string> UsedParams;
};

} // namespace

bool KinDSLParser::unexpectedItem(const std::vector<std::string> &Valid,
                                  const char *Ctx) {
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

bool KinDSLParser::parseSignedNumber(double &V) {
  bool Neg = false;
  if (cur().is('-') || cur().is('+')) {
    Neg = cur().is('-');
    Lex.consume();
  }
  if (cur().K != TextToken::Number)
    return expected("a number");
  auto D = parseDouble(cur().Text);
  if (!D)
    return fail("number '" + std::string(cur().Text) + "' is out of range");
  V = Neg ? -*D : *D;
  Lex.consume();
  return true;
}

static bool isPi(std::string_view S) {
  return S.size() == 2 && (S[0] == 'p' || S[0] == 'P') &&
         (S[1] == 'i' || S[1] == 'I');
}

bool KinDSLParser::parseValue(Expr &E) {
  E.Loc = loc();
  if (cur().is('-') || cur().is('+')) {
    E.Neg = cur().is('-');
    Lex.consume();
  }
  bool Divide = false;
  while (true) {
    Factor F;
    F.Loc = loc();
    F.Divide = Divide;
    if (cur().K == TextToken::Number) {
      auto D = parseDouble(cur().Text);
      if (!D)
        return fail("number '" + std::string(cur().Text) + "' is out of range");
      F.K = Factor::Num;
      F.V = *D;
      Lex.consume();
    } else if (cur().K == TextToken::Ident && isPi(cur().Text)) {
      F.K = Factor::Pi;
      Lex.consume();
    } else if (cur().K == TextToken::Ident) {
      F.K = Factor::Param;
      F.Name = std::string(cur().Text);
      Lex.consume();
      if (cur().is('[')) {
        Lex.consume();
        F.HasDefault = true;
        if (!parseSignedNumber(F.V) || !expectPunct(']'))
          return false;
      }
    } else if (cur().is('<')) {
      Lex.consume();
      Location NL;
      if (!ident(F.Name, NL, "a constant name after '<'"))
        return false;
      F.K = Factor::ConstUse;
      if (cur().is('=')) {
        Lex.consume();
        F.K = Factor::ConstDef;
        if (!parseSignedNumber(F.V))
          return false;
      }
      if (!expectPunct('>'))
        return false;
    } else {
      return expected(E.Fs.empty() ? "a value" : "a value after '/' or '*'");
    }
    E.Fs.push_back(F);
    // Continue with '*', '/', or a juxtaposed factor (but an identifier
    // followed by '=' starts the next item).
    Divide = false;
    if (cur().is('*') || cur().is('/')) {
      Divide = cur().is('/');
      Lex.consume();
      continue;
    }
    bool Juxtaposed = cur().K == TextToken::Number || cur().is('<') ||
                      (cur().K == TextToken::Ident && !Lex.peek().is('='));
    if (!Juxtaposed)
      return true;
  }
}

bool KinDSLParser::parseVec3(Vec3Expr &V) {
  V.Loc = loc();
  if (!expectPunct('('))
    return false;
  for (int I = 0; I < 3; ++I) {
    if (!parseValue(V.E[I]))
      return false;
    if (I < 2 && !expectPunct(','))
      return false;
  }
  return expectPunct(')');
}

bool KinDSLParser::parseRotoTrasl(Vec3Expr &T, Vec3Expr &R) {
  bool HasT = false, HasR = false;
  Location Start = loc();
  while (cur().isIdent("translation") || cur().isIdent("rotation")) {
    bool IsT = cur().isIdent("translation");
    if ((IsT && HasT) || (!IsT && HasR))
      return fail(std::string("duplicate '") +
                  (IsT ? "translation" : "rotation") + "'");
    Lex.consume();
    if (!expectPunct('=') || !parseVec3(IsT ? T : R))
      return false;
    (IsT ? HasT : HasR) = true;
  }
  if (!HasT || !HasR) {
    if (cur().K == TextToken::Ident && !cur().is('}'))
      return unexpectedItem({HasT ? "rotation" : "translation"}, "here");
    Diags.error(Start) << "missing '" << (HasT ? "rotation" : "translation")
                       << "' (a frame needs a translation and a rotation)";
    return false;
  }
  return true;
}

bool KinDSLParser::parseInertia(RawInertia &I) {
  I.Present = true;
  I.Loc = loc();
  Lex.consume();
  if (!expectPunct('{'))
    return false;
  static const char *Moments[6] = {"Ix", "Iy", "Iz", "Ixy", "Ixz", "Iyz"};
  std::vector<std::string> Items = {"mass", "CoM", "Ix",  "Iy",        "Iz",
                                    "Ixy",  "Ixz", "Iyz", "ref_frame", "}"};
  while (!cur().is('}')) {
    if (cur().K != TextToken::Ident)
      return unexpectedItem(Items, "in inertia properties");
    std::string K(cur().Text);
    Location KL = loc();
    auto Dup = [&]() {
      Diags.error(KL) << "duplicate '" << K << "' in inertia properties";
      return false;
    };
    if (K == "mass") {
      if (I.Mass)
        return Dup();
      Lex.consume();
      I.Mass.emplace();
      if (!expectPunct('=') || !parseValue(*I.Mass))
        return false;
    } else if (K == "CoM") {
      if (I.CoM)
        return Dup();
      Lex.consume();
      I.CoM.emplace();
      if (!expectPunct('=') || !parseVec3(*I.CoM))
        return false;
    } else if (K == "ref_frame") {
      if (!I.RefFrame.empty())
        return Dup();
      Lex.consume();
      if (!expectPunct('=') || !ident(I.RefFrame, I.RefLoc, "a frame name"))
        return false;
    } else {
      int M = -1;
      for (int J = 0; J < 6; ++J)
        if (K == Moments[J])
          M = J;
      if (M < 0)
        return unexpectedItem(Items, "in inertia properties");
      if (I.Moments[M])
        return Dup();
      Lex.consume();
      I.Moments[M].emplace();
      if (!expectPunct('=') || !parseValue(*I.Moments[M]))
        return false;
    }
  }
  Lex.consume();
  std::string Missing;
  if (!I.Mass)
    Missing = "mass";
  else if (!I.CoM)
    Missing = "CoM";
  for (int J = 0; J < 6 && Missing.empty(); ++J)
    if (!I.Moments[J])
      Missing = Moments[J];
  if (!Missing.empty()) {
    Diags.error(I.Loc) << "inertia properties lack '" << Missing << "'";
    return false;
  }
  return true;
}

bool KinDSLParser::parseFrames(RawLink &L) {
  Lex.consume(); // 'frames'
  if (!cur().is('{'))
    return expected("'{' after 'frames'");
  // Several groups may follow one 'frames' keyword.
  while (cur().is('{')) {
    Lex.consume();
    while (!cur().is('}')) {
      RawFrame F;
      if (!ident(F.Name, F.Loc, "a frame name or '}'") || !expectPunct('{') ||
          !parseRotoTrasl(F.T, F.R) || !expectPunct('}'))
        return false;
      L.Frames.push_back(std::move(F));
    }
    Lex.consume();
  }
  return true;
}

bool KinDSLParser::parseLinkBody(RawLink &L) {
  if (!expectPunct('{'))
    return false;
  bool HasInertia = false, HasChildren = false;
  std::vector<std::string> Items = {"inertia_properties", "inertia_params",
                                    "children", "frames", "}"};
  if (!L.IsBase)
    Items.insert(Items.begin(), "id");
  while (!cur().is('}')) {
    Location KL = loc();
    if (cur().isIdent("id") && !L.IsBase) {
      if (L.HasId)
        return fail("duplicate 'id'");
      Lex.consume();
      if (!expectPunct('='))
        return false;
      L.IdLoc = loc();
      if (cur().K != TextToken::Number)
        return expected("an integer link id");
      auto V = parseInt(cur().Text);
      if (!V)
        return fail("link id must be an integer, not '" +
                    std::string(cur().Text) + "'");
      L.Id = *V;
      L.HasId = true;
      Lex.consume();
    } else if (cur().isIdent("inertia_properties") ||
               cur().isIdent("inertia_params")) {
      if (HasInertia)
        return fail("duplicate inertia properties");
      HasInertia = true;
      if (!parseInertia(L.Inertia))
        return false;
    } else if (cur().isIdent("children")) {
      if (HasChildren) {
        Diags.error(KL) << "duplicate 'children' block";
        return false;
      }
      HasChildren = true;
      Lex.consume();
      if (!expectPunct('{'))
        return false;
      while (!cur().is('}')) {
        RawChild C;
        if (!ident(C.Link, C.LinkLoc, "a child link name or '}'") ||
            !expectKeyword("via") ||
            !ident(C.Joint, C.JointLoc, "a joint name after 'via'"))
          return false;
        L.Children.push_back(C);
      }
      Lex.consume();
    } else if (cur().isIdent("frames")) {
      if (!parseFrames(L))
        return false;
    } else if (cur().isIdent("id") && L.IsBase) {
      return fail("the robot base has no 'id' (it is number 0)");
    } else {
      return unexpectedItem(Items,
                            L.IsBase ? "in the robot base" : "in a link");
    }
  }
  Lex.consume();
  return true;
}

bool KinDSLParser::parseJoint(bool Prismatic) {
  RawJoint J;
  J.Prismatic = Prismatic;
  Lex.consume();
  if (!ident(J.Name, J.Loc, "a joint name") || !expectPunct('{'))
    return false;
  bool HasId = false;
  while (!cur().is('}')) {
    if (cur().isIdent("id")) {
      // Accepted and ignored, as by the original tools.
      if (HasId)
        return fail("duplicate 'id'");
      HasId = true;
      Lex.consume();
      double Ignored;
      if (!expectPunct('=') || !parseSignedNumber(Ignored))
        return false;
    } else if (cur().isIdent("ref_frame")) {
      if (J.HasRef)
        return fail("duplicate 'ref_frame'");
      Lex.consume();
      if (!expectPunct('{') || !parseRotoTrasl(J.T, J.R) || !expectPunct('}'))
        return false;
      J.HasRef = true;
    } else {
      return unexpectedItem({"id", "ref_frame", "}"}, "in a joint");
    }
  }
  Lex.consume();
  if (!J.HasRef) {
    Diags.error(J.Loc) << "joint '" << J.Name
                       << "' needs a 'ref_frame { translation = (..) rotation "
                          "= (..) }'";
    return false;
  }
  Joints.push_back(std::move(J));
  return true;
}

bool KinDSLParser::parseRobot() {
  if (cur().K == TextToken::Eof)
    return fail("expected 'Robot', found end of input (empty model)");
  if (!expectKeyword("Robot"))
    return false;
  Location NL;
  if (!ident(Name, NL, "a robot name"))
    return false;
  RobotLoc = NL;
  if (!expectPunct('{'))
    return false;
  while (!cur().is('}')) {
    if (cur().isIdent("RobotBase") || cur().isIdent("link")) {
      RawLink L;
      L.IsBase = cur().isIdent("RobotBase");
      Lex.consume();
      if (!ident(L.Name, L.Loc, "a link name"))
        return false;
      if (L.IsBase && cur().isIdent("floating")) {
        L.Floating = true;
        L.FloatingLoc = loc();
        Lex.consume();
      }
      if (!parseLinkBody(L))
        return false;
      Links.push_back(std::move(L));
    } else if (cur().isIdent("r_joint") || cur().isIdent("p_joint")) {
      if (!parseJoint(cur().isIdent("p_joint")))
        return false;
    } else if (cur().K == TextToken::Eof) {
      return expected("'}' at the end of robot '" + Name + "'");
    } else {
      return unexpectedItem({"RobotBase", "link", "r_joint", "p_joint", "}"},
                            "in a robot");
    }
  }
  Lex.consume();
  if (cur().K != TextToken::Eof)
    return expected("end of input after the robot");
  return true;
}

bool KinDSLParser::collectConstants() {
  bool Ok = true;
  for (const Expr *E : AllExprs)
    for (const Factor &F : E->Fs) {
      if (F.K == Factor::ConstDef) {
        auto [It, New] = Constants.emplace(F.Name, std::make_pair(F.V, F.Loc));
        if (!New && It->second.first != F.V) {
          auto D = Diags.error(F.Loc);
          D << "named constant '" << F.Name << "' is defined again with "
            << "another value";
          D.attachNote(It->second.second) << "first defined here";
          Ok = false;
        }
      } else if (F.K == Factor::Param && F.HasDefault) {
        auto [It, New] = Defaults.emplace(F.Name, std::make_pair(F.V, F.Loc));
        if (!New && It->second.first != F.V) {
          auto D = Diags.error(F.Loc);
          D << "parameter '" << F.Name << "' has a different default here";
          D.attachNote(It->second.second) << "first default given here";
          Ok = false;
        }
      }
    }
  return Ok;
}

bool KinDSLParser::evaluate(const Expr &E, double &Out) {
  double V = 1;
  for (const Factor &F : E.Fs) {
    double X = 0;
    switch (F.K) {
    case Factor::Num:
    case Factor::ConstDef:
      X = F.V;
      break;
    case Factor::Pi:
      X = M_PI;
      break;
    case Factor::ConstUse: {
      auto It = Constants.find(F.Name);
      if (It == Constants.end()) {
        Diags.error(F.Loc) << "named constant '<" << F.Name
                           << ">' is not defined (define it once as <" << F.Name
                           << "=value>)";
        return false;
      }
      X = It->second.first;
      break;
    }
    case Factor::Param: {
      auto It = Params.Values.find(F.Name);
      auto Def = Defaults.find(F.Name);
      UsedParams.push_back(F.Name);
      if (It != Params.Values.end()) {
        X = It->second;
      } else if (Def != Defaults.end()) {
        X = Def->second.first;
      } else {
        Diags.error(F.Loc) << "parameter '" << F.Name
                           << "' has no value: give it with --param " << F.Name
                           << "=<value> or --params FILE, or a "
                           << "default in the model as " << F.Name
                           << "[<value>]";
        return false;
      }
      break;
    }
    }
    if (F.Divide) {
      if (X == 0) {
        Diags.error(F.Loc) << "division by zero";
        return false;
      }
      V /= X;
    } else {
      V *= X;
    }
  }
  if (!std::isfinite(V)) {
    Diags.error(E.Loc) << "value is not finite";
    return false;
  }
  Out = E.Neg ? -V : V;
  return true;
}

bool KinDSLParser::evalVec3(const Vec3Expr &V, double Out[3]) {
  for (int I = 0; I < 3; ++I)
    if (!evaluate(V.E[I], Out[I]))
      return false;
  return true;
}

std::optional<RobotModel> KinDSLParser::run() {
  if (!parseRobot())
    return std::nullopt;
  for (RawLink &L : Links) {
    if (L.Inertia.Mass)
      AllExprs.push_back(&*L.Inertia.Mass);
    if (L.Inertia.CoM)
      for (Expr &E : L.Inertia.CoM->E)
        AllExprs.push_back(&E);
    for (auto &M : L.Inertia.Moments)
      if (M)
        AllExprs.push_back(&*M);
    for (RawFrame &F : L.Frames)
      for (int I = 0; I < 3; ++I) {
        AllExprs.push_back(&F.T.E[I]);
        AllExprs.push_back(&F.R.E[I]);
      }
  }
  for (RawJoint &J : Joints)
    for (int I = 0; I < 3; ++I) {
      AllExprs.push_back(&J.T.E[I]);
      AllExprs.push_back(&J.R.E[I]);
    }
  if (!collectConstants())
    return std::nullopt;
  RobotModel M;
  if (!build(M))
    return std::nullopt;
  for (const auto &[Name, V] : Params.Values)
    if (std::find(UsedParams.begin(), UsedParams.end(), Name) ==
        UsedParams.end())
      Diags.warning(RobotLoc)
          << "parameter '" << Name << "' (from " << Params.Origin.at(Name)
          << ") is not used by robot '" << M.Name << "'";
  return M;
}

bool KinDSLParser::build(RobotModel &Out) {
  RobotModelBuilder B(Diags, RobotModel::Format::KinDSL, Name, RobotLoc);
  RobotModel &M = B.model();
  bool Ok = true;
  auto Err = [&](Location L) {
    Ok = false;
    return Diags.error(L);
  };

  // Exactly one base, which becomes link 0.
  int Base = -1;
  for (size_t I = 0; I < Links.size(); ++I)
    if (Links[I].IsBase) {
      if (Base >= 0) {
        auto E = Err(Links[I].Loc);
        E << "a robot has exactly one RobotBase";
        E.attachNote(Links[Base].Loc)
            << "the base is already '" << Links[Base].Name << "'";
        return false;
      }
      Base = int(I);
    }
  if (Base < 0) {
    Err(RobotLoc) << "robot '" << Name << "' has no RobotBase";
    return false;
  }
  if (Links.size() < 2 || Joints.empty()) {
    Err(RobotLoc) << "robot '" << Name << "' needs at least one link and one "
                  << "joint";
    return false;
  }
  std::vector<int> Order; // raw link index of model link i
  Order.push_back(Base);
  for (size_t I = 0; I < Links.size(); ++I)
    if (int(I) != Base)
      Order.push_back(int(I));

  std::unordered_map<std::string, int> LinkIdx, JointIdx;
  for (size_t I = 0; I < Order.size(); ++I) {
    const RawLink &L = Links[Order[I]];
    auto [It, New] = LinkIdx.emplace(L.Name, int(I));
    if (!New) {
      auto E = Err(L.Loc);
      E << "duplicate link name '" << L.Name << "'";
      E.attachNote(Links[Order[It->second]].Loc) << "first defined here";
    }
  }
  for (size_t I = 0; I < Joints.size(); ++I) {
    auto [It, New] = JointIdx.emplace(Joints[I].Name, int(I));
    if (!New) {
      auto E = Err(Joints[I].Loc);
      E << "duplicate joint name '" << Joints[I].Name << "'";
      E.attachNote(Joints[It->second].Loc) << "first defined here";
    }
  }
  if (!Ok)
    return false;

  // Links, their inertia and user frames.
  for (int RI : Order) {
    const RawLink &RL = Links[RI];
    Link L;
    L.Name = RL.Name;
    L.Loc = RL.Loc;
    L.Id = RL.IsBase ? 0 : int(RL.Id);
    for (const RawFrame &RF : RL.Frames) {
      UserFrame U;
      U.Name = RF.Name;
      U.Loc = RF.Loc;
      double T[3], R[3];
      if (!evalVec3(RF.T, T) || !evalVec3(RF.R, R))
        return false;
      U.Pose = poseFromKinDSL(T, R);
      L.Frames.push_back(U);
    }
    if (RL.Inertia.Present) {
      InertiaSpec &I = L.Inertia;
      I.Present = true;
      I.Loc = RL.Inertia.Loc;
      I.MassLoc = RL.Inertia.Mass->Loc;
      double C[3], Mo[6];
      if (!evaluate(*RL.Inertia.Mass, I.Mass) || !evalVec3(*RL.Inertia.CoM, C))
        return false;
      for (int K = 0; K < 6; ++K)
        if (!evaluate(*RL.Inertia.Moments[K], Mo[K]))
          return false;
      I.CoM = Eigen::Vector3d(C[0], C[1], C[2]);
      I.Ix = Mo[0], I.Iy = Mo[1], I.Iz = Mo[2];
      I.Ixy = Mo[3], I.Ixz = Mo[4], I.Iyz = Mo[5];
      if (!RL.Inertia.RefFrame.empty()) {
        bool Found = false;
        for (const UserFrame &U : L.Frames)
          Found |= U.Name == RL.Inertia.RefFrame;
        if (!Found)
          Err(RL.Inertia.RefLoc)
              << "inertia 'ref_frame' '" << RL.Inertia.RefFrame
              << "' is not a frame of link '" << RL.Name << "'";
        I.RefFrame = RL.Inertia.RefFrame;
      }
    }
    B.addLink(L);
  }
  M.FloatingBase = Links[Base].Floating;
  M.FloatingLoc = Links[Base].FloatingLoc;

  // Joints and the tree they make.
  for (const RawJoint &RJ : Joints) {
    ModelJoint J;
    J.Name = RJ.Name;
    J.Loc = RJ.Loc;
    J.Kind =
        RJ.Prismatic ? ModelJointKind::Prismatic : ModelJointKind::Revolute;
    double T[3], R[3];
    if (!evalVec3(RJ.T, T) || !evalVec3(RJ.R, R))
      return false;
    J.Origin = poseFromKinDSL(T, R);
    B.addJoint(J);
  }
  for (size_t I = 0; I < Order.size(); ++I) {
    for (const RawChild &C : Links[Order[I]].Children) {
      auto LI = LinkIdx.find(C.Link);
      auto JI = JointIdx.find(C.Joint);
      if (LI == LinkIdx.end()) {
        std::vector<std::string> Names;
        for (auto &KV : LinkIdx)
          Names.push_back(KV.first);
        std::sort(Names.begin(), Names.end());
        auto E = Err(C.LinkLoc);
        E << "unknown link '" << C.Link << "'";
        std::string Near = closestMatch(C.Link, Names);
        if (!Near.empty())
          E << "; did you mean '" << Near << "'?";
        continue;
      }
      if (JI == JointIdx.end()) {
        std::vector<std::string> Names;
        for (auto &KV : JointIdx)
          Names.push_back(KV.first);
        std::sort(Names.begin(), Names.end());
        auto E = Err(C.JointLoc);
        E << "unknown joint '" << C.Joint << "'";
        std::string Near = closestMatch(C.Joint, Names);
        if (!Near.empty())
          E << "; did you mean '" << Near << "'?";
        continue;
      }
      Ok &= B.connect(JI->second, int(I), LI->second, C.LinkLoc, C.JointLoc);
    }
  }
  if (!Ok || !B.checkTree())
    return false;

  // Numbering: ids 1..N, unique, increasing away from the base.
  int N = int(M.Links.size()) - 1;
  std::vector<int> ById(N + 1, -1);
  bool BadIds = false;
  for (int L = 1; L <= N; ++L) {
    const RawLink &RL = Links[Order[L]];
    if (!RL.HasId) {
      Err(RL.Loc) << "link '" << RL.Name << "' has no 'id'";
      BadIds = true;
      continue;
    }
    if (RL.Id < 1 || RL.Id > N) {
      Err(RL.IdLoc) << "link id " << RL.Id << " of '" << RL.Name
                    << "' is out of range: the " << N
                    << " links are numbered 1.." << N;
      BadIds = true;
      continue;
    }
    if (ById[RL.Id] >= 0) {
      auto E = Err(RL.IdLoc);
      E << "link id " << RL.Id << " is used twice";
      E.attachNote(Links[Order[ById[RL.Id]]].IdLoc)
          << "first used by '" << Links[Order[ById[RL.Id]]].Name << "'";
      BadIds = true;
      continue;
    }
    ById[RL.Id] = L;
  }
  if (BadIds)
    return false;
  for (int L = 1; L <= N; ++L) {
    int P = M.Joints[M.Links[L].ParentJoint].Parent;
    if (P != 0 && M.Links[P].Id >= M.Links[L].Id)
      Err(Links[Order[L]].IdLoc)
          << "link '" << M.Links[L].Name << "' has id " << M.Links[L].Id
          << ", but ids increase away from the base and its parent '"
          << M.Links[P].Name << "' has id " << M.Links[P].Id;
  }
  if (!Ok)
    return false;
  // The coordinate of a joint is the id of the link it moves, minus one.
  std::optional<RobotModel> Built =
      B.finish(RobotModelBuilder::Numbering::ByLinkId);
  if (!Built)
    return false;
  Out = std::move(*Built);
  return true;
}

std::optional<RobotModel> ilk::parseKinDSL(SourceMgr &SM, DiagEngine &Diags,
                                           uint32_t File, const ParamSet &P,
                                           size_t Begin, size_t End) {
  return KinDSLParser(SM, Diags, File, P, Begin, End).run();
}
