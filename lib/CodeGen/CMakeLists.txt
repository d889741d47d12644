# What every back end shares: the emission plan, the C-family printer and
# package skeleton, batch kernels, names, options, reference data and the
# embedded templates and runtimes. The back ends are lib/Target/<name>.
add_library(ILKCodeGen STATIC
  ArrayBody.cpp
  BatchKernel.cpp
  CFamilyEmitter.cpp
  C99Runtime.cpp
  CodeGenOptions.cpp
  CppNames.cpp
  EmbeddedFiles.cpp
  EmissionPlan.cpp
  PackageSkeleton.cpp
  ReferenceData.cpp
  Templates.cpp
)
target_link_libraries(ILKCodeGen PUBLIC ILKIR ILKInterp)

# ilk_embed(<inc> <what> <root> <glob>...): the files under <root> matching
# the globs, embedded as C++ raw strings into <inc> (cmake/EmbedTemplates.cmake)
# for ILKCodeGen to include; re-globbed at every build.
function(ilk_embed inc what root)
  set(globs "")
  foreach(g ${ARGN})
    list(APPEND globs ${root}/${g})
  endforeach()
  file(GLOB_RECURSE files RELATIVE ${root} CONFIGURE_DEPENDS ${globs})
  list(SORT files)
  set(paths "")
  foreach(f ${files})
    list(APPEND paths ${root}/${f})
  endforeach()
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${inc}
    COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${inc}
            -DROOT=${root} "-DFILES=${files}"
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
    DEPENDS ${paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
    COMMENT "Embedding ${what}"
    VERBATIM)
  target_sources(ILKCodeGen PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/${inc})
endfunction()
target_include_directories(ILKCodeGen PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

# The templates of generated packages; the runtimes the C99 and Python
# packages carry (C99Runtime.h, PythonEmitter.h, OctaveEmitter.h).
ilk_embed(Templates.inc "the package templates"
          ${CMAKE_CURRENT_SOURCE_DIR}/Templates *.in)
ilk_embed(C99Runtime.inc "the C99 runtime" ${PROJECT_SOURCE_DIR}/runtime/c99/ilk
          *.h *.c)
ilk_embed(PythonRuntime.inc "the Python runtime"
          ${PROJECT_SOURCE_DIR}/runtime/python *.py)
ilk_embed(OctaveRuntime.inc "the Octave runtime"
          ${PROJECT_SOURCE_DIR}/runtime/octave *.m)
