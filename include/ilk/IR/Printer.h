//===- Printer.h - The textual form of ILK ----------------------*- C++ -*-===//
//
// The one printer of ILK: its output parses back to the same module (see
// Parser.h), which every lit test checks. Value names are printed from the
// names kept on values when they are unique, else numbered.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_IR_PRINTER_H
#define ILK_IR_PRINTER_H

#include "ilk/IR/IR.h"

#include <iosfwd>
#include <string>

namespace ilk {

struct PrintOptions {
  enum class Locs { None, Foreign, All };
  /// Which locations to print as `loc("file":line:col)`: Foreign prints
  /// those that are not in NativeFile (the file being rewritten), so that
  /// locations of model and query files survive a trip through text.
  Locs PrintLocs = Locs::Foreign;
  uint32_t NativeFile = 0;
};

void printModule(const Module &M, SourceMgr &SM, std::ostream &OS,
                 const PrintOptions &Opts = {});
std::string printModuleToString(const Module &M, SourceMgr &SM,
                                const PrintOptions &Opts = {});

} // namespace ilk

#endif // ILK_IR_PRINTER_H
