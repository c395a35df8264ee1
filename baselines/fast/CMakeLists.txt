# FAST-like baseline: convex surface decomposition, convex hull tree, conservative
# advancement with GJK (Zhang, Lee and Kim 2006). See README.md.
find_package(Qhull REQUIRED CONFIG)

add_library(baselines_fast
  src/manifold_check.cpp
  src/virtual_faces.cpp
  src/convex_decomposition.cpp
  src/convex_hull.cpp
  src/hull_tree.cpp
  src/preprocess.cpp
  src/support.cpp
  src/gjk_distance.cpp
  src/fast_ca.cpp
)
target_include_directories(baselines_fast PUBLIC include)
target_link_libraries(baselines_fast PUBLIC ccd PRIVATE Qhull::qhull_r)
set_property(GLOBAL APPEND PROPERTY CCD_METHOD_LIBRARIES baselines_fast)

add_executable(fast-decompose tools/fast_decompose.cpp)
target_link_libraries(fast-decompose PRIVATE baselines_fast)
set_target_properties(fast-decompose PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

if(CCD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
