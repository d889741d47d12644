//===- ASN1.cpp - The ASN.1 subset of TASTE data views --------------------===//
//
// A lexer and recursive-descent parser for the ASN.1 of TASTE data views, and
// name resolution across the modules read. Lexical rules are X.680's with
// asn1c's reading of hyphen runs: a `--` comment ends at the end of the line
// or at the next `--`, and a run of three or more hyphens opens a comment as
// a whole (so `---- Section ----` is one, as asn1c reads it); `/* */`
// comments nest. The first syntax error of a file ends its parse. Nesting is
// bounded (MaxTypeNesting, MaxResolveDepth) so that no input overflows the
// stack, and resolution memoizes named types so that a type used twice in
// every level stays linear.
//
//===----------------------------------------------------------------------===//
#include "ilk/DConv/ASN1.h"

#include "ilk/Support/Format.h"
#include <filesystem>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <set>

using namespace ilk;
using namespace ilk::asn1;

//===----------------------------------------------------------------------===//
// Words
//===----------------------------------------------------------------------===//

static bool isReservedWord(std::string_view W) {
  // X.680 reserved words, and ANY of X.208.
  static const char *const Words[] = {"ABSENT",
                                      "ABSTRACT-SYNTAX",
                                      "ALL",
                                      "ANY",
                                      "APPLICATION",
                                      "AUTOMATIC",
                                      "BEGIN",
                                      "BIT",
                                      "BMPString",
                                      "BOOLEAN",
                                      "BY",
                                      "CHARACTER",
                                      "CHOICE",
                                      "CLASS",
                                      "COMPONENT",
                                      "COMPONENTS",
                                      "CONSTRAINED",
                                      "CONTAINING",
                                      "DATE",
                                      "DATE-TIME",
                                      "DEFAULT",
                                      "DEFINITIONS",
                                      "DURATION",
                                      "EMBEDDED",
                                      "ENCODED",
                                      "ENCODING-CONTROL",
                                      "END",
                                      "ENUMERATED",
                                      "EXCEPT",
                                      "EXPLICIT",
                                      "EXPORTS",
                                      "EXTENSIBILITY",
                                      "EXTERNAL",
                                      "FALSE",
                                      "FROM",
                                      "GeneralizedTime",
                                      "GeneralString",
                                      "GraphicString",
                                      "IA5String",
                                      "IDENTIFIER",
                                      "IMPLICIT",
                                      "IMPLIED",
                                      "IMPORTS",
                                      "INCLUDES",
                                      "INSTANCE",
                                      "INSTRUCTIONS",
                                      "INTEGER",
                                      "INTERSECTION",
                                      "ISO646String",
                                      "MAX",
                                      "MIN",
                                      "MINUS-INFINITY",
                                      "NOT-A-NUMBER",
                                      "NULL",
                                      "NumericString",
                                      "OBJECT",
                                      "ObjectDescriptor",
                                      "OCTET",
                                      "OF",
                                      "OID-IRI",
                                      "OPTIONAL",
                                      "PATTERN",
                                      "PDV",
                                      "PLUS-INFINITY",
                                      "PRESENT",
                                      "PrintableString",
                                      "PRIVATE",
                                      "REAL",
                                      "RELATIVE-OID",
                                      "RELATIVE-OID-IRI",
                                      "SEQUENCE",
                                      "SET",
                                      "SETTINGS",
                                      "SIZE",
                                      "STRING",
                                      "SYNTAX",
                                      "T61String",
                                      "TAGS",
                                      "TeletexString",
                                      "TIME",
                                      "TIME-OF-DAY",
                                      "TRUE",
                                      "TYPE-IDENTIFIER",
                                      "UNION",
                                      "UNIQUE",
                                      "UNIVERSAL",
                                      "UniversalString",
                                      "UTCTime",
                                      "UTF8String",
                                      "VideotexString",
                                      "VisibleString",
                                      "WITH"};
  for (const char *X : Words)
    if (W == X)
      return true;
  return false;
}

/// The name of a built-in type ILK does not read, as ASN.1 writes it, or
/// null when \p W starts no such type.
static const char *unsupportedTypeName(std::string_view W) {
  static const char *const Pairs[][2] = {
      {"BIT", "BIT STRING"},
      {"NULL", "NULL"},
      {"SET", "SET"},
      {"OBJECT", "OBJECT IDENTIFIER"},
      {"EMBEDDED", "EMBEDDED PDV"},
      {"CHARACTER", "CHARACTER STRING"},
      {"EXTERNAL", "EXTERNAL"},
      {"ANY", "ANY"},
      {"INSTANCE", "INSTANCE OF"},
      {"RELATIVE-OID", "RELATIVE-OID"},
      {"OID-IRI", "OID-IRI"},
      {"RELATIVE-OID-IRI", "RELATIVE-OID-IRI"},
      {"TIME", "TIME"},
      {"DATE", "DATE"},
      {"TIME-OF-DAY", "TIME-OF-DAY"},
      {"DATE-TIME", "DATE-TIME"},
      {"DURATION", "DURATION"},
      {"BMPString", "BMPString"},
      {"GeneralizedTime", "GeneralizedTime"},
      {"GeneralString", "GeneralString"},
      {"GraphicString", "GraphicString"},
      {"IA5String", "IA5String"},
      {"ISO646String", "ISO646String"},
      {"NumericString", "NumericString"},
      {"ObjectDescriptor", "ObjectDescriptor"},
      {"PrintableString", "PrintableString"},
      {"T61String", "T61String"},
      {"TeletexString", "TeletexString"},
      {"UniversalString", "UniversalString"},
      {"UTCTime", "UTCTime"},
      {"UTF8String", "UTF8String"},
      {"VideotexString", "VideotexString"},
      {"VisibleString", "VisibleString"},
      {"TYPE-IDENTIFIER", "TYPE-IDENTIFIER"},
      {"ABSTRACT-SYNTAX", "ABSTRACT-SYNTAX"}};
  for (const auto &P : Pairs)
    if (W == P[0])
      return P[1];
  return nullptr;
}

static const char *kindName(Type::Kind K) {
  switch (K) {
  case Type::Real:
    return "REAL";
  case Type::Integer:
    return "INTEGER";
  case Type::Boolean:
    return "BOOLEAN";
  case Type::Enumerated:
    return "ENUMERATED";
  case Type::Choice:
    return "CHOICE";
  case Type::Sequence:
    return "SEQUENCE";
  case Type::SequenceOf:
    return "SEQUENCE OF";
  case Type::OctetString:
    return "OCTET STRING";
  case Type::Reference:
    break;
  }
  return "reference";
}

/// "a REAL type", "an INTEGER type", for messages.
static std::string aKind(Type::Kind K) {
  std::string N = kindName(K);
  bool Vowel = N[0] == 'A' || N[0] == 'E' || N[0] == 'I' || N[0] == 'O';
  return (Vowel ? "an " : "a ") + N + " type";
}

static std::string didYouMean(const std::string &Name,
                              const std::vector<std::string> &Candidates) {
  std::string Near = closestMatch(Name, Candidates);
  return Near.empty() ? "" : "; did you mean '" + Near + "'?";
}

//===----------------------------------------------------------------------===//
// Lexer
//===----------------------------------------------------------------------===//

namespace {
struct Token {
  enum Kind { Eof, Error, Ident, Number, Punct } K = Eof;
  std::string_view Text;
  size_t Offset = 0;

