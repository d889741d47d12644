add_executable(ilk-run ilk-run.cpp)
target_link_libraries(ilk-run PRIVATE ILKTools)
