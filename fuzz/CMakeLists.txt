# libFuzzer targets: build with clang and -DILK_BUILD_FUZZERS=ON (see
# scripts/fuzz.sh). Every library is instrumented for coverage.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ILK_BUILD_FUZZERS needs clang (CXX=clang++-14)")
endif()

function(ilk_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ILKDConv ILKExport ILKParse ILKPasses
                        ILKTaste)
endfunction()

ilk_add_fuzzer(ilk-ir-fuzzer IRFuzzer.cpp)
ilk_add_fuzzer(ilk-kindsl-fuzzer KinDSLFuzzer.cpp)
ilk_add_fuzzer(ilk-query-fuzzer QueryFuzzer.cpp)
ilk_add_fuzzer(ilk-yaml-query-fuzzer QueryFuzzer.cpp)
target_compile_definitions(ilk-yaml-query-fuzzer PRIVATE ILK_FUZZ_YAML)
ilk_add_fuzzer(ilk-urdf-fuzzer URDFFuzzer.cpp)
ilk_add_fuzzer(ilk-mjcf-fuzzer MJCFFuzzer.cpp)
ilk_add_fuzzer(ilk-export-fuzzer ExportFuzzer.cpp)
ilk_add_fuzzer(ilk-output-fuzzer OutputFuzzer.cpp)
ilk_add_fuzzer(ilk-dproto-fuzzer DProtoFuzzer.cpp)
ilk_add_fuzzer(ilk-asn1-fuzzer ASN1Fuzzer.cpp)
ilk_add_fuzzer(ilk-taste-config-fuzzer TasteConfigFuzzer.cpp)
