add_library(ILKExport STATIC
  DotWriter.cpp
  KinDSLWriter.cpp
  URDFWriter.cpp
)
target_link_libraries(ILKExport PUBLIC ILKParse)
