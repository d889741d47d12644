find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(ILKUnitTests
  IRTest.cpp
  PassesTest.cpp
  RoundTripTest.cpp
  SupportTest.cpp
  TestUtils.cpp
)
target_link_libraries(ILKUnitTests PRIVATE ILKPasses GTest::gtest GTest::gtest_main)
gtest_discover_tests(ILKUnitTests DISCOVERY_TIMEOUT 60)
