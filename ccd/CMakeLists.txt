add_library(ccd
  src/mesh_load.cpp
  src/mesh_read_text.cpp
  src/mesh_normalize.cpp
  src/motion.cpp
  src/segment_distance.cpp
  src/triangle_distance.cpp
  src/rss_fit.cpp
  src/rss_distance.cpp
  src/bvh_build.cpp
  src/node_pair_bound.cpp
  src/origin_support.cpp
  src/distance_query.cpp
  src/front_list.cpp
  src/motion_bound.cpp
  src/stage_sphere.cpp
  src/stage_upper.cpp
  src/stage_exact.cpp
  src/rssca.cpp
  src/rssca_toc.cpp
  src/toc_search.cpp
  src/method_settings.cpp
  src/convex_hull.cpp
  src/convex_support.cpp
  src/gjk_distance.cpp
  src/node_hulls.cpp
)
find_package(Qhull REQUIRED CONFIG)  # convex hulls (convex_hull.h): node_hulls.h's and the FAST-like's
target_include_directories(ccd PUBLIC include)
target_link_libraries(ccd PUBLIC Eigen3::Eigen PRIVATE assimp::assimp Qhull::qhull_r)

if(CCD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
