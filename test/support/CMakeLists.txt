# Support code for tests and benchmarks that compare ILK with Orocos KDL.
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)
add_library(ILKKdlModel STATIC KdlModel.cpp KdlUrdf.cpp)
target_include_directories(ILKKdlModel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(ILKKdlModel SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS}
                                                     ${urdfdom_INCLUDE_DIRS})
target_link_libraries(ILKKdlModel PUBLIC ILKParse ${orocos_kdl_LIBRARIES}
                                         ${urdfdom_LIBRARIES})
