add_library(ILKDConv STATIC
  ASN1.cpp
  Conversion.cpp
  DataView.cpp
  DProto.cpp
)
target_link_libraries(ILKDConv PUBLIC ILKSupport)