  bool is(std::string_view P) const { return K == Punct && Text == P; }
  bool isWord(std::string_view W) const { return K == Ident && Text == W; }
  bool isUpper() const {
    return K == Ident && Text[0] >= 'A' && Text[0] <= 'Z';
  }
  bool isLower() const {
    return K == Ident && Text[0] >= 'a' && Text[0] <= 'z';
  }
  /// An upper-case name that is not a reserved word: a type or module
  /// reference.
  bool isTypeRef() const { return isUpper() && !isReservedWord(Text); }
};

static bool isLetter(char C) {
  return (C >= 'a' && C <= 'z') || (C >= 'A' && C <= 'Z');
}
static bool isDigit(char C) { return C >= '0' && C <= '9'; }
static bool isAlnum(char C) { return isLetter(C) || isDigit(C); }

class Lexer {
public:
  Lexer(SourceMgr &SM, DiagEngine &Diags, uint32_t File, const std::string &Buf)
      : SM(SM), Diags(Diags), File(File), Buf(Buf), End(Buf.size()) {}

  /// The token \p N places ahead of the current one. References stay valid
  /// until the token is consumed.
  const Token &peek(size_t N = 0) {
    while (Ahead.size() <= N)
      Ahead.push_back(lex());
    return Ahead[N];
  }
  const Token &cur() { return peek(0); }
  void consume() {
    peek(0);
    Ahead.pop_front();
  }
  Location loc(const Token &T) { return SM.getLocation(File, T.Offset); }
  bool hadError() const { return Failed; }

private:
  Token lex();
  Token error(size_t At, const std::string &Msg) {
    Diags.error(SM.getLocation(File, At)) << Msg;
    Failed = true;
    Pos = End;
    Token T;
    T.K = Token::Error;
    T.Offset = At;
    return T;
  }
  char at(size_t P) const { return P < End ? Buf[P] : '\0'; }

  SourceMgr &SM;
  DiagEngine &Diags;
  uint32_t File;
  const std::string &Buf;
  size_t Pos = 0, End;
  std::deque<Token> Ahead;
  bool Failed = false;
};
} // namespace

Token Lexer::lex() {
  while (Pos < End) {
    char C = Buf[Pos];
    if (C == ' ' || C == '\t' || C == '\n' || C == '\r' || C == '\f' ||
        C == '\v') {
      ++Pos;
      continue;
    }
    if (C == '-' && at(Pos + 1) == '-') {
      // The whole run of hyphens opens the comment; it ends at the line's
      // end or at the next "--".
      while (Pos < End && Buf[Pos] == '-')
        ++Pos;
      while (Pos < End && Buf[Pos] != '\n' && Buf[Pos] != '\r') {
        if (Buf[Pos] == '-' && at(Pos + 1) == '-') {
          Pos += 2;
          break;
        }
        ++Pos;
      }
      continue;
    }
    if (C == '/' && at(Pos + 1) == '*') {
      size_t Start = Pos;
      size_t Depth = 1;
      Pos += 2;
      while (Pos < End && Depth) {
        if (Buf[Pos] == '/' && at(Pos + 1) == '*') {
          ++Depth;
          Pos += 2;
        } else if (Buf[Pos] == '*' && at(Pos + 1) == '/') {
          --Depth;
          Pos += 2;
        } else {
          ++Pos;
        }
      }
      if (Depth)
        return error(Start, "unterminated '/*' comment");
      continue;
    }
    break;
  }
  Token T;
  T.Offset = Pos;
  if (Pos >= End)
    return T;
  size_t Start = Pos;
  char C = Buf[Pos];
  if (isLetter(C)) {
    // Letters, digits and single hyphens between them; "--" starts a
    // comment.
    ++Pos;
    for (;;) {
      if (isAlnum(at(Pos))) {
        ++Pos;
      } else if (at(Pos) == '-' && isAlnum(at(Pos + 1))) {
        Pos += 2;
      } else if (at(Pos) == '-' && at(Pos + 1) != '-') {
        return error(Pos, "an identifier cannot end with '-'");
      } else {
        break;
      }
    }
    T.K = Token::Ident;
  } else if (isDigit(C)) {
    while (isDigit(at(Pos)))
      ++Pos;
    // "1..3" is a range, not the number "1.".
    if (at(Pos) == '.' && at(Pos + 1) != '.') {
      ++Pos;
      while (isDigit(at(Pos)))
        ++Pos;
    }
    if (at(Pos) == 'e' || at(Pos) == 'E') {
      size_t Q = Pos + 1;
      if (at(Q) == '+' || at(Q) == '-')
        ++Q;
      if (isDigit(at(Q))) {
        Pos = Q;
        while (isDigit(at(Pos)))
          ++Pos;
      }
    }
    if (isAlnum(at(Pos)) || (at(Pos) == '.' && isDigit(at(Pos + 1))))
      return error(Pos,
                   std::string("unexpected '") + Buf[Pos] + "' after a number");
    T.K = Token::Number;
  } else if (Buf.compare(Pos, 3, "::=") == 0 ||
             Buf.compare(Pos, 3, "...") == 0) {
    Pos += 3;
    T.K = Token::Punct;
  } else if (Buf.compare(Pos, 2, "..") == 0) {
    Pos += 2;
    T.K = Token::Punct;
  } else if (std::string_view("{}()[],;:.|<>@!^&-=").find(C) !=
             std::string_view::npos) {
    ++Pos;
    T.K = Token::Punct;
  } else {
    unsigned char U = C;
    char B[8];
    std::snprintf(B, sizeof(B), "0x%02X", U);
    if (U >= 0x80)
      return error(Start, "non-ASCII character outside a comment");
    if (U < 0x20 || U == 0x7F)
      return error(Start, std::string("unexpected control character ") + B);
    return error(Start, std::string("unexpected character '") + C + "'");
  }
  T.Text = std::string_view(Buf).substr(Start, Pos - Start);
  return T;
}

//===----------------------------------------------------------------------===//
// Parser
//===----------------------------------------------------------------------===//

namespace {
class Parser {
public:
  Parser(SourceMgr &SM, DiagEngine &Diags, uint32_t File,
         const std::string &Buf)
      : Diags(Diags), Lex(SM, Diags, File, Buf) {}

  /// Reads every module of the file; false on a syntax error.
  bool run(std::vector<Module> &Out);
  /// Whether errors that did not stop the parse were reported.
  bool hadSemanticError() const { return SemaError; }

private:
  const Token &cur() { return Lex.cur(); }
  void consume() { Lex.consume(); }
  Location loc() { return Lex.loc(cur()); }

  bool failAt(const Token &T, const std::string &Msg) {
    // After a lexer error the token stream ends: that error says it all.
    if (!Lex.hadError())
      Diags.error(Lex.loc(T)) << Msg;
    return false;
  }
  bool fail(const std::string &Msg) { return failAt(cur(), Msg); }
  static std::string describe(const Token &T) {
    if (T.K == Token::Eof)
      return "end of input";
    if (T.K == Token::Error)
      return "an invalid character";
    return "'" + std::string(T.Text) + "'";
  }
  bool expected(const std::string &What) {
    return fail("expected " + What + ", found " + describe(cur()));
  }
  bool expect(std::string_view P) {
    if (!cur().is(P))
      return expected("'" + std::string(P) + "'");
    consume();
    return true;
  }
  bool expectWord(std::string_view W) {
    if (!cur().isWord(W))
      return expected("'" + std::string(W) + "'");
    consume();
    return true;
  }
  /// Reports a duplicate that does not stop the parse.
  void duplicate(Location At, const std::string &Msg, Location First) {
    auto E = Diags.error(At);
    E << Msg;
    E.attachNote(First) << "first defined here";
    SemaError = true;
  }

