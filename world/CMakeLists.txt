# world/: the simulated world the executive acts in, pabt::world. Bullet, FCL, urdfdom, Assimp, Eigen
# and the standard library only (docs/architecture.md); the heavy headers stay inside the .cpp
# files that need them (Bullet: physics_world.cpp, FCL: collision_scene.cpp, fcl_geometry.*
# and self_collision_matrix.cpp, urdfdom: urdf_parse.cpp, Assimp: mesh_loader.cpp).
add_library(pabt_world
  base_path_follower.cpp
  collision_scene.cpp
  commands.cpp
  convex_envelope.cpp
  default_tuck.cpp
  event_schedule.cpp
  fault_injector.cpp
  fcl_geometry.cpp
  geometry.cpp
  joint_path_follower.cpp
  kinematics.cpp
  link_mesh_reader.cpp
  link_visuals.cpp
  mesh_loader.cpp
  mover_path.cpp
  package_resolver.cpp
  physics_world.cpp
  robot_arms.cpp
  robot_model.cpp
  robot_model_builder.cpp
  scene_geometry_check.cpp
  scene_validation.cpp
  self_collision_cache.cpp
  self_collision_matrix.cpp
  simulation.cpp
  simulation_control.cpp
  simulation_events.cpp
  urdf_parse.cpp
  urdf_text.cpp
)
target_include_directories(pabt_world PUBLIC $<BUILD_INTERFACE:${PABT_SOURCE_ROOT}>)
target_link_libraries(pabt_world
  PUBLIC Eigen3::Eigen
  PRIVATE pabt::wrapped_bullet fcl urdfdom::urdfdom_model assimp::assimp $<BUILD_INTERFACE:pabt_options>)
target_compile_features(pabt_world PUBLIC cxx_std_20)
pabt_export_library(pabt_world NAME world COMPONENT world)
pabt_install_headers(world EXCLUDE fcl_geometry.hpp urdf_parse.hpp)
