# executive/: the tick/refine loop, scenario loading, run reports, traces, the pabt command
# line. May include every layer below (docs/architecture.md).

# The scenario loader: YAML file -> executive::Scenario, with FILE:LINE:COLUMN errors.
add_library(pabt_scenario
  body_readers.cpp
  domain_choice_reader.cpp
  edit_distance.cpp
  event_reader.cpp
  expect_reader.cpp
  fact_readers.cpp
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
  reach_check.cpp
  scene_check.cpp
  robot_joint_readers.cpp
  scene_readers.cpp
  tree_file.cpp
  yaml_document.cpp
  yaml_reader.cpp
  yaml_scalars.cpp
)
target_include_directories(pabt_scenario PUBLIC $<BUILD_INTERFACE:${PABT_SOURCE_ROOT}>)
# scenario.hpp holds world::SceneSpec, which holds Eigen vectors; yaml-cpp stays inside.
# scenario.hpp exposes planner::Literal, hence pabt_planner PUBLIC.
target_link_libraries(pabt_scenario PUBLIC pabt_planner Eigen3::Eigen
                      PRIVATE yaml-cpp $<BUILD_INTERFACE:pabt_options>)
target_compile_features(pabt_scenario PUBLIC cxx_std_20)
pabt_export_library(pabt_scenario NAME scenario COMPONENT executive)

# The run report and its JSON, both directions (report_json.cpp): the core's literals and the
# headers' value types only, so that the batch tools read reports without the world.
add_library(pabt_report
  report_json.cpp
  run_report.cpp
)
target_include_directories(pabt_report PUBLIC $<BUILD_INTERFACE:${PABT_SOURCE_ROOT}>)
target_link_libraries(pabt_report PUBLIC pabt_core Eigen3::Eigen
                      PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                              $<BUILD_INTERFACE:pabt_options>)
target_compile_features(pabt_report PUBLIC cxx_std_20)
pabt_export_library(pabt_report NAME report COMPONENT executive)

# The run loop: ticks and refines against the simulation; traces, reports, DOT snapshots,
# expectations.
add_library(pabt_executive
  domain_binding.cpp
  domain_plugin_loader.cpp
  domain_registry.cpp
  dot_snapshots.cpp
  executive.cpp
  expectations.cpp
  failure_class.cpp
  manipulation_binding.cpp
  pabt_strategy.cpp
  progress_monitor.cpp
  replan_strategy.cpp
  run_recorder.cpp
  planning_ledger.cpp
  run_session.cpp
  run_watchdog.cpp
  symbolic_state.cpp
  trace_writer.cpp
  world_recorder.cpp
)
# The version header domain plugins are stamped with (domain_plugin.hpp).
set(PABT_GENERATED_INCLUDE ${PROJECT_BINARY_DIR}/generated_include)
configure_file(pabt_version.hpp.in ${PABT_GENERATED_INCLUDE}/executive/pabt_version.hpp @ONLY)
target_include_directories(pabt_executive PUBLIC $<BUILD_INTERFACE:${PABT_SOURCE_ROOT}>
                                                 $<BUILD_INTERFACE:${PABT_GENERATED_INCLUDE}>)
target_link_libraries(pabt_executive
  PUBLIC pabt_scenario pabt_planner pabt_report ${CMAKE_DL_LIBS}
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> $<BUILD_INTERFACE:pabt_options>)
# nlohmann_json is header-only: an installed pabt::executive does not need it.
pabt_export_library(pabt_executive NAME executive COMPONENT executive)

# The replay page (pabt run --html, pabt replay): a trace -> one self-contained HTML file. The
# page's template, stylesheet and script live in replay/ and are compiled in; three.js is read
# from Debian's libjs-three when a page is written.
include(PabtEmbedFiles)
set(PABT_REPLAY_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp)
pabt_embed_files(${PABT_REPLAY_ASSETS} pabt::executive::replay
  ${CMAKE_CURRENT_SOURCE_DIR}/replay/page.html.in kPageTemplate
  ${CMAKE_CURRENT_SOURCE_DIR}/replay/replay.css kReplayCss
  ${CMAKE_CURRENT_SOURCE_DIR}/replay/replay.js kReplayJs)
add_library(pabt_replay replay/replay_page.cpp replay/page_meshes.cpp ${PABT_REPLAY_ASSETS})
target_include_directories(pabt_replay PUBLIC ${PABT_SOURCE_ROOT})
target_link_libraries(pabt_replay PRIVATE pabt_executive nlohmann_json::nlohmann_json pabt_options)
target_compile_features(pabt_replay PUBLIC cxx_std_20)

