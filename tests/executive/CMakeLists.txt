pabt_add_unit_tests(pabt_scenario_tests LAYER executive
  SOURCES
    bad_files_test.cpp
    documented_examples_test.cpp
    random_ranges_test.cpp
    robustness_test.cpp
    scenario_loader_test.cpp
    yaml_helpers_test.cpp
  # yaml-cpp: documented_examples_test.cpp merges the page's snippets with it.
  LIBS pabt_scenario yaml-cpp)

# The executives end to end: the run loop's endings, snapshots and traces, expectations, and
# the replanning baseline on shipped scenarios (PA-BT's own regression runs are the scenario
# CTests).
pabt_add_unit_tests(pabt_executive_tests LAYER executive
  SOURCES
    btcpp_export_test.cpp
    executive_run_test.cpp
    run_watchdog_test.cpp
    expectations_test.cpp
    progress_monitor_test.cpp
    objects_between_hands_test.cpp
    replan_executive_test.cpp
    trace_schema_test.cpp
    report_schema_test.cpp
    world_recorder_test.cpp
    tree_file_test.cpp
    ../support/btcpp_structure.cpp
    ../batch/xml_check.cpp
  LIBS pabt_executive pabt_batch nlohmann_json::nlohmann_json)

# The replay page: a real run's trace -> one self-contained HTML file.
pabt_add_unit_tests(pabt_replay_tests LAYER executive
  SOURCES replay_page_test.cpp
  LIBS pabt_replay pabt_executive nlohmann_json::nlohmann_json)

# The run-time property over mutated library scenarios (run_property_test.cpp): labelled
# `property`, not `unit`, since it runs 300 short scenarios (about a minute in all).
add_executable(pabt_property_tests run_property_test.cpp
                                   ${PABT_SOURCE_ROOT}/executive/cli/cli_support.cpp)
target_link_libraries(pabt_property_tests PRIVATE pabt_executive yaml-cpp GTest::gtest_main
                                                  pabt_options)
target_include_directories(pabt_property_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(pabt_property_tests PRIVATE PABT_SOURCE_DIR="${PABT_SOURCE_ROOT}")
gtest_discover_tests(pabt_property_tests TEST_PREFIX "property." PROPERTIES LABELS property
                     TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# pabt render: pictures of shipped scenarios read back from their SVG, and their PNG.
pabt_add_unit_tests(pabt_render_tests LAYER executive
  SOURCES render_test.cpp ../batch/xml_check.cpp
  LIBS pabt_render pabt_executive pabt_world)
