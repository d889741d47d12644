add_library(ILKTargetC99 STATIC
  C99Batch.cpp
  C99Emitter.cpp
  C99PackageWriter.cpp
  C99Taste.cpp
  StackBound.cpp
)
target_link_libraries(ILKTargetC99 PUBLIC ILKCodeGen)
