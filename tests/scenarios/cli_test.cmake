# End-to-end checks of the pabt command line. Each check runs the program and compares its
# exit code and output with what the README and docs promise.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

include("${CMAKE_CURRENT_LIST_DIR}/expect_run.cmake")

# run: goal reached → 0, with the summary, DOT snapshots, trace and report written.
expect_run(0 ARGS run scenarios/moving_obstacle.yaml --quiet --dot-dir ${WORK}/dot
           --trace ${WORK}/a.jsonl --report ${WORK}/report.json
           OUT_MATCH "moving_obstacle: goal reached.*expansions [0-9]+.*DOT snapshots")
file(GLOB dots "${WORK}/dot/*.dot")
list(LENGTH dots n)
if(n LESS 3)
  message(FATAL_ERROR "expected DOT snapshots in ${WORK}/dot, found ${n}")
endif()
if(NOT EXISTS "${WORK}/dot/final.dot" AND NOT dots MATCHES "final")
  message(FATAL_ERROR "no final snapshot among ${dots}")
endif()
# `pabt dot` colours the final tree as the snapshots do (one colouring code): the same fill,
# node by node, as the run's final snapshot (with every node drawn: the snapshots do not fold
# finished subtrees, `pabt dot` does by default).
function(fills_of text out)
  # Brackets out first: CMake does not split a list at a semicolon inside [ ].
  string(REPLACE "[" "(" text "${text}")
  string(REPLACE "]" ")" text "${text}")
  string(REGEX MATCHALL "\n  n[0-9]+ \\([^\n]*fillcolor=\"#[0-9a-f]+\"" lines "${text}")
  set(pairs "")
  foreach(l IN LISTS lines)
    string(REGEX REPLACE "^\n  (n[0-9]+) .*fillcolor=\"(#[0-9a-f]+)\"$" "\\1=\\2" p "${l}")
    list(APPEND pairs "${p}")
  endforeach()
  set(${out} "${pairs}" PARENT_SCOPE)
endfunction()
file(GLOB final_snapshot "${WORK}/dot/*final.dot")
file(READ "${final_snapshot}" snapshot)
fills_of("${snapshot}" snapshot_fills)
expect_run(0 ARGS dot scenarios/moving_obstacle.yaml --no-fold-finished OUT_MATCH "^digraph")
fills_of("${LAST_OUT}" dot_fills)
if(NOT snapshot_fills STREQUAL dot_fills)
  message(FATAL_ERROR "pabt dot and the final snapshot colour the tree differently:\n"
                      "dot:      ${dot_fills}\nsnapshot: ${snapshot_fills}")
endif()
if(NOT dot_fills MATCHES "=#82e0aa" OR NOT dot_fills MATCHES "=#ffffff")
  message(FATAL_ERROR "expected SUCCESS and IDLE nodes in the final tree: ${dot_fills}")
endif()

file(READ "${WORK}/report.json" report)
if(NOT report MATCHES "\"outcome\": \"goal_reached\"")
  message(FATAL_ERROR "report.json does not say goal_reached")
endif()

# --report makes its folder; a report path that cannot be a file fails before the run.
expect_run(1 ARGS run scenarios/unachievable.yaml --quiet --report ${WORK}/reports/u.json)
if(NOT EXISTS "${WORK}/reports/u.json")
  message(FATAL_ERROR "pabt run did not make the folder of --report")
endif()
expect_run(2 ARGS run scenarios/unachievable.yaml --quiet --report ${WORK}/a.jsonl/u.json
           ERR_MATCH "a.jsonl/u.json: cannot write the report")

# The same scenario and seed give a byte-identical trace.
expect_run(0 ARGS run scenarios/moving_obstacle.yaml --quiet --trace ${WORK}/b.jsonl)
file(SHA256 "${WORK}/a.jsonl" ha)
file(SHA256 "${WORK}/b.jsonl" hb)
if(NOT ha STREQUAL hb)
  message(FATAL_ERROR "two runs with the same seed gave different traces")
