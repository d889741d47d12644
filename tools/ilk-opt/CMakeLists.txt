add_executable(ilk-opt ilk-opt.cpp)
target_link_libraries(ilk-opt PRIVATE ILKTools)
