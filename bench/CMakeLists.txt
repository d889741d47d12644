# Benchmarks: generated code at -O0 and -O2 against Orocos KDL, in one
# binary, on the same precomputed configurations. scripts/bench.sh builds it
# in Release and prints the table.
find_package(benchmark REQUIRED)
# The test suite builds the benchmarks only for their agreement checks with
# KDL: one 6-joint and one 7-joint robot are enough there (every shared URDF
# is checked against KDL by unittests/UrdfKdlTest.cpp).
option(ILK_BENCH_SMOKE "Benchmark the UR5 and the Panda only" OFF)

set(ILK_BENCH_GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(ILK_BENCH_INCLUDES "")
set(ILK_BENCH_ROBOTS "")
set(ILK_BENCH_SOURCES "")

# ilk_bench_package(<ns> <model> <query> <limits or ""> <eigen|c99>
# <ilkc options>...): the rule that generates package <ns> into
# ${ILK_BENCH_GEN}/<ns>, with the joint limits file if one is given.
function(ilk_bench_package ns model query limits target)
  set(dir ${ILK_BENCH_GEN}/${ns})
  set(ext cpp)
  if(target STREQUAL "c99")
    set(ext c)
  endif()
  set(lim "")
  if(limits)
    set(lim --joint-limits ${limits})
  endif()
  add_custom_command(
    OUTPUT ${dir}/${ns}.${ext} ${dir}/${ns}_batch.${ext} ${dir}/${ns}.h
    COMMAND ilkc ${model} ${query} ${lim} ${ARGN} -o ${dir} --target ${target}
            --namespace ${ns} > /dev/null
    DEPENDS ilkc ${model} ${query} ${limits}
    COMMENT "Generating ${ns}")
endfunction()

# ilk_bench_robot(<name> <model> <query> <base link> <tip link> [<limits>]):
# generates namespaces <name>_O0 and <name>_O2 from the query, whose solvers
# must be `pose` (tip wrt base) and `pose_jac` (the same and its Jacobian),
# and the C99 package <name>_c99 (-O2), with the joint limits file if one is
# given (else the model's limits).
enable_language(C)
function(ilk_bench_robot name model query base tip)
  set(limits "${ARGN}")
  set(ns ${name}_c99)
  set(dir ${ILK_BENCH_GEN}/${ns})
  ilk_bench_package(${ns} ${model} ${query} "${limits}" c99 -O2)
  list(APPEND ILK_BENCH_SOURCES ${dir}/${ns}.c ${dir}/${ns}_batch.c)
  # As the package's CMakeLists.txt with <package>_OPENMP=ON: omp simd and
  # OpenMP threads.
  set_source_files_properties(${dir}/${ns}_batch.c PROPERTIES
    COMPILE_OPTIONS "-fopenmp;-fno-math-errno"
    COMPILE_DEFINITIONS ILK_OPENMP_SIMD)
  string(APPEND ILK_BENCH_INCLUDES "#include \"${ns}/${ns}.h\"\n")
  foreach(level O0 O2)
    set(ns ${name}_${level})
    set(dir ${ILK_BENCH_GEN}/${ns})
    ilk_bench_package(${ns} ${model} ${query} "${limits}" eigen -${level})
    list(APPEND ILK_BENCH_SOURCES ${dir}/${ns}.cpp ${dir}/${ns}_batch.cpp)
    # As the package's CMakeLists.txt compiles its batch entry points.
    set_source_files_properties(${dir}/${ns}_batch.cpp PROPERTIES
      COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno"
      COMPILE_DEFINITIONS ILK_OPENMP_SIMD)
    string(APPEND ILK_BENCH_INCLUDES "#include \"${ns}/${ns}.h\"\n")
  endforeach()
  # The same at -O2 with --fp-contract=fast, built as its package's
  # <package>_FP_CONTRACT=ON does (docs/CodeGen.md, "Contraction"); not in
  # the smoke build, whose test is its agreement with KDL (lit's
  # fp-contract-fast.test checks contraction).
  if(NOT ILK_BENCH_SMOKE)
  set(ns ${name}_fma)
  set(dir ${ILK_BENCH_GEN}/${ns})
  ilk_bench_package(${ns} ${model} ${query} "${limits}" eigen -O2
                    --fp-contract=fast)
  list(APPEND ILK_BENCH_SOURCES ${dir}/${ns}.cpp ${dir}/${ns}_batch.cpp)
  set_source_files_properties(${dir}/${ns}.cpp PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=fast"
    COMPILE_DEFINITIONS ILK_FP_CONTRACT_FAST)
  set_source_files_properties(${dir}/${ns}_batch.cpp PROPERTIES
    COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno;-ffp-contract=fast"
    COMPILE_DEFINITIONS "ILK_OPENMP_SIMD;ILK_FP_CONTRACT_FAST")
  string(APPEND ILK_BENCH_INCLUDES "#include \"${ns}/${ns}.h\"\n")
  # The -O2 package built with the general sines and cosines only
  # (ILK_SINCOS_NO_SMALL): what the small forms of bounded angles gain
  # (docs/CodeGen.md, "Sines and cosines"), in the same run.
  set(ns ${name}_gen)
  set(dir ${ILK_BENCH_GEN}/${ns})
  ilk_bench_package(${ns} ${model} ${query} "${limits}" eigen -O2)
  list(APPEND ILK_BENCH_SOURCES ${dir}/${ns}.cpp ${dir}/${ns}_batch.cpp)
  set_source_files_properties(${dir}/${ns}.cpp PROPERTIES
    COMPILE_DEFINITIONS ILK_SINCOS_NO_SMALL)
  set_source_files_properties(${dir}/${ns}_batch.cpp PROPERTIES
    COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno"
    COMPILE_DEFINITIONS "ILK_OPENMP_SIMD;ILK_SINCOS_NO_SMALL")
  string(APPEND ILK_BENCH_INCLUDES "#include \"${ns}/${ns}.h\"\n")
  endif()
  string(APPEND ILK_BENCH_ROBOTS
         "ILK_BENCH_ROBOT(${name}, \"${model}\", \"${base}\", \"${tip}\")\n")
  set(ILK_BENCH_SOURCES ${ILK_BENCH_SOURCES} PARENT_SCOPE)
  set(ILK_BENCH_INCLUDES ${ILK_BENCH_INCLUDES} PARENT_SCOPE)
  set(ILK_BENCH_ROBOTS ${ILK_BENCH_ROBOTS} PARENT_SCOPE)
endfunction()

set(q ${CMAKE_CURRENT_SOURCE_DIR}/robots)
# The UR5 with its joint limits (+-360 degrees), as the IK benchmarks take it.
ilk_bench_robot(ur5 ${PROJECT_SOURCE_DIR}/examples/ur5/ur5.kindsl ${q}/ur5.dtdsl
                base wrist_3 ${PROJECT_SOURCE_DIR}/examples/ur5/ur5-joint-limits.yaml)
# Third-party URDFs, when ../shared/data is next to the repository.
set(urdfs ${PROJECT_SOURCE_DIR}/../shared/data/robots)
if(EXISTS ${urdfs}/panda.urdf)
  ilk_bench_robot(panda ${urdfs}/panda.urdf ${q}/panda.dtdsl panda_link0
                  panda_link8)
endif()
if(EXISTS ${urdfs}/panda.urdf AND NOT ILK_BENCH_SMOKE)
  ilk_bench_robot(iiwa14 ${urdfs}/iiwa14_no_collision.urdf ${q}/iiwa14.dtdsl
                  base iiwa_link_7)
  ilk_bench_robot(solo12 ${urdfs}/solo12.urdf ${q}/solo12.dtdsl base_link
                  FL_FOOT)
  ilk_bench_robot(talos ${urdfs}/talos_reduced.urdf ${q}/talos.dtdsl base_link
                  arm_left_7_link)
endif()

file(WRITE ${ILK_BENCH_GEN}/BenchRobots.inc.tmp
     "${ILK_BENCH_INCLUDES}\n#ifdef ILK_BENCH_ROBOT\n${ILK_BENCH_ROBOTS}#endif\n")
configure_file(${ILK_BENCH_GEN}/BenchRobots.inc.tmp
               ${ILK_BENCH_GEN}/BenchRobots.inc COPYONLY)

add_executable(ilk-bench KinematicsBench.cpp ${ILK_BENCH_SOURCES})
target_include_directories(ilk-bench PRIVATE ${ILK_BENCH_GEN}
                           ${PROJECT_SOURCE_DIR}/runtime/include)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS C)
