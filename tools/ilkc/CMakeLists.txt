add_executable(ilkc ilkc.cpp)
target_link_libraries(ilkc PRIVATE ILKCodeGen ILKParse ILKPasses)
# Where generated packages find the runtime when none is installed.
target_compile_definitions(ilkc PRIVATE
  ILK_RUNTIME_CMAKE_DIR="${PROJECT_SOURCE_DIR}/runtime/cmake")
