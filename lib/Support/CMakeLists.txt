add_library(ILKSupport STATIC
  CommandLine.cpp
  Diagnostics.cpp
  ErrorHandling.cpp
  Escape.cpp
  Format.cpp
  Keywords.cpp
  OutputFile.cpp
  PackageDirectory.cpp
  Process.cpp
  SHA256.cpp
  Signals.cpp
  SourceMgr.cpp
  ToolMain.cpp
  Version.cpp
)
target_include_directories(ILKSupport PUBLIC ${ILK_INCLUDE_DIR})

# The commit --version prints, refreshed on every build (cmake/VCSRevision.cmake
# rewrites the header only when the commit changes).
set(ilk_vcs_header ${CMAKE_BINARY_DIR}/include/ilk/VCSRevision.h)
add_custom_target(ilk-vcs-revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${ilk_vcs_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/VCSRevision.cmake
  BYPRODUCTS ${ilk_vcs_header}
  COMMENT "Checking the ILK commit")
add_dependencies(ILKSupport ilk-vcs-revision)
set_source_files_properties(Version.cpp PROPERTIES OBJECT_DEPENDS ${ilk_vcs_header})
target_include_directories(ILKSupport PRIVATE ${CMAKE_BINARY_DIR}/include)
