# GoogleTest suite of the FAST-like baseline, registered with ctest. Brute-force
# references and meshes made in code: ccd_test_support (ccd/tests/).
include(GoogleTest)
add_executable(fast_tests
  manifold_test.cpp
  decomposition_test.cpp
  virtual_faces_test.cpp
  support_test.cpp
  fast_ca_test.cpp
)
target_link_libraries(fast_tests PRIVATE baselines_fast ccd_test_support GTest::gtest_main)
gtest_discover_tests(fast_tests)
