//===- Parser.cpp - Reading the textual form of ILK -----------------------===//
//
// Grammar (docs/LangRef.md has the full version):
//   module   ::= 'module' @name loc? '{' (joint | frame | func)* '}'
//   joint    ::= 'joint' @name ('revolute'|'prismatic') 'coord' int
//                ('scale' num)? ('offset' num)? 'axis' '[' num ',' num ',' num
//                ']'
//                ('limits' '[' num ',' num ']')? ('velocity' num)?
//                ('effort' num)? loc?
//   frame    ::= 'frame' @name (':' @parent ('via' @joint)?)? loc?
//   func     ::= 'func' @name '(' args? ')' '->' '(' outs? ')' loc? '{' op* '}'
//   op       ::= (%name '=')? mnemonic arguments (':' type)? loc?
//   loc      ::= 'loc' '(' string ':' int ':' int ')'
//
//===----------------------------------------------------------------------===//
#include "ilk/IR/Parser.h"
#include "Lexer.h"
#include "ilk/Support/Format.h"

#include <cmath>
#include <unordered_map>

using namespace ilk;

namespace {

class Parser {
public:
  Parser(SourceMgr &SM, DiagEngine &Diags, SymbolTable &Syms, uint32_t File,
         size_t Begin, size_t End)
      : SM(SM), Diags(Diags), Syms(Syms), Lex(SM, Diags, File, Begin, End) {
    Cur = Lex.next();
  }

  std::unique_ptr<Module> parse();

private:
  // Token helpers.
  void consume() {
    if (HasPeek) {
      Cur = Peeked;
      HasPeek = false;
      return;
    }
    Cur = Lex.next();
  }
  /// The token after Cur.
  const Token &peek() {
    if (!HasPeek) {
      Peeked = Lex.next();
      HasPeek = true;
    }
    return Peeked;
  }
  Location loc() { return Lex.getLoc(Cur.Offset); }
  bool isKeyword(std::string_view K) const {
    return Cur.Kind == Tok::Ident && Cur.Text == K;
  }
  std::string describe(const Token &T);
  LogicalResult emitError(const std::string &Msg) {
    if (Cur.Kind == Tok::Error)
      return failure(); // the lexer already reported it
    Diags.error(loc()) << Msg;
    return failure();
  }
  LogicalResult expected(const std::string &What) {
    return emitError("expected " + What + ", found " + describe(Cur));
  }
  LogicalResult expect(Tok K, const char *What) {
    if (Cur.Kind != K)
      return expected(What);
    consume();
    return success();
  }
  LogicalResult expectKeyword(std::string_view K) {
    if (!isKeyword(K))
      return expected("'" + std::string(K) + "'");
    consume();
    return success();
  }

  LogicalResult parseSymbol(Symbol &Out, const char *What);
  LogicalResult parseNumber(double &Out);
  LogicalResult parseInteger(int64_t &Out);
  LogicalResult parseNumberList(std::vector<double> &Out);
  LogicalResult parseOptionalLoc(Location &L);
  LogicalResult parseType(Type &T);
  LogicalResult parseMotionFrames(Type &T);

  LogicalResult parseJoint(Module &M);
  LogicalResult parseFrame(Module &M);
  LogicalResult parseFunction(Module &M);
  LogicalResult parseOp(Function &F);
  LogicalResult parseOperand(Value *&V);

  SourceMgr &SM;
  DiagEngine &Diags;
  SymbolTable &Syms;
  Lexer Lex;
  Token Cur, Peeked;
  bool HasPeek = false;

  struct FrameRef {
    size_t Frame;
    Symbol Joint;
    Location Loc;
  };
  std::vector<FrameRef> PendingVia;
  std::unordered_map<std::string, Value *> Values;
  std::unordered_map<std::string, Location> ValueLocs;
};

} // namespace

std::string Parser::describe(const Token &T) {
  switch (T.Kind) {
  case Tok::Eof:
    return "end of input";
  case Tok::Error:
    return "an invalid token";
  case Tok::ValueName:
    return "'%" + std::string(T.Text) + "'";
  case Tok::SymName:
    return "'@" + std::string(T.Text) + "'";
  case Tok::String:
    return "a string";
  default:
    return "'" + std::string(T.Text) + "'";
  }
}

