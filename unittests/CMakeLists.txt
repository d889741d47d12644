find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(ILKUnitTests
  FrontendTest.cpp
  IRTest.cpp
  PassesTest.cpp
  RoundTripTest.cpp
  SupportTest.cpp
  TestUtils.cpp
)
target_link_libraries(ILKUnitTests PRIVATE ILKParse ILKPasses GTest::gtest GTest::gtest_main)
target_compile_definitions(ILKUnitTests PRIVATE
  ILK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ILK_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(ILKUnitTests DISCOVERY_TIMEOUT 60)
