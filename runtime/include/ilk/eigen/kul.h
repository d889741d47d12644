//===- kul.h - The original tool chain's namespace --------------*- C++ -*-===//
//
// Part of the ILK runtime: compatibility with code written for the original
// ilk-compiler (the seed's "Eigen backend"), whose types live in namespace
// kul. Here kul is another name of ilk: kul::pose_t is ilk::pose_t.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_EIGEN_KUL_H
#define ILK_EIGEN_KUL_H

namespace ilk {}
namespace kul = ilk;

#endif // ILK_EIGEN_KUL_H
