# The interpreter: ilk-run and constant-fold evaluate ops with it.
add_library(ILKInterp STATIC
  Evaluator.cpp
  EvaluatorIK.cpp
)
target_link_libraries(ILKInterp PUBLIC ILKIR)
# The evaluator runs the runtime's IK solvers, so ilk-run and generated code
# agree; it is the only compiler library that sees the runtime.
target_include_directories(ILKInterp PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include)
