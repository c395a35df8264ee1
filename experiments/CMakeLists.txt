# Python (standard library only) for the checks and runners the tools call (ccd-bench --goals, ctest).
set(CCD_PYTHON /usr/bin/python3 CACHE FILEPATH "Python (standard library only) for experiments/runners and checks")

# The scenarios' shared pieces: frames files and the registry of methods, linked with every
# method library a folder under baselines/ put on the global property CCD_METHOD_LIBRARIES.
get_property(method_libraries GLOBAL PROPERTY CCD_METHOD_LIBRARIES)
add_library(experiments_common lib/command_line.cpp lib/frames.cpp lib/method_registry.cpp lib/model_pair.cpp
            lib/output_file.cpp lib/reference.cpp scenarios/drop_scenario.cpp)
target_include_directories(experiments_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib ${CMAKE_CURRENT_SOURCE_DIR}/scenarios)
target_link_libraries(experiments_common PUBLIC ccd nlohmann_json::nlohmann_json PRIVATE ${method_libraries})

add_executable(ccd-query tools/ccd_query.cpp)
target_link_libraries(ccd-query PRIVATE experiments_common)
set_target_properties(ccd-query PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_executable(ccd-drop tools/ccd_drop.cpp)
target_link_libraries(ccd-drop PRIVATE experiments_common)
set_target_properties(ccd-drop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_executable(ccd-reference tools/ccd_reference.cpp)
target_link_libraries(ccd-reference PRIVATE experiments_common)
set_target_properties(ccd-reference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

if(CCD_BUILD_BENCHMARKS)
  add_executable(ccd-bench tools/ccd_bench.cpp)
  target_link_libraries(ccd-bench PRIVATE experiments_common benchmark::benchmark)
  target_compile_definitions(ccd-bench PRIVATE CCD_PYTHON="${CCD_PYTHON}"
                             CCD_GOALS_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/checks/check_goals.py")
  set_target_properties(ccd-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

# The stability set (README.md, "Stability"): the case generator, and a ctest that runs it
# and run_stability.py on every case for RSS-CA.
add_executable(ccd-stability-gen tools/ccd_stability_gen.cpp scenarios/stability_cases.cpp)
target_link_libraries(ccd-stability-gen PRIVATE experiments_common)
set_target_properties(ccd-stability-gen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

if(CCD_BUILD_TESTS)
  set(stability_dir ${PROJECT_BINARY_DIR}/stability-test)
  add_test(NAME stability_generate
           COMMAND ccd-stability-gen --out ${stability_dir}/cases --reference --quiet)
  set_tests_properties(stability_generate PROPERTIES FIXTURES_SETUP stability_cases TIMEOUT 300)
  # RSS-CA fails no stability case, except by a clear refusal of bad input.
  add_test(NAME stability_rssca
           COMMAND ${CCD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/runners/run_stability.py
                   --build-dir ${PROJECT_BINARY_DIR} --cases ${stability_dir}/cases
                   --out ${stability_dir}/stability-rssca.csv --methods rssca --check)
  set_tests_properties(stability_rssca PROPERTIES FIXTURES_REQUIRED stability_cases TIMEOUT 900)

  # ccd-bench's methods and rounds: --skip_methods, --rounds (tests/).
  if(TARGET ccd-bench)
    add_test(NAME bench_methods
             COMMAND ${CCD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_bench_methods.py $<TARGET_FILE:ccd-bench>
                     ${PROJECT_SOURCE_DIR}/../shared/models ${PROJECT_SOURCE_DIR}/../shared/bench/frames/shoot-1.json
                     ${PROJECT_BINARY_DIR}/bench-methods-test)
    set_tests_properties(bench_methods PROPERTIES TIMEOUT 600)
  endif()

  # The drop scenario's own references against the frames file's (tests/).
  include(GoogleTest)
  add_executable(test_drop_scenario tests/test_drop_scenario.cpp)
  target_link_libraries(test_drop_scenario PRIVATE experiments_common ccd_test_support GTest::gtest_main)
  gtest_discover_tests(test_drop_scenario DISCOVERY_TIMEOUT 60)
endif()
