# The scaling benchmark end to end on the two smallest sizes (a few seconds): it generates the
# files, runs both executives through the batch runner, writes the results and prints the
# table and the growth exponents. Its figures are not checked, only that they are there.
file(REMOVE_RECURSE "${WORK}")

function(run_bench objects executive)
  execute_process(COMMAND "${BENCH}" --objects ${objects} --seeds 1 --executive ${executive}
                          -j 2 --markdown ${ARGN} --out "${WORK}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pabt_scaling_bench --objects ${objects} --executive ${executive} ${ARGN}: "
                        "exit ${rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
  set(OUT "${out}" PARENT_SCOPE)
endfunction()

function(expect_match text pattern)
  if(NOT text MATCHES "${pattern}")
    message(FATAL_ERROR "output does not match '${pattern}':\n${text}")
  endif()
endfunction()

run_bench(2,1 both)
# Sizes sorted, one row per size and executive, every run a success.
expect_match("${OUT}" "per added object \\(ms\\) \\| per expansion med \\(ms\\)")
expect_match("${OUT}" "\\| 1 \\| pabt \\| 1 \\| 1/1 \\| 0 \\|.*\\| 2 \\| pabt \\| 1 \\| 1/1 \\| 0 \\|")
expect_match("${OUT}" "\\| 1 \\| replan \\| 1 \\| 1/1 \\| 0 \\|.*\\| 2 \\| replan \\| 1 \\| 1/1 \\| 0 \\|")
expect_match("${OUT}" "pabt, planning CPU: grows as N\\^[0-9.]+ \\(least squares over N = 1\\.\\.2")
# The counted work: collision checks (a positive count per object) and their growth.
expect_match("${OUT}" "\\| checks med \\| checks per object \\| IK solves per object \\|")
expect_match("${OUT}" "pabt, collision checks: grows as N\\^[0-9.]+ \\(least squares over N = 1\\.\\.2; median [1-9][0-9]* to [1-9][0-9]*\\)")
file(STRINGS "${WORK}/scaling.jsonl" lines)
list(LENGTH lines count)
if(NOT count EQUAL 4)
  message(FATAL_ERROR "scaling.jsonl has ${count} lines, expected 4 (2 sizes x 2 executives)")
endif()
file(READ "${WORK}/rearrangement_02.yaml" grid)
expect_match("${grid}" "2 cubes in 1 row ")

# --row-length reaches the generated files: rows of one cube make two rows of N = 2.
run_bench(2 pabt --row-length 1)
file(READ "${WORK}/rearrangement_02.yaml" rows)
expect_match("${rows}" "--row-length 1.*2 cubes in 2 rows")
