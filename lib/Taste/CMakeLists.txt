# TASTE function blocks around a package (docs/TASTE.md): the config reader
# and the bridge writer, with ilk-dconv's conversions.
find_package(yaml-cpp REQUIRED)
add_library(ILKTaste STATIC
  TasteBridge.cpp
  TasteConfig.cpp
)
target_link_libraries(ILKTaste PUBLIC ILKTarget ILKDConv ILKParse
                      PRIVATE yaml-cpp)
