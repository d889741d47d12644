add_library(ILKPasses STATIC
  Canonicalize.cpp
  ConstantFold.cpp
  CSE.cpp
  DCE.cpp
  LowerToScalar.cpp
  ScalarIdentities.cpp
  PassManager.cpp
)
target_link_libraries(ILKPasses PUBLIC ILKIR ILKInterp)
