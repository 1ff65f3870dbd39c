# pabt_motion (pabt::motion): the planner layer's geometry, independent of the world
# (docs/motion.md).
#   planner/motion/    base (SE(2)) and arm (joint-space) planning with OMPL, IK with Eigen
#   planner/sampling/  HBF-style samplers: grasps, placements, base poses
# Everything the world knows comes in through callbacks, so this needs OMPL and Eigen only,
# plus the header-only data types of world/pose.hpp and world/scene_spec.hpp. OMPL stays in
# the .cpp files (SimpleSetup.h costs seconds per translation unit).
add_library(pabt_motion STATIC
  arm_planner.cpp
  base_planner.cpp
  ik_solver.cpp
  ompl_messages.cpp
  ompl_query.cpp
  ../sampling/base_pose_sampler.cpp
  ../sampling/grasp_sampler.cpp
  ../sampling/placement_sampler.cpp
  ../sampling/release_approach.cpp
)
target_include_directories(pabt_motion PUBLIC $<BUILD_INTERFACE:${PABT_SOURCE_ROOT}>)
target_link_libraries(pabt_motion PUBLIC Eigen3::Eigen
                      PRIVATE pabt::wrapped_ompl $<BUILD_INTERFACE:pabt_options>)
target_compile_features(pabt_motion PUBLIC cxx_std_20)
pabt_export_library(pabt_motion NAME motion COMPONENT motion)
# ompl_query.hpp includes OMPL and is internal to the two planners.
pabt_install_headers(planner/motion EXCLUDE ompl_query.hpp)
pabt_install_headers(planner/sampling)
