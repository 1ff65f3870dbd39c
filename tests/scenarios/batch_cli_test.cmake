# End-to-end checks of `pabt batch`, `pabt summarize` and `pabt generate` with the real
# program: job order and shards, parallel = serial, failed runs as error lines, plots.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

include("${CMAKE_CURRENT_LIST_DIR}/expect_run.cmake")

# The lines of a results file, with the measured fields (wall and CPU times) zeroed: two runs
# of one job agree on everything else.
function(read_normalized file var)
  file(STRINGS "${file}" lines)
  set(result "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "\"(wall_seconds|planning_cpu_seconds|planner_cpu_seconds|motion_cpu_seconds|planner_cpu_after|planning_cpu_after|planner_cpu_after_first_disturbance|planning_cpu_after_first_disturbance)\":[-+.0-9eE]+"
                         "\"\\1\":0" line "${line}")
    list(APPEND result "${line}")
  endforeach()
  set(${var} "${result}" PARENT_SCOPE)
endfunction()

function(write_lines file lines)
  list(JOIN lines "\n" text)
  file(WRITE "${file}" "${text}\n")
endfunction()

set(files scenarios/moving_obstacle.yaml scenarios/example_1_1.yaml)

# Serial and parallel runs give the same lines, in job order: file (sorted), then seed.
expect_run(0 ARGS batch ${files} --seeds 1..3 --jobs 1 --out ${WORK}/serial.jsonl --quiet)
expect_run(0 ARGS batch ${files} --seeds 1..3 --jobs 3 --out ${WORK}/parallel.jsonl)
read_normalized(${WORK}/serial.jsonl serial)
read_normalized(${WORK}/parallel.jsonl parallel)
list(LENGTH serial n)
if(NOT n EQUAL 6)
  message(FATAL_ERROR "expected 6 result lines, got ${n}")
endif()
if(NOT serial STREQUAL parallel)
  message(FATAL_ERROR "parallel lines differ from serial ones:\n${serial}\n---\n${parallel}")
endif()
list(GET serial 0 first)
list(GET serial 5 last)
if(NOT first MATCHES "^\\{\"job\":0,\"scenario\":\"example_1_1\",\"file\":\"scenarios/example_1_1.yaml\",\"seed\":1,\"executive\":\"pabt\",\"undisturbed\":false,\"outcome\":\"goal_reached\"")
  message(FATAL_ERROR "unexpected first line: ${first}")
endif()
if(NOT last MATCHES "^\\{\"job\":5,\"scenario\":\"moving_obstacle\",.*\"seed\":3,")
  message(FATAL_ERROR "unexpected last line: ${last}")
endif()
foreach(field sim_time ticks expansions planner_calls full_plans planning_cpu_seconds motion_plans
              halts tree_nodes disturbances expansions_after_first_disturbance)
  if(NOT first MATCHES "\"${field}\":")
    message(FATAL_ERROR "the result line has no '${field}': ${first}")
  endif()
endforeach()

# Three shards partition the jobs; their outputs, concatenated in any order, are the whole
# batch: sorted by job they equal the unsharded output line for line.
set(concatenated "")
foreach(i 2 0 1)
  expect_run(0 ARGS batch ${files} --seeds 1..3 --shard ${i}/3 --jobs 2 --out ${WORK}/shard${i}.jsonl --quiet)
  read_normalized(${WORK}/shard${i}.jsonl shard)
  list(LENGTH shard k)
  if(NOT k EQUAL 2)
    message(FATAL_ERROR "shard ${i}/3 holds ${k} lines, expected 2")
  endif()
  foreach(line IN LISTS shard)
    if(NOT line MATCHES "^\\{\"job\":([0-9]+),")
      message(FATAL_ERROR "no job index in ${line}")
    endif()
    math(EXPR mod "${CMAKE_MATCH_1} % 3")
    if(NOT mod EQUAL i)
      message(FATAL_ERROR "shard ${i}/3 ran job ${CMAKE_MATCH_1}")
    endif()
  endforeach()
  list(APPEND concatenated ${shard})
