name: two_blockers
description: >
  Written from the docs alone (issue 19): blocking_cube with two blockers side by side in the
  doorway. Clearing the first does not clear the way; the second must get its own subtree.
seed: 3

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -2.2, y: {uniform: [-0.3, 0.3]}, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}
  holding: {arm: arm, object: cube}

floor: {min: [-4, -3], max: [4, 3]}

furniture:
  - {name: wall_left, size: [0.1, 2.6, 0.8], position: [0.0, -1.7, 0.4], color: grey}
  - {name: wall_right, size: [0.1, 2.6, 0.8], position: [0.0, 1.7, 0.4], color: grey}

objects:
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [-1.8, 0.0, 0.4], color: green}
  - {name: blocker_a, shape: box, size: [0.06, 0.06, 0.06], position: [0.0, -0.2, 0.03], color: blue}
  - {name: blocker_b, shape: box, size: [0.06, 0.06, 0.06], position: [0.0, 0.2, 0.03], color: blue}

regions:
  - {name: goal_zone, min: [1.8, -0.3, 0.0], max: [2.4, 0.3, 0.3]}

goals:
  - in_region(cube, goal_zone)

limits: {max_sim_time: 250}

# Each blocker gets its own way to clear the route (MoveAside guarded by blocks(object,
# place)); the first carried aside, its way no longer applies and the second's takes over.
# Before that, MoveAside stayed bound to blocker_a: the robot carried it about until the
# progress monitor ended the run as a livelock.
expect:
  outcome: goal_reached
  max_sim_time: 90
  facts:
    - started: "MoveAside(arm, blocker_a, *)"
    - started: "Pick(arm, blocker_b)"
