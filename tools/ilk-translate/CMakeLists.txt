add_executable(ilk-translate ilk-translate.cpp)
target_link_libraries(ilk-translate PRIVATE ILKTools)
