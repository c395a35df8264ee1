# One GoogleTest executable per topic, each registered with ctest.
include(GoogleTest)

# Helpers shared by every suite: random geometry, meshes made in code, brute-force references.
add_library(ccd_test_support STATIC test_support.cpp)
target_include_directories(ccd_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ccd_test_support PUBLIC ccd)

# The benchmark meshes are read in place (never copied); tests skip when the folder is absent.
set(CCD_MODELS_DIR "${PROJECT_SOURCE_DIR}/../shared/models")

foreach(topic mesh distance gjk bvh motion_bound time_heap ccd)
  add_executable(test_${topic} test_${topic}.cpp)
  target_link_libraries(test_${topic} PRIVATE ccd ccd_test_support GTest::gtest_main)
  target_compile_definitions(test_${topic} PRIVATE CCD_MODELS_DIR="${CCD_MODELS_DIR}")
  # Discovery runs the executable at build time; give slow machines room.
  gtest_discover_tests(test_${topic} DISCOVERY_TIMEOUT 60)
endforeach()
