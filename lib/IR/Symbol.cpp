//===- Symbol.cpp - Interned names ----------------------------------------===//
#include "ilk/IR/Symbol.h"

using namespace ilk;

Symbol SymbolTable::intern(std::string_view Name) {
  auto It = Ids.find(Name);
  if (It != Ids.end())
    return Symbol{It->second};
  uint32_t Id = Names.size();
  Names.emplace_back(Name);
  Ids.emplace(std::string_view(Names.back()), Id);
  return Symbol{Id};
}

Symbol SymbolTable::lookup(std::string_view Name) const {
  auto It = Ids.find(Name);
  return It == Ids.end() ? Symbol() : Symbol{It->second};
}

bool ilk::isBareSymbolChar(char C) {
  return (C >= 'a' && C <= 'z') || (C >= 'A' && C <= 'Z') ||
         (C >= '0' && C <= '9') || C == '_' || C == '.' || C == '-';
}

bool ilk::isValidSymbolName(std::string_view Name) {
  if (Name.empty())
    return false;
  for (char C : Name)
    if (C < 0x20 || C > 0x7e || C == '"' || C == '\\')
      return false;
  return true;
}

std::string ilk::formatSymbol(std::string_view Name) {
  for (char C : Name)
    if (!isBareSymbolChar(C))
      return "@\"" + std::string(Name) + "\"";
  return "@" + std::string(Name);
}