endforeach()
set(sorted ${concatenated})
list(SORT sorted COMPARE NATURAL)
if(NOT sorted STREQUAL serial)
  message(FATAL_ERROR "sorted shard lines differ from the unsharded run:\n${sorted}\n---\n${serial}")
endif()

# ... and summarize the same: the concatenation as it is and the unsharded run (both with the
# measured times zeroed) give the same tables.
write_lines(${WORK}/all.jsonl "${concatenated}")
write_lines(${WORK}/serial_normalized.jsonl "${serial}")
expect_run(0 ARGS summarize ${WORK}/all.jsonl)
set(summary_shards "${LAST_OUT}")
expect_run(0 ARGS summarize ${WORK}/serial_normalized.jsonl)
if(NOT summary_shards STREQUAL LAST_OUT)
  message(FATAL_ERROR "shards summarize differently:\n${summary_shards}\n---\n${LAST_OUT}")
endif()
if(NOT LAST_OUT MATCHES "moving_obstacle +pabt +3 +100 %")
  message(FATAL_ERROR "unexpected summary:\n${LAST_OUT}")
endif()

# Plots: two SVG files, their paths printed.
expect_run(0 ARGS summarize ${WORK}/serial.jsonl ${WORK}/parallel.jsonl --svg ${WORK}/svg
            OUT_MATCH "plot: [^\n]*time_to_goal.svg\nplot: [^\n]*planning_cpu.svg"
            ERR_MATCH "^$")
foreach(svg time_to_goal planning_cpu)
  file(READ "${WORK}/svg/${svg}.svg" text)
  if(NOT text MATCHES "data-panel=\"moving_obstacle\" data-label=\"pabt\" data-count=\"")
    message(FATAL_ERROR "${svg}.svg lacks the moving_obstacle PA-BT series")
  endif()
endforeach()
find_program(XMLLINT xmllint)
if(XMLLINT)
  execute_process(COMMAND ${XMLLINT} --noout ${WORK}/svg/time_to_goal.svg ${WORK}/svg/planning_cpu.svg
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "xmllint rejects the plots: ${err}")
  endif()
endif()

