# The replay page from the command line: pabt run --html, pabt replay, pabt batch --html-dir,
# --trace-poses-hz, and the errors of a trace a page cannot be written from.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

include("${CMAKE_CURRENT_LIST_DIR}/expect_run.cmake")

function(expect_page file)
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "no page ${file}")
  endif()
  file(READ "${file}" page LIMIT 200)
  if(NOT page MATCHES "^<!DOCTYPE html>")
    message(FATAL_ERROR "${file} is not an HTML page")
  endif()
endfunction()

# run --html without --trace: the page, and no trace left behind.
expect_run(0 ARGS run scenarios/moving_obstacle.yaml --quiet --html ${WORK}/run/page.html
           OUT_MATCH "replay page: .*page.html \\([0-9]+ KiB: [0-9]+ pose samples")
expect_page(${WORK}/run/page.html)
file(GLOB left "${WORK}/run/*")
if(NOT left STREQUAL "${WORK}/run/page.html")
  message(FATAL_ERROR "run --html left more than the page: ${left}")
endif()

# The same run with --trace: replay writes the same page from it.
expect_run(0 ARGS run scenarios/moving_obstacle.yaml --quiet --trace ${WORK}/t.jsonl
           --trace-poses-hz 2)
expect_run(0 ARGS replay ${WORK}/t.jsonl -o ${WORK}/replayed.html OUT_MATCH "replay page:")
expect_page(${WORK}/replayed.html)
file(STRINGS "${WORK}/t.jsonl" poses REGEX "^{\"type\":\"poses\"")
list(LENGTH poses slow)
expect_run(0 ARGS run scenarios/moving_obstacle.yaml --quiet --trace ${WORK}/t5.jsonl)
file(STRINGS "${WORK}/t5.jsonl" poses REGEX "^{\"type\":\"poses\"")
list(LENGTH poses default)
if(NOT slow LESS default)
  message(FATAL_ERROR "--trace-poses-hz 2 gave ${slow} samples, the default 5 Hz ${default}")
endif()
expect_run(2 ARGS run scenarios/moving_obstacle.yaml --trace-poses-hz -1 ERR_MATCH "poses-hz")

# A trace a page cannot be written from: one line naming the file and the line, exit 2.
file(WRITE "${WORK}/bad.jsonl" "{\"type\":\"start\",\"scenario\":\"s\",\"seed\":1,\"tick_hz\":10}\n{oops\n")
expect_run(2 ARGS replay ${WORK}/bad.jsonl -o ${WORK}/bad.html
           ERR_MATCH "bad.jsonl:2: not a JSON line of a trace")
expect_run(2 ARGS replay ${WORK}/missing.jsonl -o ${WORK}/m.html
           ERR_MATCH "missing.jsonl: cannot read the trace")
# three.js missing: said before the run, naming the package.
set(ENV{PABT_THREE_DIR} "${WORK}/no-three")
expect_run(2 ARGS run scenarios/moving_obstacle.yaml --quiet --html ${WORK}/x.html
           ERR_MATCH "three.min.js: three.js is missing.*libjs-three")
unset(ENV{PABT_THREE_DIR})

# batch --html-dir: one page per run that missed its goal (unachievable, both seeds), none for
# the runs that reached it, no traces left.
expect_run(0 ARGS batch scenarios/unachievable.yaml scenarios/blocking_cube.yaml --seeds 1..2
           --quiet -o ${WORK}/batch.jsonl --html-dir ${WORK}/pages)
file(GLOB pages RELATIVE "${WORK}/pages" "${WORK}/pages/*")
list(SORT pages)
if(NOT pages STREQUAL "unachievable-seed1-pabt.html;unachievable-seed2-pabt.html")
  message(FATAL_ERROR "batch --html-dir wrote: ${pages}")
endif()
expect_page(${WORK}/pages/unachievable-seed1-pabt.html)
