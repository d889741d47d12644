//===- EmbeddedFiles.h - Files built into the compiler ----------*- C++ -*-===//
//
// The text files ILK writes into packages are embedded at build time
// (ilk_embed in lib/CodeGen/CMakeLists.txt, cmake/EmbedTemplates.cmake): the
// package templates, the C99 runtime and the Python runtime. One table per
// set, one way to read them.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_CODEGEN_EMBEDDEDFILES_H
#define ILK_CODEGEN_EMBEDDEDFILES_H

#include <vector>

namespace ilk {

struct EmbeddedFile {
  const char *Name; ///< relative to the set's root, e.g. "eigen/main.cpp"
  const char *Text;
};

enum class EmbeddedSet {
  Templates,     ///< lib/CodeGen/Templates (renderTemplate)
  C99Runtime,    ///< runtime/c99/ilk
  PythonRuntime, ///< runtime/python
  OctaveRuntime, ///< runtime/octave (the +ilk package)
};

/// The files of \p Set, in name order.
const std::vector<EmbeddedFile> &getEmbeddedFiles(EmbeddedSet Set);

/// The text of file \p Name of \p Set, or null.
const char *findEmbeddedFile(EmbeddedSet Set, const char *Name);

} // namespace ilk

#endif // ILK_CODEGEN_EMBEDDEDFILES_H
