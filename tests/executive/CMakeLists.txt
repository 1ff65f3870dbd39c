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
    executive_run_test.cpp
    expectations_test.cpp
    replan_executive_test.cpp
    trace_schema_test.cpp
    world_recorder_test.cpp
  LIBS pabt_executive nlohmann_json::nlohmann_json)

# The replay page: a real run's trace -> one self-contained HTML file.
pabt_add_unit_tests(pabt_replay_tests LAYER executive
  SOURCES replay_page_test.cpp
  LIBS pabt_replay pabt_executive nlohmann_json::nlohmann_json)
