cmake_minimum_required(VERSION 3.20)
project(ILK VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Assertions stay on in every build of the compiler itself. ILK_DEBUG_FLAGS is
# the debug information of RelWithDebInfo: scripts/test.sh asks for line
# tables only (-g1), enough for sanitizer reports and a third less compile
# time than -g. Sanitizer builds optimize at -O1, as the ASan docs advise:
# the instrumented Eigen code compiles in half the time of -O2.
set(ILK_DEBUG_FLAGS "-g" CACHE STRING
    "Debug-information flags of RelWithDebInfo builds")
option(ILK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ILK_SANITIZE)
  set(ilk_opt -O1)
else()
  set(ilk_opt -O2)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "${ilk_opt} ${ILK_DEBUG_FLAGS}")
set(CMAKE_CXX_FLAGS_RELEASE "${ilk_opt}")

option(ILK_WERROR "Treat compiler warnings as errors" OFF)
option(ILK_BUILD_TESTS "Build the unit tests and the lit suite" ON)
# scripts/test.sh runs each test once, where it checks most: the GoogleTest
# unit and runtime tests in the sanitizer build (the same assertions, plus
# memory and UB checks), generated code against KDL and the package builds
# in the plain one.
option(ILK_BUILD_UNIT_TESTS "With ILK_BUILD_TESTS: the GoogleTest unit and runtime tests" ON)
option(ILK_BUILD_BENCH "Build the benchmarks against Orocos KDL (bench/)" OFF)
option(ILK_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra -pedantic)
# The evaluator runs the IK runtime: no FMA contraction, like the generated
# packages, so that ilk-run and generated code agree whatever -march.
add_compile_options(-ffp-contract=off)
if(ILK_WERROR)
  add_compile_options(-Werror)
endif()
if(ILK_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ILK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(ILK_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
set(ILK_TOOLS_DIR ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${ILK_TOOLS_DIR})

add_subdirectory(lib)
add_subdirectory(tools)
include(cmake/Install.cmake)

if(ILK_BUILD_TESTS OR ILK_BUILD_BENCH)
  add_subdirectory(test/support)
endif()
if(ILK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(unittests)
  add_subdirectory(test)
endif()
if(ILK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ILK_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
