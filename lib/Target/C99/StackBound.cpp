//===- StackBound.cpp - Generation-time stack bounds of C99 code ----------===//
//
// A small reader of the C the package consists of: ILK's own, regular
// output and its runtime, never user C. It knows declarations, struct
// typedefs, integer macros and function definitions, which is all the frame
// model needs; anything else is skipped. The model is deliberately coarse
// (every scalar 8 bytes, every block's locals live at once, the frames of
// all reachable functions summed): the bound must hold for any reasonable
// compiler and flags, and `make evidence` reports how close it is.
//
//===----------------------------------------------------------------------===//
#include "StackBound.h"

#include <cassert>
#include <cctype>
#include <set>

using namespace ilk;

namespace {

/// Return address, frame pointer, callee-saved registers, spills of
/// expression temporaries and alignment of one frame.
constexpr uint64_t FrameOverhead = 128;

struct Token {
  enum Kind { Ident, Number, Punct, Literal } K;
  std::string S;
};

using Tokens = std::vector<Token>;

/// A C text without comments and preprocessor lines, as tokens; the integer
/// macros (#define NAME 123) go to \p Macros.
Tokens lex(const std::string &T, std::map<std::string, uint64_t> &Macros) {
  Tokens Out;
  size_t I = 0, N = T.size();
  bool LineStart = true;
  while (I < N) {
    char C = T[I];
    if (C == '\n') {
      LineStart = true;
      ++I;
      continue;
    }
    if (std::isspace((unsigned char)C)) {
      ++I;
      continue;
    }
    if (C == '/' && I + 1 < N && T[I + 1] == '*') {
      size_t E = T.find("*/", I + 2);
      I = E == std::string::npos ? N : E + 2;
      continue;
    }
    if (C == '/' && I + 1 < N && T[I + 1] == '/') {
      while (I < N && T[I] != '\n')
        ++I;
      continue;
    }
    if (C == '#' && LineStart) {
      // A directive, with its continuation lines.
      size_t B = I;
      while (I < N && T[I] != '\n')
        I += (T[I] == '\\' && I + 1 < N) ? 2 : 1;
      std::string Line = T.substr(B, I - B);
      size_t P = Line.find("define");
      if (P != std::string::npos) {
        size_t A = Line.find_first_not_of(" \t", P + 6);
        size_t AE = A;
        while (AE < Line.size() &&
               (std::isalnum((unsigned char)Line[AE]) || Line[AE] == '_'))
          ++AE;
        size_t V = Line.find_first_not_of(" \t", AE);
        if (A != AE && V != std::string::npos &&
            std::isdigit((unsigned char)Line[V])) {
          size_t VE = V;
          while (VE < Line.size() && std::isdigit((unsigned char)Line[VE]))
            ++VE;
          while (VE < Line.size() && (Line[VE] == 'U' || Line[VE] == 'u'))
            ++VE;
          if (Line.find_first_not_of(" \t", VE) == std::string::npos)
            Macros[Line.substr(A, AE - A)] =
                std::stoull(Line.substr(V, VE - V));
        }
      }
      continue;
    }
    LineStart = false;
    if (std::isalpha((unsigned char)C) || C == '_') {
      size_t B = I;
      while (I < N && (std::isalnum((unsigned char)T[I]) || T[I] == '_'))
        ++I;
      Out.push_back({Token::Ident, T.substr(B, I - B)});
    } else if (std::isdigit((unsigned char)C)) {
      size_t B = I;
      while (I < N && (std::isalnum((unsigned char)T[I]) || T[I] == '.'))
        ++I;
      Out.push_back({Token::Number, T.substr(B, I - B)});
    } else if (C == '"' || C == '\'') {
      ++I;
      while (I < N && T[I] != C)
        I += (T[I] == '\\') ? 2 : 1;
      ++I;
      Out.push_back({Token::Literal, ""});
    } else {
      Out.push_back({Token::Punct, std::string(1, C)});
      ++I;
    }
  }
  return Out;
}

bool is(const Tokens &T, size_t I, const char *S) {
  return I < T.size() && T[I].K == Token::Punct && T[I].S == S;
}

/// The index after the bracket that closes the one at \p I.
size_t skipGroup(const Tokens &T, size_t I) {
  int Depth = 0;
  for (; I < T.size(); ++I) {
    const std::string &S = T[I].S;
    if (T[I].K != Token::Punct)
      continue;
    if (S == "(" || S == "[" || S == "{")
      ++Depth;
    else if (S == ")" || S == "]" || S == "}") {
      if (--Depth == 0)
        return I + 1;
    }
  }
  return I;
}

/// The index of the first \p Stops token at bracket depth 0 from \p I.
size_t skipTo(const Tokens &T, size_t I, const std::set<std::string> &Stops) {
  while (I < T.size()) {
    if (T[I].K == Token::Punct && Stops.count(T[I].S))
      return I;
    if (is(T, I, "(") || is(T, I, "[") || is(T, I, "{"))
      I = skipGroup(T, I);
    else
      ++I;
  }
  return I;
}

struct Model {
  std::map<std::string, uint64_t> Macros;
  /// Bytes of each type name (scalars, struct and enum typedefs).
  std::map<std::string, uint64_t> Types = {
      {"double", 8},  {"float", 8},    {"int", 8},      {"long", 8},
      {"short", 8},   {"unsigned", 8}, {"signed", 8},   {"char", 1},
      {"size_t", 8},  {"uint64_t", 8}, {"int64_t", 8},  {"uint32_t", 8},
      {"int32_t", 8}, {"uint8_t", 8},  {"int8_t", 8},   {"uint16_t", 8},
      {"int16_t", 8}, {"_Bool", 8},    {"ptrdiff_t", 8}};
  struct Fn {
    uint64_t Frame = 0;
    bool Sized = true;
    std::set<std::string> Refs;
  };
  std::map<std::string, Fn> Fns;

