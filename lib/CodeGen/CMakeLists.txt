add_library(ILKCodeGen STATIC
  CodeGenOptions.cpp
  CppNames.cpp
  EigenEmitter.cpp
  EmissionPlan.cpp
  PackageWriter.cpp
  Targets.cpp
)
target_link_libraries(ILKCodeGen PUBLIC ILKIR)
