# Test-only support that the tests and the benchmarks share; never installed.
#   pabt_strips_world  strips_world.hpp: a symbolic STRIPS world and domain for the PA-BT core,
#                      so it needs pabt::core only.
#   pabt_motion_scene  fcl_scene.hpp: a small FCL scene, the stand-in for the world's in the
#                      geometry's tests and benchmark; four_dof_arm.hpp: their test arm.
add_library(pabt_strips_world INTERFACE)
target_include_directories(pabt_strips_world INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pabt_strips_world INTERFACE pabt::core)

add_library(pabt_motion_scene STATIC fcl_scene.cpp)
target_include_directories(pabt_motion_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pabt_motion_scene PUBLIC pabt::motion PRIVATE fcl pabt_options)
