add_library(ILKTargetEigen STATIC
  EigenBatch.cpp
  EigenEmitter.cpp
  EigenPackageWriter.cpp
  EigenTaste.cpp
  PythonBinding.cpp
)
target_link_libraries(ILKTargetEigen PUBLIC ILKCodeGen)
