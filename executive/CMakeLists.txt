# executive/: the tick/refine loop, scenario loading, run reports, traces, the pabt command
# line. May include every layer below (ARCHITECTURE.md).

# The scenario loader: YAML file -> executive::Scenario, with FILE:LINE:COLUMN errors.
add_library(pabt_scenario
  body_readers.cpp
  edit_distance.cpp
  event_reader.cpp
  expect_reader.cpp
  fault_reader.cpp
  goal_readers.cpp
  literal_reader.cpp
  load_context.cpp
  message_text.cpp
  name_registry.cpp
  random_ranges.cpp
  scenario.cpp
  scenario_error.cpp
  scenario_loader.cpp
  scene_readers.cpp
  tree_file.cpp
  yaml_document.cpp
  yaml_reader.cpp
  yaml_scalars.cpp
)
target_include_directories(pabt_scenario PUBLIC ${PABT_SOURCE_ROOT})
# scenario.hpp holds world::SceneSpec, which holds Eigen vectors; yaml-cpp stays inside.
# scenario.hpp exposes planner::Literal, hence pabt_planner PUBLIC.
target_link_libraries(pabt_scenario PUBLIC pabt_planner Eigen3::Eigen PRIVATE yaml-cpp pabt_options)
target_compile_features(pabt_scenario PUBLIC cxx_std_20)

# The run loop: ticks and refines against the simulation; traces, reports, DOT snapshots,
# expectations.
add_library(pabt_executive
  dot_snapshots.cpp
  executive.cpp
  expectations.cpp
  pabt_strategy.cpp
  replan_strategy.cpp
  run_recorder.cpp
  run_report.cpp
  run_session.cpp
  trace_writer.cpp
)
target_include_directories(pabt_executive PUBLIC ${PABT_SOURCE_ROOT})
target_link_libraries(pabt_executive
  PUBLIC pabt_scenario pabt_planner
  PRIVATE nlohmann_json::nlohmann_json pabt_options)

# Batch runs over seeds and their summaries: job lists and shards, child processes, result
# lines, statistics, tables and SVG plots. POSIX and the standard library (+ JSON) only, so that
# its tests build fast.
add_library(pabt_batch
  batch/batch_runner.cpp
  batch/child_process.cpp
  batch/job_list.cpp
  batch/plot_axis.cpp
  batch/progress_display.cpp
  batch/result_line.cpp
  batch/statistics.cpp
  batch/summary.cpp
  batch/summary_plots.cpp
  batch/svg_plot.cpp
  batch/text_table.cpp
)
target_include_directories(pabt_batch PUBLIC ${PABT_SOURCE_ROOT})
target_link_libraries(pabt_batch PRIVATE nlohmann_json::nlohmann_json pabt_options)
target_compile_features(pabt_batch PUBLIC cxx_std_20)

# Generated scenario files (the scaling study's rearrangements). The standard library only.
add_library(pabt_generate generate/rearrangement_scenario.cpp)
target_include_directories(pabt_generate PUBLIC ${PABT_SOURCE_ROOT})
target_link_libraries(pabt_generate PRIVATE pabt_options)
target_compile_features(pabt_generate PUBLIC cxx_std_20)

# The command line: pabt run | validate | test | dot | export | batch | summarize | generate.
add_executable(pabt
  cli/batch_command.cpp
  cli/cli_support.cpp
  cli/generate_command.cpp
  cli/main.cpp
  cli/run_command.cpp
  cli/summarize_command.cpp
  cli/test_command.cpp
  cli/tree_commands.cpp
  cli/validate_command.cpp
)
target_link_libraries(pabt PRIVATE pabt_executive pabt_batch pabt_generate CLI11::CLI11 pabt_options)
# `pabt generate` names this tree's robot URDF by default.
target_compile_definitions(pabt PRIVATE PABT_SOURCE_DIR="${PABT_SOURCE_ROOT}")
