//===- TextLexer.h - Tokens of KinDSL and the query language ----*- C++ -*-===//
//
// Both RobCoGen-style languages share their lexical structure: identifiers,
// unsigned numbers, single-character punctuation, `//` and `/* */` comments,
// and "quoted" names (for URDF names that are not identifiers).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_LIB_PARSE_TEXTLEXER_H
#define ILK_LIB_PARSE_TEXTLEXER_H

#include "ilk/Support/Diagnostics.h"

#include <string>
#include <string_view>

namespace ilk {

struct TextToken {
  enum Kind { Eof, Error, Ident, Number, Punct, String } K = Eof;
  std::string_view Text; ///< for String, the text between the quotes
  size_t Offset = 0;
  bool is(char C) const {
    return K == Punct && Text.size() == 1 && Text[0] == C;
  }
  bool isIdent(std::string_view S) const { return K == Ident && Text == S; }
};

class TextLexer {
public:
  /// Lexes bytes [Begin, End) of \p File.
  TextLexer(SourceMgr &SM, DiagEngine &Diags, uint32_t File, size_t Begin = 0,
            size_t End = std::string::npos);

  const TextToken &cur() const { return Cur; }
  void consume();
  /// The token after the current one.
  const TextToken &peek();
  Location loc() { return SM.getLocation(File, Cur.Offset); }
  Location locAt(size_t Offset) { return SM.getLocation(File, Offset); }
  uint32_t getFile() const { return File; }
  /// "'x'" or "end of input", for messages.
  std::string describe(const TextToken &T) const;

private:
  TextToken lex();
  TextToken error(size_t At, const std::string &Msg);

  SourceMgr &SM;
  DiagEngine &Diags;
  uint32_t File;
  const std::string &Buf;
  size_t Pos = 0, End = 0;
  TextToken Cur, Next;
  bool HasNext = false;
};

} // namespace ilk

#endif // ILK_LIB_PARSE_TEXTLEXER_H