endif()
# ... and another seed gives another one (the world's random draws and the samplers differ).
expect_run(0 ARGS run scenarios/moving_obstacle.yaml --quiet --seed 99 --trace ${WORK}/c.jsonl)
file(SHA256 "${WORK}/c.jsonl" hc)
if(ha STREQUAL hc)
  message(FATAL_ERROR "a different seed gave the same trace")
endif()

# A run whose motion queries find no path repeats its counted planning work too: such a query
# fails on its bound of checked states, not on the clock (blocking_cube has about two a run).
foreach(i 1 2)
  expect_run(0 ARGS run scenarios/blocking_cube.yaml --quiet --report ${WORK}/blocking_${i}.json)
  file(READ "${WORK}/blocking_${i}.json" blocking_report)
  string(JSON failed_${i} GET "${blocking_report}" motion failed_plans)
  string(JSON timed_out_${i} GET "${blocking_report}" motion timed_out_plans)
  string(JSON checks_${i} GET "${blocking_report}" motion all_planning_collision_checks)
endforeach()
if(failed_1 EQUAL 0 OR NOT timed_out_1 EQUAL 0)
  message(FATAL_ERROR "blocking_cube: ${failed_1} failed motion queries (expected some), "
                      "${timed_out_1} ended by the clock (expected none)")
endif()
if(NOT checks_1 EQUAL checks_2 OR NOT failed_1 EQUAL failed_2)
  message(FATAL_ERROR "two blocking_cube runs with the same seed checked ${checks_1} and "
                      "${checks_2} states in planning (${failed_1} and ${failed_2} failed queries)")
endif()

# The replanning baseline: the same exit codes, the number of full plans in the summary, and a
# byte-identical trace for the same seed.
expect_run(0 ARGS run scenarios/slip.yaml --executive replan --quiet --trace ${WORK}/r1.jsonl
           OUT_MATCH "slip: goal reached.*full plans [1-9][0-9]*")
expect_run(0 ARGS run scenarios/slip.yaml --executive replan --quiet --trace ${WORK}/r2.jsonl)
file(SHA256 "${WORK}/r1.jsonl" hr1)
file(SHA256 "${WORK}/r2.jsonl" hr2)
if(NOT hr1 STREQUAL hr2)
  message(FATAL_ERROR "two replan runs with the same seed gave different traces")
endif()
file(READ "${WORK}/r1.jsonl" replan_trace)
if(NOT replan_trace MATCHES "\"type\":\"plan\",\"t\":0.0,\"plan\":1,\"reason\":\"start\"")
  message(FATAL_ERROR "the replan trace has no plan line for the first plan")
endif()
expect_run(1 ARGS run scenarios/unachievable.yaml --executive replan --quiet
           OUT_MATCH "unachievable: in_region\\(cube, tiny_zone\\)")
expect_run(2 ARGS run scenarios/slip.yaml --executive plansys2)

# unachievable → 1, naming the condition.
expect_run(1 ARGS run scenarios/unachievable.yaml --quiet OUT_MATCH "unachievable: in_region\\(cube, tiny_zone\\)")

# time limit → 1.
expect_run(1 ARGS run scenarios/moving_obstacle.yaml --quiet --max-sim-time 2 OUT_MATCH "time limit")

# bad input → 2 with FILE:LINE:COLUMN on stderr.
file(WRITE "${WORK}/bad.yaml" "name: bad\nrobot:\n  urdf: robots/none.urdf\ngoals: [battery_ok]\n")
expect_run(2 ARGS run ${WORK}/bad.yaml ERR_MATCH "bad.yaml:3:9: robot URDF 'robots/none.urdf' not found")
# A mesh the URDF asks for that cannot be had: one line naming the scenario line, the URDF line
# of the <mesh> element and why; exit 2.
set(mesh_urdf "${SOURCE}/scenarios/robots/mesh_arm.urdf")
file(WRITE "${WORK}/no_package.yaml" "name: m\nrobot:\n  urdf: ${mesh_urdf}\ngoals: [battery_ok]\n")
expect_run(2 ARGS validate ${WORK}/no_package.yaml
           ERR_MATCH "no_package.yaml:3:9: robot URDF '[^']*': [^\n]*mesh_arm.urdf:22:17: link 'base_link': mesh 'package://pabt_mesh_arm/meshes/unit_box.stl': unknown package 'pabt_mesh_arm'")
