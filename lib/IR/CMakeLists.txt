add_library(ILKIR STATIC
  Builder.cpp
  Evaluator.cpp
  EvaluatorIK.cpp
  FrameGraph.cpp
  IK.cpp
  IR.cpp
  Lexer.cpp
  Parser.cpp
  Printer.cpp
  Symbol.cpp
  Type.cpp
  Verifier.cpp
)
target_link_libraries(ILKIR PUBLIC ILKSupport Eigen3::Eigen)
# The evaluator runs the runtime's IK solvers, so ilk-run and generated code agree.
target_include_directories(ILKIR PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include)
