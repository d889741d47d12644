//===- Lexer.h - Tokens of the ILK text -------------------------*- C++ -*-===//
#ifndef ILK_LIB_IR_LEXER_H
#define ILK_LIB_IR_LEXER_H

#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/Format.h"

#include <string>
#include <string_view>

namespace ilk {

enum class Tok {
  Eof,
  Error,
  Ident,     ///< keyword, mnemonic or output name
  ValueName, ///< %name
  SymName,   ///< @name
  Number,
  String,
  LBrace,
  RBrace,
  LParen,
  RParen,
  LBracket,
  RBracket,
  Less,
  Greater,
  Comma,
  Colon,
  Equal,
  Arrow,
};

struct Token {
  Tok Kind = Tok::Eof;
  std::string_view Text; ///< for names, without the sigil
  size_t Offset = 0;
};

/// Splits [Begin, End) of a buffer into tokens. Errors (bad bytes, an
/// unterminated string) are reported through \p Diags and produce Tok::Error.
class Lexer {
public:
  Lexer(SourceMgr &SM, DiagEngine &Diags, uint32_t File, size_t Begin,
        size_t End);
  Token next();
  Location getLoc(size_t Offset) { return SM.getLocation(File, Offset); }
  uint32_t getFile() const { return File; }

private:
  Token make(Tok K, size_t Start, size_t TextStart, size_t TextEnd);
  Token error(size_t At, const std::string &Msg);
  bool skipComment(size_t &P);

  SourceMgr &SM;
  DiagEngine &Diags;
  uint32_t File;
  const std::string &Buf;
  size_t Pos, End;
};

} // namespace ilk

#endif // ILK_LIB_IR_LEXER_H
