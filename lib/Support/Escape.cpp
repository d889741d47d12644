//===- Escape.cpp - User text written into generated files ----------------===//
#include "ilk/Support/Escape.h"
#include "ilk/Support/Format.h"

#include <cstdio>

using namespace ilk;

static std::string hexByte(unsigned char C) {
  char Buf[8];
  std::snprintf(Buf, sizeof Buf, "\\x%02x", C);
  return Buf;
}

/// Appends \p S to \p Out keeping its valid UTF-8 sequences, bytes of
/// invalid UTF-8 as `\xNN`, and each ASCII byte as \p Ascii(C, Out) writes
/// it: the walk of the escapes below for text that may be UTF-8.
template <class Fn>
static void appendUtf8Escaped(std::string_view S, std::string &Out,
                              Fn &&Ascii) {
  const std::string Text(S);
  for (size_t I = 0; I < Text.size();) {
    unsigned char C = Text[I];
    if (C < 0x80) {
      Ascii(C, Out);
      ++I;
    } else if (unsigned Len = validUtf8Length(Text, I, Text.size())) {
      Out.append(Text, I, Len);
      I += Len;
    } else {
      Out += hexByte(C);
      ++I;
    }
  }
}

std::string ilk::cppStringLiteral(std::string_view S) {
  std::string Out = "\"";
  for (unsigned char C : S) {
    if (C == '\\' || C == '"' || C == '?') {
      Out += '\\';
      Out += char(C);
    } else if (C >= 0x20 && C < 0x7F) {
      Out += char(C);
    } else {
      // Octal, always three digits: a hex escape would swallow the digits
      // that follow it.
      char Buf[8];
      std::snprintf(Buf, sizeof Buf, "\\%03o", C);
      Out += Buf;
    }
  }
  return Out + "\"";
}

std::string ilk::pythonStringText(std::string_view S) {
  std::string Out;
  appendUtf8Escaped(S, Out, [](unsigned char C, std::string &O) {
    if (C == '\\' || C == '"') {
      O += '\\';
      O += char(C);
    } else if (C == '\n') {
      O += "\\n";
    } else if (C >= 0x20 && C < 0x7F) {
      O += char(C);
    } else {
      O += hexByte(C);
    }
  });
  return Out;
}

std::string ilk::jsonString(std::string_view S) {
  static const char Hex[] = "0123456789abcdef";
  const std::string Text(S);
  std::string Out = "\"";
  for (size_t I = 0; I < Text.size();) {
    const unsigned char C = Text[I];
    if (C >= 0x80) {
      if (unsigned Len = validUtf8Length(Text, I, Text.size())) {
        Out.append(Text, I, Len);
        I += Len;
        continue;
      }
    }
    if (C == '\\' || C == '"') {
      Out += '\\';
      Out += char(C);
    } else if (C >= 0x20 && C < 0x7F) {
      Out += char(C);
    } else {
      Out += "\\u00";
      Out += Hex[C >> 4];
      Out += Hex[C & 15];
    }
    ++I;
  }
  return Out + "\"";
}

std::string ilk::commentText(std::string_view S) {
  std::string Out;
  appendUtf8Escaped(S, Out, [](unsigned char C, std::string &O) {
    switch (C) {
    case '\n':
      O += "\\n";
      return;
    case '\r':
      O += "\\r";
      return;
    case '\t':
      O += "\\t";
      return;
    case '\\':
      O += "\\x5c";
      return;
    case '?':
      O += (!O.empty() && O.back() == '?') ? "\\?" : "?";
      return;
    default:
      if (C < 0x20 || C == 0x7F)
        O += hexByte(C);
      else
        O += char(C);
    }
  });
  return Out;
}

std::string ilk::matlabString(std::string_view S) {
  bool Plain = true;
  for (unsigned char C : S)
    Plain = Plain && C >= 0x20 && C < 0x7F;
  if (Plain) {
    std::string Out = "'";
    for (char C : S)
      Out += C == '\'' ? std::string("''") : std::string(1, C);
    return Out + "'";
  }
  std::string Out = "native2unicode(uint8([";
  for (size_t I = 0; I < S.size(); ++I)
    Out += (I ? " " : "") + std::to_string(unsigned((unsigned char)S[I]));
  return Out + "]), 'UTF-8')";
}

std::string ilk::yamlScalar(std::string_view S) {
  static const char *const Keywords[] = {"true", "false", "yes", "no", "on",
                                         "off",  "null",  "y",   "n",  "~"};
  bool Plain = !S.empty() && isIdentifierStart(S[0]);
  for (char C : S)
    Plain &= isIdentifierChar(C) || C == '-' || C == '.';
  if (Plain) {
    std::string Lower;
    for (char C : S)
      Lower += char(C >= 'A' && C <= 'Z' ? C - 'A' + 'a' : C);
    for (const char *K : Keywords)
      Plain &= Lower != K;
  }
  if (Plain)
    return std::string(S);
  std::string Out = "\"";
  appendUtf8Escaped(S, Out, [](unsigned char C, std::string &O) {
    if (C == '"' || C == '\\') {
      O += '\\';
      O += char(C);
    } else if (C == '\n') {
      O += "\\n";
    } else if (C == '\t') {
      O += "\\t";
    } else if (C < 0x20 || C == 0x7F) {
      O += hexByte(C);
    } else {
      O += char(C);
    }
  });
  return Out + "\"";
}

std::string ilk::xmlText(std::string_view S) {
  std::string Out;
  for (char C : S) {
    switch (C) {
    case '&':
      Out += "&amp;";
      break;
    case '<':
      Out += "&lt;";
      break;
    case '>':
      Out += "&gt;";
      break;
    case '"':
      Out += "&quot;";
      break;
    case '\'':
      Out += "&apos;";
      break;
    default:
      Out += C;
    }
  }
  return Out;
}

std::string ilk::cBlockCommentText(std::string_view S) {
  std::string T = commentText(S), Out;
  for (char C : T) {
    if (!Out.empty() && (C == '/' || C == '*') && Out.back() == '/')
      Out += ' ';
    else if (!Out.empty() && C == '/' && Out.back() == '*')
      Out += ' ';
    Out += C;
  }
  return Out;
}

std::string ilk::xmlCommentText(std::string_view S) {
  std::string Out;
  for (char C : S) {
    if (C == '-' && !Out.empty() && Out.back() == '-')
      Out += ' '; // "--" may not occur in a comment
    Out += C;
  }
  if (!Out.empty() && Out.back() == '-')
    Out += ' '; // nor may one end in '-' before "-->"
  return Out;
}

std::string ilk::dotString(std::string_view S) {
  std::string Out = "\"";
  for (char C : S) {
    if (C == '"' || C == '\\')
      Out += '\\';
    if (C == '\n') {
      Out += "\\n";
      continue;
    }
    Out += C;
  }
  return Out + "\"";
}