  bool parseModule(Module &M);
  bool parseExports(Module &M);
  bool parseImports(Module &M);
  bool parseAssignment(Module &M);
  bool parseParams(TypeAssignment &TA);
  std::shared_ptr<Type> parseType(unsigned Depth);
  bool parseEnumerated(Type &T);
  bool parseFields(Type &T, unsigned Depth);
  bool parseConstraint(Type &T);
  bool parseSize(Type &T);
  bool parseRange(std::optional<Bound> &Min, std::optional<Bound> &Max);
  bool parseBound(std::optional<Bound> &Out, bool AllowMinMax);
  bool parseNumber(double &V);
  bool skipBraces();
  void checkModule(Module &M);

  DiagEngine &Diags;
  Lexer Lex;
  bool SemaError = false;
};
} // namespace

bool Parser::run(std::vector<Module> &Out) {
  if (cur().K == Token::Eof || !cur().isTypeRef())
    return expected("a module definition ('Name DEFINITIONS ::= BEGIN ... "
                    "END')");
  while (cur().K != Token::Eof) {
    Module M;
    if (!parseModule(M))
      return false;
    checkModule(M);
    Out.push_back(std::move(M));
  }
  return true;
}

bool Parser::skipBraces() {
  Token Open = cur();
  if (!expect("{"))
    return false;
  size_t Depth = 1;
  while (Depth) {
    const Token &T = cur();
    if (T.K == Token::Eof || T.K == Token::Error)
      return failAt(Open, "unbalanced '{'");
    if (T.is("{"))
      ++Depth;
    else if (T.is("}"))
      --Depth;
    consume();
  }
  return true;
}

bool Parser::parseModule(Module &M) {
  if (!cur().isTypeRef())
    return expected("a module definition ('Name DEFINITIONS ::= BEGIN ... "
                    "END')");
  M.Name = std::string(cur().Text);
  M.Loc = loc();
  consume();
  if (cur().is("{") && !skipBraces()) // an object identifier
    return false;
  if (!expectWord("DEFINITIONS"))
    return false;
  if (cur().isWord("AUTOMATIC") || cur().isWord("IMPLICIT") ||
      cur().isWord("EXPLICIT")) {
    consume();
    if (!expectWord("TAGS"))
      return false;
  }
  if (cur().isWord("EXTENSIBILITY")) {
    consume();
    if (!expectWord("IMPLIED"))
      return false;
  }
  if (!expect("::=") || !expectWord("BEGIN"))
    return false;
  if (cur().isWord("EXPORTS") && !parseExports(M))
    return false;
  if (cur().isWord("IMPORTS") && !parseImports(M))
    return false;
  while (!cur().isWord("END"))
    if (!parseAssignment(M))
      return false;
  consume();
  return true;
}

bool Parser::parseExports(Module &M) {
  consume();
  if (cur().isWord("ALL")) {
    consume();
    return expect(";");
  }
  M.ExportsAll = false;
  if (cur().is(";")) {
    consume();
    return true;
  }
  for (;;) {
    if (cur().K != Token::Ident || isReservedWord(cur().Text))
      return expected("a name to export");
    M.Exports.emplace_back(std::string(cur().Text), loc());
    consume();
    if (cur().is("{")) { // a parameterized type: `T{}`
      consume();
      if (!expect("}"))
        return false;
    }
    if (cur().is(";")) {
      consume();
      return true;
    }
    if (!cur().is(","))
      return expected("',' or ';'");
    consume();
  }
}

bool Parser::parseImports(Module &M) {
  consume();
  if (cur().is(";")) {
    consume();
    return true;
  }
  for (;;) {
    Import Imp;
    for (;;) {
      if (cur().K != Token::Ident || isReservedWord(cur().Text))
        return expected("a name to import");
      Imp.Names.emplace_back(std::string(cur().Text), loc());
      consume();
      if (cur().is("{")) {
        consume();
        if (!expect("}"))
          return false;
      }
      if (!cur().is(","))
        break;
      consume();
    }
    if (!expectWord("FROM"))
      return false;
    if (!cur().isTypeRef())
      return expected("a module name");
    Imp.Module = std::string(cur().Text);
    Imp.Loc = loc();
    consume();
    if (cur().is("{") && !skipBraces())
      return false;
    M.Imports.push_back(std::move(Imp));
    if (cur().is(";")) {
      consume();
      return true;
    }
  }
}

bool Parser::parseAssignment(Module &M) {
  Token Name = cur();
  if (Name.isUpper()) {
    if (isReservedWord(Name.Text))
      return fail("'" + std::string(Name.Text) +
                  "' is a reserved word and cannot name a type");
    consume();
    TypeAssignment TA;
    TA.Name = std::string(Name.Text);
    TA.Loc = Lex.loc(Name);
    if (cur().is("{") && !parseParams(TA))
      return false;
    if (!expect("::="))
      return false;
    TA.Ty = parseType(1);
    if (!TA.Ty)
      return false;
    M.Types.push_back(std::move(TA));
    return true;
  }
  if (!Name.isLower())
    return expected("a type or value assignment or 'END'");
  consume();
  if (cur().is("::=") || cur().is("{"))
    return failAt(Name, "type names start with an upper-case letter: '" +
                            std::string(Name.Text) + "'");
  ValueAssignment V;
  V.Name = std::string(Name.Text);
  V.Loc = Lex.loc(Name);
  if (cur().isWord("INTEGER") || cur().isWord("REAL") ||
      cur().isWord("BOOLEAN")) {
    V.TypeName = std::string(cur().Text);
    consume();
  } else if (cur().isTypeRef()) {
    V.TypeName = std::string(cur().Text);
    consume();
    if (cur().is(".") && Lex.peek(1).isTypeRef()) {
      consume();
      V.TypeName += "." + std::string(cur().Text);
      consume();
    }
  } else {
    return expected("the type of value '" + V.Name + "'");
  }
  if (!expect("::="))
    return false;
  if (cur().is("-") || cur().K == Token::Number) {
    if (!parseNumber(V.Value))
      return false;
  } else if (cur().isWord("TRUE") || cur().isWord("FALSE")) {
    V.Numeric = false;
    V.Value = cur().isWord("TRUE");
    consume();
  } else if (cur().is("{")) {
    // A SEQUENCE or SEQUENCE OF value: read past it, bounds cannot use it.
    V.Numeric = false;
    if (!skipBraces())
      return false;
  } else {
    return expected("a number");
  }
  M.Values.push_back(std::move(V));
  return true;
}

bool Parser::parseParams(TypeAssignment &TA) {
  consume();
  for (;;) {
    Token Gov = cur();
    if (!Gov.isTypeRef() && !Gov.isWord("INTEGER") && !Gov.isWord("REAL") &&
        !Gov.isWord("BOOLEAN"))
      return expected("a value parameter ('Type: name')");
    consume();
    if (!cur().is(":"))
      return failAt(Gov, "type parameters are not supported (only value "
                         "parameters such as 'INTEGER: n')");
    consume();
    if (!cur().isLower())
      return expected("a parameter name");
    std::string N(cur().Text);
    for (size_t I = 0; I < TA.Params.size(); ++I)
      if (TA.Params[I].second == N)
        duplicate(loc(), "duplicate parameter '" + N + "'", TA.ParamLocs[I]);
    TA.Params.emplace_back(std::string(Gov.Text), N);
    TA.ParamLocs.push_back(Lex.loc(Gov));
    consume();
    if (cur().is("}")) {
      consume();
      return true;
    }
    if (!expect(","))
      return false;
  }
}

