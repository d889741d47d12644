//===- Escape.h - User text written into generated files --------*- C++ -*-===//
//
// Names and file names come from users and go into C++, CMake, YAML and XML
// files. Each language gets one helper, and every user string written into
// a generated file goes through the helper of its language, so that no
// name can end a comment, open a trigraph, break a string or inject code.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_ESCAPE_H
#define ILK_SUPPORT_ESCAPE_H

#include <string>
#include <string_view>

namespace ilk {

/// A C or C++ string literal, quotes included: `\`, `"` and `?` (no
/// trigraphs) are escaped, other bytes outside printable ASCII become
/// three-digit octal escapes.
std::string cppStringLiteral(std::string_view S);

/// Text for the inside of a Python string literal, `"..."` or a `"""`
/// docstring: `\\` and `"` escaped, control characters as escapes, valid
/// UTF-8 kept (Python source is UTF-8), other bytes as `\xNN`.
std::string pythonStringText(std::string_view S);

/// A JSON string, quotes included: `"` and `\` escaped, control characters
/// and invalid UTF-8 bytes as `\u00NN`, valid UTF-8 kept.
std::string jsonString(std::string_view S);

/// Text that may stand anywhere in a `//` or `#` comment line (C, C++, CMake,
/// YAML, shell): control characters are spelled as escapes (a newline would
/// end the comment), `\` as `\x5c` (a line ending in it continues in C), `??`
/// as `?\?` (no trigraphs), invalid UTF-8 as `\xNN`.
std::string commentText(std::string_view S);

/// Text that may stand anywhere in a C block comment: commentText, and
/// neither `*/` (it would end the comment) nor `/*` or `//` (MISRA C:2012
/// rule 3.1) survive: a space separates their characters.
std::string cBlockCommentText(std::string_view S);

/// A MATLAB/Octave character vector expression for \p S: `'...'` with `'`
/// doubled when \p S is printable ASCII, else its UTF-8 bytes decoded,
/// `native2unicode(uint8([...]), 'UTF-8')` (both languages read it alike).
std::string matlabString(std::string_view S);

/// A YAML scalar: \p S itself when it reads back as the same string (an
/// identifier-like word that is no YAML keyword), otherwise double-quoted
/// with escapes.
std::string yamlScalar(std::string_view S);

/// A Graphviz DOT string, quotes included.
std::string dotString(std::string_view S);

/// Text for XML attribute values and element content.
std::string xmlText(std::string_view S);
/// Text for an XML comment (which may not contain `--`).
std::string xmlCommentText(std::string_view S);

} // namespace ilk

#endif // ILK_SUPPORT_ESCAPE_H
