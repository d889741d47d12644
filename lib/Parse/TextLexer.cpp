//===- TextLexer.cpp - Tokens of KinDSL and the query language ------------===//
#include "TextLexer.h"
#include "ilk/Support/Format.h"

#include <algorithm>
#include <cstdio>

using namespace ilk;

static const std::string &textOf(SourceMgr &SM, uint32_t File) {
  static const std::string Empty;
  const std::string *T = SM.getText(File);
  return T ? *T : Empty;
}

TextLexer::TextLexer(SourceMgr &SM, DiagEngine &Diags, uint32_t File,
                     size_t Begin, size_t End)
    : SM(SM), Diags(Diags), File(File), Buf(textOf(SM, File)),
      Pos(std::min(Begin, Buf.size())), End(std::min(End, Buf.size())) {
  Cur = lex();
}

void TextLexer::consume() {
  if (HasNext) {
    Cur = Next;
    HasNext = false;
    return;
  }
  Cur = lex();
}

const TextToken &TextLexer::peek() {
  if (!HasNext) {
    Next = lex();
    HasNext = true;
  }
  return Next;
}

std::string TextLexer::describe(const TextToken &T) const {
  if (T.K == TextToken::Eof)
    return "end of input";
  if (T.K == TextToken::Error)
    return "an invalid character";
  if (T.K == TextToken::String)
    return "'\"" + std::string(T.Text) + "\"'";
  return "'" + std::string(T.Text) + "'";
}

TextToken TextLexer::error(size_t At, const std::string &Msg) {
  Diags.error(SM.getLocation(File, At)) << Msg;
  Pos = End;
  TextToken T;
  T.K = TextToken::Error;
  T.Offset = At;
  return T;
}

TextToken TextLexer::lex() {
  while (Pos < End) {
    char C = Buf[Pos];
    if (C == ' ' || C == '\t' || C == '\n' || C == '\r' || C == '\f') {
      ++Pos;
      continue;
    }
    if (C == '/' && Pos + 1 < End &&
        (Buf[Pos + 1] == '/' || Buf[Pos + 1] == '*')) {
      bool Block = Buf[Pos + 1] == '*';
      size_t Start = Pos;
      Pos += 2;
      while (Pos < End) {
        if (!Block && Buf[Pos] == '\n')
          break;
        if (Block && Buf[Pos] == '*' && Pos + 1 < End && Buf[Pos + 1] == '/') {
          Pos += 2;
          Block = false;
          break;
        }
        unsigned L = validUtf8Length(Buf, Pos, End);
        if (L == 0 || Buf[Pos] == '\0')
          return error(Pos, "invalid byte in comment (files are UTF-8)");
        Pos += L;
      }
      if (Block)
        return error(Start, "unterminated '/*' comment");
      continue;
    }
    break;
  }
  TextToken T;
  T.Offset = Pos;
  if (Pos >= End) {
    T.K = TextToken::Eof;
    return T;
  }
  size_t Start = Pos;
  char C = Buf[Pos];
  auto IsDigit = [&](size_t P) {
    return P < End && Buf[P] >= '0' && Buf[P] <= '9';
  };
  if (isIdentifierStart(C)) {
    while (Pos < End && isIdentifierChar(Buf[Pos]))
      ++Pos;
    T.K = TextToken::Ident;
  } else if (IsDigit(Pos) || (C == '.' && IsDigit(Pos + 1))) {
    while (IsDigit(Pos))
      ++Pos;
    if (Pos < End && Buf[Pos] == '.') {
      ++Pos;
      while (IsDigit(Pos))
        ++Pos;
    }
    if (Pos < End && (Buf[Pos] == 'e' || Buf[Pos] == 'E')) {
      size_t Q = Pos + 1;
      if (Q < End && (Buf[Q] == '+' || Buf[Q] == '-'))
        ++Q;
      if (IsDigit(Q)) {
        Pos = Q;
        while (IsDigit(Pos))
          ++Pos;
      }
    }
    if (Pos < End && isIdentifierChar(Buf[Pos]))
      return error(Pos, "unexpected character after number");
    T.K = TextToken::Number;
  } else if (C == '"') {
    // Printable ASCII except '"' and '\\', on one line.
    size_t P = Pos + 1;
    while (P < End && Buf[P] != '"' && Buf[P] >= 0x20 && Buf[P] <= 0x7e &&
           Buf[P] != '\\')
      ++P;
    if (P >= End || Buf[P] != '"')
      return error(Start, "quoted name needs a closing '\"' on the same line "
                          "(no '\\' or control characters inside)");
    if (P == Pos + 1)
      return error(Start, "empty quoted name");
    T.K = TextToken::String;
    T.Text = std::string_view(Buf).substr(Pos + 1, P - Pos - 1);
    T.Offset = Start;
    Pos = P + 1;
    return T;
  } else if (std::string_view("{}()[]<>,:=*/+-;").find(C) !=
             std::string_view::npos) {
    ++Pos;
    T.K = TextToken::Punct;
  } else {
    unsigned char U = C;
    char B[8];
    std::snprintf(B, sizeof(B), "0x%02X", U);
    if (U >= 0x80)
      return error(Start, validUtf8Length(Buf, Pos, End)
                              ? "non-ASCII character outside a comment"
                              : std::string("invalid UTF-8 byte ") + B);
    if (U < 0x20 || U == 0x7F)
      return error(Start, std::string("unexpected control character ") + B);
    return error(Start, std::string("unexpected character '") + C + "'");
  }
  T.Text = std::string_view(Buf).substr(Start, Pos - Start);
  return T;
}
