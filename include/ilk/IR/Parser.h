//===- Parser.h - Reading the textual form of ILK ---------------*- C++ -*-===//
//
// A recursive-descent parser for the grammar in docs/LangRef.md. It reports
// the first syntax error with its location and returns null; structural and
// semantic checks are left to the verifier.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_IR_PARSER_H
#define ILK_IR_PARSER_H

#include "ilk/IR/IR.h"
#include "ilk/Support/Diagnostics.h"

#include <memory>
#include <utility>
#include <vector>

namespace ilk {

/// Parses the module in bytes [Begin, End) of file \p File (already added to
/// the SourceMgr). Returns null after reporting an error.
std::unique_ptr<Module> parseModule(SourceMgr &SM, DiagEngine &Diags,
                                    SymbolTable &Syms, uint32_t File,
                                    size_t Begin, size_t End);
/// Parses a whole file.
std::unique_ptr<Module> parseModule(SourceMgr &SM, DiagEngine &Diags,
                                    SymbolTable &Syms, uint32_t File);

/// Byte ranges of the chunks of \p Text separated by lines `// -----`
/// (--split-input-file).
std::vector<std::pair<size_t, size_t>>
splitInputChunks(const std::string &Text);

} // namespace ilk

#endif // ILK_IR_PARSER_H