std::shared_ptr<Type> Parser::parseType(unsigned Depth) {
  if (Depth > MaxTypeNesting) {
    fail("type nested too deeply (more than " + std::to_string(MaxTypeNesting) +
         " levels)");
    return nullptr;
  }
  auto T = std::make_shared<Type>();
  Token Start = cur();
  T->Loc = loc();
  if (Start.is("[")) {
    fail("tags ('[...]') are not supported");
    return nullptr;
  }
  if (Start.K != Token::Ident) {
    expected("a type");
    return nullptr;
  }
  std::string_view W = Start.Text;
  if (W == "REAL" || W == "INTEGER" || W == "BOOLEAN") {
    consume();
    T->K = W == "REAL"      ? Type::Real
           : W == "INTEGER" ? Type::Integer
                            : Type::Boolean;
    if (T->K == Type::Integer && cur().is("{")) {
      fail("INTEGER with named numbers is not supported");
      return nullptr;
    }
  } else if (W == "ENUMERATED") {
    consume();
    T->K = Type::Enumerated;
    if (!parseEnumerated(*T))
      return nullptr;
  } else if (W == "SEQUENCE" || W == "CHOICE") {
    consume();
    T->K = W == "CHOICE" ? Type::Choice : Type::Sequence;
    if (T->K == Type::Choice || cur().is("{")) {
      if (!parseFields(*T, Depth))
        return nullptr;
    } else {
      T->K = Type::SequenceOf;
      if (cur().is("(")) {
        consume();
        if (!cur().isWord("SIZE")) {
          expected("'SIZE'");
          return nullptr;
        }
        if (!parseSize(*T) || !expect(")"))
          return nullptr;
      } else if (cur().isWord("SIZE") && !parseSize(*T)) {
        return nullptr;
      }
      if (!cur().isWord("OF")) {
        expected(T->SizeMin || T->SizeMax ? "'OF'"
                                          : "'{', '(', 'SIZE' or 'OF'");
        return nullptr;
      }
      consume();
      if (cur().isLower()) // an element name: `SEQUENCE OF item T`
        consume();
      T->Element = parseType(Depth + 1);
      if (!T->Element)
        return nullptr;
    }
  } else if (W == "OCTET") {
    consume();
    if (!expectWord("STRING"))
      return nullptr;
    T->K = Type::OctetString;
  } else if (const char *N = unsupportedTypeName(W)) {
    fail(std::string("ASN.1 type '") + N +
         "' is not supported (ILK reads REAL, INTEGER, BOOLEAN, ENUMERATED, "
         "SEQUENCE, SEQUENCE OF, CHOICE and OCTET STRING)");
    return nullptr;
  } else if (Start.isTypeRef()) {
    consume();
    T->K = Type::Reference;
    T->RefName = std::string(W);
    if (cur().is(".") && Lex.peek(1).isTypeRef()) {
      consume();
      T->RefModule = T->RefName;
      T->RefName = std::string(cur().Text);
      consume();
    }
    if (cur().is("{")) {
      consume();
      for (;;) {
        std::optional<Bound> A;
        if (!parseBound(A, false))
          return nullptr;
        T->Args.push_back(*A);
        if (cur().is("}")) {
          consume();
          break;
        }
        if (!expect(","))
          return nullptr;
      }
    }
  } else {
    expected("a type");
    return nullptr;
  }
  if (cur().is("(")) {
    if (!parseConstraint(*T))
      return nullptr;
    if (cur().is("(")) {
      fail("only one constraint per type is supported");
      return nullptr;
    }
  }
  return T;
}

bool Parser::parseEnumerated(Type &T) {
  if (!expect("{"))
    return false;
  std::vector<std::optional<long long>> Given;
  std::vector<Location> Locs;
  for (;;) {
    if (cur().is("..."))
      return fail("extension markers ('...') are not supported");
    if (!cur().isLower())
      return expected("an ENUMERATED item name");
    std::string N(cur().Text);
    Location L = loc();
    consume();
    for (size_t I = 0; I < T.Items.size(); ++I)
      if (T.Items[I].first == N)
        duplicate(L, "duplicate item '" + N + "' in ENUMERATED", Locs[I]);
    std::optional<long long> V;
    if (cur().is("(")) {
      consume();
      bool Neg = cur().is("-");
      if (Neg)
        consume();
      Token Num = cur();
      if (Num.K != Token::Number)
        return expected("an integer");
      std::string Text = (Neg ? "-" : "") + std::string(Num.Text);
      std::optional<int64_t> I = parseInt(Text);
      if (!I) {
        bool Digits = std::all_of(Num.Text.begin(), Num.Text.end(), isDigit);
        return failAt(Num, Digits
                               ? "ENUMERATED value " + Text + " is out of range"
                               : "ENUMERATED values must be integers, "
                                 "found '" +
                                     Text + "'");
      }
      consume();
      V = *I;
      if (!expect(")"))
        return false;
    }
    T.Items.emplace_back(N, V ? *V : 0);
    Given.push_back(V);
    Locs.push_back(L);
    if (cur().is("}")) {
      consume();
      break;
    }
    if (!expect(","))
      return false;
  }
  // X.680 19.3: items without a number take the smallest non-negative
  // values the numbered ones leave free, in order.
  std::set<long long> Used;
  for (size_t I = 0; I < Given.size(); ++I) {
    if (!Given[I])
      continue;
    if (!Used.insert(*Given[I]).second) {
      size_t First = 0;
      while (!(Given[First] && *Given[First] == *Given[I]))
        ++First;
      auto E = Diags.error(Locs[I]);
      E << "ENUMERATED value " << *Given[I] << " of '" << T.Items[I].first
        << "' is already used by '" << T.Items[First].first << "'";
      E.attachNote(Locs[First])
          << "'" << T.Items[First].first << "' is defined here";
      SemaError = true;
    }
  }
  long long Next = 0;
  for (size_t I = 0; I < Given.size(); ++I) {
    if (Given[I])
      continue;
    while (Used.count(Next))
      ++Next;
    T.Items[I].second = Next;
    Used.insert(Next);
  }
  if (cur().is("("))
    return fail("constraints on ENUMERATED types are not supported");
  return true;
}

bool Parser::parseFields(Type &T, unsigned Depth) {
  bool Seq = T.K == Type::Sequence;
  if (!expect("{"))
    return false;
  if (Seq && cur().is("}")) {
    consume();
  } else {
    for (;;) {
      if (cur().is("..."))
        return fail("extension markers ('...') are not supported");
      if (cur().isWord("COMPONENTS"))
        return fail("COMPONENTS OF is not supported");
      if (!cur().isLower())
        return expected(Seq ? "a field name" : "an alternative name");
      Field F;
      F.Name = std::string(cur().Text);
      F.Loc = loc();
      consume();
      F.Ty = parseType(Depth + 1);
      if (!F.Ty)
        return false;
      if (cur().isWord("OPTIONAL")) {
        if (!Seq)
          return fail("CHOICE alternatives cannot be OPTIONAL");
        F.Optional = true;
        consume();
      } else if (cur().isWord("DEFAULT")) {
        return fail("DEFAULT values are not supported");
      }
      for (const Field &G : T.Fields)
        if (G.Name == F.Name)
          duplicate(F.Loc,
                    std::string("duplicate ") +
                        (Seq ? "field '" : "alternative '") + F.Name + "'",
                    G.Loc);
      T.Fields.push_back(std::move(F));
      if (cur().is("}")) {
        consume();
        break;
      }
      if (!cur().is(","))
        return expected("',' or '}'");
      consume();
    }
  }
  if (cur().is("("))
    return fail(std::string("constraints on ") + kindName(T.K) +
                " types are not supported");
  return true;
}

