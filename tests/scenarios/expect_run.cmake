# expect_run(CODE ARGS ... [OUT_MATCH RE] [ERR_MATCH RE] [STDOUT FILE]): runs ${PABT} with
# ARGS in ${SOURCE} and fails the script unless it exits with CODE and its stdout and stderr
# match; LAST_OUT is its stdout, or empty when STDOUT sends it to FILE. Shared by the
# command-line test scripts of this folder (include() it).
function(expect_run code)
  cmake_parse_arguments(A "" "OUT_MATCH;ERR_MATCH;STDOUT" "ARGS" ${ARGN})
  if(A_STDOUT)
    execute_process(COMMAND "${PABT}" ${A_ARGS} RESULT_VARIABLE rc OUTPUT_FILE "${A_STDOUT}"
                    ERROR_VARIABLE err WORKING_DIRECTORY "${SOURCE}")
    set(out "")
  else()
    execute_process(COMMAND "${PABT}" ${A_ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                    ERROR_VARIABLE err WORKING_DIRECTORY "${SOURCE}")
  endif()
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "pabt ${A_ARGS}: exit ${rc}, expected ${code}\nstdout: ${out}\nstderr: ${err}")
  endif()
  if(A_OUT_MATCH AND NOT out MATCHES "${A_OUT_MATCH}")
    message(FATAL_ERROR "pabt ${A_ARGS}: stdout does not match '${A_OUT_MATCH}':\n${out}")
  endif()
  if(A_ERR_MATCH AND NOT err MATCHES "${A_ERR_MATCH}")
    message(FATAL_ERROR "pabt ${A_ARGS}: stderr does not match '${A_ERR_MATCH}':\n${err}")
  endif()
  set(LAST_OUT "${out}" PARENT_SCOPE)
endfunction()
