//===- joint-transforms.h - Forwarding header for kin-gen code  -*- C++ -*-===//
//
// Part of the ILK runtime: the original tool chain's
// <ilk/eigen/joint-transforms.h>, which code written for it includes; it is
// <ilk/runtime/joint-transforms.h> with the namespace alias kul (kul.h).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_EIGEN_JOINT_TRANSFORMS_H
#define ILK_EIGEN_JOINT_TRANSFORMS_H

#include <ilk/eigen/kul.h>
#include <ilk/runtime/joint-transforms.h>

#endif // ILK_EIGEN_JOINT_TRANSFORMS_H
