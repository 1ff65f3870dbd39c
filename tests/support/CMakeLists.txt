# Test-only support that the tests and the benchmarks share; never installed.
#   pabt_strips_world  strips_world.hpp: a symbolic STRIPS world and domain for the PA-BT core,
#                      so it needs pabt::core only.
add_library(pabt_strips_world INTERFACE)
target_include_directories(pabt_strips_world INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pabt_strips_world INTERFACE pabt::core)
