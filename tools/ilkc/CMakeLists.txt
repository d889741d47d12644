add_executable(ilkc ilkc.cpp)
target_link_libraries(ilkc PRIVATE ILKTools)