LogicalResult Parser::parseSymbol(Symbol &Out, const char *What) {
  if (Cur.Kind != Tok::SymName)
    return expected(What);
  Out = Syms.intern(Cur.Text);
  consume();
  return success();
}

LogicalResult Parser::parseNumber(double &Out) {
  if (Cur.Kind != Tok::Number)
    return expected("a number");
  auto V = parseDouble(Cur.Text);
  if (!V)
    return emitError("number '" + std::string(Cur.Text) +
                     "' is out of the range of f64");
  Out = *V;
  consume();
  return success();
}

LogicalResult Parser::parseInteger(int64_t &Out) {
  if (Cur.Kind != Tok::Number)
    return expected("an integer");
  auto V = parseInt(Cur.Text);
  if (!V) {
    bool Digits = Cur.Text.find_first_of(".eE") == std::string_view::npos;
    return emitError(
        Digits ? "integer '" + std::string(Cur.Text) + "' is out of range"
               : "expected an integer, found '" + std::string(Cur.Text) + "'");
  }
  Out = *V;
  consume();
  return success();
}

LogicalResult Parser::parseNumberList(std::vector<double> &Out) {
  if (failed(expect(Tok::LBracket, "'['")))
    return failure();
  Out.clear();
  if (Cur.Kind == Tok::RBracket) {
    consume();
    return success();
  }
  while (true) {
    double V;
    if (failed(parseNumber(V)))
      return failure();
    Out.push_back(V);
    if (Cur.Kind == Tok::Comma) {
      consume();
      continue;
    }
    return expect(Tok::RBracket, "',' or ']'");
  }
}

LogicalResult Parser::parseOptionalLoc(Location &L) {
  if (!isKeyword("loc"))
    return success();
  consume();
  if (failed(expect(Tok::LParen, "'('")))
    return failure();
  if (Cur.Kind != Tok::String)
    return expected("a file name string");
  std::string Name;
  for (size_t I = 0; I < Cur.Text.size(); ++I) {
    if (Cur.Text[I] == '\\' && I + 1 < Cur.Text.size())
      ++I;
    Name += Cur.Text[I];
  }
  consume();
  int64_t Line, Col;
  if (failed(expect(Tok::Colon, "':'")) || failed(parseInteger(Line)) ||
      failed(expect(Tok::Colon, "':'")) || failed(parseInteger(Col)))
    return failure();
  if (Line < 0 || Col < 0 || Line > UINT32_MAX || Col > UINT32_MAX)
    return emitError("location line and column must be non-negative");
  if (failed(expect(Tok::RParen, "')'")))
    return failure();
  L = Location{SM.getFileId(Name), uint32_t(Line), uint32_t(Col)};
  return success();
}

LogicalResult Parser::parseMotionFrames(Type &T) {
  if (failed(parseSymbol(T.Target, "a target frame '@name'")) ||
      failed(expectKeyword("wrt")) ||
      failed(parseSymbol(T.Ref, "a reference frame '@name'")))
    return failure();
  T.Point = T.Target;
  T.Coord = T.Ref;
  if (isKeyword("at")) {
    consume();
    if (failed(parseSymbol(T.Point, "a frame '@name' after 'at'")))
      return failure();
  }
  if (isKeyword("in")) {
    consume();
    if (failed(parseSymbol(T.Coord, "a frame '@name' after 'in'")))
      return failure();
  }
  return expect(Tok::Greater, "'>'");
}

