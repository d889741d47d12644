# Embeds template files into C++: cmake -DOUT=<file.inc> -DROOT=<dir>
# -DFILES="a;b" -P EmbedTemplates.cmake writes one {"a", R"(...)"} entry per
# file, named by its path relative to ROOT without the ".in" suffix (the
# package templates of lib/CodeGen/Templates, the C99 runtime files).
set(text "// Generated from ${ROOT} by cmake/EmbedTemplates.cmake.\n")
foreach(f ${FILES})
  file(READ ${ROOT}/${f} content)
  string(FIND "${content}" ")ilk_template\"" bad)
  if(NOT bad EQUAL -1)
    message(FATAL_ERROR "${f} contains the raw-string delimiter")
  endif()
  string(REGEX REPLACE "\\.in$" "" name "${f}")
  string(APPEND text "{\"${name}\", R\"ilk_template(${content})ilk_template\"},\n")
endforeach()
# Only touch the output when it changes, so dependents do not rebuild.
if(EXISTS ${OUT})
  file(READ ${OUT} old)
  if(old STREQUAL text)
    return()
  endif()
endif()
file(WRITE ${OUT} "${text}")
