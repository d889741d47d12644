//===- Format.cpp - Number formatting and string helpers ------------------===//
#include "ilk/Support/Format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <system_error>

using namespace ilk;

std::string ilk::formatDouble(double V) {
  if (std::isnan(V))
    return "nan";
  if (std::isinf(V))
    return V < 0 ? "-inf" : "inf";
  char Buf[64];
  auto R = std::to_chars(Buf, Buf + sizeof(Buf), V);
  return std::string(Buf, R.ptr);
}

std::string ilk::formatNumber(double V) {
  return formatDouble(V == 0 ? 0.0 : V);
}

/// Whether \p S is a complete decimal floating-point literal.
static bool isDecimalLiteral(std::string_view S) {
  if (S.empty())
    return false;
  size_t I = 0;
  if (S[I] == '+' || S[I] == '-')
    ++I;
  bool Digits = false;
  while (I < S.size() && std::isdigit((unsigned char)S[I]))
    ++I, Digits = true;
  if (I < S.size() && S[I] == '.') {
    ++I;
    while (I < S.size() && std::isdigit((unsigned char)S[I]))
      ++I, Digits = true;
  }
  if (!Digits)
    return false;
  if (I < S.size() && (S[I] == 'e' || S[I] == 'E')) {
    ++I;
    if (I < S.size() && (S[I] == '+' || S[I] == '-'))
      ++I;
    bool ExpDigits = false;
    while (I < S.size() && std::isdigit((unsigned char)S[I]))
      ++I, ExpDigits = true;
    if (!ExpDigits)
      return false;
  }
  return I == S.size();
}

std::optional<double> ilk::parseDouble(std::string_view S) {
  if (!isDecimalLiteral(S))
    return std::nullopt;
  std::string Tmp(S);
  char *End = nullptr;
  double V = std::strtod(Tmp.c_str(), &End);
  if (End != Tmp.c_str() + Tmp.size() || !std::isfinite(V))
    return std::nullopt;
  return V;
}

bool ilk::isOutOfRangeNumber(std::string_view S) {
  if (!isDecimalLiteral(S))
    return false;
  std::string Tmp(S);
  return !std::isfinite(std::strtod(Tmp.c_str(), nullptr));
}

std::optional<int64_t> ilk::parseInt(std::string_view S) {
  if (S.empty())
    return std::nullopt;
  const char *B = S.data(), *E = S.data() + S.size();
  if (*B == '+')
    ++B;
  int64_t V = 0;
  auto R = std::from_chars(B, E, V);
  if (R.ec != std::errc() || R.ptr != E)
    return std::nullopt;
  return V;
}

unsigned ilk::editDistance(std::string_view A, std::string_view B,
                           unsigned Limit) {
  if (std::max(A.size(), B.size()) - std::min(A.size(), B.size()) > Limit)
    return Limit + 1;
  std::vector<unsigned> Row(B.size() + 1);
  for (unsigned J = 0; J <= B.size(); ++J)
    Row[J] = J;
  for (unsigned I = 1; I <= A.size(); ++I) {
    unsigned Prev = Row[0];
    Row[0] = I;
    unsigned RowMin = Row[0];
    for (unsigned J = 1; J <= B.size(); ++J) {
      unsigned Cur = Row[J];
      unsigned Sub = Prev + (A[I - 1] == B[J - 1] ? 0 : 1);
      Row[J] = std::min({Row[J] + 1, Row[J - 1] + 1, Sub});
      RowMin = std::min(RowMin, Row[J]);
      Prev = Cur;
    }
    if (RowMin > Limit)
      return Limit + 1; // every later row is at least as far
  }
  return std::min(Row[B.size()], Limit + 1);
}

std::string ilk::closestMatch(std::string_view Name,
                              const std::vector<std::string> &Candidates) {
  // Suggestions are for typos in names people type: long names get none,
  // and candidates whose length alone puts them too far are skipped, so that
  // the cost stays linear in the candidates.
  if (Name.size() > MaxSuggestedNameLength)
    return {};
  unsigned Limit = std::max<unsigned>(1, unsigned(Name.size()) / 3);
  std::string Best;
  unsigned BestD = Limit + 1;
  for (const std::string &C : Candidates) {
    if (C.size() > Name.size() + Limit || C.size() + Limit < Name.size())
      continue;
    unsigned D = editDistance(Name, C, Limit);
    if (D < BestD || (D == BestD && C < Best)) {
      BestD = D;
      Best = C;
    }
  }
  if (BestD == 0 || BestD > Limit)
    return {};
  return Best;
}

std::vector<std::string> ilk::splitString(std::string_view S, char Sep) {
  std::vector<std::string> Out;
  size_t Start = 0;
  while (true) {
    size_t P = S.find(Sep, Start);
    if (P == std::string_view::npos) {
      Out.emplace_back(S.substr(Start));
      return Out;
    }
    Out.emplace_back(S.substr(Start, P - Start));
    Start = P + 1;
  }
}

bool ilk::isIdentifierStart(char C) {
  return (C >= 'a' && C <= 'z') || (C >= 'A' && C <= 'Z') || C == '_';
}
bool ilk::isIdentifierChar(char C) {
  return isIdentifierStart(C) || (C >= '0' && C <= '9');
}
bool ilk::isIdentifier(std::string_view S) {
  if (S.empty() || !isIdentifierStart(S[0]))
    return false;
  return std::all_of(S.begin(), S.end(), isIdentifierChar);
}

unsigned ilk::validUtf8Length(const std::string &S, size_t P, size_t End) {
  unsigned char C = S[P];
  unsigned Len;
  uint32_t Min;
  if (C < 0x80)
    return 1;
  if ((C & 0xE0) == 0xC0)
    Len = 2, Min = 0x80;
  else if ((C & 0xF0) == 0xE0)
    Len = 3, Min = 0x800;
  else if ((C & 0xF8) == 0xF0)
    Len = 4, Min = 0x10000;
  else
    return 0;
  if (P + Len > End)
    return 0;
  uint32_t CP = C & (0xFF >> (Len + 1));
  for (unsigned I = 1; I < Len; ++I) {
    unsigned char D = S[P + I];
    if ((D & 0xC0) != 0x80)
      return 0;
    CP = (CP << 6) | (D & 0x3F);
  }
  if (CP < Min || CP > 0x10FFFF || (CP >= 0xD800 && CP <= 0xDFFF))
    return 0;
  return Len;
}

bool ilk::endsWith(std::string_view S, std::string_view Suffix) {
  return S.size() >= Suffix.size() &&
         S.compare(S.size() - Suffix.size(), Suffix.size(), Suffix) == 0;
}
