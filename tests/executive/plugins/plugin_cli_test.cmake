# Domain plugins through the `pabt` program (docs/writing-a-domain.md, "As a plugin"): the
# office example's coffee.yaml run by `pabt test` with trace, DOT snapshots, report and its
# expect: block, by `pabt run` under the baseline and by `pabt batch` under both executives;
# then the errors of a library that cannot be used, each one located line and exit 2.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
include("${SOURCE}/tests/scenarios/expect_run.cmake")
set(coffee "${SOURCE}/examples/office_executive/coffee.yaml")
get_filename_component(plugin_dir "${OFFICE_PLUGIN}" DIRECTORY)

# ---- the scenario's plugin: office_domain.so, found on PABT_PLUGIN_PATH ----
set(ENV{PABT_PLUGIN_PATH} "${WORK}/no_such_folder:${plugin_dir}")
expect_run(0 ARGS test ${coffee} --trace ${WORK}/t.jsonl --dot-dir ${WORK}/dot
                   --report ${WORK}/r.json
           OUT_MATCH "office_coffee +goal_reached +goal_reached .* pass\n1 of 1 scenarios passed")
file(READ "${WORK}/r.json" report)
if(NOT report MATCHES "\"outcome\": *\"goal_reached\"" OR NOT report MATCHES "office_coffee")
  message(FATAL_ERROR "the report of the plugin's run:\n${report}")
endif()
file(STRINGS "${WORK}/t.jsonl" trace_lines)
list(LENGTH trace_lines n)
if(n LESS 10 OR NOT trace_lines MATCHES "OpenDoor\\(kitchen_door\\)")
  message(FATAL_ERROR "the trace of the plugin's run has ${n} lines:\n${trace_lines}")
endif()
file(GLOB dots "${WORK}/dot/*.dot")
list(LENGTH dots n)
if(n LESS 2)
  message(FATAL_ERROR "the plugin's run wrote ${n} DOT snapshots")
endif()

# Disjunctive and negated goals through a scenario: any_of(served(tea), served(coffee)) and
# not door_open(kitchen_door), under PA-BT and under the baseline, whose plan search takes both.
set(tea "${SOURCE}/examples/office_executive/tea_or_coffee.yaml")
expect_run(0 ARGS test ${tea} --dot-dir ${WORK}/tea_dot
           OUT_MATCH "office_tea_or_coffee +goal_reached +goal_reached .* pass")
file(GLOB tea_dots "${WORK}/tea_dot/*.dot")
list(SORT tea_dots)
list(POP_BACK tea_dots final_dot)
file(READ "${final_dot}" dot)
if(NOT dot MATCHES "any_of\\(served\\(tea\\), served\\(coffee\\)\\)" OR NOT dot MATCHES "not door_open\\(kitchen_door\\)")
  message(FATAL_ERROR "the final tree of tea_or_coffee.yaml lacks its any_of or not node:\n${dot}")
endif()
expect_run(0 ARGS test ${tea} --executive replan
           OUT_MATCH "office_tea_or_coffee +goal_reached +goal_reached .* pass")

# The trace is the same on a second run (one seed, one trace).
expect_run(0 ARGS test ${coffee} --trace ${WORK}/t2.jsonl)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK}/t.jsonl" "${WORK}/t2.jsonl"
                RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "two runs of coffee.yaml wrote different traces")
endif()

# Both executives: each run has its own files. The expect: block describes PA-BT's run (the
# tree halts GoTo(kitchen) when the door shuts); the baseline's GoTo fails there instead, which
# its replan: overrides say.
expect_run(0 ARGS test ${coffee} --executive both --report ${WORK}/both.json
           OUT_MATCH "office_coffee \\(pabt\\) .* pass\n.*office_coffee \\(replan\\) +goal_reached .* pass")
foreach(kind pabt replan)
  if(NOT EXISTS "${WORK}/both.coffee.${kind}.json")
    message(FATAL_ERROR "pabt test --executive both wrote no both.coffee.${kind}.json")
  endif()
endforeach()
expect_run(0 ARGS run ${coffee} --executive replan OUT_MATCH "office_coffee: goal reached")

# pabt batch: every child process loads the plugin too (the environment, and --domain-plugin).
expect_run(0 ARGS batch ${coffee} --seeds 1..2 --executive both -j2 -q --out ${WORK}/b.jsonl)
file(STRINGS "${WORK}/b.jsonl" lines)
list(LENGTH lines n)
string(REGEX MATCHALL "\"outcome\": *\"goal_reached\"" reached "${lines}")
list(LENGTH reached r)
if(NOT n EQUAL 4 OR NOT r EQUAL 4)
  message(FATAL_ERROR "pabt batch over the plugin: ${n} lines, ${r} reached:\n${lines}")
endif()
unset(ENV{PABT_PLUGIN_PATH})
expect_run(0 ARGS batch ${coffee} --seeds 3 -q --out ${WORK}/b2.jsonl
                    --domain-plugin ${OFFICE_PLUGIN})

