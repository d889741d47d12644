add_library(ILKCodeGen STATIC
  CppNames.cpp
  EigenEmitter.cpp
  PackageWriter.cpp
)
target_link_libraries(ILKCodeGen PUBLIC ILKIR)
