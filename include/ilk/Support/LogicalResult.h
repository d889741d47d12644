//===- LogicalResult.h - Success/failure result type ------------*- C++ -*-===//
//
// A two-state result that must be inspected, in the spirit of MLIR's
// LogicalResult; the project does not use exceptions.
//
//===----------------------------------------------------------------------===//
#ifndef ILK_SUPPORT_LOGICALRESULT_H
#define ILK_SUPPORT_LOGICALRESULT_H

namespace ilk {

class [[nodiscard]] LogicalResult {
public:
  static LogicalResult success() { return LogicalResult(true); }
  static LogicalResult failure() { return LogicalResult(false); }
  bool succeeded() const { return Ok; }
  bool failed() const { return !Ok; }

private:
  explicit LogicalResult(bool Ok) : Ok(Ok) {}
  bool Ok;
};

inline LogicalResult success() { return LogicalResult::success(); }
inline LogicalResult failure() { return LogicalResult::failure(); }
inline bool succeeded(LogicalResult R) { return R.succeeded(); }
inline bool failed(LogicalResult R) { return R.failed(); }

} // namespace ilk

#endif // ILK_SUPPORT_LOGICALRESULT_H