target_link_libraries(ilk-bench PRIVATE ILKKdlModel benchmark::benchmark
                      Threads::Threads OpenMP::OpenMP_C)
# As a user would build generated code for speed; C99 as the package does.
target_compile_options(ilk-bench PRIVATE -O3)
if(NOT ILK_BENCH_SMOKE)
  target_compile_definitions(ilk-bench PRIVATE ILK_BENCH_VARIANTS=1)
endif()
set_target_properties(ilk-bench PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)

# IK: ilk_ik_robot(<ns> <model> <limits or ""> <base link> <tip link>)
# generates namespace <ns> from bench/robots/<ns>.dtdsl, whose solvers must be
# `ik` (IKpos, pose) and `ikvel` (IKvel, pose) of the tip wrt the base.
set(ILK_IK_INCLUDES "")
set(ILK_IK_ROBOTS "")
set(ILK_IK_SOURCES "")
function(ilk_ik_robot ns model limits base tip)
  set(dir ${ILK_BENCH_GEN}/${ns})
  set(query ${CMAKE_CURRENT_SOURCE_DIR}/robots/${ns}.dtdsl)
  ilk_bench_package(${ns} ${model} ${query} "${limits}" eigen)
  set_source_files_properties(${dir}/${ns}_batch.cpp PROPERTIES
    COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno"
      COMPILE_DEFINITIONS ILK_OPENMP_SIMD)
  # The C99 package of the same query (<ns>_c99): the C IK core on the C99
  # FK. Its runtime's one source, ilk_ik.c, is the same in every C99
  # package: it is compiled once, from runtime/c99.
  set(cdir ${ILK_BENCH_GEN}/${ns}_c99)
  ilk_bench_package(${ns}_c99 ${model} ${query} "${limits}" c99)
  set(ILK_IK_SOURCES ${ILK_IK_SOURCES} ${dir}/${ns}.cpp ${dir}/${ns}_batch.cpp
      ${cdir}/${ns}_c99.c PARENT_SCOPE)
  set(ILK_IK_INCLUDES "${ILK_IK_INCLUDES}#include \"${ns}/${ns}.h\"\n#include \"${ns}_c99/${ns}_c99.h\"\n"
      PARENT_SCOPE)
  set(ILK_IK_ROBOTS "${ILK_IK_ROBOTS}ILK_IK_ROBOT(${ns}, \"${model}\", \"${limits}\", \"${base}\", \"${tip}\")\n"
      PARENT_SCOPE)
