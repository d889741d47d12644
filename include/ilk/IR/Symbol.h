//===- Symbol.h - Interned names --------------------------------*- C++ -*-===//
#ifndef ILK_IR_SYMBOL_H
#define ILK_IR_SYMBOL_H

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <unordered_map>

namespace ilk {

/// An interned name (frame, joint, function, value hint). Id 0 is "none".
struct Symbol {
  uint32_t Id = 0;
  explicit operator bool() const { return Id != 0; }
  bool operator==(Symbol O) const { return Id == O.Id; }
  bool operator!=(Symbol O) const { return Id != O.Id; }
  bool operator<(Symbol O) const { return Id < O.Id; }
};

class SymbolTable {
public:
  SymbolTable() { Names.emplace_back(); }
  Symbol intern(std::string_view Name);
  /// The symbol of \p Name if it was ever interned.
  Symbol lookup(std::string_view Name) const;
  const std::string &str(Symbol S) const { return Names[S.Id]; }

private:
  std::deque<std::string> Names;
  std::unordered_map<std::string_view, uint32_t> Ids;
};

/// True for the characters of a bare symbol: [A-Za-z0-9_.-].
bool isBareSymbolChar(char C);
/// True if \p Name can be written as a symbol at all: non-empty printable
/// ASCII without '"' and '\\'.
bool isValidSymbolName(std::string_view Name);
/// \p Name as written in ILK text: `@name`, or `@"name"` when it holds other
/// characters (URDF names such as `arm/link 1`).
std::string formatSymbol(std::string_view Name);

} // namespace ilk

namespace std {
template <> struct hash<ilk::Symbol> {
  size_t operator()(ilk::Symbol S) const { return hash<uint32_t>()(S.Id); }
};
} // namespace std

#endif // ILK_IR_SYMBOL_H
