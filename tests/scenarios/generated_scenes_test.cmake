# `pabt generate scene` end to end with the real program: every family over seeds 1..20
# writes a file `pabt validate` accepts; the same family and seed write the same file; a robot
# folder with ':' and '#' in its path is quoted (and so is `generate rearrangement --urdf`); a
# few scenes run to their expected outcome with `pabt test`.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(pabt_run code)
  execute_process(COMMAND "${PABT}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err WORKING_DIRECTORY "${WORK}")
  if(NOT rc EQUAL code)
    message(FATAL_ERROR "pabt ${ARGN}: exit ${rc}, expected ${code}\nstdout: ${out}\nstderr: ${err}")
  endif()
  set(LAST_OUT "${out}" PARENT_SCOPE)
endfunction()

pabt_run(0 generate scene --list-families)
string(REGEX MATCHALL "(^|\n)[a-z_]+\t" lines "${LAST_OUT}")
set(families "")
foreach(l IN LISTS lines)
  string(STRIP "${l}" l)
  list(APPEND families "${l}")
endforeach()
list(LENGTH families n)
if(n LESS 10)
  message(FATAL_ERROR "expected at least 10 families, got ${n}: ${families}")
endif()

set(files "")
foreach(family IN LISTS families)
  foreach(seed RANGE 1 20)
    set(f "${WORK}/scenes/${family}_${seed}.yaml")
    pabt_run(0 generate scene --family ${family} --seed ${seed} -o ${f})
    list(APPEND files "${f}")
  endforeach()
endforeach()
pabt_run(0 validate ${files})

# Deterministic: the same file again, to standard output.
pabt_run(0 generate scene --family clutter --seed 5)
file(READ "${WORK}/scenes/clutter_5.yaml" written)
if(NOT LAST_OUT STREQUAL written)
  message(FATAL_ERROR "generate scene --family clutter --seed 5 wrote two different files")
endif()

pabt_run(2 generate scene --family no_such_family --seed 1)
pabt_run(2 generate scene --seed 1)

# Paths with ':' and '#': unquoted, YAML would read a mapping and a comment.
set(odd "${WORK}/robots: #1")
file(COPY "${SOURCE}/scenarios/robots/single_arm.urdf" "${SOURCE}/scenarios/robots/dual_arm.urdf"
     DESTINATION "${odd}")
pabt_run(0 generate rearrangement --objects 2 --urdf "${odd}/single_arm.urdf" -o ${WORK}/odd_rearrangement.yaml)
pabt_run(0 validate ${WORK}/odd_rearrangement.yaml)
pabt_run(0 generate scene --family faults --seed 2 --robot-dir "robots: #1" -o ${WORK}/odd_scene.yaml)
pabt_run(0 validate ${WORK}/odd_scene.yaml)

# A few scenes end to end, to the outcome their expect: block names.
foreach(scene open_room_1 faults_1 events_1)
  pabt_run(0 test ${WORK}/scenes/${scene}.yaml)
endforeach()
