//===- Range.h - Intervals of scalars from the joint limits -----*- C++ -*-===//
//
// What the joint limits say about a scalar of a function body: an interval
// that holds it whenever every joint is within its limits. Back ends use it
// to specialize code to the range a value takes (the sines and cosines of
// bounded angles, docs/CodeGen.md); the code must still be right outside,
// because callers may pass positions beyond the limits.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_IR_RANGE_H
#define ILK_IR_RANGE_H

#include <cstdint>
#include <limits>

namespace ilk {

class Module;
class Value;

/// The closed interval [Lo, Hi]; an unbounded end is an infinity.
struct Range {
  double Lo = -std::numeric_limits<double>::infinity();
  double Hi = std::numeric_limits<double>::infinity();

  /// Whether every value of the range has magnitude at most \p M.
  bool within(double M) const { return Lo >= -M && Hi <= M; }
};

/// The values coordinate \p Coord takes with every joint it drives within
/// its limits: the intersection over those joints of the coordinates that
/// put the joint position s q + o between its limits (unbounded when no
/// such joint has limits).
Range getCoordRange(const Module &M, uint32_t Coord);

/// An interval holding scalar \p V of a function of \p M with its first
/// argument, the joint positions, within the limits: constants, elements of
/// that argument, and sums, differences, negations and products of such
/// values; anything else is unbounded.
Range getValueRange(const Module &M, const Value &V);

} // namespace ilk

#endif // ILK_IR_RANGE_H
