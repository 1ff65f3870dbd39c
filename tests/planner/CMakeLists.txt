# The PA-BT core on symbolic domains (the STRIPS world of tests/support): linked against
# pabt::core alone, so a core that reaches for the world or the geometry fails to link here.
pabt_add_unit_tests(pabt_core_tests LAYER core
  SOURCES
    conflict_test.cpp
    cycle_response_test.cpp
    goal_order_test.cpp
    dead_precondition_resample_test.cpp
    disjunctive_conditions_test.cpp
    disjunction_conflict_test.cpp
    domain_checks_test.cpp
    stale_subtree_refresh_test.cpp
    example_7_3_test.cpp
    fault_tolerance_test.cpp
    give_up_test.cpp
    literal_test.cpp
    safety_test.cpp
    sequence_planner_test.cpp
    unachievable_test.cpp
  LIBS pabt::core pabt_strips_world)

# The built-in manipulation domain, bound to the world.
pabt_add_unit_tests(pabt_planner_tests LAYER planner
  SOURCES
    back_off_test.cpp
    battery_monitor_test.cpp
    make_room_test.cpp
    manipulation_domain_test.cpp
    objects_between_hands_test.cpp
    seven_dof_ik_test.cpp
    wait_bound_test.cpp
  LIBS pabt::manipulation)

# planner/ geometry: motion planning, IK and samplers (pabt_motion). The FCL scene of
# tests/support stands in for the world's; bench/motion_bench.cpp uses it and the test arm too.
pabt_add_unit_tests(pabt_motion_tests LAYER planner
  SOURCES
    arm_planner_test.cpp
    base_clearance_test.cpp
    base_planner_test.cpp
    base_pose_sampler_test.cpp
    grasp_sampler_test.cpp
    ik_solver_test.cpp
    ompl_messages_test.cpp
    placement_sampler_test.cpp
    release_approach_test.cpp
  LIBS pabt_motion_scene)
