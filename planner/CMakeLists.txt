# planner/: three libraries (docs/architecture.md).
#   pabt::core          the top-level files: literals, the domain interface, PA-BT expansion,
#                       conflicts and priority, the baseline's plan search. bt/ only: no world,
#                       no geometry, so that a symbolic domain builds against it alone.
#   pabt::motion        motion/ and sampling/: world-independent geometry (OMPL, Eigen).
#   pabt::manipulation  manipulation/: the built-in domain, bound to the world; never
#                       executive/.
add_subdirectory(motion)

add_library(pabt_core
  condition.cpp
  conflict.cpp
  domain.cpp
  effects.cpp
  literal.cpp
  pabt_planner.cpp
  plan_tree.cpp
  relaxed_cost.cpp
  relevant_actions.cpp
  sequence_planner.cpp
  xml_subtree.cpp
)
target_include_directories(pabt_core PUBLIC $<BUILD_INTERFACE:${PABT_SOURCE_ROOT}>)
target_link_libraries(pabt_core PUBLIC pabt_bt PRIVATE $<BUILD_INTERFACE:pabt_options>)
target_compile_features(pabt_core PUBLIC cxx_std_20)
pabt_export_library(pabt_core NAME core COMPONENT core)
pabt_install_headers(planner EXCLUDE manipulation motion sampling)

add_library(pabt_manipulation
  manipulation/arm_actions.cpp
  manipulation/arm_steps.cpp
  manipulation/back_off.cpp
  manipulation/make_room.cpp
  manipulation/base_actions.cpp
  manipulation/manipulation_context.cpp
  manipulation/manipulation_domain.cpp
  manipulation/robot_checker.cpp
  manipulation/route_book.cpp
  manipulation/reach_planner.cpp
  manipulation/route_binder.cpp
  manipulation/place_geometry.cpp
  manipulation/mover_checks.cpp
  manipulation/places.cpp
  manipulation/wait_ledger.cpp
  manipulation/route_clearance.cpp
  manipulation/world_action.cpp
)
target_include_directories(pabt_manipulation PUBLIC $<BUILD_INTERFACE:${PABT_SOURCE_ROOT}>)
target_link_libraries(pabt_manipulation PUBLIC pabt_core pabt_world pabt_motion
                      PRIVATE $<BUILD_INTERFACE:pabt_options>)
pabt_export_library(pabt_manipulation NAME manipulation COMPONENT manipulation)
pabt_install_headers(planner/manipulation)

# The name of the core and the built-in domain when they were one library, kept inside this
# build for the targets that link both.
add_library(pabt_planner ALIAS pabt_manipulation)
