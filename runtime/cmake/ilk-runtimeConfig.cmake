# Uses the ILK runtime straight from an ILK source tree (what ilkc --build
# does): -Dilk-runtime_DIR=<ilk>/runtime/cmake. Installed copies use the
# config generated from ilk-runtimeConfig.cmake.in instead.
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.3 NO_MODULE)
if(NOT TARGET ilk::runtime)
  add_library(ilk::runtime INTERFACE IMPORTED)
  set_target_properties(ilk::runtime PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${CMAKE_CURRENT_LIST_DIR}/../include"
    INTERFACE_LINK_LIBRARIES Eigen3::Eigen)
endif()
set(ilk-runtime_FOUND TRUE)
