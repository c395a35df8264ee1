cmake_minimum_required(VERSION 3.16)
project(ccd_benchmark_suite LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release is what every reported figure is measured with (-O3, no asserts).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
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
