# The scenarios' shared pieces: frames files and the registry of methods.
add_library(experiments_common command_line.cpp frames.cpp method_registry.cpp output_file.cpp reference.cpp drop_scenario.cpp)
target_include_directories(experiments_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(experiments_common PUBLIC ccd PRIVATE nlohmann_json::nlohmann_json baselines_fcl baselines_fast)

add_executable(ccd-query ccd_query.cpp)
target_link_libraries(ccd-query PRIVATE experiments_common)
set_target_properties(ccd-query PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_executable(ccd-drop ccd_drop.cpp)
target_link_libraries(ccd-drop PRIVATE experiments_common)
set_target_properties(ccd-drop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_executable(ccd-reference ccd_reference.cpp)
target_link_libraries(ccd-reference PRIVATE experiments_common)
set_target_properties(ccd-reference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

if(CCD_BUILD_BENCHMARKS)
  add_executable(ccd-bench ccd_bench.cpp)
  target_link_libraries(ccd-bench PRIVATE experiments_common benchmark::benchmark)
  set_target_properties(ccd-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