# Pictures of a scenario's scene (pabt render): the world stepped to a time, drawn as SVG by
# our own code, PNG converted from it by rsvg-convert (librsvg2-bin) at run time.
add_library(pabt_render
  render/label_layout.cpp
  render/outline.cpp
  render/picture_file.cpp
  render/scene_snapshot.cpp
  render/scene_svg.cpp
)
target_include_directories(pabt_render PUBLIC ${PABT_SOURCE_ROOT})
target_link_libraries(pabt_render PUBLIC pabt_scenario PRIVATE pabt_world pabt_options)
target_compile_features(pabt_render PUBLIC cxx_std_20)

# Batch runs over seeds and their summaries: job lists and shards, child processes, result
# lines, statistics, tables and SVG plots. POSIX, the standard library, JSON and the run report
# (pabt_report) only, so that its tests build fast.
add_library(pabt_batch
  batch/batch_runner.cpp
  batch/child_process.cpp
  batch/failure_table.cpp
  batch/job_list.cpp
  batch/plot_axis.cpp
  batch/progress_display.cpp
  batch/result_line.cpp
  batch/resume.cpp
  batch/statistics.cpp
  batch/summary.cpp
  batch/summary_plots.cpp
  batch/svg_plot.cpp
  batch/text_table.cpp
)
target_include_directories(pabt_batch PUBLIC ${PABT_SOURCE_ROOT})
target_link_libraries(pabt_batch PRIVATE nlohmann_json::nlohmann_json pabt_report pabt_options)
target_compile_features(pabt_batch PUBLIC cxx_std_20)

# Generated scenario files: the scaling study's rearrangements, and the scene families of the
# population benchmark, whose feasibility witness reads the robot's URDF (world/) and solves
# its IK (planner/motion/).
add_library(pabt_generate
  generate/rearrangement_scenario.cpp
  generate/scene.cpp
  generate/scene_families.cpp
  generate/scene_families_dynamic.cpp
  generate/scene_families_layout.cpp
  generate/scene_generator.cpp
  generate/scene_parts.cpp
  generate/scene_witness.cpp
)
target_include_directories(pabt_generate PUBLIC ${PABT_SOURCE_ROOT})
target_link_libraries(pabt_generate PRIVATE pabt_world pabt_motion pabt_options)
target_compile_features(pabt_generate PUBLIC cxx_std_20)

# The command line: pabt run | validate | test | dot | export | batch | summarize | generate.
add_executable(pabt
  cli/batch_command.cpp
  cli/batch_pages.cpp
  cli/cli_support.cpp
  cli/flag_checks.cpp
  cli/generate_command.cpp
  cli/main.cpp
  cli/replay_command.cpp
  cli/render_command.cpp
  cli/run_command.cpp
  cli/summarize_command.cpp
  cli/test_command.cpp
  cli/tree_commands.cpp
  cli/validate_command.cpp
)
target_link_libraries(pabt PRIVATE pabt_executive pabt_replay pabt_render pabt_batch pabt_generate CLI11::CLI11 pabt_options)
# Domain plugins (executive/domain_plugin.hpp) link no pabt library: their calls into pabt bind
# to the program's own code, one copy of it in the process. So the program exports its symbols,
# and takes in every object of the libraries a plugin builds against, used here or not.
set_target_properties(pabt PROPERTIES ENABLE_EXPORTS ON)
target_link_options(pabt PRIVATE
  "LINKER:--whole-archive" $<TARGET_FILE:pabt_bt> $<TARGET_FILE:pabt_core>
  $<TARGET_FILE:pabt_scenario> $<TARGET_FILE:pabt_executive> "LINKER:--no-whole-archive")
# `pabt generate` names this tree's robot URDF by default.
target_compile_definitions(pabt PRIVATE PABT_SOURCE_DIR="${PABT_SOURCE_ROOT}"
                                        PABT_VERSION="${PROJECT_VERSION}")

# Installed: the program, and the headers of pabt::scenario and pabt::executive (the batch
# tools, the generator and the command line are the program's own).
install(TARGETS pabt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
pabt_install_headers(executive EXCLUDE batch cli generate render)
install(FILES ${PABT_GENERATED_INCLUDE}/executive/pabt_version.hpp
        DESTINATION ${PABT_INSTALL_INCLUDEDIR}/executive)

# What a domain plugin builds against (docs/writing-a-domain.md): the headers of
# pabt::executive and what they include (Eigen), and no library: the program that loads the
# plugin provides pabt's code.
add_library(pabt_domain_plugin INTERFACE)
target_include_directories(pabt_domain_plugin INTERFACE
  $<BUILD_INTERFACE:${PABT_SOURCE_ROOT}> $<BUILD_INTERFACE:${PABT_GENERATED_INCLUDE}>)
target_link_libraries(pabt_domain_plugin INTERFACE Eigen3::Eigen)
target_compile_features(pabt_domain_plugin INTERFACE cxx_std_20)
pabt_export_library(pabt_domain_plugin NAME domain_plugin COMPONENT domain_plugin)
