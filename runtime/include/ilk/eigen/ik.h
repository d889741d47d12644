//===- ik.h - Forwarding header for kin-gen code -------------- -*- C++ -*-===//
//
// Part of the ILK runtime: the original tool chain's <ilk/eigen/ik.h>,
// which code written for it includes; it is <ilk/runtime/ik.h> with the
// namespace alias kul (kul.h).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_EIGEN_IK_H
#define ILK_EIGEN_IK_H

#include <ilk/eigen/kul.h>
#include <ilk/runtime/ik.h>

#endif // ILK_EIGEN_IK_H
