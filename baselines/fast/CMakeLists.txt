# FAST-like baseline: convex surface decomposition, convex hull tree, conservative
# advancement with GJK (Zhang, Lee and Kim 2006). See README.md.
add_library(baselines_fast
  src/manifold_check.cpp
  src/virtual_faces.cpp
  src/convex_decomposition.cpp
  src/hull_tree.cpp
  src/preprocess.cpp
  src/fast_ca.cpp
)
target_include_directories(baselines_fast PUBLIC include)
# Hulls and GJK are the library's (ccd/include/ccd/convex_hull.h, gjk_distance.h).
target_link_libraries(baselines_fast PUBLIC ccd)
set_property(GLOBAL APPEND PROPERTY CCD_METHOD_LIBRARIES baselines_fast)

add_executable(fast-decompose tools/fast_decompose.cpp)
target_link_libraries(fast-decompose PRIVATE baselines_fast)
set_target_properties(fast-decompose PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

if(CCD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
