add_executable(ilk-dconv ilk-dconv.cpp)
target_link_libraries(ilk-dconv PRIVATE ILKTools)
