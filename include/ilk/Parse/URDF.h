//===- URDF.h - Reading URDF robot models -----------------------*- C++ -*-===//
//
// URDF files are read by urdfdom (the ROS parser) after ILK has checked the
// XML itself, so every error has a file, line and column. See
// docs/Frontend.md ("URDF models") for what is accepted and how URDF maps
// onto the robot model.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_PARSE_URDF_H
#define ILK_PARSE_URDF_H

#include "ilk/Parse/RobotModel.h"

#include <optional>

namespace ilk {

/// The deepest nesting of XML elements a URDF file may have (checked before
/// parsing: the XML parser recurses once per level).
constexpr size_t MaxURDFDepth = 100;

/// Parses and checks the URDF model in bytes [Begin, End) of \p File
/// (--split-input-file). Returns nullopt after reporting errors.
std::optional<RobotModel> parseURDF(SourceMgr &SM, DiagEngine &Diags,
                                    uint32_t File, size_t Begin = 0,
                                    size_t End = std::string::npos);

} // namespace ilk

#endif // ILK_PARSE_URDF_H
