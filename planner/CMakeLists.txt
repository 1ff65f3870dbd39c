# planner/: the domain (predicates, action templates), PA-BT expansion, conflicts and priority.
# May include bt/, world/, OMPL, FCL, Eigen; never executive/ (ARCHITECTURE.md).
# The world-independent geometry (OMPL, IK, samplers): motion/ and sampling/.
add_subdirectory(motion)

add_library(pabt_planner
  conflict.cpp
  domain.cpp
  literal.cpp
  pabt_planner.cpp
  plan_tree.cpp
  relaxed_cost.cpp
  relevant_actions.cpp
  sequence_planner.cpp
  xml_subtree.cpp
  manipulation/arm_actions.cpp
  manipulation/arm_steps.cpp
  manipulation/base_actions.cpp
  manipulation/manipulation_context.cpp
  manipulation/manipulation_domain.cpp
  manipulation/places.cpp
  manipulation/world_action.cpp
)
target_include_directories(pabt_planner PUBLIC ${PABT_SOURCE_ROOT})
target_link_libraries(pabt_planner PUBLIC pabt_bt pabt_world pabt_motion PRIVATE pabt_options)