endfunction()

set(shared ${PROJECT_SOURCE_DIR}/../shared/data)
if(EXISTS ${shared}/kin-gen/models/ur5/ur5-kul.kindsl)
  # The protocol's UR5: joint-limited to [-pi, pi].
  ilk_ik_robot(ur5_ik ${shared}/kin-gen/models/ur5/ur5-kul.kindsl
               ${shared}/limits/ur5-kul-joint-limits.yaml base wrist_3)
else()
  ilk_ik_robot(ur5_ik ${PROJECT_SOURCE_DIR}/examples/ur5/ur5.kindsl
               ${PROJECT_SOURCE_DIR}/examples/ur5/ur5-joint-limits.yaml base
               wrist_3)
endif()
if(EXISTS ${urdfs}/panda.urdf)
  ilk_ik_robot(panda_ik ${urdfs}/panda.urdf "" panda_link0 panda_link8)
  if(NOT ILK_BENCH_SMOKE)
    ilk_ik_robot(iiwa14_ik ${urdfs}/iiwa14_no_collision.urdf "" base
                 iiwa_link_7)
  endif()
endif()
file(WRITE ${ILK_BENCH_GEN}/IKRobots.inc.tmp
     "${ILK_IK_INCLUDES}\n#ifdef ILK_IK_ROBOT\n${ILK_IK_ROBOTS}#endif\n")
configure_file(${ILK_BENCH_GEN}/IKRobots.inc.tmp ${ILK_BENCH_GEN}/IKRobots.inc
               COPYONLY)
add_executable(ilk-ik-bench IKBench.cpp ${ILK_IK_SOURCES}
               ${PROJECT_SOURCE_DIR}/runtime/c99/ilk/ilk_ik.c)
target_include_directories(ilk-ik-bench PRIVATE ${ILK_BENCH_GEN}
                           ${PROJECT_SOURCE_DIR}/runtime/include)
target_link_libraries(ilk-ik-bench PRIVATE ILKKdlModel benchmark::benchmark
                      Threads::Threads)
target_compile_options(ilk-ik-bench PRIVATE -O3)
set_target_properties(ilk-ik-bench PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)

