//===- Frontend.h - Robot model + query -> ILK in one call ------*- C++ -*-===//
#ifndef ILK_PARSE_FRONTEND_H
#define ILK_PARSE_FRONTEND_H

#include "ilk/IR/IR.h"
#include "ilk/Parse/KinDSL.h"
#include "ilk/Parse/Lowering.h"
#include "ilk/Parse/MJCF.h"
#include "ilk/Parse/Query.h"

#include <memory>
#include <optional>

namespace ilk {

struct ImportOptions {
  std::string ModelPath;
  enum class Format { Auto, KinDSL, URDF, MJCF } ModelFormat = Format::Auto;
  std::string QueryPath; ///< empty: the default query
  ParamSet Params;
  std::string JointLimitsPath; ///< empty: the model's own limits
  /// --floating-base: a free joint between the world and the base, as
  /// URDF loaders add it (Pinocchio's JointModelFreeFlyer).
  bool FloatingBase = false;
  MJCFOptions MJCF;
  /// Without a query: what the default one holds (--frames, --wrt).
  DefaultQueryOptions DefaultQuery;
};

/// Reads --frames (comma-separated frame names) and --wrt into \p O; false
/// with \p Err set on an empty name.
bool parseDefaultQueryOptions(const std::string &Frames, const std::string &Wrt,
                              DefaultQueryOptions &O, std::string &Err);
extern const char *const FramesOptionHelp, *const WrtOptionHelp;

/// The --allow-include-outside help text both ilkc and ilk-translate show.
extern const char *const AllowIncludeOutsideHelp;
extern const char *const MJCFCompatHelp;

/// The --floating-base help text both ilkc and ilk-translate show.
extern const char *const FloatingBaseOptionHelp;

/// The format of model \p Path with contents \p Text, as ilkc and
/// ilk-translate infer it: .urdf and .xacro are URDF, .xml is URDF or MJCF
/// by its root element (<robot>, <mujoco>), anything else KinDSL.
ImportOptions::Format inferModelFormat(const std::string &Path,
                                       const std::string &Text);

/// Reads a robot model; the format comes from the option, else
/// inferModelFormat. Applies the joint-limits file if there is one.
std::optional<RobotModel> loadRobotModel(const ImportOptions &Opts,
                                         SourceMgr &SM, DiagEngine &Diags);

/// Lowers \p Q on \p M and verifies the result.
std::unique_ptr<Module> lowerAndVerify(const RobotModel &M, const Query &Q,
                                       SymbolTable &Syms, DiagEngine &Diags);

/// Reads the model and the query and lowers them to a verified ILK module.
/// \p ModelOut receives the robot model when not null.
std::unique_ptr<Module> importRobot(const ImportOptions &Opts, SourceMgr &SM,
                                    DiagEngine &Diags, SymbolTable &Syms,
                                    RobotModel *ModelOut = nullptr);

} // namespace ilk

#endif // ILK_PARSE_FRONTEND_H
