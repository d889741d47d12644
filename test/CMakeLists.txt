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
