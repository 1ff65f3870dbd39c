# fuzz/: libFuzzer targets for the two parsers that read files a user writes (docs/fuzzing.md).
# Built with -DPABT_FUZZ=ON and clang, under AddressSanitizer + UndefinedBehaviorSanitizer
# (PABT_FUZZ turns PABT_SANITIZE on). Each target is one input format:
#   fuzz_scenario  scenario YAML -> executive::Scenario, through cli::load (what `pabt validate`
#                  calls: goals against the domain's predicates, arms against the URDF)
#   fuzz_urdf      URDF XML -> world::RobotModel
add_executable(fuzz_scenario scenario_fuzzer.cpp fuzz_files.cpp
                             ${PABT_SOURCE_ROOT}/executive/cli/cli_support.cpp)
target_link_libraries(fuzz_scenario PRIVATE pabt_executive pabt_options)

add_executable(fuzz_urdf urdf_fuzzer.cpp fuzz_files.cpp)
target_link_libraries(fuzz_urdf PRIVATE pabt_world pabt_options)

foreach(target fuzz_scenario fuzz_urdf)
  target_include_directories(${target} PRIVATE ${PABT_SOURCE_ROOT})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  # The seeds' robots (`urdf: robots/dual_arm.urdf`, `../robots/tiny.urdf`) are linked into
  # the fuzzer's work folder from here.
  target_compile_definitions(${target} PRIVATE PABT_SOURCE_DIR="${PABT_SOURCE_ROOT}")
endforeach()
