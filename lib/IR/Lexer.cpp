//===- Lexer.cpp - Tokens of the ILK text ---------------------------------===//
#include "Lexer.h"
#include "ilk/Support/Format.h"

#include <cstdio>

using namespace ilk;

static const std::string &bufferOf(SourceMgr &SM, uint32_t File) {
  static const std::string Empty;
  const std::string *T = SM.getText(File);
  return T ? *T : Empty;
}

Lexer::Lexer(SourceMgr &SM, DiagEngine &Diags, uint32_t File, size_t Begin,
             size_t End)
    : SM(SM), Diags(Diags), File(File), Buf(bufferOf(SM, File)), Pos(Begin),
      End(std::min(End, bufferOf(SM, File).size())) {}

Token Lexer::make(Tok K, size_t Start, size_t TextStart, size_t TextEnd) {
  Token T;
  T.Kind = K;
  T.Offset = Start;
  T.Text = std::string_view(Buf).substr(TextStart, TextEnd - TextStart);
  return T;
}

Token Lexer::error(size_t At, const std::string &Msg) {
  Diags.error(getLoc(At)) << Msg;
  Pos = End;
  Token T;
  T.Kind = Tok::Error;
  T.Offset = At;
  return T;
}

static std::string describeByte(unsigned char C) {
  char B[8];
  std::snprintf(B, sizeof(B), "0x%02X", C);
  return B;
}

Token Lexer::next() {
  while (Pos < End) {
    char C = Buf[Pos];
    if (C == ' ' || C == '\t' || C == '\n' || C == '\r') {
      ++Pos;
      continue;
    }
    if (C == '/' && Pos + 1 < End && Buf[Pos + 1] == '/') {
      // Comments may hold any valid UTF-8.
      while (Pos < End && Buf[Pos] != '\n') {
        unsigned L = validUtf8Length(Buf, Pos, End);
        if (L == 0)
          return error(Pos, "invalid UTF-8 byte " + describeByte(Buf[Pos]) +
                                " in comment");
        if (Buf[Pos] == '\0')
          return error(Pos, "NUL byte in comment");
        Pos += L;
      }
      continue;
    }
    break;
  }
  if (Pos >= End)
    return make(Tok::Eof, End, End, End);
  size_t Start = Pos;
  char C = Buf[Pos];
  auto Single = [&](Tok K) {
    ++Pos;
    return make(K, Start, Start, Pos);
  };
  switch (C) {
  case '{':
    return Single(Tok::LBrace);
  case '}':
    return Single(Tok::RBrace);
  case '(':
    return Single(Tok::LParen);
  case ')':
    return Single(Tok::RParen);
  case '[':
    return Single(Tok::LBracket);
  case ']':
    return Single(Tok::RBracket);
  case '<':
    return Single(Tok::Less);
  case '>':
    return Single(Tok::Greater);
  case ',':
    return Single(Tok::Comma);
  case ':':
    return Single(Tok::Colon);
  case '=':
    return Single(Tok::Equal);
  default:
    break;
  }
  if (C == '-' && Pos + 1 < End && Buf[Pos + 1] == '>') {
    Pos += 2;
    return make(Tok::Arrow, Start, Start, Pos);
  }
  if (C == '@' && Pos + 1 < End && Buf[Pos + 1] == '"') {
    // A quoted symbol: printable ASCII except '"' and '\\', on one line.
    size_t P = Pos + 2;
    while (P < End && Buf[P] != '"' && Buf[P] >= 0x20 && Buf[P] <= 0x7e &&
           Buf[P] != '\\')
      ++P;
    if (P >= End || Buf[P] != '"')
      return error(P < End ? P : Start,
                   "quoted symbol needs a closing '\"' on the same line (no "
                   "'\\' or control characters inside)");
    if (P == Pos + 2)
      return error(Start, "empty quoted symbol");
    Pos = P + 1;
    return make(Tok::SymName, Start, Start + 2, P);
  }
  if (C == '%' || C == '@') {
    // Symbols may also hold '-' and '.', as URDF link and joint names do.
    auto SymChar = [&](char X) {
      return isIdentifierChar(X) || (C == '@' && (X == '-' || X == '.'));
    };
    size_t P = Pos + 1;
    while (P < End && SymChar(Buf[P]))
      ++P;
    if (P == Pos + 1)
      return error(Start, std::string("expected a name after '") + C + "'");
    Pos = P;
    return make(C == '%' ? Tok::ValueName : Tok::SymName, Start, Start + 1, P);
  }
  if (isIdentifierStart(C)) {
    size_t P = Pos + 1;
    while (P < End && (isIdentifierChar(Buf[P]) || Buf[P] == '.'))
      ++P;
    Pos = P;
    return make(Tok::Ident, Start, Start, P);
  }
  auto IsDigit = [&](size_t P) {
    return P < End && Buf[P] >= '0' && Buf[P] <= '9';
  };
  bool StartsNumber =
      IsDigit(Pos) || (C == '.' && IsDigit(Pos + 1)) ||
      ((C == '-' || C == '+') &&
       (IsDigit(Pos + 1) ||
        (Pos + 1 < End && Buf[Pos + 1] == '.' && IsDigit(Pos + 2))));
  if (StartsNumber) {
    size_t P = Pos;
    if (Buf[P] == '-' || Buf[P] == '+')
      ++P;
    while (IsDigit(P))
      ++P;
    if (P < End && Buf[P] == '.') {
      ++P;
      while (IsDigit(P))
        ++P;
    }
    if (P < End && (Buf[P] == 'e' || Buf[P] == 'E')) {
      size_t Q = P + 1;
      if (Q < End && (Buf[Q] == '+' || Buf[Q] == '-'))
        ++Q;
      if (!IsDigit(Q))
        return error(P, "malformed exponent in number");
      P = Q;
      while (IsDigit(P))
        ++P;
    }
    if (P < End && (isIdentifierChar(Buf[P]) || Buf[P] == '.'))
      return error(P, "unexpected character after number");
    Pos = P;
    return make(Tok::Number, Start, Start, P);
  }
  if (C == '"') {
    size_t P = Pos + 1;
    while (P < End && Buf[P] != '"') {
      if (Buf[P] == '\n')
        return error(Start, "unterminated string");
      if (Buf[P] == '\\')
        ++P;
      unsigned L = P < End ? validUtf8Length(Buf, P, End) : 0;
      if (L == 0 || Buf[P] == '\0')
        return error(P, "invalid byte in string");
      P += L;
    }
    if (P >= End)
      return error(Start, "unterminated string");
    Pos = P + 1;
    return make(Tok::String, Start, Start + 1, P);
  }
  unsigned char U = C;
  if (U >= 0x80) {
    if (validUtf8Length(Buf, Pos, End) == 0)
      return error(Start, "invalid UTF-8 byte " + describeByte(U));
    return error(Start, "non-ASCII character outside a comment");
  }
  if (U < 0x20 || U == 0x7F)
    return error(Start, "unexpected control character " + describeByte(U));
  return error(Start, std::string("unexpected character '") + C + "'");
}
