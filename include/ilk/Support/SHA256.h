//===- SHA256.h - SHA-256 digests of inputs ---------------------*- C++ -*-===//
//
// The digest C99 packages record of the model and query they were generated
// from (their evidence's traceability, docs/C99.md). FIPS 180-4.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_SHA256_H
#define ILK_SUPPORT_SHA256_H

#include <string>
#include <string_view>

namespace ilk {

/// The SHA-256 digest of \p Data as 64 lowercase hex digits.
std::string sha256Hex(std::string_view Data);

} // namespace ilk

#endif // ILK_SUPPORT_SHA256_H
