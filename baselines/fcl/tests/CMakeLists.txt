# GoogleTest suites of the FCL baselines, each registered with ctest.
include(GoogleTest)

# Brute-force reference and closed test meshes made in code.
add_library(fcl_test_support STATIC reference.cpp test_meshes.cpp)
target_include_directories(fcl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcl_test_support PUBLIC ccd)

foreach(test fcl_layout_test fcl_motion_test fcl_ca_test)
  add_executable(${test} ${test}.cpp)
  # These include FCL headers: same Eigen alignment as libfcl.so (../CMakeLists.txt).
  target_compile_definitions(${test} PRIVATE ${FCL_EIGEN_ABI_DEFINITIONS})
  target_link_libraries(${test} PRIVATE baselines_fcl fcl_test_support fcl GTest::gtest_main)
  gtest_discover_tests(${test} DISCOVERY_TIMEOUT 60)
endforeach()