LogicalResult Parser::parseType(Type &T) {
  if (Cur.Kind != Tok::Ident)
    return expected("a type");
  std::string_view K = Cur.Text;
  Location L = loc();
  if (K == "f64" || K == "vec3" || K == "rot3") {
    T = K == "f64" ? Type::f64() : K == "vec3" ? Type::vec3() : Type::rot3();
    consume();
    return success();
  }
  auto Size = [&](uint32_t &N) -> LogicalResult {
    int64_t V;
    Location SL = loc();
    if (failed(parseInteger(V)))
      return failure();
    if (V <= 0 || V > 100000) {
      Diags.error(SL) << "size must be between 1 and 100000, not " << V;
      return failure();
    }
    N = uint32_t(V);
    return success();
  };
  if (K == "jstate") {
    consume();
    uint32_t N;
    if (failed(expect(Tok::Less, "'<'")) || failed(Size(N)) ||
        failed(expect(Tok::Greater, "'>'")))
      return failure();
    T = Type::jstate(N);
    return success();
  }
  if (K == "pose") {
    consume();
    Symbol A, B;
    if (failed(expect(Tok::Less, "'<'")) ||
        failed(parseSymbol(A, "a target frame '@name'")) ||
        failed(expectKeyword("wrt")) ||
        failed(parseSymbol(B, "a reference frame '@name'")) ||
        failed(expect(Tok::Greater, "'>'")))
      return failure();
    T = Type::pose(A, B);
    return success();
  }
  if (K == "twist" || K == "accel") {
    T = Type::twist(Symbol(), Symbol(), Symbol(), Symbol());
    if (K == "accel")
      T.Kind = TypeKind::Accel;
    consume();
    if (failed(expect(Tok::Less, "'<'")))
      return failure();
    return parseMotionFrames(T);
  }
  if (K == "force" || K == "inertia") {
    // force<@P (in @C)?>, inertia<@A (at @P)? (in @C)?>: `in` defaults to
    // the point, `at` to the body.
    bool Force = K == "force";
    consume();
    Symbol A, P, C;
    if (failed(expect(Tok::Less, "'<'")) ||
        failed(parseSymbol(A, Force ? "a point frame '@name'"
                                    : "a body frame '@name'")))
      return failure();
    P = A;
    if (!Force && isKeyword("at")) {
      consume();
      if (failed(parseSymbol(P, "a frame '@name' after 'at'")))
        return failure();
    }
    C = P;
    if (isKeyword("in")) {
      consume();
      if (failed(parseSymbol(C, "a frame '@name' after 'in'")))
        return failure();
    }
    if (failed(expect(Tok::Greater, "'>'")))
      return failure();
    T = Force ? Type::force(P, C) : Type::inertia(A, P, C);
    return success();
  }
  if (K == "jac") {
    consume();
    uint32_t N;
    if (failed(expect(Tok::Less, "'<'")) || failed(Size(N)) ||
        failed(expect(Tok::Comma, "','")))
      return failure();
    T = Type::jac(N, Symbol(), Symbol(), Symbol(), Symbol());
    return parseMotionFrames(T);
  }
  Diags.error(L) << "unknown type '" << std::string(K) << "'";
  return failure();
}

LogicalResult Parser::parseJoint(Module &M) {
  Joint J;
  J.Loc = loc();
  consume(); // 'joint'
  if (failed(parseSymbol(J.Name, "a joint name '@name'")))
    return failure();
  if (isKeyword("free")) {
    // A floating base: no coordinate, axis, scale or limits.
    consume();
    J.Kind = JointKind::Free;
    if (failed(parseOptionalLoc(J.Loc)))
      return failure();
    M.Joints.push_back(J);
    return success();
  }
  if (isKeyword("revolute"))
    J.Kind = JointKind::Revolute;
  else if (isKeyword("prismatic"))
    J.Kind = JointKind::Prismatic;
  else
    return expected("'revolute', 'prismatic' or 'free'");
  consume();
  int64_t Coord;
  if (failed(expectKeyword("coord")) || failed(parseInteger(Coord)))
    return failure();
  if (Coord < 0 || Coord > 100000)
    return emitError("joint coordinate must be between 0 and 100000");
  J.Coord = uint32_t(Coord);
  if (isKeyword("scale")) {
    consume();
    if (failed(parseNumber(J.Scale)))
      return failure();
  }
  if (isKeyword("offset")) {
    consume();
    if (failed(parseNumber(J.Offset)))
      return failure();
  }
  if (failed(expectKeyword("axis")))
    return failure();
  Location AxisLoc = loc();
  std::vector<double> Axis;
  if (failed(parseNumberList(Axis)))
    return failure();
  if (Axis.size() != 3) {
    Diags.error(AxisLoc) << "joint axis needs 3 components, not "
                         << Axis.size();
    return failure();
  }
  for (int I = 0; I < 3; ++I)
    J.Axis[I] = Axis[I];
  if (isKeyword("limits")) {
    consume();
    Location LL = loc();
    std::vector<double> Lim;
    if (failed(parseNumberList(Lim)))
      return failure();
    if (Lim.size() != 2) {
      Diags.error(LL) << "joint limits need 2 values [lower, upper], not "
                      << Lim.size();
      return failure();
    }
    J.HasLimits = true;
    J.Lower = Lim[0];
    J.Upper = Lim[1];
  }
  for (auto [Key, Out] : {std::pair{"velocity", &J.MaxVelocity},
                          std::pair{"effort", &J.MaxEffort}}) {
    if (!isKeyword(Key))
      continue;
    consume();
    if (failed(parseNumber(*Out)))
      return failure();
  }
  if (failed(parseOptionalLoc(J.Loc)))
    return failure();
  M.Joints.push_back(J);
  return success();
}

