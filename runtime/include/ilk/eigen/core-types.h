//===- core-types.h - Forwarding header for kin-gen code ------ -*- C++ -*-===//
//-*-===//
//
// Part of the ILK runtime: the original tool chain's <ilk/eigen/core-types.h>,
// which code written for it includes; it is <ilk/runtime/core-types.h> with the
// namespace alias kul (kul.h).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_EIGEN_CORE_TYPES_H
#define ILK_EIGEN_CORE_TYPES_H

#include <ilk/eigen/kul.h>
#include <ilk/runtime/core-types.h>

#endif // ILK_EIGEN_CORE_TYPES_H
