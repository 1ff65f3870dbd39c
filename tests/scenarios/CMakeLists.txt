# One CTest per regression scenario: `pabt test` runs the file and checks its expect: block.
# Labelled "scenario" (the sanitizer job runs only "unit").
file(GLOB scenario_files CONFIGURE_DEPENDS "${PABT_SOURCE_ROOT}/scenarios/*.yaml")
foreach(file IN LISTS scenario_files)
  get_filename_component(name "${file}" NAME_WE)
  add_test(NAME scenario.${name} COMMAND pabt test "${file}")
  set_tests_properties(scenario.${name} PROPERTIES LABELS scenario TIMEOUT 300)
endforeach()

# Scenes written from the docs alone that livelocked or hung before the progress monitor and
# the bounds on retries and waits (issue 19): each must end with a named outcome.
file(GLOB robust_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/robust/*.yaml")
foreach(file IN LISTS robust_files)
  get_filename_component(name "${file}" NAME_WE)
  add_test(NAME scenario.robust.${name} COMMAND pabt test "${file}")
  set_tests_properties(scenario.robust.${name} PROPERTIES LABELS scenario TIMEOUT 300)
endforeach()
# pabt_mobile7, the 7-DOF mesh robot in the published layout: pick and place, a failed grasp,
# a moving obstacle (issue 22).
file(GLOB mobile7_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/mobile7/*.yaml")
foreach(file IN LISTS mobile7_files)
  get_filename_component(name "${file}" NAME_WE)
  add_test(NAME scenario.mobile7.${name} COMMAND pabt test "${file}")
  set_tests_properties(scenario.mobile7.${name} PROPERTIES LABELS scenario TIMEOUT 300)
endforeach()
# Its committed URDF and meshes are what scripts/make-pabt-mobile7.py writes.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME robots.pabt_mobile7_generated
    COMMAND Python3::Interpreter ${PABT_SOURCE_ROOT}/scripts/make-pabt-mobile7.py --check)
  set_tests_properties(robots.pabt_mobile7_generated PROPERTIES LABELS unit TIMEOUT 60)
endif()
# Mutated scenario files and URDFs through `pabt validate` and `pabt run`
# (scripts/mutation-check.py, docs/fuzzing.md): the oracle's own self-test, then a small seeded
# sample (about 20 s), so the checker stays under test; the big run is in docs/fuzzing.md.
if(Python3_Interpreter_FOUND)
  add_test(NAME cli.mutation
    COMMAND Python3::Interpreter ${PABT_SOURCE_ROOT}/scripts/mutation-check.py --self-test
            --pabt $<TARGET_FILE:pabt> --scenarios 160 --urdfs 40 --generated 0
            --run-sample 0.25 -j 2 -q --work ${CMAKE_CURRENT_BINARY_DIR}/mutation)
  set_tests_properties(cli.mutation PROPERTIES LABELS mutation TIMEOUT 300)
endif()
# A robot whose arm the scenario declares as a group (robot.arms), with held joints and
# prismatic, continuous and mimic joints (issue 22).
add_test(NAME scenario.group_arm_pick_place
  COMMAND pabt test "${CMAKE_CURRENT_SOURCE_DIR}/joints/group_arm_pick_place.yaml")
set_tests_properties(scenario.group_arm_pick_place PROPERTIES LABELS scenario TIMEOUT 300)
# A scenario whose tree starts with a hand-written BehaviorTree.CPP XML subtree (`tree:`).
add_test(NAME scenario.hand_written_safety
  COMMAND pabt test "${PABT_SOURCE_ROOT}/tests/executive/data/tree/hand_written_safety.yaml")
set_tests_properties(scenario.hand_written_safety PROPERTIES LABELS scenario TIMEOUT 300)

# The CLI end to end: exit codes, bad input messages, DOT and XML output, determinism.
add_test(NAME cli.end_to_end
  COMMAND ${CMAKE_COMMAND} -DPABT=$<TARGET_FILE:pabt> -DSOURCE=${PABT_SOURCE_ROOT}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
set_tests_properties(cli.end_to_end PROPERTIES LABELS scenario TIMEOUT 300)

# pabt batch / summarize / generate end to end (about 15 s).
add_test(NAME cli.batch
  COMMAND ${CMAKE_COMMAND} -DPABT=$<TARGET_FILE:pabt> -DSOURCE=${PABT_SOURCE_ROOT}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/batch -P ${CMAKE_CURRENT_SOURCE_DIR}/batch_cli_test.cmake)
set_tests_properties(cli.batch PROPERTIES LABELS scenario TIMEOUT 300)

# pabt generate scene end to end: every family validates, determinism, quoting, a few runs.
add_test(NAME cli.generated_scenes
  COMMAND ${CMAKE_COMMAND} -DPABT=$<TARGET_FILE:pabt> -DSOURCE=${PABT_SOURCE_ROOT}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/generated -P ${CMAKE_CURRENT_SOURCE_DIR}/generated_scenes_test.cmake)
set_tests_properties(cli.generated_scenes PROPERTIES LABELS scenario TIMEOUT 300)
# Bad input on the command line and in files: exit 2 and a located message, never a crash.
add_test(NAME cli.bad_input
  COMMAND ${CMAKE_COMMAND} -DPABT=$<TARGET_FILE:pabt> -DSOURCE=${PABT_SOURCE_ROOT}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad_input -P ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_cli_test.cmake)
# Labelled `sanitize` too: CI runs it under AddressSanitizer + UBSan with the unit tests, so
# memory errors on hostile command lines and files fail CI, not only wrong messages.
set_tests_properties(cli.bad_input PROPERTIES LABELS "scenario;sanitize" TIMEOUT 120)
# pabt render and validate --render from the command line (a few seconds).
add_test(NAME cli.render
  COMMAND ${CMAKE_COMMAND} -DPABT=$<TARGET_FILE:pabt> -DSOURCE=${PABT_SOURCE_ROOT}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/render -P ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.cmake)
set_tests_properties(cli.render PROPERTIES LABELS scenario TIMEOUT 120)
# The replay page from the command line: run --html, replay, batch --html-dir (about 10 s).
add_test(NAME cli.replay
  COMMAND ${CMAKE_COMMAND} -DPABT=$<TARGET_FILE:pabt> -DSOURCE=${PABT_SOURCE_ROOT}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/replay -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_cli_test.cmake)
set_tests_properties(cli.replay PROPERTIES LABELS scenario TIMEOUT 300)

pabt_isolate_tests()
