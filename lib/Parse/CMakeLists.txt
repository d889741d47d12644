find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_library(ILK_TINYXML_LIBRARY tinyxml REQUIRED)
add_library(ILKParse STATIC
  Frontend.cpp
  JointLimits.cpp
  KinDSL.cpp
  ClosedFormIK.cpp
  Dynamics.cpp
  Lowering.cpp
  QueryDSL.cpp
  QueryYAML.cpp
  RobotModel.cpp
  RobotModelBuilder.cpp
  TextLexer.cpp
  URDF.cpp
  XMLFile.cpp
  MJCF.cpp
  YAMLText.cpp
)
target_link_libraries(ILKParse PUBLIC ILKIR
                      PRIVATE yaml-cpp ${urdfdom_LIBRARIES} ${ILK_TINYXML_LIBRARY})
target_include_directories(ILKParse SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
