//===- PythonEmitter.h - ILK to NumPy/PyTorch array code --------*- C++ -*-===//
//
// Translates an ILK module into a Python package (docs/Python.md): one
// `__init__.py` with a function per solver, straight-line array code over
// the operations NumPy and PyTorch share, batched over any leading shape of
// the inputs and differentiable with autograd; and the runtime it imports
// (runtime/python: _ilk.py, and _ilk_ik.py for IK solvers).
//
//===----------------------------------------------------------------------===//
#ifndef ILK_CODEGEN_PYTHONEMITTER_H
#define ILK_CODEGEN_PYTHONEMITTER_H

#include "ilk/CodeGen/CodeGenOptions.h"
#include "ilk/CodeGen/EmissionPlan.h"
#include "ilk/IR/IR.h"
#include "ilk/Support/Diagnostics.h"
#include "ilk/Support/PackageDirectory.h"

#include <string>
#include <vector>

namespace ilk {

/// The Python back end (Targets.def): emits the package of verified module
/// \p M into \p Files. Geometric ops (a module not optimized) are lowered to
/// scalar arithmetic first, on a copy. \p PackageName, when given, receives
/// the module name the package is imported by.
LogicalResult emitPythonPackage(const Module &M, DiagEngine &Diags,
                                const CodeGenOptions &Opts, FileMap &Files,
                                std::string *PackageName = nullptr);

/// The trailing shape of a value of type \p T in the Python APIs (the
/// generated code's and the compiled module's): (4, 4) poses, (6, N)
/// Jacobians, (6,) twists, (N,) joint states, () scalars.
std::vector<unsigned> pythonShape(const Type &T);

/// "(..., 4, 4)": the shape of a value of type \p T in the docstrings of
/// both Python APIs.
std::string pythonShapeText(const Type &T);

/// What argument \p I, or output \p K, of solver \p S of plan \p P is, for
/// the docstrings of both Python APIs: joint states by their size (an IK
/// solver's result by what it reaches), the rest by describeValue with the
/// Python layout (4x4 homogeneous poses, rows [angular; linear]).
std::string pythonDescribeArg(const ModulePlan &P, const SolverPlan &S,
                              size_t I);
std::string pythonDescribeOutput(const ModulePlan &P, const SolverPlan &S,
                                 size_t K);

/// The Python names of a module's functions (by index in M.Functions),
/// their arguments and their outputs (named-tuple fields), shared by the
/// generated package and the compiled module (ilkc --python): ILK names
/// made identifiers, keywords with a trailing '_', the packages' own names
/// (DOFS, IKPosConfig, ...) and '_'-prefixed names avoided.
struct PythonNames {
  std::vector<std::string> Functions;
  std::vector<std::vector<std::string>> Args, Fields;
};
PythonNames getPythonNames(const Module &M);

/// The Python runtime files (runtime/python), by name: "_ilk.py" and, when
/// \p WithIK, "_ilk_ik.py".
std::vector<std::pair<std::string, std::string>>
getPythonRuntimeFiles(bool WithIK);

} // namespace ilk

#endif // ILK_CODEGEN_PYTHONEMITTER_H
