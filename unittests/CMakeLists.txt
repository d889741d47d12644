find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(ILKUnitTests
  FrontendTest.cpp
  IRTest.cpp
  KdlTest.cpp
  PassesTest.cpp
  RoundTripTest.cpp
  SupportTest.cpp
  TestUtils.cpp
)
target_link_libraries(ILKUnitTests PRIVATE ILKParse ILKPasses ILKKdlModel GTest::gtest GTest::gtest_main)
target_compile_definitions(ILKUnitTests PRIVATE
  ILK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ILK_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(ILKUnitTests DISCOVERY_TIMEOUT 60)

# The runtime is tested on its own: only Eigen and runtime/include.
add_executable(ILKRuntimeTests RuntimeTest.cpp)
target_include_directories(ILKRuntimeTests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include)
target_link_libraries(ILKRuntimeTests PRIVATE Eigen3::Eigen GTest::gtest GTest::gtest_main)
gtest_discover_tests(ILKRuntimeTests DISCOVERY_TIMEOUT 60)
