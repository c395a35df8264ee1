# GoogleTest suites of the FCL baselines, each registered with ctest.
include(GoogleTest)

# Brute-force references and meshes made in code: ccd_test_support (ccd/tests/), which
# includes no FCL header, so it is built without FCL's Eigen definitions.
foreach(test fcl_layout_test fcl_motion_test fcl_ca_test)
  add_executable(${test} ${test}.cpp)
  # These include FCL headers: same Eigen alignment as libfcl.so (../CMakeLists.txt).
  target_compile_definitions(${test} PRIVATE ${FCL_EIGEN_ABI_DEFINITIONS})
  target_link_libraries(${test} PRIVATE baselines_fcl ccd_test_support fcl GTest::gtest_main)
  gtest_discover_tests(${test} DISCOVERY_TIMEOUT 60)
endforeach()
