//===- Format.h - Number formatting and small string helpers ----*- C++ -*-===//
#ifndef ILK_SUPPORT_FORMAT_H
#define ILK_SUPPORT_FORMAT_H

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ilk {

/// The shortest decimal text that reads back as exactly \p V ("0.13585",
/// "1e-05", "-0"), for ILK text, whose constants keep the sign of zero.
/// Non-finite values print as "nan", "inf", "-inf".
std::string formatDouble(double V);

/// The same for people (tool output, messages, exported models): -0 prints
/// as "0", its sign meaning nothing there.
std::string formatNumber(double V);

/// Parses a complete decimal floating-point literal. Returns nullopt for
/// malformed text and for values that overflow to infinity.
std::optional<double> parseDouble(std::string_view S);

/// True when \p S is a well-formed decimal literal whose value overflows a
/// double (parseDouble rejects it as well, but the message differs).
bool isOutOfRangeNumber(std::string_view S);

/// Parses a complete (optionally signed) decimal integer within int64.
std::optional<int64_t> parseInt(std::string_view S);

/// Levenshtein distance, for "did you mean" suggestions; any distance above
/// \p Limit is reported as Limit + 1 (found in O(|A| |B|) at worst, often
/// much sooner).
unsigned editDistance(std::string_view A, std::string_view B,
                      unsigned Limit = ~0u - 1);

/// Names longer than this get no "did you mean" suggestion.
constexpr size_t MaxSuggestedNameLength = 256;

/// The candidate closest to \p Name if it is close enough to be a plausible
/// typo (distance at most a third of the length, at least 1), else empty.
/// Linear in the number of candidates for names up to
/// MaxSuggestedNameLength; none for longer names.
std::string closestMatch(std::string_view Name,
                         const std::vector<std::string> &Candidates);

/// Whether \p S ends with \p Suffix (file extensions).
bool endsWith(std::string_view S, std::string_view Suffix);

/// Splits on \p Sep, keeping empty fields.
std::vector<std::string> splitString(std::string_view S, char Sep);

/// Length of the valid UTF-8 sequence starting at \p P (before \p End), or 0
/// if the bytes there are not valid UTF-8.
unsigned validUtf8Length(const std::string &S, size_t P, size_t End);

bool isIdentifierStart(char C);
bool isIdentifierChar(char C);
bool isIdentifier(std::string_view S);

} // namespace ilk

#endif // ILK_SUPPORT_FORMAT_H
