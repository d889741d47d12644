//===- TasteConfig.h - The config.yml of a TASTE function block -*- C++ -*-===//
//
// The seed's taste-gen reads a small YAML file naming the function block and
// the solvers it provides (reference §7.4):
//
//   block_name: 'kinsolver'
//   robot_name: 'ur5'
//   solver_filename: 'ur5'
//   solver_functions:
//   - function_name: 'fk1'
//   interface_type: 'nonsporadic'
//   bridge_library_name: 'libkinsolverbridge.a'
//   model_constants: |
//         // C code run by <block>_startup()
//
// output_directory, solver_library_name and solver_library_location are
// read and checked too (docs/TASTE.md says what ILK does with them). The
// reader checks the file's own rules; what needs the module (the robot
// name, the solvers) is checked by the bridge writer at the same locations.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_PARSE_TASTECONFIG_H
#define ILK_PARSE_TASTECONFIG_H

#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/SourceMgr.h"

#include <string>
#include <vector>

namespace ilk {

struct TasteConfig {
  /// A string value and where it was written.
  struct Field {
    std::string Value;
    Location Loc;
    bool Given = false;
  };
  Field BlockName, RobotName, SolverFilename, InterfaceType, OutputDirectory,
      SolverLibraryName, SolverLibraryLocation, BridgeLibraryName,
      ModelConstants;
  std::vector<Field> Functions; ///< solver_functions, in file order
  Location FileStart;           ///< line 1, column 1 of the file
};

/// Reads \p Path ('-' for stdin) into \p Out. Reports every problem located
/// in the file and returns false if there was one.
bool readTasteConfig(const std::string &Path, SourceMgr &SM, DiagEngine &Diags,
                     TasteConfig &Out);
/// The same for file \p File of \p SM.
bool readTasteConfig(uint32_t File, SourceMgr &SM, DiagEngine &Diags,
                     TasteConfig &Out);

/// The interface types a block's provided interfaces may have: TASTE's
/// protected and unprotected ones (the seed's "nonsporadic"). Sporadic
/// interfaces have no output parameters, so they cannot return results.
bool isTasteInterfaceType(const std::string &Name);

} // namespace ilk

#endif // ILK_PARSE_TASTECONFIG_H