bool Parser::parseSize(Type &T) {
  consume(); // SIZE
  if (!expect("("))
    return false;
  if (!parseRange(T.SizeMin, T.SizeMax))
    return false;
  return expect(")");
}

bool Parser::parseConstraint(Type &T) {
  Token Open = cur();
  consume();
  bool Size = cur().isWord("SIZE");
  if (Size ? !parseSize(T) : !parseRange(T.Min, T.Max))
    return false;
  if (!cur().is(")"))
    return expected(cur().is("|") || cur().is("^") || cur().is(",")
                        ? "')' (only a single range or SIZE is supported)"
                        : "')'");
  consume();
  switch (T.K) {
  case Type::Real:
  case Type::Integer:
  case Type::Boolean:
    if (Size)
      return failAt(Open, std::string("a SIZE constraint does not apply to ") +
                              kindName(T.K));
    break;
  case Type::OctetString:
  case Type::SequenceOf:
    if (!Size)
      return failAt(Open, std::string("a value range does not apply to ") +
                              kindName(T.K));
    break;
  case Type::Enumerated:
  case Type::Sequence:
  case Type::Choice:
    return failAt(Open, std::string("constraints on ") + kindName(T.K) +
                            " types are not supported");
  case Type::Reference:
    break; // checked against the referenced type
  }
  return true;
}

bool Parser::parseRange(std::optional<Bound> &Min, std::optional<Bound> &Max) {
  if (!parseBound(Min, true))
    return false;
  if (cur().is("<"))
    return fail("exclusive bounds ('<') are not supported");
  if (!cur().is("..")) {
    Max = Min;
    return true;
  }
  consume();
  if (cur().is("<"))
    return fail("exclusive bounds ('<') are not supported");
  return parseBound(Max, true);
}

bool Parser::parseBound(std::optional<Bound> &Out, bool AllowMinMax) {
  Out.reset();
  const Token &T = cur();
  if (AllowMinMax && (T.isWord("MIN") || T.isWord("MAX"))) {
    consume();
    return true;
  }
  Bound B;
  B.Loc = loc();
  if (T.is("-") || T.K == Token::Number) {
    double V;
    if (!parseNumber(V))
      return false;
    B.Number = V;
  } else if (T.isLower()) {
    B.ValueRef = std::string(T.Text);
    consume();
  } else {
    return expected(AllowMinMax ? "a number, MIN, MAX or a value name"
                                : "a number or a value name");
  }
  Out = B;
  return true;
}

bool Parser::parseNumber(double &V) {
  bool Neg = cur().is("-");
  if (Neg) {
    consume();
    if (cur().K != Token::Number)
      return expected("a number after '-'");
  }
  if (cur().K != Token::Number)
    return expected("a number");
  std::string_view Text = cur().Text;
  std::optional<double> D = parseDouble(Text);
  if (!D)
    return fail(isOutOfRangeNumber(Text)
                    ? "number '" + std::string(Text) +
                          "' is out of the range of a double"
                    : "invalid number '" + std::string(Text) + "'");
  consume();
  V = Neg ? -*D : *D;
  return true;
}

/// Duplicates inside one module, and what it exports or imports.
void Parser::checkModule(Module &M) {
  std::map<std::string, Location> Defined;
  auto Define = [&](const std::string &N, Location L) {
    auto [It, New] = Defined.emplace(N, L);
    if (!New)
      duplicate(L,
                "duplicate assignment '" + N + "' in module '" + M.Name + "'",
                It->second);
  };
  for (const TypeAssignment &TA : M.Types)
    Define(TA.Name, TA.Loc);
  for (const ValueAssignment &V : M.Values)
    Define(V.Name, V.Loc);
  std::map<std::string, std::pair<Location, std::string>> Imported;
  for (const Import &Imp : M.Imports)
    for (const auto &[N, L] : Imp.Names) {
      auto [It, New] = Imported.emplace(N, std::make_pair(L, Imp.Module));
      if (!New) {
        auto E = Diags.error(L);
        E << "duplicate import '" << N << "'";
        E.attachNote(It->second.first) << "first imported here";
        SemaError = true;
        continue;
      }
      auto D = Defined.find(N);
      if (D != Defined.end()) {
        auto E = Diags.error(D->second);
        E << "'" << N << "' is both defined and imported (from '" << Imp.Module
          << "')";
        E.attachNote(L) << "imported here";
        SemaError = true;
      }
    }
  for (const auto &[N, L] : M.Exports)
    if (!Defined.count(N) && !Imported.count(N)) {
      Diags.error(L) << "module '" << M.Name << "' exports '" << N
                     << "', which it neither defines nor imports";
      SemaError = true;
    }
}

//===----------------------------------------------------------------------===//
// Schema: reading and looking up
//===----------------------------------------------------------------------===//

LogicalResult Schema::parseFile(SourceMgr &SM, DiagEngine &Diags,
                                uint32_t File) {
  const std::string *Text = SM.getText(File);
  if (!Text) {
    Diags.error(Location()) << "cannot read '" << SM.getFileName(File) << "'";
    return failure();
  }
  Parser P(SM, Diags, File, *Text);
  std::vector<Module> New;
  if (!P.run(New))
    return failure();
  bool Bad = P.hadSemanticError();
  for (Module &M : New) {
    if (const Module *Old = findModule(M.Name)) {
      auto E = Diags.error(M.Loc);
      E << "duplicate module '" << M.Name << "'";
      E.attachNote(Old->Loc) << "first defined here";
      Bad = true;
      continue;
    }
    Modules.push_back(std::move(M));
  }
  return Bad ? failure() : success();
}

const Module *Schema::findModule(const std::string &Name) const {
  for (const Module &M : Modules)
    if (M.Name == Name)
      return &M;
  return nullptr;
}

static const TypeAssignment *ownType(const Module &M, const std::string &N) {
  for (const TypeAssignment &TA : M.Types)
    if (TA.Name == N)
      return &TA;
  return nullptr;
}

static const ValueAssignment *ownValue(const Module &M, const std::string &N) {
  for (const ValueAssignment &V : M.Values)
    if (V.Name == N)
      return &V;
  return nullptr;
}

/// The import of \p N into \p From, or null.
static const Import *importOf(const Module &From, const std::string &N) {
  for (const Import &Imp : From.Imports)
    for (const auto &Name : Imp.Names)
      if (Name.first == N)
        return &Imp;
  return nullptr;
}

const TypeAssignment *Schema::lookup(const Module &From,
                                     const std::string &Name,
                                     const Module **Where) const {
  const Module *M = &From;
  if (!ownType(From, Name)) {
    const Import *Imp = importOf(From, Name);
    M = Imp ? findModule(Imp->Module) : nullptr;
  }
  const TypeAssignment *TA = M ? ownType(*M, Name) : nullptr;
  if (TA && Where)
    *Where = M;
  return TA;
}

std::optional<double> Schema::lookupValue(const Module &From,
                                          const std::string &Name) const {
  const Module *M = &From;
  if (!ownValue(From, Name)) {
    const Import *Imp = importOf(From, Name);
    M = Imp ? findModule(Imp->Module) : nullptr;
  }
  const ValueAssignment *V = M ? ownValue(*M, Name) : nullptr;
  if (!V || !V->Numeric)
    return std::nullopt;
  return V->Value;
}

