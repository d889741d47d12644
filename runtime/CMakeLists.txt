# The ILK runtime: headers that generated code includes. It can be built
# (installed) on its own: cmake -S runtime -B build-rt && cmake --install
# build-rt --prefix /usr/local, after which find_package(ilk-runtime) works.
cmake_minimum_required(VERSION 3.16)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(ilk-runtime VERSION 0.1.0 LANGUAGES CXX)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()

include(GNUInstallDirs)
# Installed as an installed ILK holds it (share/ilk/runtime/{include,c99}):
# ik.h and sincos.h include the C99 runtime's IK core and sin/cos by their
# place next to include/.
set(ilk_runtime_dir ${CMAKE_INSTALL_DATADIR}/ilk/runtime)
add_library(ilk-runtime INTERFACE)
add_library(ilk::runtime ALIAS ilk-runtime)
target_include_directories(ilk-runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${ilk_runtime_dir}/include>)
target_link_libraries(ilk-runtime INTERFACE Eigen3::Eigen)
target_compile_features(ilk-runtime INTERFACE cxx_std_14)
set_target_properties(ilk-runtime PROPERTIES EXPORT_NAME runtime)

include(CMakePackageConfigHelpers)
install(DIRECTORY include/ilk DESTINATION ${ilk_runtime_dir}/include)
install(DIRECTORY c99/ilk DESTINATION ${ilk_runtime_dir}/c99)
install(TARGETS ilk-runtime EXPORT ilk-runtimeTargets)
install(EXPORT ilk-runtimeTargets NAMESPACE ilk::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ilk-runtime)
configure_package_config_file(cmake/ilk-runtimeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ilk-runtimeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ilk-runtime)
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/ilk-runtimeConfigVersion.cmake
  VERSION 0.1.0 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ilk-runtimeConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ilk-runtimeConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ilk-runtime)
