add_library(ILKCodeGen STATIC
  BatchKernel.cpp
  C99Batch.cpp
  C99Emitter.cpp
  C99PackageWriter.cpp
  C99Runtime.cpp
  CodeGenOptions.cpp
  CppNames.cpp
  EigenBatch.cpp
  EigenEmitter.cpp
  EmissionPlan.cpp
  PackageWriter.cpp
  PythonBinding.cpp
  PythonEmitter.cpp
  ReferenceData.cpp
  TasteBridge.cpp
  Targets.cpp
  Templates.cpp
)
target_link_libraries(ILKCodeGen PUBLIC ILKIR ILKDConv ILKPasses)

# Template files of generated packages, embedded as C++ raw strings.
file(GLOB_RECURSE ilk_templates RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/Templates
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Templates/*.in)
list(SORT ilk_templates)
set(ilk_template_paths "")
foreach(t ${ilk_templates})
  list(APPEND ilk_template_paths ${CMAKE_CURRENT_SOURCE_DIR}/Templates/${t})
endforeach()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/Templates.inc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/Templates.inc
          -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/Templates
          "-DFILES=${ilk_templates}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
  DEPENDS ${ilk_template_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
  COMMENT "Embedding the package templates"
  VERBATIM)
target_sources(ILKCodeGen PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/Templates.inc)
target_include_directories(ILKCodeGen PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

# The C99 runtime, written into every C99 package (C99Runtime.h).
set(ilk_c99_rt ${PROJECT_SOURCE_DIR}/runtime/c99/ilk)
file(GLOB ilk_c99_rt_files RELATIVE ${ilk_c99_rt} CONFIGURE_DEPENDS
     ${ilk_c99_rt}/*.h ${ilk_c99_rt}/*.c)
list(SORT ilk_c99_rt_files)
set(ilk_c99_rt_paths "")
foreach(t ${ilk_c99_rt_files})
  list(APPEND ilk_c99_rt_paths ${ilk_c99_rt}/${t})
endforeach()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/C99Runtime.inc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/C99Runtime.inc
          -DROOT=${ilk_c99_rt} "-DFILES=${ilk_c99_rt_files}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
  DEPENDS ${ilk_c99_rt_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
  COMMENT "Embedding the C99 runtime"
  VERBATIM)
target_sources(ILKCodeGen PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/C99Runtime.inc)

# The Python runtime, written into every Python package (PythonEmitter.h).
set(ilk_py_rt ${PROJECT_SOURCE_DIR}/runtime/python)
file(GLOB ilk_py_rt_files RELATIVE ${ilk_py_rt} CONFIGURE_DEPENDS
     ${ilk_py_rt}/*.py)
list(SORT ilk_py_rt_files)
set(ilk_py_rt_paths "")
foreach(t ${ilk_py_rt_files})
  list(APPEND ilk_py_rt_paths ${ilk_py_rt}/${t})
endforeach()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/PythonRuntime.inc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/PythonRuntime.inc
          -DROOT=${ilk_py_rt} "-DFILES=${ilk_py_rt_files}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
  DEPENDS ${ilk_py_rt_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedTemplates.cmake
  COMMENT "Embedding the Python runtime"
  VERBATIM)
target_sources(ILKCodeGen PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/PythonRuntime.inc)