const TypeAssignment *Schema::findQualified(const std::string &Name,
                                            Location Use, DiagEngine &Diags,
                                            const Module **Where) const {
  size_t Dot = Name.find('.');
  if (Dot == std::string::npos) {
    std::vector<const Module *> In;
    std::vector<std::string> All;
    for (const Module &M : Modules) {
      if (ownType(M, Name))
        In.push_back(&M);
      for (const TypeAssignment &TA : M.Types)
        All.push_back(TA.Name);
    }
    if (In.size() == 1) {
      if (Where)
        *Where = In[0];
      return ownType(*In[0], Name);
    }
    if (In.empty()) {
      Diags.error(Use) << "unknown ASN.1 type '" << Name << "'"
                       << didYouMean(Name, All);
      return nullptr;
    }
    auto E = Diags.error(Use);
    E << "ASN.1 type '" << Name << "' is defined in several modules (";
    for (size_t I = 0; I < In.size(); ++I)
      E << (I ? ", " : "") << In[I]->Name;
    E << "): write 'Module." << Name << "'";
    return nullptr;
  }
  std::string Mod = Name.substr(0, Dot), T = Name.substr(Dot + 1);
  const Module *M = findModule(Mod);
  if (!M) {
    std::vector<std::string> Names;
    for (const Module &X : Modules)
      Names.push_back(X.Name);
    Diags.error(Use) << "unknown ASN.1 module '" << Mod << "'"
                     << didYouMean(Mod, Names);
    return nullptr;
  }
  const TypeAssignment *TA = ownType(*M, T);
  if (!TA) {
    std::vector<std::string> Names;
    for (const TypeAssignment &X : M->Types)
      Names.push_back(X.Name);
    Diags.error(Use) << "ASN.1 module '" << Mod << "' defines no type '" << T
                     << "'" << didYouMean(T, Names);
    return nullptr;
  }
  if (Where)
    *Where = M;
  return TA;
}

//===----------------------------------------------------------------------===//
// Resolution
//===----------------------------------------------------------------------===//

namespace {
/// What one resolve() or check() call has learnt: diagnostics already
/// given (each problem is reported once), named types resolved or failed.
struct ResolveState {
  explicit ResolveState(DiagEngine &Diags) : Diags(Diags) {}
  DiagEngine &Diags;
  std::set<std::string> Reported;
  std::map<std::string, std::shared_ptr<Type>> Done;
  std::set<std::string> Failed;
  std::vector<const TypeAssignment *> Stack; // named types being resolved
  unsigned Depth = 0;
};

/// An actual parameter: its number (none: a parameter check() leaves
/// symbolic) and where it is written, which is where the problems it causes
/// are reported.
struct Arg {
  std::optional<double> Number;
  Location Loc;
};
/// The value parameters of the instantiation being resolved.
using ParamMap = std::map<std::string, Arg>;

class Resolver {
public:
  Resolver(const Schema &S, ResolveState &St) : S(S), St(St) {}

  std::shared_ptr<Type> type(const Module &M, const Type &T, const ParamMap *P);
  std::shared_ptr<Type> named(const Module &Where, const TypeAssignment &TA,
                              const std::vector<Arg> &Args, Location Use);

  static std::string importKey(const Module &From, const std::string &N) {
    return "import\n" + From.Name + "\n" + N;
  }

private:
  std::shared_ptr<Type> reference(const Module &M, const Type &T,
                                  const ParamMap *P);
  std::shared_ptr<Type> constrain(const Module &M, const Type &Ref,
                                  std::shared_ptr<Type> R, const ParamMap *P);
  const TypeAssignment *findType(const Module &From, const Type &Ref,
                                 const Module *&Where);
  bool bound(const Module &M, const std::optional<Bound> &In,
             std::optional<Bound> &Out, const ParamMap *P);
  bool checkBounds(const Type &T);
  bool report(Location L, const std::string &Msg, std::string Key = "") {
    if (Key.empty())
      Key = std::to_string(L.File) + ":" + std::to_string(L.Line) + ":" +
            std::to_string(L.Col) + ":" + Msg;
    if (St.Reported.insert(Key).second)
      St.Diags.error(L) << Msg;
    return false;
  }
  /// The names \p From sees (its own and imported), for suggestions.
  std::vector<std::string> visible(const Module &From, bool Types) const {
    std::vector<std::string> Names;
    if (Types)
      for (const TypeAssignment &TA : From.Types)
        Names.push_back(TA.Name);
    else
      for (const ValueAssignment &V : From.Values)
        Names.push_back(V.Name);
    for (const Import &Imp : From.Imports)
      for (const auto &N : Imp.Names)
        if (N.first.empty() ? false : (N.first[0] <= 'Z') == Types)
          Names.push_back(N.first);
    return Names;
  }

  const Schema &S;
  ResolveState &St;
};

/// Decrements the resolution depth when a level is left.
struct DepthScope {
  explicit DepthScope(unsigned &D) : D(D) { ++D; }
  ~DepthScope() { --D; }
  unsigned &D;
};
} // namespace

const TypeAssignment *Resolver::findType(const Module &From, const Type &Ref,
                                         const Module *&Where) {
  const std::string &N = Ref.RefName;
  if (!Ref.RefModule.empty()) {
    const Module *M = S.findModule(Ref.RefModule);
    if (!M) {
      std::vector<std::string> Names;
      for (const Module &X : S.getModules())
        Names.push_back(X.Name);
      report(Ref.Loc, "unknown module '" + Ref.RefModule + "'" +
                          didYouMean(Ref.RefModule, Names));
      return nullptr;
    }
    const TypeAssignment *TA = ownType(*M, N);
    if (!TA) {
      report(Ref.Loc,
             "type '" + N + "' is not defined in module '" + M->Name + "'");
      return nullptr;
    }
    Where = M;
    return TA;
  }
  if (const TypeAssignment *TA = ownType(From, N)) {
    Where = &From;
    return TA;
  }
  if (const Import *Imp = importOf(From, N)) {
    const Module *M = S.findModule(Imp->Module);
    const TypeAssignment *TA = M ? ownType(*M, N) : nullptr;
    if (!TA) {
      report(Ref.Loc,
             M ? "type '" + N + "' is not defined in module '" + M->Name + "'"
               : "type '" + N + "' is imported from unknown module '" +
                     Imp->Module + "'",
             importKey(From, N));
      return nullptr;
    }
    Where = M;
    return TA;
  }
  report(Ref.Loc,
         "unknown type '" + N + "'" + didYouMean(N, visible(From, true)));
  return nullptr;
}

bool Resolver::bound(const Module &M, const std::optional<Bound> &In,
                     std::optional<Bound> &Out, const ParamMap *P) {
  Out = In;
  if (!In || In->Number)
    return true;
  const std::string &N = In->ValueRef;
  if (P) {
    auto It = P->find(N);
    if (It != P->end()) {
      Out->Number = It->second.Number;
      if (It->second.Loc.isKnown())
        Out->Loc = It->second.Loc;
      return true;
    }
  }
  const ValueAssignment *V = ownValue(M, N);
  if (!V) {
    if (const Import *Imp = importOf(M, N)) {
      const Module *From = S.findModule(Imp->Module);
      V = From ? ownValue(*From, N) : nullptr;
      if (!V)
        return report(In->Loc,
                      From ? "value '" + N + "' is not defined in module '" +
                                 From->Name + "'"
                           : "value '" + N +
                                 "' is imported from unknown module '" +
                                 Imp->Module + "'",
                      importKey(M, N));
    } else {
      std::vector<std::string> Names = visible(M, false);
      if (P)
        for (const auto &KV : *P)
          Names.push_back(KV.first);
      return report(In->Loc,
                    "unknown value '" + N + "'" + didYouMean(N, Names));
    }
  }
  if (!V->Numeric)
    return report(In->Loc, "value '" + N + "' is not a number");
  Out->Number = V->Value;
  return true;
}

