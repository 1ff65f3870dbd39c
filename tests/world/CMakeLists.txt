pabt_add_unit_tests(pabt_world_tests LAYER world
  SOURCES
    collision_scene_test.cpp
    controllers_test.cpp
    default_tuck_test.cpp
    determinism_test.cpp
    events_test.cpp
    faults_test.cpp
    grasping_test.cpp
    kinematics_test.cpp
    link_visuals_test.cpp
    mesh_test.cpp
    mobile7_model_test.cpp
    package_resolver_test.cpp
    physics_test.cpp
    reach_test.cpp
    robot_envelope_test.cpp
    joint_types_test.cpp
    robot_model_test.cpp
    self_collision_test.cpp
  LIBS pabt_world)
