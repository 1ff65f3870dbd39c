name: three_goals
description: >
  Written from the docs alone (issue 19): three cubes in a row in a corridor, each to be
  carried to the goal region beyond its end, the farthest listed first. Fetching the farthest
  needs the way past the nearer two, and carrying any of them needs the free hand: the goals'
  order forces conflicts.
seed: 5

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -3.0, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-4, -2.5], max: [4, 2.5]}

furniture:
  - {name: north_block, size: [4.0, 1.8, 0.8], position: [0.0, 1.6, 0.4], color: grey}
  - {name: south_block, size: [4.0, 1.8, 0.8], position: [0.0, -1.6, 0.4], color: grey}

objects:
  - {name: cube_1, shape: box, size: [0.05, 0.05, 0.05], position: [-1.2, 0.0, 0.025], color: red}
  - {name: cube_2, shape: box, size: [0.05, 0.05, 0.05], position: [0.0, 0.0, 0.025], color: green}
  - {name: cube_3, shape: box, size: [0.05, 0.05, 0.05], position: [1.2, 0.0, 0.025], color: blue}

regions:
  - {name: goal_zone, min: [2.8, -0.6, 0.0], max: [3.6, 0.6, 0.3]}

goals:
  - in_region(cube_3, goal_zone)
  - in_region(cube_2, goal_zone)
  - in_region(cube_1, goal_zone)

limits: {max_sim_time: 400}

# It reaches the goal before and after the progress monitor (52 s, seed 5; the robot passes
# beside the nearer cubes, so no conflict arises after all): a check that the
# monitor leaves a run with three goals and re-visits of one corridor alone.
expect:
  outcome: goal_reached
  max_sim_time: 120
  first_action: "MoveTo(arm, cube_3)"
  facts:
    - completed: "Place(arm, cube_3, goal_zone#*)"
