name: alcove_inner_base_pose
description: >
  Generated (pabt generate scene --family conflicts --seed 2, issue 19): two cubes into the
  bays of a dead-end alcove, listed outer bay first. Once item_1 stands in bay_2, every base
  pose from which the arm reaches bay_1 stands on it: the base pose is taken where only that
  cube stands, and the cube is moved aside as a blocker of the route, instead of the Place
  re-sampling its placement until it is declared unachievable.
seed: 3

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -2.7, y: -0.202, theta: 0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-3.5, -2.5], max: [3.5, 2.5]}

furniture:
  - {name: alcove_north, size: [2, 0.1, 0.8], position: [2.5, 1.229, 0.4], color: grey}
  - {name: alcove_south, size: [2, 0.1, 0.8], position: [2.5, 0.181, 0.4], color: grey}

objects:
  - {name: item_1, shape: box, size: [0.05, 0.05, 0.05], position: [0.185, 0.469, 0.025], color: red}
  - {name: item_2, shape: box, size: [0.05, 0.05, 0.05], position: [-0.786, 0.818, 0.025], color: orange}

regions:
  - {name: bay_1, min: [3.13, 0.605, 0], max: [3.37, 0.805, 0.3]}
  - {name: bay_2, min: [2.58, 0.605, 0], max: [2.82, 0.805, 0.3]}

goals:
  - in_region(item_1, bay_2)
  - in_region(item_2, bay_1)

limits: {max_sim_time: 170}

expect:
  outcome: goal_reached
  facts:
    - completed: "Place(arm, item_2, bay_1#*)"