# Closed-form IK: ilk_cf_robot(<ns> <model> <limits or ""> <kind>) generates
# the C99 package of bench/robots/<ns>.dtdsl (fk, ikc: method analytic, ik:
# numeric); <kind> is the traits macro of ClosedFormBench.cpp, with its
# arguments after the namespace.
set(ILK_CF_INCLUDES "")
set(ILK_CF_TRAITS "")
set(ILK_CF_ROBOTS "")
set(ILK_CF_SOURCES "")
function(ilk_cf_robot ns model limits kind)
  set(dir ${ILK_BENCH_GEN}/${ns})
  set(query ${CMAKE_CURRENT_SOURCE_DIR}/robots/${ns}.dtdsl)
  ilk_bench_package(${ns} ${model} ${query} "${limits}" c99)
  # As the package's CMakeLists.txt compiles its batch entry points.
  set_source_files_properties(${ILK_BENCH_GEN}/${ns}/${ns}_batch.c PROPERTIES
    COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno"
    COMPILE_DEFINITIONS ILK_OPENMP_SIMD)
  set(ILK_CF_SOURCES ${ILK_CF_SOURCES} ${dir}/${ns}.c ${dir}/${ns}_batch.c
      PARENT_SCOPE)
  set(ILK_CF_INCLUDES "${ILK_CF_INCLUDES}#include \"${ns}/${ns}.h\"\n"
      PARENT_SCOPE)
  string(REPLACE ";" ", " args "${ARGN}")
  set(ILK_CF_TRAITS "${ILK_CF_TRAITS}${kind}(${ns}, ${args})\n" PARENT_SCOPE)
  set(ILK_CF_ROBOTS "${ILK_CF_ROBOTS}ILK_CF_ROBOT(${ns})\n" PARENT_SCOPE)
endfunction()
if(EXISTS ${shared}/kin-gen/models/ur5/ur5-kul.kindsl)
  ilk_cf_robot(ur5_cf ${shared}/kin-gen/models/ur5/ur5-kul.kindsl
               ${shared}/limits/ur5-kul-joint-limits.yaml ILK_CF_POSE
               "\"UR family\"")
else()
  ilk_cf_robot(ur5_cf ${PROJECT_SOURCE_DIR}/examples/ur5/ur5.kindsl
               ${PROJECT_SOURCE_DIR}/examples/ur5/ur5-joint-limits.yaml
               ILK_CF_POSE "\"UR family\"")
endif()
if(EXISTS ${urdfs}/iiwa14_no_collision.urdf)
  ilk_cf_robot(iiwa14_cf ${urdfs}/iiwa14_no_collision.urdf "" ILK_CF_FREE 2
               "\"spherical wrist, joint 3 given\"")
  ilk_cf_robot(solo12_cf ${urdfs}/solo12.urdf "" ILK_CF_POSITION
               "\"3R leg, position\"")
endif()
file(WRITE ${ILK_BENCH_GEN}/ClosedFormRobots.inc.tmp
     "${ILK_CF_INCLUDES}\n#ifdef ILK_CF_TRAITS\n${ILK_CF_TRAITS}#endif\n#ifdef ILK_CF_ROBOT\n${ILK_CF_ROBOTS}#endif\n")
configure_file(${ILK_BENCH_GEN}/ClosedFormRobots.inc.tmp
               ${ILK_BENCH_GEN}/ClosedFormRobots.inc COPYONLY)
add_executable(ilk-closed-form-bench ClosedFormBench.cpp ${ILK_CF_SOURCES}
               ${PROJECT_SOURCE_DIR}/runtime/c99/ilk/ilk_ik.c)
target_include_directories(ilk-closed-form-bench PRIVATE ${ILK_BENCH_GEN})
target_compile_options(ilk-closed-form-bench PRIVATE -O3)
set_target_properties(ilk-closed-form-bench PROPERTIES C_STANDARD 99
                      C_EXTENSIONS OFF)

