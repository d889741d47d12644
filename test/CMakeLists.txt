find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(ILK_LIT lit.py PATHS /usr/lib/llvm-14/build/utils/lit
             NO_DEFAULT_PATH REQUIRED)
find_program(ILK_FILECHECK FileCheck PATHS /usr/lib/llvm-14/bin
             NO_DEFAULT_PATH REQUIRED)
get_filename_component(ILK_LLVM_TOOLS_DIR ${ILK_FILECHECK} DIRECTORY)

set(ILK_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data)
configure_file(lit/lit.site.cfg.py.in
               ${CMAKE_CURRENT_BINARY_DIR}/lit/lit.site.cfg.py @ONLY)

add_test(NAME lit
         COMMAND ${Python3_EXECUTABLE} ${ILK_LIT} -sv
                 ${CMAKE_CURRENT_BINARY_DIR}/lit)
# lit's per-test timeout needs psutil, which is not installed; bound the
# whole suite instead.
set_tests_properties(lit PROPERTIES TIMEOUT 1800)

# The Python back ends (test/python, docs/Python.md): pytest under the
# interpreter that has Debian's NumPy, PyTorch, PyKDL and pybind11
# (scripts/test.sh passes -DPython3_EXECUTABLE=/usr/bin/python3). Once, in
# the plain build: it compiles C++ packages, which the sanitizers would only
# slow down.
if(NOT ILK_SANITIZE)
  add_test(NAME python
           COMMAND ${Python3_EXECUTABLE} -m pytest -p no:cacheprovider -q
                   ${CMAKE_CURRENT_SOURCE_DIR}/python
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/python-tmp)
  set_tests_properties(python PROPERTIES TIMEOUT 1200 ENVIRONMENT
    "ILK_TOOLS_DIR=${ILK_TOOLS_DIR};ILK_RUNTIME_CMAKE_DIR=${PROJECT_SOURCE_DIR}/runtime/cmake;ILK_SHARED_DATA=${ILK_SHARED_DATA_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()

# The install test (test/install/install-test.sh, docs/Install.md): install,
# move the prefix, hide the source tree, build a find_package(ILK) consumer,
# pkg-config and the .deb. Once, in the plain build.
if(NOT ILK_SANITIZE)
  add_test(NAME install
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install-test.sh
                   ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/install-tmp)
  set_tests_properties(install PROPERTIES TIMEOUT 900)
endif()

# The command blocks of README.md and docs/GettingStarted.md, run as a
# reader would type them, with this build installed (test/docs).
if(NOT ILK_SANITIZE)
  add_test(NAME docs
           COMMAND ${Python3_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/docs/run-doc-blocks.py
                   --build ${CMAKE_BINARY_DIR} --src ${PROJECT_SOURCE_DIR}
                   --tmp ${CMAKE_CURRENT_BINARY_DIR}/docs-tmp
                   ${PROJECT_SOURCE_DIR}/README.md
                   ${PROJECT_SOURCE_DIR}/docs/GettingStarted.md)
  set_tests_properties(docs PROPERTIES TIMEOUT 900)
endif()
