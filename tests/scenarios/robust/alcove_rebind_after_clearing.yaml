name: alcove_rebind_after_clearing
description: >
  Generated (pabt generate scene --family conflicts --seed 10, issue 19): three cubes into the
  bays of a dead-end alcove 0.83 m wide, listed outer bay first. When the release of item_2 in
  bay_2 was bound, item_1 stood in bay_3 where the near-side base poses are, so every pose
  drawn stood deeper in the alcove than bay_2 and its route passed over the release point. The
  tree then moved item_1 away, but the drive kept the route bound before: the robot placed
  item_2 from the far side, was shut in behind it, moved it aside and placed it again, and the
  run reached the generator's time limit (230 s) still progressing.
  A route bound over its release point is bound afresh when its drive starts
  (RouteBinder::rebind_route_over_release), at most twice.
seed: 1

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -2.7, y: 0.064, theta: 0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-3.5, -2.5], max: [3.5, 2.5]}

furniture:
  - {name: alcove_north, size: [2.55, 0.1, 0.8], position: [2.225, 1.46, 0.4], color: grey}
  - {name: alcove_south, size: [2.55, 0.1, 0.8], position: [2.225, 0.527, 0.4], color: grey}

objects:
  - {name: item_1, shape: box, size: [0.05, 0.05, 0.05], position: [-0.864, 0.776, 0.025], color: red}
  - {name: item_2, shape: box, size: [0.05, 0.05, 0.05], position: [-1.394, 1.272, 0.025], color: orange}
  - {name: item_3, shape: box, size: [0.05, 0.05, 0.05], position: [-0.481, 0.026, 0.025], color: blue}

regions:
  - {name: bay_1, min: [3.13, 0.893, 0], max: [3.37, 1.093, 0.3]}
  - {name: bay_2, min: [2.58, 0.893, 0], max: [2.82, 1.093, 0.3]}
  - {name: bay_3, min: [2.03, 0.893, 0], max: [2.27, 1.093, 0.3]}

goals:
  - in_region(item_1, bay_3)
  - in_region(item_2, bay_2)
  - in_region(item_3, bay_1)

limits: {max_sim_time: 230}

expect:
  outcome: goal_reached
