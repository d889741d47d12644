add_library(ILKIR STATIC
  Builder.cpp
  FrameGraph.cpp
  Geometry.cpp
  IK.cpp
  IR.cpp
  Range.cpp
  Lexer.cpp
  Parser.cpp
  Printer.cpp
  Symbol.cpp
  Type.cpp
  Verifier.cpp
)
target_link_libraries(ILKIR PUBLIC ILKSupport Eigen3::Eigen)
