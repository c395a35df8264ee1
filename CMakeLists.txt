cmake_minimum_required(VERSION 3.16)
project(ccd_benchmark_suite LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release is what every reported figure is measured with (-O3, no asserts). No errno
# from libm: nothing reads it, and without it a square root is one instruction, not one
# with a branch to the library for a negative argument (a NaN either way); RSS-CA-ToC's
# instructions -2.4% on the golf ball and the torus knot, every answer and count the same.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -fno-math-errno")
# The flags in use, for machine.json (the cache's CMAKE_CXX_FLAGS_RELEASE keeps CMake's default).
set(CCD_CXX_FLAGS_RELEASE_IN_USE "${CMAKE_CXX_FLAGS_RELEASE}" CACHE INTERNAL "Release flags in use")
# Link-time optimisation of Release builds: the searches' hottest calls cross files (the
# pair and motion bounds, a node's axes); inlined, a query takes 3-6% less time, with the
# same arithmetic (every per-frame answer and count checked equal). Recorded in machine.json.
option(CCD_LTO "Link-time optimisation of Release builds" ON)
set(CCD_LTO_IN_USE OFF CACHE INTERNAL "whether CCD_LTO applies")
if(CCD_LTO)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT ccd_lto_supported OUTPUT ccd_lto_error LANGUAGES CXX)
  if(ccd_lto_supported)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
    set(CCD_LTO_IN_USE ON CACHE INTERNAL "whether CCD_LTO applies")
  else()
    message(WARNING "CCD_LTO: link-time optimisation is not supported here, building without it: ${ccd_lto_error}")
  endif()
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

option(CCD_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CCD_BUILD_BENCHMARKS "Build the Google Benchmark drivers" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

if(CCD_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
if(CCD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(ccd)
add_subdirectory(baselines)
add_subdirectory(experiments)
