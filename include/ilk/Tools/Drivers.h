//===- Drivers.h - The bodies of the command-line tools ---------*- C++ -*-===//
//
// Each tool's main is one line (tools/<tool>/<tool>.cpp) calling runTool with
// its body here, as MLIR's MlirOptMain: the option parsing, the steps and the
// messages live in lib/Tools, where other drivers and tests can reuse them.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_TOOLS_DRIVERS_H
#define ILK_TOOLS_DRIVERS_H

namespace ilk {

/// ilk-opt: parse, verify, transform and print ILK.
int optMain(int Argc, char **Argv);
/// ilk-translate: import models and queries, emit packages and models.
int translateMain(int Argc, char **Argv);
/// ilk-run: evaluate functions, check pipelines and datasets.
int runMain(int Argc, char **Argv);
/// ilkc: model and query to a (built) package.
int compileMain(int Argc, char **Argv);
/// ilk-dconv: conversion code between data representations (dproto).
int dconvMain(int Argc, char **Argv);

} // namespace ilk

#endif // ILK_TOOLS_DRIVERS_H