file(MAKE_DIRECTORY "${WORK}/pkg/pabt_mesh_arm/meshes")
file(WRITE "${WORK}/no_mesh.yaml" "name: m\nrobot:\n  urdf: ${mesh_urdf}\n  packages: {pabt_mesh_arm: pkg/pabt_mesh_arm}\ngoals: [battery_ok]\n")
expect_run(2 ARGS validate ${WORK}/no_mesh.yaml
           ERR_MATCH "no_mesh.yaml:3:9: .*mesh_arm.urdf:22:17: .*unit_box.stl': mesh file not found")
file(WRITE "${WORK}/pkg/pabt_mesh_arm/meshes/unit_box.stl" "")
expect_run(2 ARGS validate ${WORK}/no_mesh.yaml ERR_MATCH "mesh_arm.urdf:22:17: .*the mesh file is empty")
file(WRITE "${WORK}/bad_pkg_dir.yaml" "name: m\nrobot:\n  urdf: ${mesh_urdf}\n  packages: {pabt_mesh_arm: nowhere}\ngoals: [battery_ok]\n")
expect_run(2 ARGS validate ${WORK}/bad_pkg_dir.yaml
           ERR_MATCH "bad_pkg_dir.yaml:4:29: package 'pabt_mesh_arm': folder 'nowhere' not found")
# PABT_PACKAGE_PATH: a folder that holds the package folder.
set(ENV{PABT_PACKAGE_PATH} "/nonexistent:${SOURCE}/scenarios/robots")
expect_run(0 ARGS validate ${WORK}/no_package.yaml)
unset(ENV{PABT_PACKAGE_PATH})
file(WRITE "${WORK}/typo.yaml" "name: typo\nrobot:\n  urdf: ${SOURCE}/scenarios/robots/single_arm.urdf\n  strat: {x: 0, y: 0, theta: 0}\ngoals: [battery_ok]\n")
expect_run(2 ARGS validate ${WORK}/typo.yaml ERR_MATCH "typo.yaml:4:3: unknown key 'strat'.*did you mean 'start'")
file(WRITE "${WORK}/goal.yaml" "name: goal\nrobot:\n  urdf: ${SOURCE}/scenarios/robots/single_arm.urdf\ngoals: [holding(hand, cube)]\n")
expect_run(2 ARGS validate ${WORK}/goal.yaml ERR_MATCH "goal.yaml:4:")
expect_run(2 ARGS run ${WORK}/missing.yaml ERR_MATCH "missing.yaml: cannot open scenario file")
file(WRITE "${WORK}/malformed.yaml" "name: [unclosed\n")
expect_run(2 ARGS validate ${WORK}/malformed.yaml ERR_MATCH "malformed.yaml:[0-9]+:[0-9]+: ")

# validate: every shipped scenario is valid.
expect_run(0 ARGS validate scenarios OUT_MATCH "moving_obstacle.yaml: ok")

# dot / export.
expect_run(0 ARGS dot scenarios/moving_obstacle.yaml --initial OUT_MATCH "^digraph")
expect_run(0 ARGS dot scenarios/example_1_1.yaml OUT_MATCH "PPA.*Place\\(arm, ball, bin#1\\)")
expect_run(0 ARGS export scenarios/example_1_1.yaml --format btcpp-xml
           OUT_MATCH "<root BTCPP_format=\"4\".*<ReactiveFallback name=\"in_region\\(ball, bin\\)\">")
expect_run(2 ARGS export scenarios/example_1_1.yaml --format json)

# help on every subcommand.
foreach(sub run validate test dot export)
  expect_run(0 ARGS ${sub} --help OUT_MATCH "Usage|usage|Options|OPTIONS")
endforeach()