# Dynamics: ilk_dyn_robot(<ns> <model> <KDL|KDL_TREE|MUJOCO>) generates the
# C99 package of bench/robots/dynamics.dtdsl and its op counts (ilk-opt -O2
# --stats), compared with the reference the third argument names
# (DynamicsBench.cpp).
find_path(ILK_BENCH_MUJOCO_INCLUDE mujoco/mujoco.h)
find_library(ILK_BENCH_MUJOCO_LIBRARY mujoco)
set(ILK_DYN_INCLUDES "")
set(ILK_DYN_ROBOTS "")
set(ILK_DYN_SOURCES "")
function(ilk_dyn_robot ns model ref)
  set(dir ${ILK_BENCH_GEN}/${ns})
  set(query ${CMAKE_CURRENT_SOURCE_DIR}/robots/dynamics.dtdsl)
  ilk_bench_package(${ns} ${model} ${query} "" c99)
  add_custom_command(
    OUTPUT ${dir}.stats
    COMMAND ilk-translate ${model} --query ${query} -o ${dir}.ilk
    COMMAND ilk-opt -O2 --stats ${dir}.ilk -o ${dir}.O2.ilk 2> ${dir}.stats
    DEPENDS ilk-translate ilk-opt ${model} ${query}
    COMMENT "Counting the ops of ${ns}")
  set(ILK_DYN_SOURCES ${ILK_DYN_SOURCES} ${dir}/${ns}.c ${dir}.stats
      PARENT_SCOPE)
  set(ILK_DYN_INCLUDES "${ILK_DYN_INCLUDES}#include \"${ns}/${ns}.h\"\n"
      PARENT_SCOPE)
  set(ILK_DYN_ROBOTS
      "${ILK_DYN_ROBOTS}ILK_DYN_${ref}(${ns}, \"${model}\", \"${dir}.stats\")\n"
      PARENT_SCOPE)
endfunction()
if(ILK_BENCH_MUJOCO_INCLUDE AND ILK_BENCH_MUJOCO_LIBRARY)
  ilk_dyn_robot(ur5_dyn ${PROJECT_SOURCE_DIR}/examples/ur5/ur5.kindsl KDL)
  if(EXISTS ${shared}/mjcf/panda_nohand.xml)
    ilk_dyn_robot(panda_dyn ${shared}/mjcf/panda_nohand.xml MUJOCO)
  endif()
  if(EXISTS ${shared}/mjcf/panda_nohand.xml AND NOT ILK_BENCH_SMOKE)
    ilk_dyn_robot(iiwa14_dyn ${urdfs}/iiwa14_no_collision.urdf KDL)
    ilk_dyn_robot(ur5_urdf_dyn ${urdfs}/ur5_robot.urdf KDL)
    ilk_dyn_robot(iiwa14_mj_dyn ${shared}/mjcf/iiwa14.xml MUJOCO)
    ilk_dyn_robot(ur5e_dyn ${shared}/mjcf/ur5e.xml MUJOCO)
    ilk_dyn_robot(solo12_dyn ${urdfs}/solo12.urdf KDL_TREE)
    ilk_dyn_robot(talos_dyn ${urdfs}/talos_reduced.urdf KDL_TREE)
  endif()
  file(WRITE ${ILK_BENCH_GEN}/DynamicsRobots.inc.tmp
       "${ILK_DYN_INCLUDES}\n#ifdef ILK_DYN_KDL\n${ILK_DYN_ROBOTS}#endif\n")
  configure_file(${ILK_BENCH_GEN}/DynamicsRobots.inc.tmp
                 ${ILK_BENCH_GEN}/DynamicsRobots.inc COPYONLY)
  add_executable(ilk-dynamics-bench DynamicsBench.cpp ${ILK_DYN_SOURCES}
                 ${PROJECT_SOURCE_DIR}/test/support/MujocoLoad.cpp)
  target_include_directories(ilk-dynamics-bench PRIVATE ${ILK_BENCH_GEN})
  target_include_directories(ilk-dynamics-bench SYSTEM PRIVATE
                             ${ILK_BENCH_MUJOCO_INCLUDE})
  target_link_libraries(ilk-dynamics-bench PRIVATE ILKKdlModel
                        ${ILK_BENCH_MUJOCO_LIBRARY} ${ILK_TINYXML_LIBRARY})
  target_compile_options(ilk-dynamics-bench PRIVATE -O3)
  set_target_properties(ilk-dynamics-bench PROPERTIES C_STANDARD 99
                        C_EXTENSIONS OFF)
  if(ILK_BUILD_TESTS)
    # Not a timing: every generated solver agrees with its reference.
    add_test(NAME dynamics-bench-smoke
             COMMAND ilk-dynamics-bench --samples 100 --check-only)
  endif()
endif()

if(ILK_BUILD_TESTS)
  # Not a timing: every closed form solves every target of a short run.
  add_test(NAME closed-form-bench-smoke
           COMMAND ilk-closed-form-bench --samples 200)
  # Not a timing: runs the agreement check against KDL that precedes the
  # benchmarks, so the benchmark cannot rot.
  add_test(NAME bench-agreement
           COMMAND ilk-bench --benchmark_filter=^none$)
  # The protocol on a few targets, and the ikvel agreement with KDL.
  add_test(NAME ik-bench-smoke
           COMMAND ilk-ik-bench --ik-samples 50 --benchmark_filter=^none$)
endif()
