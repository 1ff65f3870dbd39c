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
    expectations_test.cpp
    replan_executive_test.cpp
    tree_file_test.cpp
    ../support/btcpp_structure.cpp
    ../batch/xml_check.cpp
  LIBS pabt_executive)
