# pabt render and pabt validate --render end to end: the pictures written, and bad input
# refused with exit 2 and one located line.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
include("${CMAKE_CURRENT_LIST_DIR}/expect_run.cmake")

set(demo scenarios/moving_obstacle.yaml)
expect_run(0 ARGS render ${demo} -o ${WORK}/demo.svg OUT_MATCH "demo.svg")
file(READ "${WORK}/demo.svg" svg)
foreach(part "<g class=\"view\" data-view=\"top\"" "<g class=\"view\" data-view=\"side\""
        "data-for=\"object:cube\"" "data-for=\"object:ball\"" "data-for=\"furniture:corridor_north\""
        "data-for=\"region:goal_zone\"" "data-for=\"reach:arm\"" "data-for=\"robot:single_arm\""
        "moving_obstacle at t = 0.00 s")
  string(FIND "${svg}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "demo.svg lacks ${part}")
  endif()
endforeach()
expect_run(0 ARGS render ${demo} --at 2.5 -o ${WORK}/sub/demo.PNG)
file(READ "${WORK}/sub/demo.PNG" head LIMIT 8 HEX)
if(NOT head STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "demo.PNG is not a PNG: ${head}")
endif()
expect_run(0 ARGS render ${demo} -o ${WORK}/demo2.svg)
file(READ "${WORK}/demo2.svg" svg_again)
if(NOT svg STREQUAL svg_again)
  message(FATAL_ERROR "two renders of the same scene differ")
endif()

# validate --render: one picture per valid file, named after it.
expect_run(0 ARGS validate scenarios --render ${WORK}/library OUT_MATCH "warehouse.yaml: ok, ")
file(GLOB scenario_files "${SOURCE}/scenarios/*.yaml")
file(GLOB pictures "${WORK}/library/*.svg")
list(LENGTH scenario_files n_files)
list(LENGTH pictures n_pictures)
if(NOT n_files EQUAL n_pictures)
  message(FATAL_ERROR "validate --render wrote ${n_pictures} pictures for ${n_files} files")
endif()
expect_run(0 ARGS validate scenarios/slip.yaml --render ${WORK}/png --render-format png)
if(NOT EXISTS "${WORK}/png/slip.png")
  message(FATAL_ERROR "validate --render-format png wrote no slip.png")
endif()

# Bad input: exit 2, one line naming the flag or the file.
expect_run(2 ARGS render ${demo} --at -1 -o ${WORK}/x.svg
           ERR_MATCH "--at: expected a number in \\[0, 1000000\\], got '-1'")
expect_run(2 ARGS render ${demo} --at nan -o ${WORK}/x.svg ERR_MATCH "--at: expected a number")
expect_run(2 ARGS render ${demo} --at inf -o ${WORK}/x.svg ERR_MATCH "--at: expected a number")
expect_run(2 ARGS render ${demo} --at 1000 -o ${WORK}/x.svg
           ERR_MATCH "moving_obstacle.yaml: --at 1000 is past the scenario's time limit \\(90 s\\)")
expect_run(2 ARGS render ${demo} -o ${WORK}/x.jpg
           ERR_MATCH "x.jpg: unknown picture format '.jpg' \\(the picture is written as .svg or .png\\)")
expect_run(2 ARGS render ${demo} -o ${WORK}/x ERR_MATCH "x: no picture format")
expect_run(2 ARGS render ${demo} -o /dev/full/x.svg ERR_MATCH "^pabt: error: /dev/full/x.svg: cannot write the picture")
expect_run(2 ARGS render ${demo} -o /dev/full/x.png ERR_MATCH "^pabt: error: /dev/full/x.png: cannot write the picture")
expect_run(2 ARGS render missing.yaml -o ${WORK}/x.svg ERR_MATCH "missing.yaml: cannot open")
expect_run(2 ARGS render ${SOURCE}/tests/scenarios/data/object_floating.yaml -o ${WORK}/x.svg
           ERR_MATCH "object_floating.yaml:8:12: object 'cube' floats")
expect_run(2 ARGS validate scenarios/slip.yaml --render /dev/full/pictures
           ERR_MATCH "/dev/full/pictures/slip.svg: cannot write the picture")
foreach(bad x.jpg x x.svg)
  if(EXISTS "${WORK}/${bad}")
    message(FATAL_ERROR "a refused render left ${bad} behind")
  endif()
endforeach()
