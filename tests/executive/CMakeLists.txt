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
    report_json_test.cpp
    report_schema_test.cpp
    planning_ledger_test.cpp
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
                     ENVIRONMENT "${PABT_TEST_ENVIRONMENT}"
                     TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# pabt render: pictures of shipped scenarios read back from their SVG, and their PNG.
pabt_add_unit_tests(pabt_render_tests LAYER executive
  SOURCES render_test.cpp ../batch/xml_check.cpp
  LIBS pabt_render pabt_executive pabt_world)

# A user's own symbolic domain through the executive: the office robot of
# examples/office_executive, built here from its sources. The example includes pabt as an
# installed consumer does (<pabt/executive/...>); links in the build tree give the source
# folders that prefix.
set(PABT_PREFIXED_INCLUDE ${CMAKE_BINARY_DIR}/prefixed_include)
file(MAKE_DIRECTORY ${PABT_PREFIXED_INCLUDE}/pabt)
foreach(layer bt planner world executive)
  file(CREATE_LINK ${PABT_SOURCE_ROOT}/${layer} ${PABT_PREFIXED_INCLUDE}/pabt/${layer} SYMBOLIC)
endforeach()
set(PABT_OFFICE_EXAMPLE ${PABT_SOURCE_ROOT}/examples/office_executive)
add_library(pabt_office_example STATIC ${PABT_OFFICE_EXAMPLE}/office_binding.cpp)
target_include_directories(pabt_office_example PUBLIC ${PABT_PREFIXED_INCLUDE})
target_link_libraries(pabt_office_example PUBLIC pabt_executive PRIVATE pabt_options)

pabt_add_unit_tests(pabt_domain_binding_tests LAYER executive
  SOURCES domain_binding_test.cpp
  LIBS pabt_office_example pabt_executive nlohmann_json::nlohmann_json)

# The example's own program, as a consumer runs it, with trace, DOT snapshots and report, under
# each executive; the scenario's expect: block decides, with its replan: overrides for the
# baseline (coffee.yaml: PA-BT's tree halts GoTo(kitchen) when the door shuts, the baseline's
# GoTo(kitchen) fails there instead; tea_or_coffee.yaml: a disjunctive and a negated goal).
add_executable(run_office ${PABT_OFFICE_EXAMPLE}/run_office.cpp)
target_link_libraries(run_office PRIVATE pabt_office_example pabt_options)
foreach(scenario coffee tea_or_coffee)
  foreach(executive pabt replan)
    set(name examples.office_executive.${executive})
    if(NOT scenario STREQUAL "coffee")
      set(name examples.office_executive.${scenario}.${executive})
    endif()
    set(out ${CMAKE_CURRENT_BINARY_DIR}/office_${scenario}_${executive})
    add_test(NAME ${name}
             COMMAND run_office ${PABT_OFFICE_EXAMPLE}/${scenario}.yaml --executive ${executive}
                     --trace ${out}/trace.jsonl --dot ${out}/dot --report ${out}/report.json)
    set_tests_properties(${name} PROPERTIES LABELS unit
                         PASS_REGULAR_EXPRESSION "office_${scenario}: goal_reached.*expectations met")
  endforeach()
endforeach()

# The office domain as a plugin of the `pabt` program (docs/writing-a-domain.md, "As a plugin"),
# built from the example's sources against the headers only, as an installed consumer builds it
# with pabt::domain_plugin; and two libraries the loader must refuse. The CLI test runs
# `pabt test`, `run` and `batch` on the example's coffee.yaml through the plugin, and checks
# the errors of a missing library, one without the entry point, one of another ABI and a
# domain that is not registered.
add_library(office_domain MODULE ${PABT_OFFICE_EXAMPLE}/office_plugin.cpp
                                 ${PABT_OFFICE_EXAMPLE}/office_binding.cpp)
target_include_directories(office_domain PRIVATE ${PABT_PREFIXED_INCLUDE})
target_link_libraries(office_domain PRIVATE pabt_domain_plugin pabt_options)
set_target_properties(office_domain PROPERTIES PREFIX "")
add_library(not_a_plugin MODULE plugins/not_a_plugin.cpp)
add_library(wrong_abi_plugin MODULE plugins/wrong_abi_plugin.cpp)
target_link_libraries(wrong_abi_plugin PRIVATE pabt_domain_plugin pabt_options)
add_test(NAME cli.domain_plugin
  COMMAND ${CMAKE_COMMAND} -DPABT=$<TARGET_FILE:pabt> -DSOURCE=${PABT_SOURCE_ROOT}
          -DOFFICE_PLUGIN=$<TARGET_FILE:office_domain> -DNOT_A_PLUGIN=$<TARGET_FILE:not_a_plugin>
          -DWRONG_ABI_PLUGIN=$<TARGET_FILE:wrong_abi_plugin>
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/domain_plugin
          -P ${CMAKE_CURRENT_SOURCE_DIR}/plugins/plugin_cli_test.cmake)
set_tests_properties(cli.domain_plugin PROPERTIES LABELS scenario TIMEOUT 120)

pabt_isolate_tests()
