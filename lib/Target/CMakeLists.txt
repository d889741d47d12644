# One library per back end, and the registry the tools see (Targets.def).
add_subdirectory(Eigen)
add_subdirectory(C99)
add_subdirectory(Python)
add_subdirectory(Octave)

add_library(ILKTarget STATIC Targets.cpp)
target_link_libraries(ILKTarget PUBLIC ILKTargetEigen ILKTargetC99
                      ILKTargetPython ILKTargetOctave)
