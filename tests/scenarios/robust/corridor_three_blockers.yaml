name: corridor_three_blockers
description: >
  Issue 19, several blockers on one route, in a layout the clutter family does not make: a
  2.4 m corridor, 1.1 m wide, with three cubes standing in it one behind the other, staggered
  across it. The route to the goal zone runs through the corridor; each cube must be carried
  out of the way (the first two to spots clear of the route, the last one too), and no spot the
  robot puts one on may block the route again.
seed: 1

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -3.0, y: {uniform: [-0.2, 0.2]}, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-4.5, -3], max: [4.5, 3]}

furniture:
  - {name: wall_north, size: [2.4, 0.1, 0.8], position: [0.0, 0.6, 0.4], color: grey}
  - {name: wall_south, size: [2.4, 0.1, 0.8], position: [0.0, -0.6, 0.4], color: grey}
  - {name: block_north, size: [0.1, 2.4, 0.8], position: [0.0, 1.85, 0.4], color: grey}
  - {name: block_south, size: [0.1, 2.4, 0.8], position: [0.0, -1.85, 0.4], color: grey}

objects:
  - {name: parcel, shape: box, size: [0.05, 0.05, 0.05], position: [-2.4, 0.9, 0.025], color: green}
  - {name: blocker_1, shape: box, size: [0.06, 0.06, 0.06], position: [-0.8, 0.2, 0.03], color: blue}
  - {name: blocker_2, shape: box, size: [0.06, 0.06, 0.06], position: [0.0, -0.2, 0.03], color: blue}
  - {name: blocker_3, shape: box, size: [0.06, 0.06, 0.06], position: [0.8, 0.1, 0.03], color: blue}

regions:
  - {name: goal_zone, min: [2.8, -0.3, 0.0], max: [3.4, 0.3, 0.3]}

goals:
  - in_region(parcel, goal_zone)

limits: {max_sim_time: 300}

expect:
  outcome: goal_reached