# Failed runs become result lines with an error, and the batch finishes with exit code 1: a file
# that does not load (not run at all), a scene the world would reject (found while loading, at
# its place in the file, since validation runs the world's scene checks), next to a run that
# works.
file(WRITE "${WORK}/bad.yaml" "name: bad\nrobot:\n  urdf: robots/none.urdf\ngoals: [battery_ok]\n")
file(WRITE "${WORK}/throws.yaml" "name: throws
robot:
  urdf: ${SOURCE}/scenarios/robots/single_arm.urdf
  arm_start: {arm: [0.0, -1.2, 2.4]}
objects:
  - {name: cube, position: [1, 0, 0.05]}
regions:
  - {name: zone, min: [2, -0.3, 0], max: [2.6, 0.3, 0.3]}
goals: [\"in_region(cube, zone)\"]
")
expect_run(1 ARGS batch ${WORK}/bad.yaml scenarios/moving_obstacle.yaml ${WORK}/throws.yaml
            --seeds 4 --jobs 2 --out ${WORK}/failed.jsonl ERR_MATCH "2 failed")
file(STRINGS ${WORK}/failed.jsonl failed)
list(LENGTH failed n)
if(NOT n EQUAL 3)
  message(FATAL_ERROR "expected 3 lines, got ${n}: ${failed}")
endif()
# (Sorted as paths: relative ones before the absolute paths of the work folder's files.)
list(GET failed 0 good)
list(GET failed 1 bad)
list(GET failed 2 throws)
if(NOT bad MATCHES "\"scenario\":\"bad\".*\"outcome\":\"error\".*\"error\":\"[^\"]*bad.yaml:3:9: robot URDF 'robots/none.urdf' not found")
  message(FATAL_ERROR "bad scenario line: ${bad}")
endif()
if(NOT good MATCHES "\"outcome\":\"goal_reached\".*\"error\":null")
  message(FATAL_ERROR "good line: ${good}")
endif()
if(NOT throws MATCHES "\"scenario\":\"throws\".*\"outcome\":\"error\".*\"error\":\"[^\"]*throws.yaml:4:20: scene: robot.arm_start")
  message(FATAL_ERROR "throwing run's line: ${throws}")
endif()
expect_run(0 ARGS summarize ${WORK}/failed.jsonl OUT_MATCH "throws +pabt +1 +0 % +1")

# Both executives: every line has an outcome or an error, and the exit code says whether any
# failed (while the baseline is not built, its runs throw).
execute_process(COMMAND "${PABT}" batch scenarios/moving_obstacle.yaml --seeds 1 --executive both
                        --out ${WORK}/both.jsonl --quiet
                RESULT_VARIABLE rc WORKING_DIRECTORY "${SOURCE}")
file(STRINGS ${WORK}/both.jsonl both)
list(LENGTH both n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "expected 2 lines with --executive both, got ${n}")
endif()
list(GET both 1 replan)
if(NOT replan MATCHES "\"executive\":\"replan\"")
  message(FATAL_ERROR "the second line is not the baseline's: ${replan}")
endif()
set(any_error FALSE)
foreach(line IN LISTS both)
  if(line MATCHES "\"outcome\":\"error\",.*\"error\":\"[^\"]+\"")
    set(any_error TRUE)
  elseif(NOT line MATCHES "\"outcome\":\"(goal_reached|unachievable|time_limit)\",.*\"error\":null")
    message(FATAL_ERROR "a line with neither an outcome nor an error: ${line}")
  endif()
endforeach()
if(any_error AND NOT rc EQUAL 1)
  message(FATAL_ERROR "a run failed but the batch exited with ${rc}")
endif()
if(NOT any_error AND NOT rc EQUAL 0)
  message(FATAL_ERROR "no run failed but the batch exited with ${rc}")
endif()

# Undisturbed twins: the same jobs with the events and faults left out (every draw kept);
# summarize pairs them with the disturbed runs.
expect_run(0 ARGS batch scenarios/slip.yaml --seeds 1 --executive both --out ${WORK}/slip.jsonl
            --quiet)
expect_run(0 ARGS batch scenarios/slip.yaml --seeds 1 --executive both --without-disturbances
            --out ${WORK}/slip_twins.jsonl --quiet)
file(STRINGS ${WORK}/slip_twins.jsonl twins)
list(LENGTH twins n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "expected 2 twin lines, got ${n}")
endif()
foreach(line IN LISTS twins)
  if(NOT line MATCHES "\"undisturbed\":true" OR NOT line MATCHES "\"disturbances\":\\[\\]"
     OR NOT line MATCHES "\"outcome\":\"goal_reached\"")
    message(FATAL_ERROR "not an undisturbed twin that reached the goal: ${line}")
  endif()
endforeach()
expect_run(0 ARGS summarize ${WORK}/slip.jsonl ${WORK}/slip_twins.jsonl
            OUT_MATCH "extra planner checks med pabt[^\n]*\nslip +1 / 1 ")

# --resume: the runs already in --out (same scenario, seed, executive, twin flag) are skipped,
# the others appended; the lines there are kept byte for byte.
expect_run(0 ARGS batch scenarios/unachievable.yaml --seeds 1..2 --jobs 1 --quiet
            --out ${WORK}/resume.jsonl)
file(READ ${WORK}/resume.jsonl first_two)
expect_run(0 ARGS batch scenarios/unachievable.yaml --seeds 1..4 --jobs 2 --resume
            --out ${WORK}/resume.jsonl ERR_MATCH "resuming .*resume.jsonl: 2 of 4 runs already there")
file(STRINGS ${WORK}/resume.jsonl resumed)
file(READ ${WORK}/resume.jsonl resumed_text)
string(FIND "${resumed_text}" "${first_two}" kept_at)
list(LENGTH resumed n)
if(NOT n EQUAL 4 OR NOT kept_at EQUAL 0)
  message(FATAL_ERROR "--resume did not keep 2 lines and append 2:\n${resumed_text}")
endif()
list(GET resumed 2 third)
list(GET resumed 3 fourth)
if(NOT third MATCHES "\"seed\":3," OR NOT fourth MATCHES "\"seed\":4,")
  message(FATAL_ERROR "--resume appended the wrong runs:\n${resumed_text}")
endif()
expect_run(0 ARGS batch scenarios/unachievable.yaml --seeds 1..4 --resume --quiet
            --out ${WORK}/resume.jsonl)
file(STRINGS ${WORK}/resume.jsonl resumed)
list(LENGTH resumed n)
if(NOT n EQUAL 4)
  message(FATAL_ERROR "a second --resume ran runs again: ${n} lines")
endif()
# A batch killed while writing a line leaves it torn: --resume cuts it off and runs it again.
string(SUBSTRING "${third}" 0 30 torn)
file(APPEND ${WORK}/resume.jsonl "${torn}")
expect_run(0 ARGS batch scenarios/unachievable.yaml --seeds 1..5 --resume --quiet
            --out ${WORK}/resume.jsonl)
file(STRINGS ${WORK}/resume.jsonl resumed)
list(LENGTH resumed n)
list(GET resumed 4 fifth)
if(NOT n EQUAL 5 OR NOT fifth MATCHES "^{\"job\":4,.*\"seed\":5,.*}$")
  message(FATAL_ERROR "--resume after a torn line:\n${resumed}")
endif()
expect_run(2 ARGS batch scenarios/unachievable.yaml --seeds 1 --resume --out -
            ERR_MATCH "--resume needs the results file")
file(WRITE ${WORK}/not_results.jsonl "{\"job\": 0}\n")
expect_run(2 ARGS batch scenarios/unachievable.yaml --seeds 1 --resume
            --out ${WORK}/not_results.jsonl ERR_MATCH "not_results.jsonl:1: not a result line")

# Bad command lines: exit code 2.
expect_run(2 ARGS batch scenarios/moving_obstacle.yaml --seeds 5..1 --out ${WORK}/x.jsonl ERR_MATCH "first seed is above the last")
expect_run(2 ARGS batch scenarios/moving_obstacle.yaml --seeds 1 --shard 3/3 --out ${WORK}/x.jsonl ERR_MATCH "0 <= I < N")
expect_run(2 ARGS batch ${WORK}/no_such_folder --seeds 1 --out ${WORK}/x.jsonl ERR_MATCH "no such file or folder")
expect_run(2 ARGS summarize ${WORK}/bad.yaml ERR_MATCH "bad.yaml:1: not a batch result")
# The results' folder is made when missing; a path that cannot be a file fails before any run.
expect_run(0 ARGS batch scenarios/unachievable.yaml --seeds 1 --jobs 1 --quiet
            --out ${WORK}/new/folder/r.jsonl)
if(NOT EXISTS "${WORK}/new/folder/r.jsonl")
  message(FATAL_ERROR "pabt batch did not make the folder of --out")
endif()
expect_run(2 ARGS batch scenarios/unachievable.yaml --seeds 1 --out ${WORK}/serial.jsonl/r.jsonl
            ERR_MATCH "serial.jsonl/r.jsonl: cannot write the results")

# Generated scenarios are valid files.
expect_run(0 ARGS generate rearrangement --objects 5 --seed 2 --out ${WORK}/rearrangement_5.yaml)
expect_run(0 ARGS validate ${WORK}/rearrangement_5.yaml OUT_MATCH "rearrangement_5.yaml: ok")
expect_run(0 ARGS generate rearrangement --objects 2 --no-mover STDOUT ${WORK}/rearrangement_2.yaml)
expect_run(0 ARGS validate ${WORK}/rearrangement_2.yaml)
expect_run(2 ARGS generate rearrangement --objects 0)
# Rows of a fixed length: 12 cubes in rows of 5 are 3 rows, so 3 bins.
expect_run(0 ARGS generate rearrangement --objects 12 --row-length 5
            OUT_MATCH "--row-length 5.*12 cubes in 3 rows.*name: bin_3")
expect_run(0 ARGS generate rearrangement --objects 12 --row-length 5 -o ${WORK}/rows_12.yaml)
expect_run(0 ARGS validate ${WORK}/rows_12.yaml)
expect_run(2 ARGS generate rearrangement --objects 12 --row-length 0)

foreach(sub batch summarize generate)
  expect_run(0 ARGS ${sub} --help OUT_MATCH "Usage|usage|Options|OPTIONS")
endforeach()