# ---- errors: one located line, exit 2 ----
# Without the search path the scenario's plugin is not found; the message says where it looked.
expect_run(2 ARGS run ${coffee}
           ERR_MATCH "coffee.yaml:12:[0-9]+: plugin: no domain plugin 'office_domain.so'; looked in .*office_executive/ \\(PABT_PLUGIN_PATH is not set\\)\n$")
# --domain-plugin registers the domain: the scenario's plugin: is then not needed.
expect_run(0 ARGS run ${coffee} --domain-plugin ${OFFICE_PLUGIN} --quiet
           OUT_MATCH "office_coffee: goal reached")
expect_run(2 ARGS run ${coffee} --domain-plugin ${WORK}/missing.so
           ERR_MATCH "missing.so: cannot read the domain plugin .*missing.so \\(No such file or directory\\)\n$")

function(scenario name domain)
  file(WRITE "${WORK}/${name}.yaml" "name: ${name}\ndomain: ${domain}\nfacts: [robot_at(office)]\ngoals: [served(coffee)]\n")
endfunction()
scenario(no_entry "{name: office, plugin: ${NOT_A_PLUGIN}}")
expect_run(2 ARGS run ${WORK}/no_entry.yaml
           ERR_MATCH "no_entry.yaml:2:[0-9]+: plugin: not a pabt domain plugin: the library defines no pabt_domain_plugin_abi \\(define its entry point with PABT_REGISTER_DOMAINS")
scenario(wrong_abi "{name: office, plugin: ${WRONG_ABI_PLUGIN}}")
expect_run(2 ARGS run ${WORK}/wrong_abi.yaml
           ERR_MATCH "wrong_abi.yaml:2:[0-9]+: plugin: the domain plugin was built against pabt 9.9.9 \\(domain plugin ABI [0-9]+\\), this is pabt [0-9.]+ \\(domain plugin ABI [0-9]+\\): rebuild it against this pabt\n$")
scenario(not_a_library "{name: office, plugin: ${coffee}}")
expect_run(2 ARGS run ${WORK}/not_a_library.yaml
           ERR_MATCH "not_a_library.yaml:2:[0-9]+: plugin: cannot load the domain plugin: ")
scenario(typo "{name: offfice, plugin: ${OFFICE_PLUGIN}}")
expect_run(2 ARGS run ${WORK}/typo.yaml
           ERR_MATCH "typo.yaml:2:16: domain 'offfice' is not registered \\(did you mean 'office'\\?\\); its plugin registers office\n$")
scenario(unknown "kitchen")
expect_run(2 ARGS validate ${WORK}/unknown.yaml
           ERR_MATCH "unknown.yaml:2:9: domain 'kitchen' is not registered \\(known: manipulation\\); name the library that defines it")
# With the plugin loaded by the command line, the file's plugin: is not needed, and the name is
# still checked.
expect_run(2 ARGS validate ${WORK}/typo.yaml --domain-plugin ${OFFICE_PLUGIN}
           ERR_MATCH "typo.yaml:2:16: domain 'offfice' is not registered")
scenario(office "office")
expect_run(0 ARGS validate ${WORK}/office.yaml --domain-plugin ${OFFICE_PLUGIN}
           OUT_MATCH "office.yaml: ok")

# ---- the goal syntax of disjunctions and negations: located errors ----
function(goal_file name goals)
  file(WRITE "${WORK}/${name}.yaml" "domain: office\nfacts: [robot_at(office)]\ngoals:\n${goals}")
endfunction()
goal_file(one_alternative "  - any_of: [served(tea)]\n")
expect_run(2 ARGS validate ${WORK}/one_alternative.yaml --domain-plugin ${OFFICE_PLUGIN}
           ERR_MATCH "one_alternative.yaml:4:13: .*expected at least two alternatives")
goal_file(nested "  - any_of: [served(tea), {any_of: [served(coffee), served(tea)]}]\n")
expect_run(2 ARGS validate ${WORK}/nested.yaml --domain-plugin ${OFFICE_PLUGIN}
           ERR_MATCH "nested.yaml:4:.*an any_of inside an any_of")
goal_file(not_of_any "  - not: {any_of: [served(coffee), served(tea)]}\n")
expect_run(2 ARGS validate ${WORK}/not_of_any.yaml --domain-plugin ${OFFICE_PLUGIN}
           ERR_MATCH "not_of_any.yaml:4:.*not takes one literal")
goal_file(not_unknown "  - not: door_opn(kitchen_door)\n")
expect_run(2 ARGS validate ${WORK}/not_unknown.yaml --domain-plugin ${OFFICE_PLUGIN}
           ERR_MATCH "not_unknown.yaml:4:.*door_opn")
goal_file(both_fine "  - any_of: [served(tea), {not: door_open(kitchen_door)}]\n")
expect_run(0 ARGS validate ${WORK}/both_fine.yaml --domain-plugin ${OFFICE_PLUGIN})
