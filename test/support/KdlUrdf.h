//===- KdlUrdf.h - An Orocos KDL tree straight from urdfdom -----*- C++ -*-===//
//
// The reference for URDF models: the KDL tree built from urdfdom's model the
// way kdl_parser builds it, with nothing from ILK's importer, so tests
// compare two independent readings of the same file.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_TEST_SUPPORT_KDLURDF_H
#define ILK_TEST_SUPPORT_KDLURDF_H

#include <kdl/tree.hpp>
#include <urdf_model/model.h>

#include <string>

namespace ilk {

/// The KDL tree of \p U: one segment per link, named after it, whose joint
/// carries the URDF joint's name (fixed joints become Joint::Fixed), with the
/// link's inertia as kdl_parser reads it.
bool buildKdlTree(const urdf::ModelInterface &U, KDL::Tree &Out,
                  std::string &Err);

} // namespace ilk

#endif // ILK_TEST_SUPPORT_KDLURDF_H