LogicalResult Parser::parseFrame(Module &M) {
  Frame F;
  F.Loc = loc();
  consume(); // 'frame'
  if (failed(parseSymbol(F.Name, "a frame name '@name'")))
    return failure();
  Location Via;
  Symbol ViaJoint;
  if (Cur.Kind == Tok::Colon) {
    consume();
    Location PL = loc();
    Symbol Parent;
    if (failed(parseSymbol(Parent, "a parent frame '@name'")))
      return failure();
    for (size_t I = 0; I < M.Frames.size(); ++I)
      if (M.Frames[I].Name == Parent) {
        F.Parent = int(I);
        break;
      }
    if (F.Parent < 0) {
      Diags.error(PL) << "parent frame '@" << Syms.str(Parent)
                      << "' must be declared before frame '@"
                      << Syms.str(F.Name) << "'";
      return failure();
    }
    if (isKeyword("via")) {
      consume();
      Via = loc();
      if (failed(parseSymbol(ViaJoint, "a joint name '@name'")))
        return failure();
    }
  }
  if (failed(parseOptionalLoc(F.Loc)))
    return failure();
  if (ViaJoint)
    PendingVia.push_back({M.Frames.size(), ViaJoint, Via});
  M.Frames.push_back(F);
  return success();
}

LogicalResult Parser::parseOperand(Value *&V) {
  if (Cur.Kind != Tok::ValueName)
    return expected("a value '%name'");
  auto It = Values.find(std::string(Cur.Text));
  if (It == Values.end())
    return emitError("use of undefined value '%" + std::string(Cur.Text) + "'");
  V = It->second;
  consume();
  return success();
}

