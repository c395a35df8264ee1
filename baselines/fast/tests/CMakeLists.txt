include(GoogleTest)
add_executable(fast_tests
  test_meshes.cpp
  reference.cpp
  manifold_test.cpp
  decomposition_test.cpp
  gjk_test.cpp
  fast_ca_test.cpp
)
target_link_libraries(fast_tests PRIVATE baselines_fast GTest::gtest_main)
gtest_discover_tests(fast_tests)
