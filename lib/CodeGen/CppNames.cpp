//===- CppNames.cpp - Turning ILK names into C++ identifiers --------------===//
#include "ilk/CodeGen/CppNames.h"
#include "ilk/Support/Format.h"

#include <cctype>
#include <unordered_set>

using namespace ilk;

static const char *const Keywords[] = {
    "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor",
    "bool", "break", "case", "catch", "char", "char16_t", "char32_t", "char8_t",
    "class", "co_await", "co_return", "co_yield", "compl", "concept", "const",
    "const_cast", "consteval", "constexpr", "constinit", "continue", "decltype",
    "default", "delete", "do", "double", "dynamic_cast", "else", "enum",
    "explicit", "export", "extern", "false", "float", "for", "friend", "goto",
    "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept",
    "not", "not_eq", "nullptr", "operator", "or", "or_eq", "private",
    "protected", "public", "register", "reinterpret_cast", "requires", "return",
    "short", "signed", "sizeof", "static", "static_assert", "static_cast",
    "struct", "switch", "template", "this", "thread_local", "throw", "true",
    "try", "typedef", "typeid", "typename", "union", "unsigned", "using",
    "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
    // Names the generated code itself uses.
    "std", "Eigen", "ilk", "main"};

bool ilk::isCppKeyword(const std::string &S) {
  static const std::unordered_set<std::string> Set(std::begin(Keywords),
                                                   std::end(Keywords));
  return Set.count(S) > 0;
}

std::string ilk::cppIdentifier(const std::string &Name) {
  std::string Out;
  for (char C : Name)
    Out += (std::isalnum((unsigned char)C) || C == '_') ? C : '_';
  if (Out.empty())
    return "x";
  if (std::isdigit((unsigned char)Out[0]))
    Out = "x" + Out;
  if (isCppKeyword(Out))
    Out += "_";
  return Out;
}

std::string NameScope::unique(const std::string &Name) {
  std::string Base = cppIdentifier(Name);
  for (const std::string &P : Prefixes)
    if (Base.compare(0, P.size(), P) == 0) {
      Base = "x_" + Base;
      break;
    }
  std::string N = Base;
  // Suffixes continue where the last request for this base stopped, so
  // naming n values "v" is linear, not quadratic.
  unsigned &I = NextSuffix[Base];
  if (I < 2)
    I = 2;
  while (Used.count(N))
    N = Base + "_" + std::to_string(I++);
  Used.insert(N);
  return N;
}

std::string ilk::cppDouble(double V) {
  std::string S = formatDouble(V);
  if (S.find_first_of(".e") == std::string::npos)
    S += ".0";
  return S;
}

void ilk::reserveCLibraryMacros(NameScope &S) {
  for (const char *N : {"HUGE_VAL", "INFINITY", "NAN", "NULL", "errno",
                        "assert", "math_errhandling", "offsetof"})
    S.reserve(N);
  for (const char *P : {"FP_", "HUGE_VAL", "MATH_", "M_", "INT", "UINT",
                        "SIZE_", "PTRDIFF_", "WCHAR_", "WINT_", "SIG_ATOMIC_"})
    S.reservePrefix(P);
}
