find_package(yaml-cpp REQUIRED)
add_library(ILKParse STATIC
  Frontend.cpp
  KinDSL.cpp
  Lowering.cpp
  QueryDSL.cpp
  QueryYAML.cpp
  RobotModel.cpp
  TextLexer.cpp
)
target_link_libraries(ILKParse PUBLIC ILKIR PRIVATE yaml-cpp)
