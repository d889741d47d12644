add_subdirectory(ilk-opt)
add_subdirectory(ilk-run)
add_subdirectory(ilk-translate)
add_subdirectory(ilkc)