bool Resolver::checkBounds(const Type &T) {
  bool Ok = true;
  auto Num = [](const std::optional<Bound> &B) {
    return B && B->Number ? B->Number : std::nullopt;
  };
  auto Pair = [&](const std::optional<Bound> &Lo,
                  const std::optional<Bound> &Hi) {
    return "(" + formatNumber(*Num(Lo)) + " .. " + formatNumber(*Num(Hi)) + ")";
  };
  if (T.K == Type::Integer)
    for (const std::optional<Bound> *B : {&T.Min, &T.Max})
      if (auto V = Num(*B); V && *V != std::floor(*V))
        Ok = report((*B)->Loc,
                    "INTEGER bound " + formatNumber(*V) + " is not an integer");
  if (Ok && Num(T.Min) && Num(T.Max) && *Num(T.Min) > *Num(T.Max))
    Ok = report(T.Min->Loc, "empty range " + Pair(T.Min, T.Max));
  if (T.K == Type::SequenceOf || T.K == Type::OctetString) {
    bool SizeOk = true;
    for (const std::optional<Bound> *B : {&T.SizeMin, &T.SizeMax})
      if (auto V = Num(*B); V && (*V < 0 || *V != std::floor(*V)))
        SizeOk = report((*B)->Loc,
                        "SIZE bound must be a non-negative integer, not " +
                            formatNumber(*V));
    if (SizeOk && Num(T.SizeMin) && Num(T.SizeMax) &&
        *Num(T.SizeMin) > *Num(T.SizeMax))
      SizeOk = report(T.SizeMin->Loc,
                      "empty SIZE range " + Pair(T.SizeMin, T.SizeMax));
    Ok = Ok && SizeOk;
  }
  return Ok;
}

std::shared_ptr<Type> Resolver::type(const Module &M, const Type &T,
                                     const ParamMap *P) {
  DepthScope Guard(St.Depth);
  if (St.Depth > MaxResolveDepth) {
    report(T.Loc,
           "type nesting too deep (more than " +
               std::to_string(MaxResolveDepth) +
               " levels, counting references)",
           "depth");
    return nullptr;
  }
  if (T.K == Type::Reference)
    return reference(M, T, P);
  auto N = std::make_shared<Type>();
  N->K = T.K;
  N->Loc = T.Loc;
  N->Items = T.Items;
  bool Ok = bound(M, T.Min, N->Min, P);
  Ok = bound(M, T.Max, N->Max, P) && Ok;
  Ok = bound(M, T.SizeMin, N->SizeMin, P) && Ok;
  Ok = bound(M, T.SizeMax, N->SizeMax, P) && Ok;
  // Every field, even after a failure, so that check() reports them all.
  for (const Field &F : T.Fields) {
    Field G = F;
    G.Ty = F.Ty ? type(M, *F.Ty, P) : nullptr;
    Ok = G.Ty && Ok;
    N->Fields.push_back(std::move(G));
  }
  if (T.K == Type::SequenceOf) {
    N->Element = T.Element ? type(M, *T.Element, P) : nullptr;
    Ok = N->Element && Ok;
  }
  if (!Ok || !checkBounds(*N))
    return nullptr;
  return N;
}

std::shared_ptr<Type> Resolver::reference(const Module &M, const Type &T,
                                          const ParamMap *P) {
  const Module *Where = nullptr;
  const TypeAssignment *TA = findType(M, T, Where);
  if (!TA)
    return nullptr;
  size_t NP = TA->Params.size(), NA = T.Args.size();
  if (NP != NA) {
    std::string Q = "'" + T.RefName + "'";
    if (!NP)
      report(T.Loc, "type " + Q + " has no parameters");
    else if (!NA)
      report(T.Loc, "parameterized type " + Q + " needs " + std::to_string(NP) +
                        (NP == 1 ? " argument" : " arguments"));
    else
      report(T.Loc, "type " + Q + " takes " + std::to_string(NP) +
                        (NP == 1 ? " argument" : " arguments") + ", not " +
                        std::to_string(NA));
    return nullptr;
  }
  std::vector<Arg> Args;
  for (const Bound &A : T.Args) {
    std::optional<Bound> V;
    if (!bound(M, A, V, P))
      return nullptr;
    Args.push_back({V->Number, V->Loc});
  }
  std::shared_ptr<Type> R = named(*Where, *TA, Args, T.Loc);
  if (R && (T.Min || T.Max || T.SizeMin || T.SizeMax))
    R = constrain(M, T, R, P);
  return R;
}

/// The constraint written on a reference, `T-UInt32 (0 .. 5)`, intersected
/// with the referenced type's.
std::shared_ptr<Type> Resolver::constrain(const Module &M, const Type &Ref,
                                          std::shared_ptr<Type> R,
                                          const ParamMap *P) {
  bool Size = Ref.SizeMin || Ref.SizeMax;
  bool Sizable = R->K == Type::SequenceOf || R->K == Type::OctetString;
  bool Ranged =
      R->K == Type::Integer || R->K == Type::Real || R->K == Type::Boolean;
  if (Size ? !Sizable : !Ranged) {
    report(Ref.Loc, std::string(Size ? "a SIZE constraint" : "a value range") +
                        " does not apply to '" + Ref.RefName + "', " +
                        aKind(R->K));
    return nullptr;
  }
  auto N = std::make_shared<Type>(*R);
  auto Meet = [&](const std::optional<Bound> &Own, std::optional<Bound> &Dst,
                  bool Lower) {
    std::optional<Bound> B;
    if (!bound(M, Own, B, P))
      return false;
    if (!B)
      return true;
    if (!Dst || !Dst->Number || !B->Number ||
        (Lower ? *B->Number > *Dst->Number : *B->Number < *Dst->Number))
      Dst = B;
    return true;
  };
  bool Ok = Size ? Meet(Ref.SizeMin, N->SizeMin, true) &&
                       Meet(Ref.SizeMax, N->SizeMax, false)
                 : Meet(Ref.Min, N->Min, true) && Meet(Ref.Max, N->Max, false);
  if (!Ok || !checkBounds(*N))
    return nullptr;
  return N;
}

std::shared_ptr<Type> Resolver::named(const Module &Where,
                                      const TypeAssignment &TA,
                                      const std::vector<Arg> &Args,
                                      Location Use) {
  std::string Key = Where.Name + "\n" + TA.Name;
  for (const Arg &A : Args)
    Key += "\n" + (A.Number ? formatDouble(*A.Number) : std::string("?"));
  if (St.Failed.count(Key))
    return nullptr;
  auto Known = St.Done.find(Key);
  if (Known != St.Done.end())
    return Known->second;
  // Through the same assignment again: a type that contains itself, which
  // has no finite layout (asn1scc rejects it too).
  for (size_t I = 0; I < St.Stack.size(); ++I) {
    if (St.Stack[I] != &TA)
      continue;
    std::string Path;
    std::vector<std::string> Members;
    for (size_t J = I; J < St.Stack.size(); ++J) {
      Path += St.Stack[J]->Name + " -> ";
      Members.push_back(St.Stack[J]->Name);
    }
    std::sort(Members.begin(), Members.end());
    std::string CycleKey = "cycle";
    for (const std::string &X : Members)
      CycleKey += "\n" + X;
    report(Use, "cyclic type reference: " + Path + TA.Name, CycleKey);
    return nullptr;
  }
  ParamMap PM;
  for (size_t I = 0; I < TA.Params.size() && I < Args.size(); ++I)
    PM[TA.Params[I].second] = Args[I];
  St.Stack.push_back(&TA);
  std::shared_ptr<Type> R =
      TA.Ty ? type(Where, *TA.Ty, TA.Params.empty() ? nullptr : &PM) : nullptr;
  St.Stack.pop_back();
  if (!R) {
    St.Failed.insert(Key);
    return nullptr;
  }
  if (TA.Params.empty()) {
    // The outermost name wins: `D ::= T-UInt32` resolves to an INTEGER
    // named D.
    R = std::make_shared<Type>(*R);
    R->AssignedName = TA.Name;
    R->AssignedModule = Where.Name;
  }
  St.Done[Key] = R;
  return R;
}

