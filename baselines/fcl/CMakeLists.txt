# FCL 0.7 baselines (Debian's libfcl-dev): README.md says what each method is.
#
# fcl-config pulls in libccd's config, whose imported target is also named `ccd`: as the
# suite's own `ccd` target already exists, libccd's config returns early and `fcl`'s link
# interface resolves `ccd` to the suite's library. Nothing here calls libccd directly, and
# libfcl.so brings libccd.so.2 along as its own dependency.
find_package(fcl 0.7 REQUIRED)

# Eigen's alignment changes the layout of FCL's structs (Transform3d and everything that
# holds one): it must match the prebuilt libfcl.so (16 bytes), whatever -march the suite
# is built with. Every file that includes FCL headers uses these (tests/ too).
set(FCL_EIGEN_ABI_DEFINITIONS EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MAX_STATIC_ALIGN_BYTES=16)

add_library(baselines_fcl fcl_model.cpp fcl_motion.cpp fcl_ca.cpp fcl_distance_oracle.cpp)
target_include_directories(baselines_fcl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(baselines_fcl PRIVATE ${FCL_EIGEN_ABI_DEFINITIONS})
target_link_libraries(baselines_fcl PUBLIC ccd PRIVATE fcl)
set_property(GLOBAL APPEND PROPERTY CCD_METHOD_LIBRARIES baselines_fcl)

if(CCD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
