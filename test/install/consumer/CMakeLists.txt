# A project that uses an installed ILK as a user would (docs/Install.md):
# find_package(ILK), then one ilk_add_package per back end.
cmake_minimum_required(VERSION 3.16)
project(ilk_consumer LANGUAGES C CXX)

find_package(ILK 0.1 REQUIRED)

ilk_add_package(arm MODEL model/ur5.kindsl QUERY model/fk.dtdsl)
ilk_add_package(arm_c MODEL model/ur5.kindsl QUERY model/fk.dtdsl TARGET c99
                OPTIONS -O2)

add_executable(use-eigen use-eigen.cpp)
target_link_libraries(use-eigen PRIVATE ILK::arm)
add_executable(use-c99 use-c99.c)
target_link_libraries(use-c99 PRIVATE ILK::arm_c)