LogicalResult Parser::parseOp(Function &F) {
  Location L = loc();
  std::string ResultName;
  bool HasResult = false;
  if (Cur.Kind == Tok::ValueName) {
    ResultName = std::string(Cur.Text);
    HasResult = true;
    consume();
    if (failed(expect(Tok::Equal, "'='")))
      return failure();
  }
  if (Cur.Kind != Tok::Ident)
    return expected("an operation name");
  Location NameLoc = loc();
  auto Kind = lookupOpKind(Cur.Text);
  if (!Kind) {
    std::vector<std::string> All;
    for (unsigned I = 0; I < getNumOpKinds(); ++I)
      All.push_back(getOpInfo(OpKind(I)).Mnemonic);
    std::string Near = closestMatch(Cur.Text, All);
    std::string Msg = "unknown operation '" + std::string(Cur.Text) + "'";
    if (!Near.empty())
      Msg += "; did you mean '" + Near + "'?";
    return emitError(Msg);
  }
  auto O = std::make_unique<Op>(*Kind, HasResult ? L : NameLoc);
  bool Term = hasProp(*Kind, Terminator);
  if (Term && HasResult) {
    Diags.error(L) << "'" << O->getName() << "' does not produce a value";
    return failure();
  }
  if (!Term && !HasResult)
    return emitError(std::string("operation '") + O->getName() +
                     "' needs a result: '%name = " + O->getName() + " ...'");
  consume();

  const char *Sig = getOpInfo(*Kind).Signature;
  bool First = true;
  for (const char *P = Sig; *P; ++P) {
    if (*P == ',')
      continue;
    if (*P == 'V') {
      // Zero or more operands; `%x =` on the next line starts the next op.
      if (Cur.Kind != Tok::ValueName || peek().Kind == Tok::Equal)
        continue;
      while (true) {
        Value *V;
        if (failed(parseOperand(V)))
          return failure();
        O->Operands.push_back(V);
        if (Cur.Kind != Tok::Comma)
          break;
        consume();
      }
      First = false;
      continue;
    }
    if (!First && failed(expect(Tok::Comma, "','")))
      return failure();
    First = false;
    switch (*P) {
    case 'v': {
      Value *V;
      if (failed(parseOperand(V)))
        return failure();
      O->Operands.push_back(V);
      break;
    }
    case 's':
      if (failed(parseSymbol(O->Sym, "a symbol '@name'")))
        return failure();
      break;
    case 'i': {
      int64_t V;
      if (failed(parseInteger(V)))
        return failure();
      O->Ints.push_back(V);
      break;
    }
    case 'n':
      if (Cur.Kind == Tok::LBracket) {
        if (failed(parseNumberList(O->Nums)))
          return failure();
      } else {
        double V;
        if (failed(parseNumber(V)))
          return failure();
        O->Nums.push_back(V);
      }
      break;
    default:
      break;
    }
  }
  if (!Term) {
    if (failed(expect(Tok::Colon, "':' and the result type")) ||
        failed(parseType(O->Result.Ty)))
      return failure();
  }
  if (failed(parseOptionalLoc(O->Loc)))
    return failure();
  if (HasResult) {
    auto It = Values.find(ResultName);
    if (It != Values.end()) {
      auto D = Diags.error(L);
      D << "redefinition of value '%" << ResultName << "'";
      D.attachNote(ValueLocs[ResultName]) << "previous definition is here";
      return failure();
    }
    bool Numeric =
        ResultName.find_first_not_of("0123456789") == std::string::npos;
    if (!Numeric)
      O->Result.Name = Syms.intern(ResultName);
    Values[ResultName] = &O->Result;
    ValueLocs[ResultName] = L;
  }
  F.append(std::move(O));
  return success();
}

LogicalResult Parser::parseFunction(Module &M) {
  auto F = std::make_unique<Function>();
  F->Loc = loc();
  consume(); // 'func'
  if (failed(parseSymbol(F->Name, "a function name '@name'")) ||
      failed(expect(Tok::LParen, "'('")))
    return failure();
  Values.clear();
  ValueLocs.clear();
  if (Cur.Kind != Tok::RParen) {
    while (true) {
      if (Cur.Kind != Tok::ValueName)
        return expected("an argument '%name: type'");
      std::string Name(Cur.Text);
      Location AL = loc();
      consume();
      Type T;
      if (failed(expect(Tok::Colon, "':'")) || failed(parseType(T)))
        return failure();
      if (Values.count(Name)) {
        Diags.error(AL) << "redefinition of argument '%" << Name << "'";
        return failure();
      }
      Value *V = F->addArg(Syms.intern(Name), T);
      Values[Name] = V;
      ValueLocs[Name] = AL;
      if (Cur.Kind != Tok::Comma)
        break;
      consume();
    }
  }
  if (failed(expect(Tok::RParen, "',' or ')'")) ||
      failed(expect(Tok::Arrow, "'->'")) || failed(expect(Tok::LParen, "'('")))
    return failure();
  if (Cur.Kind != Tok::RParen) {
    while (true) {
      if (Cur.Kind != Tok::Ident)
        return expected("an output 'name: type'");
      FuncOutput Out;
      Out.Name = Syms.intern(Cur.Text);
      Out.Loc = loc();
      consume();
      if (failed(expect(Tok::Colon, "':'")) || failed(parseType(Out.Ty)))
        return failure();
      F->Outputs.push_back(Out);
      if (Cur.Kind != Tok::Comma)
        break;
      consume();
    }
  }
  if (failed(expect(Tok::RParen, "',' or ')'")) ||
      failed(parseOptionalLoc(F->Loc)) || failed(expect(Tok::LBrace, "'{'")))
    return failure();
  while (Cur.Kind != Tok::RBrace) {
    if (Cur.Kind == Tok::Eof)
      return expected("'}' at the end of function '@" + Syms.str(F->Name) +
                      "'");
    if (failed(parseOp(*F)))
      return failure();
  }
  consume();
  M.Functions.push_back(std::move(F));
  return success();
}

