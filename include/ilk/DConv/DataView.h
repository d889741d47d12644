//===- DataView.h - C declarations of ASN.1 types, as asn1scc's -*- C++ -*-===//
//
// Writes the C types that ESA's asn1scc compiler (4.x, run by TASTE with
// `-typePrefix asn1Scc`) declares for ASN.1 type assignments, as one
// self-contained header that compiles as C99 and as C++: conversion code
// written against TASTE's dataview-uniq.h can then be compiled and tested
// without asn1scc. Types only: no encoders, constraint checks or values.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_DCONV_DATAVIEW_H
#define ILK_DCONV_DATAVIEW_H

#include "ilk/DConv/ASN1.h"

#include <string>
#include <vector>

namespace ilk {
namespace asn1 {

/// The C name asn1scc gives type assignment \p TypeName: `asn1Scc` and the
/// name with '-' as '_' ("Wrappers-Vector3d" -> "asn1SccWrappers_Vector3d").
std::string getDataViewTypeName(const std::string &TypeName);

/// Whether the data view renames a SEQUENCE/CHOICE member of this C name
/// (C and C++ keywords, the basic type names).
bool isRenamedDataViewMember(const std::string &CName);

/// Writes to \p Out the header declaring \p Roots (`Module.Type`, or a
/// `Type` only one module defines) and every type they use, referenced types
/// first, each once. With no roots, every non-parameterized type assignment
/// of every module, in source order; one that does not resolve or has no C
/// layout is then left out with a warning naming it. A root that fails is
/// an error. The output depends only on the schema and the roots.
LogicalResult writeDataView(const Schema &S,
                            const std::vector<std::string> &Roots,
                            DiagEngine &Diags, std::string &Out);

} // namespace asn1
} // namespace ilk

#endif // ILK_DCONV_DATAVIEW_H
