add_library(ILKSupport STATIC
  CommandLine.cpp
  Diagnostics.cpp
  Format.cpp
  SourceMgr.cpp
)
target_include_directories(ILKSupport PUBLIC ${ILK_INCLUDE_DIR})