  /// The value of the array length in [B, E), or nullopt.
  std::optional<uint64_t> eval(const Tokens &T, size_t &I, size_t E) const;
  std::optional<uint64_t> primary(const Tokens &T, size_t &I, size_t E) const;
  std::optional<uint64_t> term(const Tokens &T, size_t &I, size_t E) const;

  /// Parses a declaration at \p I (its type name there), adds its bytes to
  /// \p Bytes (nullopt when it cannot be sized) and returns the index after
  /// its ';'. Returns \p I when no declaration starts there.
  size_t declaration(const Tokens &T, size_t I,
                     std::optional<uint64_t> &Bytes) const;
  void read(const Tokens &T);
};

std::optional<uint64_t> Model::primary(const Tokens &T, size_t &I,
                                       size_t E) const {
  if (I >= E)
    return std::nullopt;
  if (is(T, I, "(")) {
    ++I;
    auto V = eval(T, I, E);
    if (!is(T, I, ")"))
      return std::nullopt;
    ++I;
    return V;
  }
  const Token &K = T[I++];
  if (K.K == Token::Number) {
    std::string D;
    for (char C : K.S)
      if (std::isdigit((unsigned char)C))
        D += C;
      else if (C != 'U' && C != 'u')
        return std::nullopt;
    return D.empty() || D.size() > 18 ? std::nullopt
                                      : std::optional(std::stoull(D));
  }
  if (K.K == Token::Ident) {
    auto It = Macros.find(K.S);
    if (It != Macros.end())
      return It->second;
  }
  return std::nullopt;
}

std::optional<uint64_t> Model::term(const Tokens &T, size_t &I,
                                    size_t E) const {
  auto V = primary(T, I, E);
  while (V && I < E && is(T, I, "*")) {
    ++I;
    auto W = primary(T, I, E);
    if (!W)
      return std::nullopt;
    *V *= *W;
  }
  return V;
}

std::optional<uint64_t> Model::eval(const Tokens &T, size_t &I,
                                    size_t E) const {
  auto V = term(T, I, E);
  while (V && I < E && is(T, I, "+")) {
    ++I;
    auto W = term(T, I, E);
    if (!W)
      return std::nullopt;
    *V += *W;
  }
  return V;
}

size_t Model::declaration(const Tokens &T, size_t I,
                          std::optional<uint64_t> &Bytes) const {
  size_t B = I;
  while (I < T.size() && T[I].K == Token::Ident &&
         (T[I].S == "const" || T[I].S == "volatile" || T[I].S == "register"))
    ++I;
  if (I < T.size() && T[I].K == Token::Ident && T[I].S == "struct")
    ++I;
  if (I >= T.size() || T[I].K != Token::Ident || !Types.count(T[I].S))
    return B;
  uint64_t Base = Types.at(T[I].S);
  ++I;
  // "unsigned int", "long long", "const" after the type.
  while (I < T.size() && T[I].K == Token::Ident && Types.count(T[I].S) &&
         Types.at(T[I].S) == 8 && !is(T, I + 1, "("))
    ++I;
  while (I < T.size() && T[I].K == Token::Ident && T[I].S == "const")
    ++I;
  // The declarators.
  while (I < T.size()) {
    bool Pointer = false;
    while (is(T, I, "*") ||
           (I < T.size() && T[I].K == Token::Ident && T[I].S == "const")) {
      Pointer = Pointer || is(T, I, "*");
      ++I;
    }
    uint64_t Count = 1;
    if (is(T, I, "(")) {
      // A function pointer: one pointer.
      I = skipTo(T, I, {",", ";"});
      Pointer = true;
    } else {
      if (I >= T.size() || T[I].K != Token::Ident)
        return B;
      ++I;
      while (is(T, I, "[")) {
        size_t E = skipGroup(T, I) - 1;
        size_t J = I + 1;
        auto V = eval(T, J, E);
        if (!V || J != E)
          Bytes.reset();
        else
          Count *= *V;
        I = E + 1;
      }
      if (is(T, I, "("))
        return B; // A prototype, not a declaration.
    }
    if (Bytes)
      *Bytes += Pointer ? 8 : ((Base + 7) / 8 * 8) * Count;
    I = skipTo(T, I, {",", ";"});
    if (is(T, I, ";"))
      return I + 1;
    if (!is(T, I, ","))
      return B;
    ++I;
  }
  return B;
}

void Model::read(const Tokens &T) {
  size_t I = 0;
  while (I < T.size()) {
    // extern "C" { ... } of the headers: its contents are at file scope.
    if (T[I].K == Token::Ident && T[I].S == "extern" && I + 2 < T.size() &&
        T[I + 1].K == Token::Literal && is(T, I + 2, "{")) {
      I += 3;
      continue;
    }
    if (is(T, I, "}")) {
      ++I;
      continue;
    }
    // typedef struct [TAG] { members } NAME; and typedef enum { } NAME;
    if (T[I].K == Token::Ident && T[I].S == "typedef") {
      size_t J = I + 1;
      bool Struct = J < T.size() && T[J].S == "struct";
      bool Enum = J < T.size() && T[J].S == "enum";
      if (Struct || Enum) {
        ++J;
        if (J < T.size() && T[J].K == Token::Ident)
          ++J;
      }
      std::optional<uint64_t> Bytes = 0;
      if ((Struct || Enum) && is(T, J, "{")) {
        size_t E = skipGroup(T, J) - 1;
        if (Enum) {
          Bytes = 8;
        } else {
          for (size_t K = J + 1; K < E;) {
            size_t N = declaration(T, K, Bytes);
            if (N == K) {
              Bytes.reset();
              break;
            }
            K = N;
          }
        }
        J = E + 1;
        if (J < T.size() && T[J].K == Token::Ident && Bytes)
          Types[T[J].S] = *Bytes;
        I = skipTo(T, J, {";"}) + 1;
        continue;
      }
      // typedef double NAME; typedef void (*NAME)(...): 8 bytes.
      size_t E = skipTo(T, J, {";"});
      std::string Name;
      for (size_t K = J; K < E; ++K) {
        if (is(T, K, "(") && is(T, K + 1, "*") && K + 2 < E &&
            T[K + 2].K == Token::Ident) {
          Name = T[K + 2].S;
          break;
        }
        if (T[K].K == Token::Ident && K + 1 == E)
          Name = T[K].S;
      }
      if (!Name.empty())
        Types[Name] = 8;
      I = E + 1;
      continue;
    }
    // Anything else at file scope: a declaration, or a function definition
    // (an identifier, its parameters and a body).
    size_t J = I;
    std::string Name;
    size_t Params = 0;
    bool Def = false;
    while (J < T.size()) {
      if (is(T, J, ";")) {
        ++J;
        break;
      }
      if (is(T, J, "(") && Name.empty() && J > I &&
          T[J - 1].K == Token::Ident) {
        Name = T[J - 1].S;
        size_t E = skipGroup(T, J) - 1;
        bool Void = E == J + 2 && T[J + 1].S == "void";
        if (E > J + 1 && !Void)
          for (size_t K = J + 1; K <= E; K = skipTo(T, K, {",", ")"}) + 1)
            ++Params;
        J = E + 1;
        if (is(T, J, "{")) {
          Def = true;
          break;
        }
        continue;
      }
      if (is(T, J, "(") || is(T, J, "[") || is(T, J, "{"))
        J = skipGroup(T, J);
      else
        ++J;
    }
    if (!Def) {
      I = J;
      continue;
    }
    size_t E = skipGroup(T, J) - 1;
    std::optional<uint64_t> Bytes = 8 * Params;
    std::set<std::string> Refs;
    for (size_t K = J + 1; K < E;) {
      bool Start = is(T, K - 1, "{") || is(T, K - 1, "}") ||
                   is(T, K - 1, ";") ||
                   (is(T, K - 1, "(") && T[K - 2].S == "for");
      if (Start && T[K].K == Token::Ident && T[K].S == "static") {
        K = skipTo(T, K, {";"}) + 1;
        continue;
      }
      if (Start) {
        size_t N = declaration(T, K, Bytes);
        if (N != K) {
          K = N;
          continue;
        }
      }
      if (T[K].K == Token::Ident)
        Refs.insert(T[K].S);
      ++K;
    }
    Fn &F = Fns[Name];
    // A function defined twice (#if branches): the larger frame, all calls.
    uint64_t Frame = Bytes ? (*Bytes + FrameOverhead + 15) / 16 * 16 : 0;
    F.Frame = std::max(F.Frame, Frame);
    F.Sized = F.Sized && Bytes.has_value();
    F.Refs.insert(Refs.begin(), Refs.end());
    I = E + 1;
  }
}

} // namespace

std::map<std::string, uint64_t>
ilk::stackBounds(const std::vector<std::string> &Texts,
                 const std::vector<std::string> &Roots) {
  Model M;
  std::vector<Tokens> Lexed;
  for (const std::string &T : Texts)
    Lexed.push_back(lex(T, M.Macros));
  // Types first, wherever they are declared, then the functions.
  for (int Pass = 0; Pass < 2; ++Pass) {
    M.Fns.clear();
    for (const Tokens &T : Lexed)
      M.read(T);
  }
  std::map<std::string, uint64_t> Out;
  for (const std::string &R : Roots) {
    if (!M.Fns.count(R))
      continue;
    std::set<std::string> Seen;
    std::vector<std::string> Pending = {R};
    uint64_t Sum = 0;
    bool Sized = true;
    while (!Pending.empty()) {
      std::string N = Pending.back();
      Pending.pop_back();
      auto It = M.Fns.find(N);
      if (It == M.Fns.end() || !Seen.insert(N).second)
        continue;
      Sum += It->second.Frame;
      Sized = Sized && It->second.Sized;
      for (const std::string &C : It->second.Refs)
        Pending.push_back(C);
    }
    if (Sized)
      Out[R] = Sum;
  }
  return Out;
}
