# What `cmake --install` puts under the prefix, and the .deb of `cpack -G DEB`
# (docs/Install.md):
#   bin/                        the tools
#   share/ilk/runtime/          the generated code's runtime: include/ (the
#                               Eigen headers), cmake/ (ilk-runtimeConfig),
#                               c99/ and python/ (the sources ilkc embeds)
#   share/cmake/ILK/            ILKConfig.cmake: find_package(ILK),
#                               ilk_add_package()
#   share/cmake/ilk-runtime/    find_package(ilk-runtime) for packages built
#                               by hand
#   share/doc/ilk/, share/man/man1/, share/bash-completion/completions/
# The build tree mirrors share/ilk/runtime (staged below), so ilkc finds its
# runtime next to itself (<prefix>/bin/../share/ilk/runtime) in both.
include(GNUInstallDirs)

set(ILK_TOOL_NAMES ilkc ilk-translate ilk-opt ilk-run ilk-dconv)
install(TARGETS ${ILK_TOOL_NAMES} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The runtime, staged into the build tree (copied only when changed).
set(ilk_runtime_stage ${CMAKE_BINARY_DIR}/share/ilk/runtime)
file(GLOB_RECURSE ilk_runtime_files RELATIVE ${PROJECT_SOURCE_DIR}/runtime
  CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/runtime/include/*.h
  ${PROJECT_SOURCE_DIR}/runtime/c99/*.h ${PROJECT_SOURCE_DIR}/runtime/c99/*.c
  ${PROJECT_SOURCE_DIR}/runtime/python/*.py)
list(APPEND ilk_runtime_files cmake/ilk-runtimeConfig.cmake)
set(ilk_staged)
foreach(f ${ilk_runtime_files})
  add_custom_command(OUTPUT ${ilk_runtime_stage}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different
            ${PROJECT_SOURCE_DIR}/runtime/${f} ${ilk_runtime_stage}/${f}
    DEPENDS ${PROJECT_SOURCE_DIR}/runtime/${f} VERBATIM)
  list(APPEND ilk_staged ${ilk_runtime_stage}/${f})
  get_filename_component(d ${f} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/runtime/${f}
          DESTINATION ${CMAKE_INSTALL_DATADIR}/ilk/runtime/${d})
endforeach()
add_custom_target(ilk-runtime-stage ALL DEPENDS ${ilk_staged})
add_dependencies(ilkc ilk-runtime-stage)

# The CMake packages.
include(CMakePackageConfigHelpers)
set(ilk_cmake_dir ${CMAKE_INSTALL_DATADIR}/cmake/ILK)
file(RELATIVE_PATH ILK_CONFIG_TO_PREFIX /prefix/${ilk_cmake_dir} /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/ILKConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/ILKConfig.cmake @ONLY)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/ILKConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/ILKConfig.cmake
              ${CMAKE_BINARY_DIR}/cmake/ILKConfigVersion.cmake
        DESTINATION ${ilk_cmake_dir})
file(WRITE ${CMAKE_BINARY_DIR}/cmake/ilk-runtime/ilk-runtimeConfig.cmake
  "# The ILK runtime of this prefix (share/ilk/runtime).\n"
  "include(\"\${CMAKE_CURRENT_LIST_DIR}/../../ilk/runtime/cmake/ilk-runtimeConfig.cmake\")\n")
install(FILES ${CMAKE_BINARY_DIR}/cmake/ilk-runtime/ilk-runtimeConfig.cmake
        DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/ilk-runtime)

# Documentation.
file(GLOB ilk_docs ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${ilk_docs}
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/ilk)

# Man pages, from each tool's --help and --version (help2man; Debian's
# help2man package, which scripts/lib/deps.sh installs).
find_program(ILK_HELP2MAN help2man)
if(ILK_HELP2MAN)
  set(ilk_mans)
  set(ilk_name_ilkc "compile a robot model and a query into a package")
  set(ilk_name_ilk-translate "import robot models into ILK and emit packages")
  set(ilk_name_ilk-opt "verify, optimize and print ILK")
  set(ilk_name_ilk-run "evaluate ILK functions")
  set(ilk_name_ilk-dconv "generate conversions between data representations")
  foreach(t ${ILK_TOOL_NAMES})
    set(man ${CMAKE_BINARY_DIR}/share/man/man1/${t}.1)
    add_custom_command(OUTPUT ${man}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/share/man/man1
      COMMAND ${ILK_HELP2MAN} --no-info --no-discard-stderr
              --source=ILK --section=1 "--name=${ilk_name_${t}}"
              --output=${man} $<TARGET_FILE:${t}>
      DEPENDS ${t} VERBATIM)
    list(APPEND ilk_mans ${man})
  endforeach()
  add_custom_target(ilk-man-pages ALL DEPENDS ${ilk_mans})
  install(FILES ${ilk_mans} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found: no man pages (apt-get install help2man)")
endif()

# Bash completion: one script, installed under every tool's name (the name
# bash-completion looks up); it completes options from the tool's --help.
foreach(t ${ILK_TOOL_NAMES})
  install(FILES ${PROJECT_SOURCE_DIR}/scripts/completion/ilk.bash
          DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          RENAME ${t})
endforeach()

# cpack -G DEB: a .deb of the install tree for Debian 12.
set(CPACK_PACKAGE_NAME ilk)
set(CPACK_PACKAGE_VENDOR "ILK")
set(CPACK_PACKAGE_CONTACT "ILK developers <ilk@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Compiler for robot kinematics: URDF, MJCF, KinDSL to C++, C99, Python")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
# The tools' shared libraries (urdfdom, yaml-cpp, tinyxml, ...) from
# dpkg-shlibdeps; what generated packages need to build, by name.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "cmake (>= 3.16), g++, libeigen3-dev (>= 3.3)")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3-numpy, pybind11-dev, pkg-config")
include(CPack)
