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
  std::string Out, Text(S);
  for (size_t I = 0; I < Text.size();) {
    unsigned char C = Text[I];
    if (C >= 0x80) {
      unsigned Len = validUtf8Length(Text, I, Text.size());
      if (Len) {
        Out.append(Text, I, Len);
        I += Len;
      } else {
        Out += hexByte(C);
        ++I;
      }
      continue;
    }
    ++I;
    if (C == '\\' || C == '"') {
      Out += '\\';
      Out += char(C);
    } else if (C == '\n') {
      Out += "\\n";
    } else if (C >= 0x20 && C < 0x7F) {
      Out += char(C);
    } else {
      Out += hexByte(C);
    }
  }
  return Out;
}

std::string ilk::commentText(std::string_view S) {
  std::string Out, Text(S);
  for (size_t I = 0; I < Text.size();) {
    unsigned char C = Text[I];
    if (C >= 0x80) {
      unsigned Len = validUtf8Length(Text, I, Text.size());
      if (Len) {
        Out.append(Text, I, Len);
        I += Len;
      } else {
        Out += hexByte(C);
        ++I;
      }
      continue;
    }
    ++I;
    switch (C) {
    case '\n':
      Out += "\\n";
      continue;
    case '\r':
      Out += "\\r";
      continue;
    case '\t':
      Out += "\\t";
      continue;
    case '\\':
      Out += "\\x5c";
      continue;
    case '?':
      Out += (!Out.empty() && Out.back() == '?') ? "\\?" : "?";
      continue;
    default:
      if (C < 0x20 || C == 0x7F)
        Out += hexByte(C);
      else
        Out += char(C);
    }
  }
  return Out;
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
  std::string Out = "\"", Text(S);
  for (size_t I = 0; I < Text.size();) {
    unsigned char C = Text[I];
    if (C >= 0x80) {
      unsigned Len = validUtf8Length(Text, I, Text.size());
      if (Len) {
        Out.append(Text, I, Len);
        I += Len;
        continue;
      }
    }
    ++I;
    if (C == '"' || C == '\\') {
      Out += '\\';
      Out += char(C);
    } else if (C == '\n') {
      Out += "\\n";
    } else if (C == '\t') {
      Out += "\\t";
    } else if (C < 0x20 || C >= 0x7F) {
      Out += hexByte(C); // a lone byte of invalid UTF-8 included
    } else {
      Out += char(C);
    }
  }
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
