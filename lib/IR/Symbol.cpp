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
