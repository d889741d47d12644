add_library(ILKCodeGen STATIC
  CodeGenOptions.cpp
  CppNames.cpp
  EigenEmitter.cpp
  EmissionPlan.cpp
  PackageWriter.cpp
  ReferenceData.cpp
  Targets.cpp
  Templates.cpp
)
target_link_libraries(ILKCodeGen PUBLIC ILKIR)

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
