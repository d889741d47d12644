# Benchmarks: generated code at -O0 and -O2 against Orocos KDL, in one
# binary, on the same precomputed configurations. scripts/bench.sh builds it
# in Release and prints the table.
find_package(benchmark REQUIRED)

set(ILK_BENCH_GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(ILK_BENCH_INCLUDES "")
set(ILK_BENCH_ROBOTS "")
set(ILK_BENCH_SOURCES "")

# ilk_bench_robot(<name> <model> <query> <base link> <tip link>): generates
# namespaces <name>_O0 and <name>_O2 from the query, whose solvers must be
# `pose` (tip wrt base) and `pose_jac` (the same and its Jacobian).
function(ilk_bench_robot name model query base tip)
  foreach(level O0 O2)
    set(ns ${name}_${level})
    set(dir ${ILK_BENCH_GEN}/${ns})
    add_custom_command(
      OUTPUT ${dir}/${ns}.cpp ${dir}/${ns}.h
      COMMAND ilkc ${model} ${query} -o ${dir} -${level} --namespace ${ns}
              > /dev/null
      DEPENDS ilkc ${model} ${query}
      COMMENT "Generating ${ns}")
    list(APPEND ILK_BENCH_SOURCES ${dir}/${ns}.cpp)
    string(APPEND ILK_BENCH_INCLUDES "#include \"${ns}/${ns}.h\"\n")
  endforeach()
  string(APPEND ILK_BENCH_ROBOTS
         "ILK_BENCH_ROBOT(${name}, \"${model}\", \"${base}\", \"${tip}\")\n")
  set(ILK_BENCH_SOURCES ${ILK_BENCH_SOURCES} PARENT_SCOPE)
  set(ILK_BENCH_INCLUDES ${ILK_BENCH_INCLUDES} PARENT_SCOPE)
  set(ILK_BENCH_ROBOTS ${ILK_BENCH_ROBOTS} PARENT_SCOPE)
endfunction()

set(q ${CMAKE_CURRENT_SOURCE_DIR}/robots)
ilk_bench_robot(ur5 ${PROJECT_SOURCE_DIR}/examples/ur5/ur5.kindsl ${q}/ur5.dtdsl
                base wrist_3)
# Third-party URDFs, when ../shared/data is next to the repository.
set(urdfs ${PROJECT_SOURCE_DIR}/../shared/data/robots)
if(EXISTS ${urdfs}/panda.urdf)
  ilk_bench_robot(panda ${urdfs}/panda.urdf ${q}/panda.dtdsl panda_link0
                  panda_link8)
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
target_link_libraries(ilk-bench PRIVATE ILKKdlModel benchmark::benchmark)
# As a user would build generated code for speed.
target_compile_options(ilk-bench PRIVATE -O3)

if(ILK_BUILD_TESTS)
  # Not a timing: runs the agreement check against KDL that precedes the
  # benchmarks, so the benchmark cannot rot.
  add_test(NAME bench-agreement
           COMMAND ilk-bench --benchmark_filter=^none$)
endif()