std::shared_ptr<const Type> Schema::resolve(const Module &From, const Type &T,
                                            DiagEngine &Diags) const {
  ResolveState St(Diags);
  return Resolver(*this, St).type(From, T, nullptr);
}

std::shared_ptr<const Type> Schema::resolveAssignment(const Module &M,
                                                      const TypeAssignment &TA,
                                                      DiagEngine &Diags) const {
  if (!TA.Params.empty()) {
    Diags.error(TA.Loc) << "parameterized type '" << TA.Name
                        << "' cannot be resolved without arguments";
    return nullptr;
  }
  ResolveState St(Diags);
  return Resolver(*this, St).named(M, TA, {}, TA.Loc);
}

LogicalResult Schema::check(DiagEngine &Diags) const {
  unsigned Before = Diags.getNumErrors();
  ResolveState St(Diags);
  Resolver R(*this, St);
  // Imports first: a name whose import is wrong is then not reported again
  // where it is used.
  for (const Module &M : Modules)
    for (const Import &Imp : M.Imports) {
      const Module *From = findModule(Imp.Module);
      if (!From) {
        std::vector<std::string> Names;
        for (const Module &X : Modules)
          Names.push_back(X.Name);
        Diags.error(Imp.Loc) << "unknown module '" << Imp.Module
                             << "' in IMPORTS" << didYouMean(Imp.Module, Names);
        for (const auto &N : Imp.Names)
          St.Reported.insert(Resolver::importKey(M, N.first));
        continue;
      }
      for (const auto &Name : Imp.Names) {
        const std::string &N = Name.first;
        Location L = Name.second;
        if (!ownType(*From, N) && !ownValue(*From, N)) {
          Diags.error(L) << "'" << N << "' is not defined in module '"
                         << From->Name << "'";
          St.Reported.insert(Resolver::importKey(M, N));
          continue;
        }
        if (!From->ExportsAll &&
            std::none_of(From->Exports.begin(), From->Exports.end(),
                         [&](const auto &E) { return E.first == N; }))
          Diags.error(L) << "'" << N << "' is not exported by module '"
                         << From->Name << "'";
      }
    }
  for (const Module &M : Modules)
    for (const TypeAssignment &TA : M.Types) {
      if (TA.Params.empty()) {
        R.named(M, TA, {}, TA.Loc);
        continue;
      }
      // A parameterized type is checked with symbolic parameters, and its
      // parameters' types must exist.
      for (size_t I = 0; I < TA.Params.size(); ++I) {
        const std::string &G = TA.Params[I].first;
        if (G == "INTEGER" || G == "REAL" || G == "BOOLEAN")
          continue;
        Type Ref;
        Ref.RefName = G;
        Ref.Loc = I < TA.ParamLocs.size() ? TA.ParamLocs[I] : TA.Loc;
        R.type(M, Ref, nullptr);
      }
      R.named(M, TA, std::vector<Arg>(TA.Params.size()), TA.Loc);
    }
  // Numeric values must fit their types; TRUE, FALSE and {...} are not
  // checked.
  for (const Module &M : Modules)
    for (const ValueAssignment &V : M.Values) {
      if (!V.Numeric)
        continue;
      const std::string &TN = V.TypeName;
      Type::Kind K;
      std::shared_ptr<Type> T;
      if (TN == "INTEGER" || TN == "REAL" || TN == "BOOLEAN") {
        K = TN == "INTEGER" ? Type::Integer
            : TN == "REAL"  ? Type::Real
                            : Type::Boolean;
      } else {
        Type Ref;
        size_t Dot = TN.find('.');
        Ref.RefName = Dot == std::string::npos ? TN : TN.substr(Dot + 1);
        if (Dot != std::string::npos)
          Ref.RefModule = TN.substr(0, Dot);
        Ref.Loc = V.Loc;
        T = R.type(M, Ref, nullptr);
        if (!T)
          continue;
        K = T->K;
      }
      if (K != Type::Integer && K != Type::Real) {
        Diags.error(V.Loc) << "value '" << V.Name << "' is a number but its "
                           << "type '" << TN << "' is " << aKind(K);
        continue;
      }
      if (K == Type::Integer && V.Value != std::floor(V.Value)) {
        Diags.error(V.Loc) << "value '" << V.Name << "' of type '" << TN
                           << "' is not an integer: " << V.Value;
        continue;
      }
      auto Num = [](const std::optional<Bound> &B) {
        return B && B->Number ? B->Number : std::nullopt;
      };
      if (T && ((Num(T->Min) && V.Value < *Num(T->Min)) ||
                (Num(T->Max) && V.Value > *Num(T->Max)))) {
        auto E = Diags.error(V.Loc);
        E << "value '" << V.Name << "' (" << V.Value
          << ") is outside the range of '" << TN << "' (";
        if (Num(T->Min))
          E << *Num(T->Min);
        else
          E << "MIN";
        E << " .. ";
        if (Num(T->Max))
          E << *Num(T->Max);
        else
          E << "MAX";
        E << ")";
      }
    }
  return Diags.getNumErrors() > Before ? failure() : success();
}

//===----------------------------------------------------------------------===//
// Summary
//===----------------------------------------------------------------------===//

static std::string summaryKind(const Type &T) {
  if (T.K != Type::Reference)
    return kindName(T.K);
  return T.RefModule.empty() ? T.RefName : T.RefModule + "." + T.RefName;
}

std::string asn1::printSchemaSummary(const Schema &S) {
  std::string Out;
  for (const Module &M : S.getModules())
    for (const TypeAssignment &TA : M.Types) {
      if (!TA.Ty)
        continue;
      Out += M.Name + "." + TA.Name + " ::= " + summaryKind(*TA.Ty) + "\n";
      if (TA.Ty->K != Type::Sequence && TA.Ty->K != Type::Choice)
        continue;
      for (const Field &F : TA.Ty->Fields) {
        if (!F.Ty)
          continue;
        Out += "  " + F.Name + " " + summaryKind(*F.Ty);
        if (F.Ty->K == Type::SequenceOf && F.Ty->Element)
          Out += " " + summaryKind(*F.Ty->Element);
        Out += "\n";
      }
    }
  return Out;
}

bool asn1::collectASN1Files(const std::vector<std::string> &Paths,
                            std::vector<std::string> &Out, std::string &Error,
                            const std::string &Skip) {
  for (const std::string &F : Paths) {
    std::error_code EC;
    if (F == "-" || !std::filesystem::is_directory(F, EC)) {
      Out.push_back(F);
      continue;
    }
    std::vector<std::string> In;
    for (const auto &E : std::filesystem::directory_iterator(F, EC))
      if (E.path().extension() == ".asn" &&
          (Skip.empty() || E.path().filename() != Skip))
        In.push_back(E.path().string());
    if (EC) {
      Error = "cannot read directory '" + F + "': " + EC.message();
      return false;
    }
    if (In.empty()) {
      Error = "no .asn file in directory '" + F + "'";
      return false;
    }
    std::sort(In.begin(), In.end());
    Out.insert(Out.end(), In.begin(), In.end());
  }
  return true;
}