std::unique_ptr<Module> Parser::parse() {
  auto M = std::make_unique<Module>(Syms);
  if (Cur.Kind == Tok::Eof) {
    Diags.error(loc()) << "expected 'module', found end of input (empty file)";
    return nullptr;
  }
  M->Loc = loc();
  if (failed(expectKeyword("module")) ||
      failed(parseSymbol(M->Name, "a module name '@name'")) ||
      failed(parseOptionalLoc(M->Loc)) || failed(expect(Tok::LBrace, "'{'")))
    return nullptr;
  while (Cur.Kind != Tok::RBrace) {
    LogicalResult R = success();
    if (isKeyword("joint"))
      R = parseJoint(*M);
    else if (isKeyword("frame"))
      R = parseFrame(*M);
    else if (isKeyword("func"))
      R = parseFunction(*M);
    else if (Cur.Kind == Tok::Eof)
      R = expected("'}' at the end of the module");
    else
      R = expected("'joint', 'frame', 'func' or '}'");
    if (failed(R))
      return nullptr;
  }
  consume();
  if (Cur.Kind != Tok::Eof) {
    (void)expected("end of input after the module");
    return nullptr;
  }
  for (const FrameRef &R : PendingVia) {
    int J = -1;
    for (size_t I = 0; I < M->Joints.size() && J < 0; ++I)
      if (M->Joints[I].Name == R.Joint)
        J = int(I);
    if (J < 0) {
      Diags.error(R.Loc) << "unknown joint '@" << Syms.str(R.Joint) << "'";
      return nullptr;
    }
    M->Frames[R.Frame].Joint = J;
  }
  M->reindex();
  return M;
}

std::unique_ptr<Module> ilk::parseModule(SourceMgr &SM, DiagEngine &Diags,
                                         SymbolTable &Syms, uint32_t File,
                                         size_t Begin, size_t End) {
  return Parser(SM, Diags, Syms, File, Begin, End).parse();
}

std::unique_ptr<Module> ilk::parseModule(SourceMgr &SM, DiagEngine &Diags,
                                         SymbolTable &Syms, uint32_t File) {
  const std::string *T = SM.getText(File);
  return parseModule(SM, Diags, Syms, File, 0, T ? T->size() : 0);
}

std::vector<std::pair<size_t, size_t>>
ilk::splitInputChunks(const std::string &Text) {
  std::vector<std::pair<size_t, size_t>> Out;
  size_t Start = 0, LineStart = 0;
  while (LineStart <= Text.size()) {
    size_t Nl = Text.find('\n', LineStart);
    size_t LineEnd = Nl == std::string::npos ? Text.size() : Nl;
    std::string_view Line(Text.data() + LineStart, LineEnd - LineStart);
    while (!Line.empty() &&
           (Line.back() == ' ' || Line.back() == '\r' || Line.back() == '\t'))
      Line.remove_suffix(1);
    while (!Line.empty() && (Line.front() == ' ' || Line.front() == '\t'))
      Line.remove_prefix(1);
    if (Line == "// -----") {
      Out.push_back({Start, LineStart});
      Start = Nl == std::string::npos ? Text.size() : Nl + 1;
    }
    if (Nl == std::string::npos)
      break;
    LineStart = Nl + 1;
  }
  Out.push_back({Start, Text.size()});
  return Out;
}
