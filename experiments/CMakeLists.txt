# The scenarios' shared pieces: frames files and the registry of methods.
add_library(experiments_common frames.cpp method_registry.cpp)
target_include_directories(experiments_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(experiments_common PUBLIC ccd PRIVATE nlohmann_json::nlohmann_json)

add_executable(ccd-query ccd_query.cpp)
target_link_libraries(ccd-query PRIVATE experiments_common)
set_target_properties(ccd-query PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
