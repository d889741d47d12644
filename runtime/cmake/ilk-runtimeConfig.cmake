# The ILK runtime next to this file: <prefix>/share/ilk/runtime/cmake in an
# installed ILK or a build tree (what ilkc --build passes as
# -Dilk-runtime_DIR), or <ilk source>/runtime/cmake. The runtime built on
# its own (runtime/CMakeLists.txt) installs the config generated from
# ilk-runtimeConfig.cmake.in instead.
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.3 NO_MODULE)
if(NOT TARGET ilk::runtime)
  get_filename_component(_ilk_runtime_include "${CMAKE_CURRENT_LIST_DIR}/../include"
                         ABSOLUTE)
  add_library(ilk::runtime INTERFACE IMPORTED)
  set_target_properties(ilk::runtime PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${_ilk_runtime_include}"
    INTERFACE_LINK_LIBRARIES Eigen3::Eigen)
endif()
set(ilk-runtime_FOUND TRUE)
